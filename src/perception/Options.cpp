#include <siftvs/perception/Options.h>

#include <cmath>
#include <string>

#include <siftvs/Exception.h>

#include "Numeric.h"

namespace siftvs::perception
{

namespace
{

// throws InvalidArgument with "<where>: <field> <requirement>, got <value>"
[[noreturn]] void reject(const char *where, const char *field, const char *requirement, double value)
{
  throw Exception(Exception::Code::InvalidArgument,
                  std::string(where) + ": " + field + " " + requirement + ", got " + std::to_string(value));
}

} // namespace

// checks the SIFT option ranges documented in Options.h
void validate(const SiftOptions &o)
{
  const char *where = "SiftOptions";
  if (o.octaveLayers < 1) {
    reject(where, "octaveLayers", "must be >= 1", o.octaveLayers);
  }
  if (o.maxFeatures < 0) {
    reject(where, "maxFeatures", "must be >= 0 (0 = all)", o.maxFeatures);
  }
  if (!std::isfinite(o.downscale) || o.downscale <= 0.0 || o.downscale > 1.0) {
    reject(where, "downscale", "must be in (0, 1]", o.downscale);
  }
  if (!std::isfinite(o.contrastThreshold) || o.contrastThreshold < 0.0) {
    reject(where, "contrastThreshold", "must be finite and >= 0", o.contrastThreshold);
  }
  if (!std::isfinite(o.edgeThreshold) || o.edgeThreshold < 1.0) {
    reject(where, "edgeThreshold", "must be finite and >= 1", o.edgeThreshold);
  }
  if (!detail::isPositiveFinite(o.sigma)) {
    reject(where, "sigma", "must be finite and > 0 px", o.sigma);
  }
  if (o.sparseKeypoints < 0) {
    reject(where, "sparseKeypoints", "must be >= 0 (0 = never adapt)", o.sparseKeypoints);
  }
}

// field-by-field comparison (the struct has no padding-sensitive members)
bool operator==(const SiftOptions &a, const SiftOptions &b)
{
  return a.octaveLayers == b.octaveLayers && a.maxFeatures == b.maxFeatures && a.downscale == b.downscale &&
         a.contrastThreshold == b.contrastThreshold && a.edgeThreshold == b.edgeThreshold && a.sigma == b.sigma &&
         a.correctUpsamplingOffset == b.correctUpsamplingOffset && a.sparseKeypoints == b.sparseKeypoints;
}

// negation of operator==
bool operator!=(const SiftOptions &a, const SiftOptions &b) { return !(a == b); }

namespace
{

// checks the tracking option ranges documented in Options.h (field names prefixed "tracking.")
void validateTracking(const TrackingOptions &t)
{
  const char *where = "MatchOptions";
  if (!detail::isPositiveFinite(t.windowPx)) {
    reject(where, "tracking.windowPx", "must be finite and > 0 px", t.windowPx);
  }
  if (!std::isfinite(t.windowGrowth) || t.windowGrowth < 0.0) {
    reject(where, "tracking.windowGrowth", "must be finite and >= 0", t.windowGrowth);
  }
  if (!std::isfinite(t.maxWindowPx) || t.maxWindowPx < t.windowPx) {
    reject(where, "tracking.maxWindowPx", "must be finite and >= tracking.windowPx", t.maxWindowPx);
  }
  if (!detail::isPositiveFinite(t.maxDescriptorDistance)) {
    reject(where, "tracking.maxDescriptorDistance", "must be finite and > 0", t.maxDescriptorDistance);
  }
  if (t.minInliers < 1) {
    reject(where, "tracking.minInliers", "must be >= 1", t.minInliers);
  }
  if (!std::isfinite(t.minRetention) || t.minRetention < 0.0 || t.minRetention > 1.0) {
    reject(where, "tracking.minRetention", "must be in [0, 1]", t.minRetention);
  }
  if (!std::isfinite(t.minInlierRatio) || t.minInlierRatio < 0.0 || t.minInlierRatio > 1.0) {
    reject(where, "tracking.minInlierRatio", "must be in [0, 1]", t.minInlierRatio);
  }
}

// checks the refinement option ranges documented in Options.h; \p prefix ("refine." or "") starts each field name
void validateRefine(const char *where, const std::string &prefix, const RefineOptions &r)
{
  const auto field = [&](const char *name) { return prefix + name; };
  if (r.halfSizePx < 1 || r.halfSizePx > 32) {
    reject(where, field("halfSizePx").c_str(), "must be in [1, 32] px", r.halfSizePx);
  }
  if (r.maxIterations < 1 || r.maxIterations > 100) {
    reject(where, field("maxIterations").c_str(), "must be in [1, 100]", r.maxIterations);
  }
  if (!detail::isPositiveFinite(r.convergencePx)) {
    reject(where, field("convergencePx").c_str(), "must be finite and > 0 px", r.convergencePx);
  }
  if (!std::isfinite(r.minCorrelation) || r.minCorrelation < -1.0 || r.minCorrelation > 1.0) {
    reject(where, field("minCorrelation").c_str(), "must be in [-1, 1]", r.minCorrelation);
  }
  if (!detail::isPositiveFinite(r.maxShiftPx)) {
    reject(where, field("maxShiftPx").c_str(), "must be finite and > 0 px", r.maxShiftPx);
  }
  if (!std::isfinite(r.maxScaleChange) || r.maxScaleChange <= 0.0 || r.maxScaleChange >= 1.0) {
    reject(where, field("maxScaleChange").c_str(), "must be in (0, 1)", r.maxScaleChange);
  }
  if (!std::isfinite(r.minGradient) || r.minGradient < 0.0) {
    reject(where, field("minGradient").c_str(), "must be finite and >= 0 grey levels/px", r.minGradient);
  }
  if (!detail::isPositiveFinite(r.maxPositionSigmaPx)) {
    reject(where, field("maxPositionSigmaPx").c_str(), "must be finite and > 0 px", r.maxPositionSigmaPx);
  }
  if (r.scaleLevels < 0 || r.scaleLevels > 4) {
    reject(where, field("scaleLevels").c_str(), "must be in [0, 4]", r.scaleLevels);
  }
}

// the following ranges documented in Options.h
void validateFollow(const FollowOptions &f)
{
  const char *where = "MatchOptions";
  if (f.maxPatches < 1) {
    reject(where, "follow.maxPatches", "must be >= 1", f.maxPatches);
  }
  if (!std::isfinite(f.marginPx) || f.marginPx < 0.0) {
    reject(where, "follow.marginPx", "must be finite and >= 0 px", f.marginPx);
  }
  if (!std::isfinite(f.redetectFraction) || f.redetectFraction < 0.0 || f.redetectFraction > 1.0) {
    reject(where, "follow.redetectFraction", "must be in [0, 1]", f.redetectFraction);
  }
  if (f.redetectPeriod < 0) {
    reject(where, "follow.redetectPeriod", "must be >= 0", f.redetectPeriod);
  }
  if (!detail::isPositiveFinite(f.orderCellPx)) {
    reject(where, "follow.orderCellPx", "must be finite and > 0 px", f.orderCellPx);
  }
}

} // namespace

// checks the refinement option ranges documented in Options.h
void validate(const RefineOptions &options) { validateRefine("RefineOptions", "", options); }

// checks the matching option ranges documented in Options.h
void validate(const MatchOptions &o)
{
  const char *where = "MatchOptions";
  if (!std::isfinite(o.ratio) || o.ratio <= 0.0 || o.ratio > 1.0) {
    reject(where, "ratio", "must be in (0, 1]", o.ratio);
  }
  if (o.geometry != Geometry::None && o.geometry != Geometry::Homography && o.geometry != Geometry::Fundamental) {
    reject(where, "geometry", "must be None, Homography or Fundamental", static_cast<double>(o.geometry));
  }
  if (!detail::isPositiveFinite(o.ransacThresholdPx)) {
    reject(where, "ransacThresholdPx", "must be finite and > 0 px", o.ransacThresholdPx);
  }
  if (!std::isfinite(o.ransacConfidence) || o.ransacConfidence <= 0.0 || o.ransacConfidence >= 1.0) {
    reject(where, "ransacConfidence", "must be in (0, 1)", o.ransacConfidence);
  }
  if (!std::isfinite(o.fundamentalMinGain) || o.fundamentalMinGain < 0.0) {
    reject(where, "fundamentalMinGain", "must be finite and >= 0", o.fundamentalMinGain);
  }
  if (o.ransacMaxIterations < 1) {
    reject(where, "ransacMaxIterations", "must be >= 1", o.ransacMaxIterations);
  }
  if (o.minMatches < 1) {
    reject(where, "minMatches", "must be >= 1", o.minMatches);
  }
  if (o.fullMatcher != FullMatcher::Exhaustive && o.fullMatcher != FullMatcher::KdTree) {
    reject(where, "fullMatcher", "must be Exhaustive or KdTree", static_cast<double>(o.fullMatcher));
  }
  if (o.kdTreeChecks < 1) {
    reject(where, "kdTreeChecks", "must be >= 1", o.kdTreeChecks);
  }
  if (o.estimator != Estimator::Ransac && o.estimator != Estimator::UsacDefault && o.estimator != Estimator::UsacFast &&
      o.estimator != Estimator::UsacAccurate) {
    reject(where, "estimator", "must be Ransac, UsacDefault, UsacFast or UsacAccurate",
           static_cast<double>(o.estimator));
  }
  validateTracking(o.tracking);
  validateRefine(where, "refine.", o.refine);
  validateFollow(o.follow);
}

// log name of a geometry model
std::string toString(Geometry geometry) { return nameOf(geometry); }

// log name of a full matcher
std::string toString(FullMatcher matcher) { return nameOf(matcher); }

// log name of an estimator
std::string toString(Estimator estimator) { return nameOf(estimator); }

// sample size of the estimators OpenCV runs for each model
int minimumModelMatches(Geometry geometry)
{
  switch (geometry) {
  case Geometry::None:
    return 0;
  case Geometry::Homography:
    return 4;
  case Geometry::Fundamental:
    return 15; // below 15 points OpenCV 4.6's FM_RANSAC silently switches to LMedS, ignoring the threshold
  }
  return 0;
}

} // namespace siftvs::perception
