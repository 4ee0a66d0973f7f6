// The poster of ViSP's own simulators for the tests of GrabberObserver and the closed loops through
// VispRobot: a 0.8 x 0.6 m plane with a random texture, a 640x480 camera (fx = fy = 502.3 px), the goal
// 0.6 m in front of the plane's centre, fronto-parallel.
#ifndef SIFTVS_TEST_PERCEPTION_VISPPOSTER_H
#define SIFTVS_TEST_PERCEPTION_VISPPOSTER_H

#include <visp3/core/vpCameraParameters.h>
#include <visp3/core/vpImageConvert.h>
#include <visp3/core/vpRxyzVector.h>

#include <siftvs/perception/PlaneImageGrabber.h>

#include "SyntheticImages.h"

namespace siftvs::perception::test
{

constexpr unsigned int kPosterRows = 480;
constexpr unsigned int kPosterCols = 640;
constexpr double kGoalDistance = 0.6; // m

//! The poster's camera.
inline vpCameraParameters posterCamera()
{
  vpCameraParameters cam;
  cam.initPersProjWithoutDistortion(502.3, 502.3, 319.5, 239.5);
  return cam;
}

//! The poster, seen fronto-parallel from wMgoal at kGoalDistance.
inline TexturedPlane posterFacing(const vpHomogeneousMatrix &wMgoal)
{
  TexturedPlane plane;
  vpImageConvert::convert(test::makeTexture(cv::Size(800, 600), 11), plane.texture);
  plane.wMo = wMgoal * vpHomogeneousMatrix(0, 0, kGoalDistance, 0, 0, 0);
  return plane;
}

//! (dx, dy, dz) mm and (rx, ry, rz) deg (Rxyz) as a displacement.
inline vpHomogeneousMatrix displacement(double dx, double dy, double dz, double rx, double ry, double rz)
{
  return vpHomogeneousMatrix(vpTranslationVector(1e-3 * dx, 1e-3 * dy, 1e-3 * dz),
                             vpRotationMatrix(vpRxyzVector(vpMath::rad(rx), vpMath::rad(ry), vpMath::rad(rz))));
}

} // namespace siftvs::perception::test

#endif
