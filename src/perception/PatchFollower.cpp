#include "PatchFollower.h"

#include <algorithm>
#include <cmath>

namespace siftvs::perception
{

// the buffers are sized by setReference()
PatchFollower::PatchFollower(const FollowOptions &options, int halfSizePx)
  : m_options(options), m_halfSizePx(halfSizePx)
{}

// cells of orderCellPx, ranked by response inside each; then rank 0 of every cell, rank 1 of every cell, …
void PatchFollower::setReference(const std::vector<cv::KeyPoint> &keypoints, const cv::Size &size)
{
  const std::size_t n = keypoints.size();
  const double cell = m_options.orderCellPx;
  const int cols = std::max(1, static_cast<int>(std::ceil(size.width / cell)));
  const int rows = std::max(1, static_cast<int>(std::ceil(size.height / cell)));
  std::vector<std::pair<int, int>> cellOf(n); // (cell, keypoint)
  m_referencePoints.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const cv::Point2f &p = keypoints[i].pt;
    m_referencePoints[i] = cv::Point2d(p.x, p.y);
    const int cx = std::clamp(static_cast<int>(p.x / cell), 0, cols - 1);
    const int cy = std::clamp(static_cast<int>(p.y / cell), 0, rows - 1);
    cellOf[i] = {cy * cols + cx, static_cast<int>(i)};
  }
  // within a cell: strongest first, ties by index, so the order is a function of the keypoints alone
  std::sort(cellOf.begin(), cellOf.end(), [&](const std::pair<int, int> &a, const std::pair<int, int> &b) {
    if (a.first != b.first) {
      return a.first < b.first;
    }
    const float ra = keypoints[static_cast<std::size_t>(a.second)].response;
    const float rb = keypoints[static_cast<std::size_t>(b.second)].response;
    return ra != rb ? ra > rb : a.second < b.second;
  });
  std::vector<std::pair<std::pair<int, int>, int>> ranked(n); // ((rank in cell, cell), keypoint)
  for (std::size_t k = 0, rank = 0; k < n; ++k) {
    rank = (k > 0 && cellOf[k].first == cellOf[k - 1].first) ? rank + 1 : 0;
    ranked[k] = {{static_cast<int>(rank), cellOf[k].first}, cellOf[k].second};
  }
  std::sort(ranked.begin(), ranked.end());
  m_order.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    m_order[k] = ranked[k].second;
  }

  m_seen.assign(n, 0);
  m_c.assign(n, cv::Point2d());
  m_A.assign(n, cv::Matx22d::eye());
  const auto budget = std::min(n, static_cast<std::size_t>(m_options.maxPatches));
  m_targets.reserve(budget);
  m_guesses.reserve(budget);
  m_indices.reserve(budget);
  m_frame = 1; // no keypoint was seen in frame 1, which reset() leaves behind at once
  reset();
}

// a new frame number that no keypoint carries: nothing counts as returned last frame
void PatchFollower::reset()
{
  ++m_frame;
  m_hasFrame = false;
}

// a point returned last frame moves by M from where it was; any other from the predicted homography
PatchGuess PatchFollower::guessOf(int i, const FollowPrediction &prediction) const
{
  const auto k = static_cast<std::size_t>(i);
  if (m_hasFrame && m_seen[k] == m_frame) {
    PatchGuess g = guessFromHomography(prediction.M, m_c[k]);
    g.A = g.A * m_A[k];
    return g;
  }
  return guessFromHomography(prediction.H, m_referencePoints[k]);
}

// the candidate order, keeping the patches predicted well inside the image, up to the budget
std::size_t PatchFollower::select(const FollowPrediction &prediction, const cv::Size &size, std::size_t limit)
{
  m_targets.clear();
  m_guesses.clear();
  m_indices.clear();
  std::size_t followed = 0;
  const auto budget = std::min(static_cast<std::size_t>(m_options.maxPatches), limit);
  // the patch's corners and the bicubic and derivative taps, in reference px from its centre
  const double reach = m_halfSizePx + 2.5;
  for (const int i : m_order) {
    if (m_indices.size() >= budget) {
      break;
    }
    const PatchGuess g = guessOf(i, prediction);
    const double extentU = reach * (std::abs(g.A(0, 0)) + std::abs(g.A(0, 1))) + m_options.marginPx;
    const double extentV = reach * (std::abs(g.A(1, 0)) + std::abs(g.A(1, 1))) + m_options.marginPx;
    // false for NaN: a guess sent to infinity is no candidate
    const bool inside = g.c.x - extentU >= 0.0 && g.c.x + extentU <= size.width - 1.0 && g.c.y - extentV >= 0.0 &&
                        g.c.y + extentV <= size.height - 1.0;
    if (!inside) {
      continue;
    }
    m_targets.push_back(m_referencePoints[static_cast<std::size_t>(i)]);
    m_guesses.push_back(g);
    m_indices.push_back(i);
    if (m_hasFrame && m_seen[static_cast<std::size_t>(i)] == m_frame) {
      ++followed;
    }
  }
  return followed;
}

// the frame's returned points become the last ones
void PatchFollower::commit(const std::vector<std::pair<int, int>> &matches, const std::vector<RefinedPatch> &patches)
{
  ++m_frame;
  m_hasFrame = true;
  if (patches.size() != matches.size()) {
    return; // unrefined correspondences: detections, no local map to follow from
  }
  for (std::size_t k = 0; k < matches.size(); ++k) {
    const auto i = static_cast<std::size_t>(matches[k].second);
    m_seen[i] = m_frame;
    m_c[i] = patches[k].c;
    m_A[i] = patches[k].A;
  }
}

} // namespace siftvs::perception
