/*!
  \file DescriptorIndex.h
  \brief A KD-tree over float descriptors (built once per reference) and the ratio-test matcher that searches it.

  Internal to siftvs::perception (src/perception/, not installed; tests reach it through siftvs_perception_internal).
*/
#ifndef SIFTVS_PERCEPTION_DESCRIPTORINDEX_H
#define SIFTVS_PERCEPTION_DESCRIPTORINDEX_H

#include <limits>
#include <utility>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "RatioMatcher.h"

namespace siftvs::perception
{

//! The two nearest indexed descriptors of one query, by squared L2 distance; index −1 when there is none.
struct TwoNearest
{
  int first = -1;                                        //!< row of the nearest descriptor
  int second = -1;                                       //!< row of the second nearest
  float firstDist2 = std::numeric_limits<float>::max();  //!< its squared distance
  float secondDist2 = std::numeric_limits<float>::max(); //!< the second's squared distance
};

/*!
  \brief Single KD-tree over the rows of a CV_32F descriptor matrix, searched best-bin-first (as FLANN's
  randomized KD-tree, but deterministic: the split is the median of the highest-variance dimension).

  Approximate: a search stops after a given number of distance evaluations, so the true nearest neighbour
  is occasionally missed (the ratio test and the geometric check absorb that). Immutable after
  construction; searches are const and use caller-owned scratch, so one index can be searched by any number
  of threads at once (Reference shares one between SiftMatchers).
*/
class DescriptorIndex
{
public:
  //! Per-caller search state (a priority queue of unexplored branches); reuse it between searches.
  struct Scratch
  {
    std::vector<std::pair<float, int>> heap; //!< (lower bound of squared distance, node), a min-heap
  };

  //! An empty index (size() == 0; searches find nothing).
  DescriptorIndex() = default;

  /*!
    \brief Builds the tree over a copy of \p descriptors (rows reordered leaf by leaf for locality).

    \param descriptors CV_32F, one descriptor per row (may be empty).
    \param leafSize at most this many rows per leaf, >= 1.
    \throw siftvs::Exception (InvalidArgument) for another type or leafSize < 1.
  */
  explicit DescriptorIndex(const cv::Mat &descriptors, int leafSize = 8);

  /*!
    \brief The two nearest rows of \p query (dims() floats).

    \param query the descriptor searched for, dims() floats.
    \param maxChecks stop after this many distance evaluations once a leaf has been reached, >= 1.
    \param scratch search state, reused between calls.
  */
  TwoNearest nearestTwo(const float *query, int maxChecks, Scratch &scratch) const;

  //! Number of indexed descriptors.
  int size() const { return static_cast<int>(m_original.size()); }
  //! Descriptor length (0 for an empty index).
  int dims() const { return m_data.cols; }

private:
  //! Tree node: internal nodes split on m_data(·, dim) < split; leaves (dim < 0) hold rows [begin, end).
  struct Node
  {
    int dim = -1;
    float split = 0.0f;
    int left = -1;
    int right = -1;
    int begin = 0;
    int end = 0;
  };

  //! Builds the subtree over m_original[begin, end) from the source rows; returns its node index.
  int buildNode(const cv::Mat &source, int begin, int end, int leafSize);
  //! Walks from \p node down to a leaf, queueing the far children, and scans that leaf.
  void descend(const float *query, int node, float bound, TwoNearest &best, int &checks, Scratch &scratch) const;

  std::vector<Node> m_nodes;
  cv::Mat m_data;              //!< the descriptors in leaf order
  std::vector<int> m_original; //!< row of m_data → row of the source matrix
};

/*!
  \brief Ratio-test matching of query descriptors against a DescriptorIndex, with an optional one-to-one
  check (each indexed row keeps only its closest query): the counterpart of RatioMatcher for KD-tree search.

  A true mutual check would need the reverse search; the one-to-one check is its necessary half and removes
  the same duplicates in practice. Not thread-safe (scratch buffers are members); the index may be shared.
*/
class IndexRatioMatcher
{
public:
  //! \param ratio ratio-test threshold in (0, 1]; \param oneToOne keep only the closest query per indexed row;
  //! \param maxChecks distance evaluations per query, >= 1. \throw siftvs::Exception (InvalidArgument) otherwise.
  IndexRatioMatcher(double ratio, bool oneToOne, int maxChecks);

  /*!
    \brief Matches every row of \p query against \p index.

    \param query descriptors of the current image, CV_32F, one per row.
    \param index the reference descriptors' tree.
    \param[out] matches pairs (query row, index row), in increasing query row.
    \return counts: raw = queries with a nearest neighbour, ratio = passing the ratio test, mutual = after
      the one-to-one check (= ratio when it is off).
    \throw siftvs::Exception (InvalidArgument) for a type or width mismatch.
  */
  RatioMatchCounts match(const cv::Mat &query, const DescriptorIndex &index, std::vector<std::pair<int, int>> &matches);

private:
  double m_ratio;
  bool m_oneToOne;
  int m_maxChecks;
  DescriptorIndex::Scratch m_scratch;
  std::vector<float> m_bestOfRow;                //!< per indexed row: smallest squared distance of a candidate
  std::vector<int> m_argOfRow;                   //!< per indexed row: that candidate's query row
  std::vector<std::pair<int, int>> m_candidates; //!< ratio-test survivors
};

} // namespace siftvs::perception

#endif
