#include "DescriptorIndex.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include <opencv2/core/hal/hal.hpp>

#include <siftvs/Exception.h>

namespace siftvs::perception
{

namespace
{

// min-heap order on the bound
bool farther(const std::pair<float, int> &a, const std::pair<float, int> &b) { return a.first > b.first; }

} // namespace

// reorders a copy of the rows leaf by leaf while building
DescriptorIndex::DescriptorIndex(const cv::Mat &descriptors, int leafSize)
{
  if (!descriptors.empty() && descriptors.type() != CV_32F) {
    throw Exception(Exception::Code::InvalidArgument,
                    "DescriptorIndex: descriptors must be CV_32F, got " + cv::typeToString(descriptors.type()));
  }
  if (leafSize < 1) {
    throw Exception(Exception::Code::InvalidArgument,
                    "DescriptorIndex: leafSize must be >= 1, got " + std::to_string(leafSize));
  }
  if (descriptors.empty()) {
    return;
  }
  const int n = descriptors.rows;
  m_original.resize(static_cast<std::size_t>(n));
  std::iota(m_original.begin(), m_original.end(), 0);
  m_nodes.reserve(static_cast<std::size_t>(2 * (n / leafSize + 1)));
  buildNode(descriptors, 0, n, leafSize);
  m_data.create(n, descriptors.cols, CV_32F);
  for (int r = 0; r < n; ++r) {
    descriptors.row(m_original[static_cast<std::size_t>(r)]).copyTo(m_data.row(r));
  }
}

// median split on the dimension of largest variance; a node whose rows are all equal there stays a leaf
int DescriptorIndex::buildNode(const cv::Mat &source, int begin, int end, int leafSize)
{
  const int id = static_cast<int>(m_nodes.size());
  m_nodes.emplace_back();
  m_nodes.back().begin = begin;
  m_nodes.back().end = end;
  const int count = end - begin;
  if (count <= leafSize) {
    return id;
  }
  const int dims = source.cols;
  std::vector<double> sum(static_cast<std::size_t>(dims), 0.0);
  std::vector<double> sum2(static_cast<std::size_t>(dims), 0.0);
  for (int k = begin; k < end; ++k) {
    const float *row = source.ptr<float>(m_original[static_cast<std::size_t>(k)]);
    for (int d = 0; d < dims; ++d) {
      sum[static_cast<std::size_t>(d)] += row[d];
      sum2[static_cast<std::size_t>(d)] += static_cast<double>(row[d]) * row[d];
    }
  }
  int bestDim = -1;
  double bestVar = 0.0;
  for (int d = 0; d < dims; ++d) {
    const double mean = sum[static_cast<std::size_t>(d)] / count;
    const double var = sum2[static_cast<std::size_t>(d)] / count - mean * mean;
    if (var > bestVar) {
      bestVar = var;
      bestDim = d;
    }
  }
  if (bestDim < 0) {
    return id; // identical rows: no split separates them
  }
  const int mid = begin + count / 2;
  const auto first = m_original.begin() + begin;
  std::nth_element(first, m_original.begin() + mid, m_original.begin() + end,
                   [&](int a, int b) { return source.ptr<float>(a)[bestDim] < source.ptr<float>(b)[bestDim]; });
  const float split = source.ptr<float>(m_original[static_cast<std::size_t>(mid)])[bestDim];
  const int left = buildNode(source, begin, mid, leafSize);
  const int right = buildNode(source, mid, end, leafSize);
  Node &node = m_nodes[static_cast<std::size_t>(id)]; // taken after the recursion, which may reallocate
  node.dim = bestDim;
  node.split = split;
  node.left = left;
  node.right = right;
  return id;
}

// the far side of a split is at least (q[dim] − split)² away; bounds add up along a path as in FLANN
void DescriptorIndex::descend(const float *query, int node, float bound, TwoNearest &best, int &checks,
                              Scratch &scratch) const
{
  for (;;) {
    const Node &n = m_nodes[static_cast<std::size_t>(node)];
    if (n.dim < 0) {
      for (int r = n.begin; r < n.end; ++r) {
        const float d2 = cv::hal::normL2Sqr_(query, m_data.ptr<float>(r), m_data.cols);
        ++checks;
        const int row = m_original[static_cast<std::size_t>(r)];
        if (d2 < best.firstDist2) {
          best.second = best.first;
          best.secondDist2 = best.firstDist2;
          best.first = row;
          best.firstDist2 = d2;
        }
        else if (d2 < best.secondDist2) {
          best.second = row;
          best.secondDist2 = d2;
        }
      }
      return;
    }
    const float diff = query[n.dim] - n.split;
    const int nearChild = diff < 0.0f ? n.left : n.right;
    const int farChild = diff < 0.0f ? n.right : n.left;
    const float farBound = bound + diff * diff;
    if (farBound < best.secondDist2) {
      scratch.heap.emplace_back(farBound, farChild);
      std::push_heap(scratch.heap.begin(), scratch.heap.end(), farther);
    }
    node = nearChild;
  }
}

// best-bin-first: the first leaf, then the closest unexplored branches until the budget is spent
TwoNearest DescriptorIndex::nearestTwo(const float *query, int maxChecks, Scratch &scratch) const
{
  TwoNearest best;
  if (m_nodes.empty()) {
    return best;
  }
  scratch.heap.clear();
  int checks = 0;
  descend(query, 0, 0.0f, best, checks, scratch);
  while (!scratch.heap.empty() && checks < maxChecks) {
    std::pop_heap(scratch.heap.begin(), scratch.heap.end(), farther);
    const auto [bound, node] = scratch.heap.back();
    scratch.heap.pop_back();
    if (bound >= best.secondDist2) {
      break; // every queued branch is at least this far
    }
    descend(query, node, bound, best, checks, scratch);
  }
  return best;
}

// validates here too, since the matcher can be used without MatchOptions
IndexRatioMatcher::IndexRatioMatcher(double ratio, bool oneToOne, int maxChecks)
  : m_ratio(ratio), m_oneToOne(oneToOne), m_maxChecks(maxChecks)
{
  if (!std::isfinite(ratio) || ratio <= 0.0 || ratio > 1.0) {
    throw Exception(Exception::Code::InvalidArgument,
                    "IndexRatioMatcher: ratio must be in (0, 1], got " + std::to_string(ratio));
  }
  if (maxChecks < 1) {
    throw Exception(Exception::Code::InvalidArgument,
                    "IndexRatioMatcher: maxChecks must be >= 1, got " + std::to_string(maxChecks));
  }
}

// one search per query; the one-to-one check keeps, per indexed row, the candidate with the smallest distance
RatioMatchCounts IndexRatioMatcher::match(const cv::Mat &query, const DescriptorIndex &index,
                                          std::vector<std::pair<int, int>> &matches)
{
  matches.clear();
  m_candidates.clear();
  RatioMatchCounts counts;
  if (query.empty() || index.size() == 0) {
    return counts;
  }
  if (query.type() != CV_32F || query.cols != index.dims()) {
    throw Exception(Exception::Code::InvalidArgument,
                    "IndexRatioMatcher::match: descriptors must be CV_32F with equal widths, got " +
                        std::to_string(query.cols) + " and " + std::to_string(index.dims()) + " columns");
  }
  counts.raw = static_cast<std::size_t>(query.rows);
  const auto ratio2 = static_cast<float>(m_ratio * m_ratio);
  m_bestOfRow.assign(static_cast<std::size_t>(index.size()), std::numeric_limits<float>::max());
  m_argOfRow.assign(static_cast<std::size_t>(index.size()), -1);
  for (int q = 0; q < query.rows; ++q) {
    const TwoNearest nn = index.nearestTwo(query.ptr<float>(q), m_maxChecks, m_scratch);
    // no second neighbour (a one-row index): the ratio cannot be judged, so reject, as RatioMatcher does
    if (nn.second < 0 || !(nn.firstDist2 < ratio2 * nn.secondDist2)) {
      continue;
    }
    m_candidates.emplace_back(q, nn.first);
    const auto row = static_cast<std::size_t>(nn.first);
    if (nn.firstDist2 < m_bestOfRow[row]) {
      m_bestOfRow[row] = nn.firstDist2;
      m_argOfRow[row] = q;
    }
  }
  counts.ratio = m_candidates.size();
  for (const auto &[q, t] : m_candidates) {
    if (!m_oneToOne || m_argOfRow[static_cast<std::size_t>(t)] == q) {
      matches.emplace_back(q, t);
    }
  }
  counts.mutual = matches.size();
  return counts;
}

} // namespace siftvs::perception
