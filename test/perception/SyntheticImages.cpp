#include "SyntheticImages.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <opencv2/imgproc.hpp>

namespace siftvs::perception::test
{

// shapes from 2 px to a tenth of the image make keypoints on every SIFT octave
cv::Mat makeTexture(const cv::Size &size, std::uint64_t seed)
{
  cv::RNG rng(seed);
  cv::Mat t(size, CV_8UC1, cv::Scalar(128));
  const int maxR = std::max(4, std::min(size.width, size.height) / 10);
  const int shapes = size.area() / 200;
  for (int k = 0; k < shapes; ++k) {
    const cv::Point c(rng.uniform(0, size.width), rng.uniform(0, size.height));
    // small shapes are more frequent, as in natural images
    const double u = rng.uniform(0.0, 1.0);
    const int r = 2 + static_cast<int>(u * u * (maxR - 2));
    const cv::Scalar grey(rng.uniform(0, 256));
    switch (rng.uniform(0, 4)) {
    case 0:
      cv::circle(t, c, r, grey, cv::FILLED, cv::LINE_AA);
      break;
    case 1:
      cv::ellipse(t, c, cv::Size(r, std::max(1, r / 2)), rng.uniform(0.0, 180.0), 0.0, 360.0, grey, cv::FILLED,
                  cv::LINE_AA);
      break;
    case 2:
      cv::rectangle(t, cv::Rect(c.x, c.y, r, rng.uniform(2, r + 3)), grey, cv::FILLED);
      break;
    default:
      cv::line(t, c, c + cv::Point(rng.uniform(-2 * r, 2 * r + 1), rng.uniform(-2 * r, 2 * r + 1)), grey,
               rng.uniform(1, 4), cv::LINE_AA);
      break;
    }
  }
  // band-limit the hard edges so that warped copies resample consistently
  cv::GaussianBlur(t, t, cv::Size(0, 0), 0.8);
  return t;
}

// the reference is the centre crop of a texture twice as large (see makeSequence())
WarpedPair makePair(const cv::Size &imageSize, const cv::Matx33d &H, std::uint64_t seed)
{
  WarpedSequence seq = makeSequence(imageSize, {H}, seed);
  return WarpedPair{seq.reference, seq.frames.front(), H};
}

// one texture, one crop, one warp per homography; the texture is twice the image size, so no border enters
WarpedSequence makeSequence(const cv::Size &imageSize, const std::vector<cv::Matx33d> &Hs, std::uint64_t seed)
{
  const cv::Mat texture = sequenceTexture(imageSize, seed);
  return makeSequence(imageSize, Hs, texture, texture);
}

// the texture of makeSequence(): twice the image size
cv::Mat sequenceTexture(const cv::Size &imageSize, std::uint64_t seed)
{
  return makeTexture(cv::Size(2 * imageSize.width, 2 * imageSize.height), seed);
}

// the reference cropped from one texture, the frames warped from another of the same size
WarpedSequence makeSequence(const cv::Size &imageSize, const std::vector<cv::Matx33d> &Hs, const cv::Mat &texture,
                            const cv::Mat &currentTexture)
{
  const int ox = imageSize.width / 2;
  const int oy = imageSize.height / 2;
  WarpedSequence seq;
  seq.reference = texture(cv::Rect(ox, oy, imageSize.width, imageSize.height)).clone();
  const cv::Matx33d crop(1, 0, -ox, 0, 1, -oy, 0, 0, 1);
  for (const cv::Matx33d &H : Hs) {
    cv::Mat frame;
    cv::warpPerspective(currentTexture, frame, cv::Mat(H * crop), imageSize, cv::INTER_LINEAR, cv::BORDER_REFLECT);
    seq.frames.push_back(frame);
    seq.H.push_back(H);
  }
  return seq;
}

// the start warp scaled by 0.8 per frame
std::vector<cv::Matx33d> convergingWarps(const cv::Size &imageSize, int frames)
{
  std::vector<cv::Matx33d> Hs;
  double s = 1.0;
  for (int k = 0; k < frames; ++k, s *= 0.8) {
    Hs.push_back(translation(12.0 * s, -8.0 * s) * rotationZoom(imageSize, 12.0 * s, std::pow(1.12, s)));
  }
  return Hs;
}

// a shift and a turn growing linearly
std::vector<cv::Matx33d> driftingWarps(const cv::Size &imageSize, int frames)
{
  std::vector<cv::Matx33d> Hs;
  for (int k = 0; k < frames; ++k) {
    Hs.push_back(translation(1.0 * k, 0.5 * k) * rotationZoom(imageSize, 0.1 * k, 1.0));
  }
  return Hs;
}

// pure translation
cv::Matx33d translation(double dx, double dy) { return cv::Matx33d(1, 0, dx, 0, 1, dy, 0, 0, 1); }

// OpenCV's getRotationMatrix2D: positive angle = counter-clockwise on screen (y down)
cv::Matx33d rotationZoom(const cv::Size &imageSize, double degrees, double zoom)
{
  const cv::Point2f centre(0.5f * static_cast<float>(imageSize.width - 1),
                           0.5f * static_cast<float>(imageSize.height - 1));
  const cv::Mat A = cv::getRotationMatrix2D(centre, degrees, zoom);
  return cv::Matx33d(A.at<double>(0, 0), A.at<double>(0, 1), A.at<double>(0, 2), A.at<double>(1, 0), A.at<double>(1, 1),
                     A.at<double>(1, 2), 0, 0, 1);
}

// square pixels, centred principal point
vpCameraParameters cameraFor(const cv::Size &size, double focalPx)
{
  return vpCameraParameters(focalPx, focalPx, 0.5 * size.width, 0.5 * size.height);
}

// inverse of x = (u − u0)/px, y = (v − v0)/py
cv::Point2d toPixel(const SiftPoint &p, const vpCameraParameters &cam)
{
  return {p.x * cam.get_px() + cam.get_u0(), p.y * cam.get_py() + cam.get_v0()};
}

// projective transfer of one pixel
cv::Point2d apply(const cv::Matx33d &H, const cv::Point2d &p)
{
  const cv::Vec3d q = H * cv::Vec3d(p.x, p.y, 1.0);
  return {q[0] / q[2], q[1] / q[2]};
}

// transfer error of every correspondence in pixels
std::vector<double> transferErrorsPx(const Correspondences &c, const cv::Matx33d &H, const vpCameraParameters &cam)
{
  std::vector<double> e;
  e.reserve(c.size());
  for (const auto &k : c) {
    const cv::Point2d d = apply(H, toPixel(k.desired, cam)) - toPixel(k.current, cam);
    e.push_back(std::hypot(d.x, d.y));
  }
  return e;
}

// share of values under a limit
double fractionBelow(const std::vector<double> &values, double limit)
{
  if (values.empty()) {
    return 0.0;
  }
  const auto n = std::count_if(values.begin(), values.end(), [&](double v) { return v < limit; });
  return static_cast<double>(n) / static_cast<double>(values.size());
}

// middle element (upper median for even sizes)
double median(std::vector<double> values)
{
  if (values.empty()) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  const auto mid = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), mid, values.end());
  return *mid;
}

// (−π, π] wrap
double wrapPi(double a)
{
  a = std::remainder(a, 2.0 * M_PI);
  return a <= -M_PI ? a + 2.0 * M_PI : a;
}

} // namespace siftvs::perception::test
