/*!
  \file RatioMatcher.h
  \brief Nearest-neighbour descriptor matching with Lowe's ratio test and an optional mutual check.

  Internal to siftvs::perception (src/perception/, not installed; tests reach it through siftvs_perception_internal).
*/
#ifndef SIFTVS_PERCEPTION_RATIOMATCHER_H
#define SIFTVS_PERCEPTION_RATIOMATCHER_H

#include <cstddef>
#include <utility>
#include <vector>

#include <opencv2/core/mat.hpp>

namespace siftvs::perception
{

//! \brief How many candidate matches survived each stage of RatioMatcher::match().
struct RatioMatchCounts
{
  std::size_t raw = 0;    //!< query descriptors that have a nearest neighbour (all of them when train is non-empty)
  std::size_t ratio = 0;  //!< ... that also pass the ratio test
  std::size_t mutual = 0; //!< ... that also pass the mutual check (= ratio when the check is off)
};

/*!
  \brief Exhaustive L2 matcher for float descriptors (SIFT), computed in row blocks.

  One pass over the query × train distance matrix gives both each query's two nearest train descriptors
  (ratio test) and each train descriptor's nearest query (mutual check), so the mutual check costs no
  second matching pass. Memory is bounded by the block size, not by the number of descriptors.
  Results are exact and deterministic. Not thread-safe (scratch buffers are members).
*/
class RatioMatcher
{
public:
  //! \param ratio ratio-test threshold in (0, 1]; \param mutualCheck require mutual nearest neighbours.
  //! \throw siftvs::Exception (InvalidArgument) for a ratio outside (0, 1].
  RatioMatcher(double ratio, bool mutualCheck);

  /*!
    \brief Matches \p query (current image) against \p train (reference image).

    \param query CV_32F descriptors, one per row.
    \param train CV_32F descriptors with the same number of columns.
    \param[out] matches pairs (query row, train row), in increasing query row.
    \return the per-stage counts.
    \throw siftvs::Exception (InvalidArgument) for a type or width mismatch.
  */
  RatioMatchCounts match(const cv::Mat &query, const cv::Mat &train, std::vector<std::pair<int, int>> &matches);

private:
  double m_ratio;
  bool m_mutualCheck;
  cv::Mat m_block;                               //!< squared distances of one block of query rows
  std::vector<float> m_trainBest;                //!< per train row: smallest squared distance to any query row
  std::vector<int> m_trainArg;                   //!< per train row: that query row
  std::vector<std::pair<int, int>> m_candidates; //!< ratio-test survivors
};

} // namespace siftvs::perception

#endif
