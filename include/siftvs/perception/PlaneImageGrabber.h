/*!
  \file PlaneImageGrabber.h
  \brief A camera made of ViSP's image simulator: a textured plane seen from a pose the robot reports,
  as a vpFrameGrabber, to try a program on ViSP's simulated robots before the real camera.
*/
#ifndef SIFTVS_PERCEPTION_PLANEIMAGEGRABBER_H
#define SIFTVS_PERCEPTION_PLANEIMAGEGRABBER_H

#include <functional>
#include <vector>

#include <visp3/core/vpCameraParameters.h>
#include <visp3/core/vpFrameGrabber.h>
#include <visp3/core/vpHomogeneousMatrix.h>
#include <visp3/core/vpImage.h>
#include <visp3/robot/vpImageSimulator.h>

namespace siftvs::perception
{

//! A flat textured target: the image, its size, where it is.
struct TexturedPlane
{
  vpImage<unsigned char> texture; //!< what is printed on it (stretched over the whole plane)
  double width = 0.8;             //!< along the texture's columns (plane x), m
  double height = 0.6;            //!< along the texture's rows (plane y), m
  vpHomogeneousMatrix wMo;        //!< the plane's frame (origin at its centre, x right, y down, z into it) in w
};

/*!
  \brief Renders a TexturedPlane with vpImageSimulator (bilinear, black background) at the camera pose
  wMc a callback returns, e.g. `[&] { return robot.pose(); }`: every acquire() is the robot camera's
  current view.

  A plane is seen from the side its z axis points away from: the camera at wMo · (0, 0, −d), identity
  rotation, sees it fronto-parallel at distance d, its centre on the optical axis. No noise, no blur,
  no light: a world the camera sees exactly; it is for trying a program, not for scoring perception. A
  plane with a corner behind the camera (or within 1 mm of it) is not drawn at all: vpImageSimulator does
  not clip, and crashes on such a corner.
*/
class PlaneImageGrabber : public vpFrameGrabber
{
public:
  //! The camera pose wMc, metres.
  using PoseSource = std::function<vpHomogeneousMatrix()>;

  /*!
    \param plane the target. \param cam intrinsics. \param rows, cols image size, px.
    \param wMc the camera's pose at each acquire().
    \throw siftvs::Exception InvalidArgument for an empty texture, a size ≤ 0, an empty \p wMc.
  */
  PlaneImageGrabber(const TexturedPlane &plane, const vpCameraParameters &cam, unsigned int rows, unsigned int cols,
                    PoseSource wMc);

  //! Sizes \p I (no frame is taken).
  void open(vpImage<unsigned char> &I) override;
  //! Sizes \p I (no frame is taken).
  void open(vpImage<vpRGBa> &I) override;
  //! The view from the current pose.
  void acquire(vpImage<unsigned char> &I) override;
  //! The view from the current pose, grey in colour.
  void acquire(vpImage<vpRGBa> &I) override;
  //! Nothing to release.
  void close() override {}

  //! The view from camera pose \p wMc into \p I (resized), e.g. the reference image at the goal.
  void render(const vpHomogeneousMatrix &wMc, vpImage<unsigned char> &I);

private:
  TexturedPlane m_plane;
  vpCameraParameters m_cam;
  PoseSource m_wMc;
  vpImageSimulator m_simulator;
  vpImage<unsigned char> m_gray;       // the colour acquire's grey frame
  std::vector<vpColVector> m_wCorners; // the plane's corners in w, homogeneous (4)
};

} // namespace siftvs::perception

#endif
