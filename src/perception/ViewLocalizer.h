/*!
  \file ViewLocalizer.h
  \brief One KD-tree over the descriptors of every key view of a memory, and the votes of an image's
  descriptors for the views they come from.

  Internal to siftvs::perception (src/perception/, not installed; tests reach it through siftvs_perception_internal).
*/
#ifndef SIFTVS_PERCEPTION_VIEWLOCALIZER_H
#define SIFTVS_PERCEPTION_VIEWLOCALIZER_H

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include <opencv2/core/mat.hpp>

#include <siftvs/perception/MemoryObserver.h>

#include "DescriptorIndex.h"
#include "Reference.h"

namespace siftvs::perception
{

/*!
  \brief Votes of query descriptors for key views through one index (LocalizeOptions says the rule).
  Not thread-safe (its search scratch is a member).
*/
class ViewLocalizer
{
public:
  //! Indexes the descriptors of every reference (view i = references[i]).
  explicit ViewLocalizer(const std::vector<std::shared_ptr<const Reference>> &references);

  /*!
    \brief One vote per query row that passes the rule, for the view of its nearest indexed descriptor.
    \param descriptors CV_32F, 128 columns (may be empty). \param options ratio and checks.
    \param[out] votes one count per view, resized to the number of views.
  */
  void vote(const cv::Mat &descriptors, const LocalizeOptions &options, std::vector<std::size_t> &votes);

  //! The views with the most votes, at most \p count, best first (ties: lower index), none with 0 votes.
  static std::vector<std::size_t> best(const std::vector<std::size_t> &votes, std::size_t count);

  //! Number of indexed descriptors.
  int size() const { return m_index.size(); }

private:
  DescriptorIndex m_index;
  std::vector<std::uint32_t> m_viewOfRow; //!< indexed row -> key view
  std::size_t m_views = 0;
  DescriptorIndex::Scratch m_scratch;
};

} // namespace siftvs::perception

#endif
