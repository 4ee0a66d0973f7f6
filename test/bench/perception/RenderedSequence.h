/*!
  \file RenderedSequence.h
  \brief A fixed sequence of rendered frames along a converging 6DOF trajectory, with the true homographies.
*/
#ifndef SIFTVS_BENCH_PERCEPTION_RENDEREDSEQUENCE_H
#define SIFTVS_BENCH_PERCEPTION_RENDEREDSEQUENCE_H

#include <vector>

#include <opencv2/core.hpp>
#include <visp3/core/vpCameraParameters.h>

#include <siftvs/sim/PoseDisplacement.h>

namespace siftvs::bench
{

//! How to record a sequence.
struct SequenceSpec
{
  int width = 640;  //!< image width, px
  int height = 480; //!< image height, px
  int frames = 20;  //!< number of current frames
  //! start displacement from the scene's reference pose (mm, deg; siftvs::sim::Displacement convention)
  sim::Displacement start{30.0, -20.0, 30.0, 8.0, -8.0, 30.0};
  //! frame k is at the fraction decay^k of the start displacement along the SE(3) geodesic: a servo with
  //! gain 0.3 per period (siftvs_servo's default 7.5 1/s at 40 ms) shrinks its error by 0.7 per frame
  double decay = 0.7;
  /*!
    The target's texture reduced to this fraction of its resolution (area averaging) and enlarged back, in
    (0, 1]: 1 is the project's texture; 0.25 keeps only its coarse detail, a texture of another keypoint density
    (about a fifth of the keypoints at 640×480).
  */
  double textureDetail = 1.0;
};

//! Reference image, current frames and the plane-induced homography of each frame.
struct RenderedSequence
{
  vpCameraParameters cam;         //!< intrinsics of every image
  cv::Mat reference;              //!< grey image at the scene's reference pose (CV_8UC1)
  std::vector<cv::Mat> frames;    //!< grey current images, first = start pose (CV_8UC1)
  std::vector<cv::Matx33d> trueH; //!< per frame: reference pixels → frame pixels, from the poses and the target plane
};

/*!
  \brief Renders the free-camera scene (scene_free_camera.xml, "free") along the trajectory of \p spec, with
  the target's texture reduced to SequenceSpec::textureDetail.

  Grey conversion is OpenCV's BGR2GRAY, as siftvs_servo does.
  \throw siftvs::Exception from the simulator (missing model, no OSMesa context).
*/
RenderedSequence recordSequence(const SequenceSpec &spec);

} // namespace siftvs::bench

#endif
