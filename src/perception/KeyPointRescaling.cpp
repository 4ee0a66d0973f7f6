#include "KeyPointRescaling.h"

#include <cmath>

#include <siftvs/Exception.h>

#include "Numeric.h"

namespace siftvs::perception
{

// inverse of cv::resize's half-pixel-centred sampling; see the header for the formulas
cv::KeyPoint toFullResolution(const cv::KeyPoint &keypoint, double sx, double sy, double offsetPx)
{
  cv::KeyPoint out = keypoint;
  out.pt.x = static_cast<float>((keypoint.pt.x - offsetPx + 0.5) / sx - 0.5);
  out.pt.y = static_cast<float>((keypoint.pt.y - offsetPx + 0.5) / sy - 0.5);
  out.size = static_cast<float>(keypoint.size / std::sqrt(sx * sy));
  if (sx != sy && keypoint.angle >= 0.0f) {
    // a direction stretches by (1/sx, 1/sy); keep OpenCV's [0, 360) degrees, -1 ("none") untouched
    const double theta = detail::radians(keypoint.angle);
    double deg = detail::degrees(std::atan2(std::sin(theta) / sy, std::cos(theta) / sx));
    if (deg < 0.0) {
      deg += 360.0;
    }
    out.angle = static_cast<float>(deg >= 360.0 ? 0.0 : deg);
  }
  return out;
}

// per-axis factors come from the actual rounded sizes, not from the requested downscale
void toFullResolution(std::vector<cv::KeyPoint> &keypoints, const cv::Size &detectionSize, const cv::Size &fullSize,
                      double offsetPx)
{
  if (detectionSize.area() <= 0 || fullSize.area() <= 0) {
    throw Exception(Exception::Code::InvalidArgument, "toFullResolution: image sizes must be non-empty");
  }
  const double sx = static_cast<double>(detectionSize.width) / fullSize.width;
  const double sy = static_cast<double>(detectionSize.height) / fullSize.height;
  for (auto &kp : keypoints) {
    kp = toFullResolution(kp, sx, sy, offsetPx);
  }
}

} // namespace siftvs::perception
