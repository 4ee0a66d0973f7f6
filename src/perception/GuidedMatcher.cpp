#include "GuidedMatcher.h"

#include <cmath>
#include <limits>
#include <string>

#include <opencv2/core/hal/hal.hpp>

#include <siftvs/Exception.h>

#include "Numeric.h"

namespace siftvs::perception
{

namespace
{

//! The two smallest squared descriptor distances in one window, and how many candidates it held.
struct NearestTwo
{
  float best = std::numeric_limits<float>::max();   //!< smallest squared distance
  float second = std::numeric_limits<float>::max(); //!< second smallest
  int bestRef = -1;                                 //!< the reference keypoint at \p best
  int candidates = 0;                               //!< reference keypoints predicted in the window
};

// apart so the per-keypoint loop reads as its tests: the window's two nearest reference descriptors to q
NearestTwo nearestTwo(const PointGrid &grid, const cv::Point2f &centre, float radius, const float *q,
                      const cv::Mat &refDesc, int dims)
{
  NearestTwo n;
  grid.forEachWithin(centre, radius, [&](int j, const cv::Point2f &) {
    ++n.candidates;
    const float d2 = cv::hal::normL2Sqr_(q, refDesc.ptr<float>(j), dims);
    if (d2 < n.best) {
      n.second = n.best;
      n.best = d2;
      n.bestRef = j;
    }
    else if (d2 < n.second) {
      n.second = d2;
    }
  });
  return n;
}

} // namespace

// validates like the other matchers, since it can be used without MatchOptions
GuidedMatcher::GuidedMatcher(double ratio, bool oneToOne, double maxDescriptorDistance)
  : m_ratio(ratio), m_oneToOne(oneToOne), m_maxDescriptorDistance(maxDescriptorDistance)
{
  if (!std::isfinite(ratio) || ratio <= 0.0 || ratio > 1.0) {
    throw Exception(Exception::Code::InvalidArgument,
                    "GuidedMatcher: ratio must be in (0, 1], got " + std::to_string(ratio));
  }
  if (!detail::isPositiveFinite(maxDescriptorDistance)) {
    throw Exception(Exception::Code::InvalidArgument,
                    "GuidedMatcher: maxDescriptorDistance must be > 0, got " + std::to_string(maxDescriptorDistance));
  }
}

// predicted positions → grid → per current keypoint: nearest two candidates in the window → tests
RatioMatchCounts GuidedMatcher::match(const std::vector<cv::KeyPoint> &current, const cv::Mat &descriptors,
                                      const Reference &reference, const cv::Matx33d &H, double radiusPx,
                                      const cv::Size &imageSize, std::vector<std::pair<int, int>> &matches)
{
  matches.clear();
  m_candidates.clear();
  RatioMatchCounts counts;
  if (!detail::isPositiveFinite(radiusPx)) {
    throw Exception(Exception::Code::InvalidArgument,
                    "GuidedMatcher::match: radius must be > 0 px, got " + std::to_string(radiusPx));
  }
  const cv::Mat &refDesc = reference.descriptors();
  if (current.empty() || reference.size() == 0) {
    return counts;
  }
  if (descriptors.type() != CV_32F || refDesc.type() != CV_32F || descriptors.cols != refDesc.cols ||
      descriptors.rows != static_cast<int>(current.size())) {
    throw Exception(Exception::Code::InvalidArgument,
                    "GuidedMatcher::match: need one CV_32F descriptor per keypoint, as wide as the reference's");
  }
  predict(reference.keypoints(), H);
  const auto radius = static_cast<float>(radiusPx);
  m_grid.build(m_predicted, imageSize, radius);

  counts.raw = selectCandidates(current, descriptors, refDesc, radius);
  counts.ratio = m_candidates.size();
  for (const auto &[i, j] : m_candidates) {
    if (!m_oneToOne || m_argOfRef[static_cast<std::size_t>(j)] == i) {
      matches.emplace_back(i, j);
    }
  }
  counts.mutual = matches.size();
  return counts;
}

// apart so match() reads as its steps: the projective division, and where H hides a keypoint
void GuidedMatcher::predict(const std::vector<cv::KeyPoint> &refKps, const cv::Matx33d &H)
{
  m_predicted.resize(refKps.size());
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (std::size_t j = 0; j < refKps.size(); ++j) {
    const cv::Point2f &p = refKps[j].pt;
    const double w = H(2, 0) * p.x + H(2, 1) * p.y + H(2, 2);
    if (!(w > 0.0)) { // on or behind the horizon of H: not visible
      m_predicted[j] = cv::Point2f(nan, nan);
      continue;
    }
    m_predicted[j] = cv::Point2f(static_cast<float>((H(0, 0) * p.x + H(0, 1) * p.y + H(0, 2)) / w),
                                 static_cast<float>((H(1, 0) * p.x + H(1, 1) * p.y + H(1, 2)) / w));
  }
}

// apart so match() reads as its steps: the per-keypoint tests, and each reference keypoint's nearest survivor
std::size_t GuidedMatcher::selectCandidates(const std::vector<cv::KeyPoint> &current, const cv::Mat &descriptors,
                                            const cv::Mat &refDesc, float radius)
{
  std::size_t raw = 0;
  const auto ratio2 = static_cast<float>(m_ratio * m_ratio);
  const auto maxDist2 = static_cast<float>(m_maxDescriptorDistance * m_maxDescriptorDistance);
  m_bestOfRef.assign(m_predicted.size(), std::numeric_limits<float>::max());
  m_argOfRef.assign(m_predicted.size(), -1);
  const int dims = descriptors.cols;
  for (std::size_t i = 0; i < current.size(); ++i) {
    const NearestTwo n =
        nearestTwo(m_grid, current[i].pt, radius, descriptors.ptr<float>(static_cast<int>(i)), refDesc, dims);
    if (n.candidates == 0) {
      continue;
    }
    ++raw;
    // one candidate: only the absolute distance can judge; two or more: the ratio test as well
    if (n.best > maxDist2 || (n.candidates >= 2 && !(n.best < ratio2 * n.second))) {
      continue;
    }
    m_candidates.emplace_back(static_cast<int>(i), n.bestRef);
    const auto j = static_cast<std::size_t>(n.bestRef);
    if (n.best < m_bestOfRef[j]) {
      m_bestOfRef[j] = n.best;
      m_argOfRef[j] = static_cast<int>(i);
    }
  }
  return raw;
}

} // namespace siftvs::perception
