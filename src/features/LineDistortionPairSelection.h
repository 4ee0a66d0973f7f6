/*!
  \file LineDistortionPairSelection.h
  \brief The keypoint pairs of the line-distortion sums: about n k pairs chosen from the reference
  (desired) keypoints only, instead of all n(n-1)/2.

  Internal to siftvs::features: beside its sources in src/features, not installed.
*/
#ifndef SIFTVS_SRC_FEATURES_LINEDISTORTIONPAIRSELECTION_H
#define SIFTVS_SRC_FEATURES_LINEDISTORTIONPAIRSELECTION_H

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include <siftvs/AlignedCorrespondences.h>
#include <siftvs/SiftPoint.h>

namespace siftvs
{

/*!
  \brief Chooses which correspondence pairs (i, j) enter the line-distortion sums
  \f$ \sum_{(i,j)\in P} c_{ij}\,\ell_{ij} \f$ (LineDistortionMoments).

  Rule, with \f$ k \f$ = pairsPerKeypoint:
  1. every desired keypoint \f$ \hat F_i \f$ gets a 64-bit key \f$ h_i = H(\hat x_i, \hat y_i, \hat\sigma_i,
     \hat\varphi_i) \f$, a well-mixed hash (splitmix64 rounds) of the bit patterns of its four attributes
     (-0 read as +0). Correspondences are sorted by \f$ h \f$; equal keys of different keypoints (a hash
     collision) are ordered by the attributes' bits, so the order is a strict total order of the distinct
     desired keypoints and does not depend on the input order;
  2. correspondences with bit-identical desired keypoints (one reference keypoint matched twice) form a
     group; the G groups are placed on a ring in that order;
  3. a pair (i, j) is used when i and j are in the same group, or when j's group is one of the k
     successors of i's group on the ring. With no duplicates (the usual case, kind() == Ring) these are
     the \f$ n k \f$ pairs \f$ (r, r+d \bmod n) \f$, \f$ d = 1..k \f$, of ring positions r;
  4. when \f$ G \le 2k+1 \f$, or k = kAllPairs, every pair is used (kind() == AllPairs): at
     \f$ G = 2k+1 \f$ the ring already holds all \f$ G(G-1)/2 \f$ pairs, below it would repeat pairs.

  Properties (each tested in test_line_distortion_pair_selection):
  - P is a function of the multiset of desired keypoints only: the current keypoints and the order of
    the correspondences play no part. The current and desired sums therefore use the same pairs, and P
    is a constant of the camera motion (the desired image does not move), so the interaction matrix of
    the sums over P is exact;
  - a pseudo-random sample: the hash order is unrelated to position, so the partners of a keypoint are
    spread over the whole image and the lines have the length distribution of all pairs (nearest
    neighbours would give short lines, whose perspective change is smallest and relative noise largest);
  - stable under a changing match set: removing correspondences keeps the ring order of the others,
    so every pair whose two ends remain is still used (some new pairs join around the gaps). If 10 %
    of the keypoints drop out at random, about \f$ 0.9^2 = 81\,\% \f$ of the pairs are kept.

  Cost O(n): the keys, a counting pass on their top bits into about n buckets, then an insertion sort
  of the about one key per bucket (std::sort for a bucket of many duplicates); a List adds its pairs.
  Buffers keep their capacity: once warm, select() allocates only when n or the pair count grows.
*/
class LineDistortionPairSelection
{
public:
  //! pairsPerKeypoint value meaning every pair \f$ i < j \f$ (the paper's n(n-1)/2).
  static constexpr std::size_t kAllPairs = 0;

  //! How the pairs are stored.
  enum class Kind
  {
    AllPairs, //!< every pair i < j of input indices
    Ring,     //!< pairs (order()[r], order()[(r + d) mod n]), d = 1..ringOffsets(): no duplicated keypoint
    List      //!< the explicit pairList(): some desired keypoints are duplicated
  };

