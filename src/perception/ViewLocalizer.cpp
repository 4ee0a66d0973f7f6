#include "ViewLocalizer.h"

#include <algorithm>
#include <numeric>

#include <siftvs/Exception.h>

namespace siftvs::perception
{

// the descriptors of all views stacked, each row tagged with its view
ViewLocalizer::ViewLocalizer(const std::vector<std::shared_ptr<const Reference>> &references)
  : m_views(references.size())
{
  cv::Mat all;
  for (std::size_t i = 0; i < references.size(); ++i) {
    const cv::Mat &d = references[i]->descriptors();
    if (d.empty()) {
      continue;
    }
    all.push_back(d);
    m_viewOfRow.insert(m_viewOfRow.end(), static_cast<std::size_t>(d.rows), static_cast<std::uint32_t>(i));
  }
  if (!all.empty()) {
    m_index = DescriptorIndex(all);
  }
}


// a descriptor whose two nearest are in one view must pass the ratio test there; one whose two nearest
// are in two views is the same point seen twice, and votes for the nearest's view
void ViewLocalizer::vote(const cv::Mat &descriptors, const LocalizeOptions &options, std::vector<std::size_t> &votes)
{
  votes.assign(m_views, 0);
  if (descriptors.empty() || m_index.size() == 0) {
    return;
  }
  if (descriptors.type() != CV_32F || descriptors.cols != m_index.dims()) {
    throw Exception(Exception::Code::InvalidArgument,
                    "ViewLocalizer: descriptors must be CV_32F rows of the index's width");
  }
  const double ratio2 = options.ratio * options.ratio;
  for (int r = 0; r < descriptors.rows; ++r) {
    const TwoNearest n = m_index.nearestTwo(descriptors.ptr<float>(r), options.maxChecks, m_scratch);
    if (n.first < 0) {
      continue;
    }
    const std::uint32_t view = m_viewOfRow[static_cast<std::size_t>(n.first)];
    const bool sameView = n.second >= 0 && m_viewOfRow[static_cast<std::size_t>(n.second)] == view;
    if (sameView && !(n.firstDist2 < ratio2 * n.secondDist2)) {
      continue; // ambiguous within its view
    }
    ++votes[view];
  }
}


// sorted by votes, stable on the index
std::vector<std::size_t> ViewLocalizer::best(const std::vector<std::size_t> &votes, std::size_t count)
{
  std::vector<std::size_t> order(votes.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return votes[a] > votes[b]; });
  std::vector<std::size_t> kept;
  for (const std::size_t v : order) {
    if (kept.size() == count || votes[v] == 0) {
      break;
    }
    kept.push_back(v);
  }
  return kept;
}

} // namespace siftvs::perception
