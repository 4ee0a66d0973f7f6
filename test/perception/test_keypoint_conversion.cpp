// siftvs::toSiftPoint / toCorrespondences (src/perception): cv::KeyPoint (pixels, degrees) to normalized SiftPoint.
#include <cmath>
#include <limits>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/core/types.hpp>
#include <visp3/core/vpCameraParameters.h>

#include <siftvs/Exception.h>

#include "KeyPointConversion.h"

namespace
{

using siftvs::Exception;
using siftvs::perception::toCorrespondences;
using siftvs::perception::toSiftPoint;

constexpr double kTol = 1e-6; // float keypoint fields converted to double
constexpr double kDeg = M_PI / 180.0;

// positions follow x = (u − u0)/px, y = (v − v0)/py; size divides by px; degrees become radians
TEST(KeyPointConversion, SquarePixels)
{
  const vpCameraParameters cam(400.0, 400.0, 160.0, 120.0);
  const cv::KeyPoint kp(cv::Point2f(200.0f, 100.0f), 8.0f, 30.0f);
  const siftvs::SiftPoint p = toSiftPoint(kp, cam);
  EXPECT_NEAR(p.x, 40.0 / 400.0, kTol);
  EXPECT_NEAR(p.y, -20.0 / 400.0, kTol);
  EXPECT_NEAR(p.scale, 8.0 / 400.0, kTol);
  EXPECT_NEAR(p.angle, 30.0 * kDeg, kTol);
}

// angles come out wrapped into (−π, π]
TEST(KeyPointConversion, AnglesAreWrapped)
{
  const vpCameraParameters cam(300.0, 300.0, 0.0, 0.0);
  EXPECT_NEAR(toSiftPoint(cv::KeyPoint(cv::Point2f(0, 0), 2.0f, 350.0f), cam).angle, -10.0 * kDeg, kTol);
  EXPECT_NEAR(toSiftPoint(cv::KeyPoint(cv::Point2f(0, 0), 2.0f, 180.0f), cam).angle, M_PI, kTol);
  EXPECT_NEAR(toSiftPoint(cv::KeyPoint(cv::Point2f(0, 0), 2.0f, 0.0f), cam).angle, 0.0, kTol);
  EXPECT_NEAR(toSiftPoint(cv::KeyPoint(cv::Point2f(0, 0), 2.0f, 90.0f), cam).angle, 0.5 * M_PI, kTol);
}

// px ≠ py: positions per axis, size by sqrt(px·py), a direction (cos, sin) in pixels becomes (cos/px, sin/py)
TEST(KeyPointConversion, AnisotropicPixels)
{
  const double px = 400.0;
  const double py = 200.0;
  const vpCameraParameters cam(px, py, 160.0, 120.0);
  const siftvs::SiftPoint p = toSiftPoint(cv::KeyPoint(cv::Point2f(240.0f, 140.0f), 10.0f, 45.0f), cam);
  EXPECT_NEAR(p.x, 80.0 / px, kTol);
  EXPECT_NEAR(p.y, 20.0 / py, kTol);
  EXPECT_NEAR(p.scale, 10.0 / std::sqrt(px * py), kTol);
  EXPECT_NEAR(p.angle, std::atan2(1.0 / py, 1.0 / px), kTol); // 26.57°, not 45°
  // the axes themselves keep their angles
  EXPECT_NEAR(toSiftPoint(cv::KeyPoint(cv::Point2f(0, 0), 2.0f, 90.0f), cam).angle, 0.5 * M_PI, kTol);
  EXPECT_NEAR(toSiftPoint(cv::KeyPoint(cv::Point2f(0, 0), 2.0f, 270.0f), cam).angle, -0.5 * M_PI, kTol);
}

// OpenCV marks "orientation not computed" with −1; non-positive sizes and NaNs are refused too
TEST(KeyPointConversion, InvalidKeypointsThrow)
{
  const vpCameraParameters cam(300.0, 300.0, 160.0, 120.0);
  const auto codeOf = [&](const cv::KeyPoint &kp) {
    try {
      toSiftPoint(kp, cam);
    }
    catch (const Exception &e) {
      return static_cast<int>(e.code());
    }
    return -1;
  };
  const int invalidValue = static_cast<int>(Exception::Code::InvalidValue);
  EXPECT_EQ(codeOf(cv::KeyPoint(cv::Point2f(10, 10), 3.0f, -1.0f)), invalidValue);
  EXPECT_EQ(codeOf(cv::KeyPoint(cv::Point2f(10, 10), 0.0f, 10.0f)), invalidValue);
  EXPECT_EQ(codeOf(cv::KeyPoint(cv::Point2f(std::numeric_limits<float>::quiet_NaN(), 10), 3.0f, 10.0f)), invalidValue);
}

// one correspondence per (current, desired) index pair, in order; bad indices throw
TEST(KeyPointConversion, CorrespondencesFollowMatchOrder)
{
  const vpCameraParameters cam(300.0, 300.0, 0.0, 0.0);
  const std::vector<cv::KeyPoint> current{cv::KeyPoint(cv::Point2f(30, 0), 3.0f, 10.0f),
                                          cv::KeyPoint(cv::Point2f(60, 0), 6.0f, 20.0f)};
  const std::vector<cv::KeyPoint> desired{cv::KeyPoint(cv::Point2f(0, 30), 3.0f, 30.0f),
                                          cv::KeyPoint(cv::Point2f(0, 90), 9.0f, 40.0f)};
  const siftvs::Correspondences c = toCorrespondences(current, desired, {{1, 0}, {0, 1}}, cam);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_NEAR(c[0].current.x, 0.2, kTol);
  EXPECT_NEAR(c[0].desired.y, 0.1, kTol);
  EXPECT_NEAR(c[1].current.angle, 10.0 * kDeg, kTol);
  EXPECT_NEAR(c[1].desired.scale, 9.0 / 300.0, kTol);
  for (const std::pair<int, int> &bad : {std::make_pair(2, 0), std::make_pair(0, -1)}) {
    try {
      toCorrespondences(current, desired, {bad}, cam);
      ADD_FAILURE() << "no exception for (" << bad.first << ", " << bad.second << ")";
    }
    catch (const Exception &e) {
      EXPECT_EQ(e.code(), Exception::Code::InvalidArgument);
    }
  }
}

} // namespace
