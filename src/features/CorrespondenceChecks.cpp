#include "CorrespondenceChecks.h"

#include <cmath>
#include <string>

#include <siftvs/Exception.h>

namespace siftvs
{
namespace
{

// true when every field of a keypoint is a finite number
bool isFinite(const SiftPoint &p)
{
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.scale) && std::isfinite(p.angle);
}

// true when no field of a keypoint exceeds the magnitude a camera can produce
bool isInRange(const SiftPoint &p)
{
  return std::abs(p.x) <= kMaxKeypointMagnitude && std::abs(p.y) <= kMaxKeypointMagnitude &&
         p.scale <= kMaxKeypointMagnitude && std::abs(p.angle) <= kMaxKeypointMagnitude;
}

} // namespace


// finiteness, positive scales and magnitudes of one correspondence
void checkCorrespondence(const Correspondence &c, std::size_t index, const char *who)
{
  if (!isFinite(c.current) || !isFinite(c.desired)) {
    throw Exception(Exception::Code::InvalidValue,
                    std::string(who) + ": correspondence " + std::to_string(index) + " has a NaN or infinite field");
  }
  if (c.current.scale <= 0.0 || c.desired.scale <= 0.0) {
    throw Exception(Exception::Code::InvalidValue,
                    std::string(who) + ": correspondence " + std::to_string(index) + " has a non-positive scale");
  }
  if (c.current.scale < kMinKeypointScale || c.desired.scale < kMinKeypointScale) {
    throw Exception(Exception::Code::InvalidValue,
                    std::string(who) + ": correspondence " + std::to_string(index) +
                        " has a scale below 1e-6 (normalized units): not a camera's keypoint");
  }
  if (!isInRange(c.current) || !isInRange(c.desired)) {
    throw Exception(
        Exception::Code::InvalidValue,
        std::string(who) + ": correspondence " + std::to_string(index) +
            " has a coordinate, scale or angle beyond 1e3 (normalized units, rad): not a camera's keypoint");
  }
}


// the count only
void checkCount(const Correspondences &c, std::size_t minCount, const char *who)
{
  if (c.size() < minCount) {
    throw Exception(Exception::Code::TooFewCorrespondences, std::string(who) + ": " + std::to_string(c.size()) +
                                                                " correspondences, at least " +
                                                                std::to_string(minCount) + " needed");
  }
}


// count, finiteness and positive scales
void checkCorrespondences(const Correspondences &c, std::size_t minCount, const char *who)
{
  checkCount(c, minCount, who);
  for (std::size_t i = 0; i < c.size(); ++i) {
    checkCorrespondence(c[i], i, who);
  }
}


// coincident or collinear current points, from the spread kept by AlignedCorrespondences::build
void checkSpread(const AlignedCorrespondences &aligned, double minEigenRatio, const char *who)
{
  const auto [largest, smallest] = aligned.spread();
  constexpr double kMinSpread = 1e-6; // normalized units: well below a pixel at any focal length
  if (!(largest > kMinSpread * kMinSpread)) {
    throw Exception(Exception::Code::DegeneratePointSet, std::string(who) + ": the current points are coincident");
  }
  if (smallest < minEigenRatio * largest) {
    throw Exception(Exception::Code::DegeneratePointSet,
                    std::string(who) + ": the current points are (nearly) collinear; eigenvalue ratio " +
                        std::to_string(smallest / largest) + " < " + std::to_string(minEigenRatio));
  }
}

} // namespace siftvs
