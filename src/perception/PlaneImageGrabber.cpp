#include <siftvs/perception/PlaneImageGrabber.h>

#include <utility>
#include <vector>

#include <visp3/core/vpImageConvert.h>
#include <visp3/core/vpPoint.h>

#include <siftvs/Exception.h>

namespace siftvs::perception
{
namespace
{

constexpr double kNearPlane = 1e-3; // m: a corner nearer the camera than this (or behind it) hides the plane

} // namespace


// the plane's corners in w, TL TR BR BL as vpImageSimulator wants them
PlaneImageGrabber::PlaneImageGrabber(const TexturedPlane &plane, const vpCameraParameters &cam, unsigned int rows,
                                     unsigned int cols, PoseSource wMc)
  : m_plane(plane), m_cam(cam), m_wMc(std::move(wMc)), m_simulator(vpImageSimulator::GRAY_SCALED)
{
  if (plane.texture.getSize() == 0 || !(plane.width > 0.0) || !(plane.height > 0.0) || rows == 0 || cols == 0) {
    throw Exception(Exception::Code::InvalidArgument,
                    "PlaneImageGrabber: needs a texture, a plane size > 0 m and an image size > 0 px");
  }
  if (!m_wMc) {
    throw Exception(Exception::Code::InvalidArgument, "PlaneImageGrabber: needs a camera pose callback");
  }
  height = rows;
  width = cols;
  const double w = plane.width / 2, h = plane.height / 2;
  std::vector<vpPoint> corners{vpPoint(-w, -h, 0), vpPoint(w, -h, 0), vpPoint(w, h, 0), vpPoint(-w, h, 0)};
  for (vpPoint &corner : corners) {
    m_wCorners.push_back(plane.wMo * vpColVector({corner.get_oX(), corner.get_oY(), corner.get_oZ(), 1.0}));
    corner.changeFrame(plane.wMo); // plane frame -> w
    corner.set_oX(corner.get_X());
    corner.set_oY(corner.get_Y());
    corner.set_oZ(corner.get_Z());
  }
  m_simulator.setInterpolationType(vpImageSimulator::BILINEAR_INTERPOLATION);
  vpImage<unsigned char> texture = plane.texture;
  m_simulator.init(texture, corners);
  init = true;
}


// sizes the image
void PlaneImageGrabber::open(vpImage<unsigned char> &I) { I.resize(height, width, 0); }


// sizes the image
void PlaneImageGrabber::open(vpImage<vpRGBa> &I) { I.resize(height, width, vpRGBa(0)); }


// the view from the camera pose at this instant
void PlaneImageGrabber::acquire(vpImage<unsigned char> &I) { render(m_wMc(), I); }


// the grey view in colour
void PlaneImageGrabber::acquire(vpImage<vpRGBa> &I)
{
  render(m_wMc(), m_gray);
  vpImageConvert::convert(m_gray, I);
}


// cMw = wMc^-1; vpImageSimulator neither resizes nor clears, so both here
void PlaneImageGrabber::render(const vpHomogeneousMatrix &wMc, vpImage<unsigned char> &I)
{
  I.resize(height, width);
  I = 0;
  const vpHomogeneousMatrix cMw = wMc.inverse();
  for (const vpColVector &wX : m_wCorners) {
    const double Z = cMw[2][0] * wX[0] + cMw[2][1] * wX[1] + cMw[2][2] * wX[2] + cMw[2][3]; // depth in c
    if (Z < kNearPlane) {
      return; // vpImageSimulator crashes on a corner behind the camera: the plane is not drawn
    }
  }
  m_simulator.setCameraPosition(cMw);
  m_simulator.getImage(I, m_cam);
}

} // namespace siftvs::perception
