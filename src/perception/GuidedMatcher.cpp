#include "GuidedMatcher.h"

#include <cmath>
#include <limits>
#include <string>

#include <opencv2/core/hal/hal.hpp>

#include <siftvs/Exception.h>

namespace siftvs::perception
{

// validates like the other matchers, since it can be used without MatchOptions
GuidedMatcher::GuidedMatcher(double ratio, bool oneToOne, double maxDescriptorDistance)
  : m_ratio(ratio), m_oneToOne(oneToOne), m_maxDescriptorDistance(maxDescriptorDistance)
{
  if (!std::isfinite(ratio) || ratio <= 0.0 || ratio > 1.0) {
    throw Exception(Exception::Code::InvalidArgument,
                    "GuidedMatcher: ratio must be in (0, 1], got " + std::to_string(ratio));
  }
  if (!std::isfinite(maxDescriptorDistance) || maxDescriptorDistance <= 0.0) {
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
  if (!(radiusPx > 0.0) || !std::isfinite(radiusPx)) {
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
  const std::vector<cv::KeyPoint> &refKps = reference.keypoints();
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
  const auto radius = static_cast<float>(radiusPx);
  m_grid.build(m_predicted, imageSize, radius);

  const auto ratio2 = static_cast<float>(m_ratio * m_ratio);
  const auto maxDist2 = static_cast<float>(m_maxDescriptorDistance * m_maxDescriptorDistance);
  m_bestOfRef.assign(refKps.size(), std::numeric_limits<float>::max());
  m_argOfRef.assign(refKps.size(), -1);
  const int dims = descriptors.cols;
  for (std::size_t i = 0; i < current.size(); ++i) {
    const float *q = descriptors.ptr<float>(static_cast<int>(i));
    float best = std::numeric_limits<float>::max();
    float second = std::numeric_limits<float>::max();
    int bestRef = -1;
    int candidates = 0;
    m_grid.forEachWithin(current[i].pt, radius, [&](int j, const cv::Point2f &) {
      ++candidates;
      const float d2 = cv::hal::normL2Sqr_(q, refDesc.ptr<float>(j), dims);
      if (d2 < best) {
        second = best;
        best = d2;
        bestRef = j;
      }
      else if (d2 < second) {
        second = d2;
      }
    });
    if (candidates == 0) {
      continue;
    }
    ++counts.raw;
    // one candidate: only the absolute distance can judge; two or more: the ratio test as well
    if (best > maxDist2 || (candidates >= 2 && !(best < ratio2 * second))) {
      continue;
    }
    m_candidates.emplace_back(static_cast<int>(i), bestRef);
    const auto j = static_cast<std::size_t>(bestRef);
    if (best < m_bestOfRef[j]) {
      m_bestOfRef[j] = best;
      m_argOfRef[j] = static_cast<int>(i);
    }
  }
  counts.ratio = m_candidates.size();
  for (const auto &[i, j] : m_candidates) {
    if (!m_oneToOne || m_argOfRef[static_cast<std::size_t>(j)] == i) {
      matches.emplace_back(i, j);
    }
  }
  counts.mutual = matches.size();
  return counts;
}

} // namespace siftvs::perception
