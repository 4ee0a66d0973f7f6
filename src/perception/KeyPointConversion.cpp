#include "KeyPointConversion.h"

#include <cmath>
#include <string>

#include <visp3/core/vpPixelMeterConversion.h>

#include <siftvs/Exception.h>

#include "Numeric.h"

namespace siftvs::perception
{

// converts one keypoint; see the header for units and conventions
SiftPoint toSiftPoint(const cv::KeyPoint &keypoint, const vpCameraParameters &cam)
{
  const double u = keypoint.pt.x;
  const double v = keypoint.pt.y;
  const double size = keypoint.size;
  const double angleDeg = keypoint.angle;
  if (!std::isfinite(u) || !std::isfinite(v) || !std::isfinite(size) || !std::isfinite(angleDeg)) {
    throw Exception(Exception::Code::InvalidValue, "toSiftPoint: keypoint has a non-finite field");
  }
  if (size <= 0.0) {
    throw Exception(Exception::Code::InvalidValue,
                    "toSiftPoint: keypoint size must be > 0 px, got " + std::to_string(size));
  }
  if (angleDeg < 0.0) {
    throw Exception(Exception::Code::InvalidValue,
                    "toSiftPoint: keypoint has no orientation (angle = " + std::to_string(angleDeg) + ")");
  }
  SiftPoint p;
  vpPixelMeterConversion::convertPoint(cam, u, v, p.x, p.y);
  const double px = cam.get_px();
  const double py = cam.get_py();
  p.scale = size / std::sqrt(px * py);
  const double theta = detail::radians(angleDeg);
  p.angle = std::atan2(std::sin(theta) / py, std::cos(theta) / px);
  return p;
}

// converts matched keypoint pairs, checking every index
Correspondences toCorrespondences(const std::vector<cv::KeyPoint> &current, const std::vector<cv::KeyPoint> &desired,
                                  const std::vector<std::pair<int, int>> &matches, const vpCameraParameters &cam)
{
  Correspondences out;
  out.reserve(matches.size());
  for (const auto &[ic, id] : matches) {
    if (ic < 0 || id < 0 || static_cast<size_t>(ic) >= current.size() || static_cast<size_t>(id) >= desired.size()) {
      throw Exception(Exception::Code::InvalidArgument, "toCorrespondences: match (" + std::to_string(ic) + ", " +
                                                            std::to_string(id) + ") is out of range");
    }
    out.push_back(Correspondence{toSiftPoint(current[ic], cam), toSiftPoint(desired[id], cam)});
  }
  return out;
}

} // namespace siftvs::perception