  /*!
    \brief Chooses the pairs of \p aligned's correspondences (only their desired keypoints are read).
    \param aligned the prepared correspondences.
    \param pairsPerKeypoint k >= 1 (about n k pairs), or kAllPairs.
    \throw siftvs::Exception InvalidArgument when n does not fit 32 bits.
  */
  void select(const AlignedCorrespondences &aligned, std::size_t pairsPerKeypoint);
  //! The same rule on raw correspondences (only the desired side is read).
  void select(const Correspondences &correspondences, std::size_t pairsPerKeypoint);

  //! Storage of the last selection.
  Kind kind() const { return m_kind; }
  //! Number of correspondences n of the last selection.
  std::size_t size() const { return m_count; }
  //! Number of pairs: n(n-1)/2, n k or pairList().size().
  std::size_t pairCount() const;
  //! k of a Ring selection (the ring offsets 1..k).
  std::size_t ringOffsets() const { return m_offsets; }
  //! Ring order (Ring kind): order()[r] is the input index at ring position r, r < n.
  const std::vector<std::uint32_t> &order() const { return m_order; }
  //! Explicit pairs of input indices (List kind).
  const std::vector<std::pair<std::uint32_t, std::uint32_t>> &pairList() const { return m_pairs; }

  //! Calls f(i, j) once for every selected pair of input indices (i != j, unordered).
  template <typename F>
  void forEachPair(F &&f) const
  {
    if (m_kind == Kind::AllPairs) {
      for (std::size_t i = 0; i < m_count; ++i) {
        for (std::size_t j = i + 1; j < m_count; ++j) {
          f(i, j);
        }
      }
    }
    else if (m_kind == Kind::Ring) {
      for (std::size_t d = 1; d <= m_offsets; ++d) {
        for (std::size_t r = 0; r < m_count; ++r) {
          f(std::size_t{m_order[r]}, std::size_t{m_order[(r + d) % m_count]});
        }
      }
    }
    else {
      for (const auto &p : m_pairs) {
        f(std::size_t{p.first}, std::size_t{p.second});
      }
    }
  }

  //! The 64-bit ordering key \f$ H \f$ of a keypoint (bit patterns of x, y, scale, angle; -0 as +0).
  static std::uint64_t keyOf(const SiftPoint &p);

private:
  //! The rule, on n desired keypoints read through \p desired(i).
  template <typename Desired>
  void selectFrom(std::size_t n, const Desired &desired, std::size_t pairsPerKeypoint);
  //! Step 1: m_keys sorted by key (the counting pass, then each bucket sorted).
  template <typename Desired>
  void sortKeys(std::size_t n, const Desired &desired);
  //! The buckets of m_sorted (ends in m_bucketEnds) each sorted by \p before.
  template <typename Before>
  void sortBuckets(const Before &before);
  //! Step 2: the ring order m_order and the group starts m_groupStarts from the sorted keys.
  template <typename Desired>
  void groupRing(std::size_t n, const Desired &desired);
  //! Step 3 with duplicates: m_pairs, the pairs of the ring over groups with k successors (kind List).
  void listGroupRingPairs(std::size_t k);

  struct Key
  {
    std::uint64_t hash;
    std::uint32_t index;
  };
  std::vector<Key> m_keys;                 // sorted keys after select()
  std::vector<Key> m_sorted;               // the counting pass's output, swapped into m_keys
  std::vector<std::uint32_t> m_bucketEnds; // the counting pass's buckets
  std::vector<std::uint32_t> m_order;
  std::vector<std::uint32_t> m_groupStarts; // ring positions where a group of equal keypoints starts
  std::vector<std::pair<std::uint32_t, std::uint32_t>> m_pairs;
  Kind m_kind = Kind::AllPairs;
  std::size_t m_count = 0;
  std::size_t m_offsets = 0;
};

} // namespace siftvs

#endif
