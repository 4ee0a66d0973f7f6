#include "RatioMatcher.h"

#include <cmath>
#include <limits>
#include <string>

#include <opencv2/core.hpp>

#include <siftvs/Exception.h>

namespace siftvs::perception
{

namespace
{
// query rows per distance block: 256 × (train rows) floats stays in L2/L3 for typical SIFT counts
constexpr int kBlockRows = 256;
} // namespace

// checks the ratio here too, since the matcher can be used without MatchOptions
RatioMatcher::RatioMatcher(double ratio, bool mutualCheck) : m_ratio(ratio), m_mutualCheck(mutualCheck)
{
  if (!std::isfinite(ratio) || ratio <= 0.0 || ratio > 1.0) {
    throw Exception(Exception::Code::InvalidArgument,
                    "RatioMatcher: ratio must be in (0, 1], got " + std::to_string(ratio));
  }
}

// one blocked pass over the squared-distance matrix feeds both the ratio test and the mutual check
RatioMatchCounts RatioMatcher::match(const cv::Mat &query, const cv::Mat &train,
                                     std::vector<std::pair<int, int>> &matches)
{
  matches.clear();
  m_candidates.clear();
  RatioMatchCounts counts;
  if (query.empty() || train.empty()) {
    return counts;
  }
  if (query.type() != CV_32F || train.type() != CV_32F || query.cols != train.cols) {
    throw Exception(Exception::Code::InvalidArgument,
                    "RatioMatcher::match: descriptors must be CV_32F with equal widths, got " +
                        std::to_string(query.cols) + " and " + std::to_string(train.cols) + " columns");
  }
  const int nTrain = train.rows;
  counts.raw = static_cast<std::size_t>(query.rows);
  m_trainBest.assign(static_cast<std::size_t>(nTrain), std::numeric_limits<float>::max());
  m_trainArg.assign(static_cast<std::size_t>(nTrain), -1);
  // compare squared distances: d1 < r d2  <=>  d1² < r² d2²
  const auto ratio2 = static_cast<float>(m_ratio * m_ratio);

  for (int r0 = 0; r0 < query.rows; r0 += kBlockRows) {
    const int r1 = std::min(query.rows, r0 + kBlockRows);
    cv::batchDistance(query.rowRange(r0, r1), train, m_block, CV_32F, cv::noArray(), cv::NORM_L2SQR);
    for (int r = r0; r < r1; ++r) {
      const float *d = m_block.ptr<float>(r - r0);
      float best = std::numeric_limits<float>::max();
      float second = std::numeric_limits<float>::max();
      int bestIdx = -1;
      for (int t = 0; t < nTrain; ++t) {
        const float v = d[t];
        if (v < best) {
          second = best;
          best = v;
          bestIdx = t;
        }
        else if (v < second) {
          second = v;
        }
        if (v < m_trainBest[static_cast<std::size_t>(t)]) {
          m_trainBest[static_cast<std::size_t>(t)] = v;
          m_trainArg[static_cast<std::size_t>(t)] = r;
        }
      }
      // a single train descriptor gives no second neighbour: the ratio cannot be judged, so reject
      if (nTrain >= 2 && best < ratio2 * second) {
        m_candidates.emplace_back(r, bestIdx);
      }
    }
  }
  counts.ratio = m_candidates.size();
  for (const auto &[q, t] : m_candidates) {
    if (!m_mutualCheck || m_trainArg[static_cast<std::size_t>(t)] == q) {
      matches.emplace_back(q, t);
    }
  }
  counts.mutual = matches.size();
  return counts;
}

} // namespace siftvs::perception
