#include "LineDistortionPairSelection.h"

#include <algorithm>
#include <array>
#include <cstring>
#include <limits>

#include <siftvs/Exception.h>

#include "Numeric.h"

namespace siftvs
{
namespace
{

// the bit pattern of v, with -0 read as +0 (equal values, equal bits)
std::uint64_t bitsOf(double v)
{
  const double canonical = v == 0.0 ? 0.0 : v;
  std::uint64_t b = 0;
  std::memcpy(&b, &canonical, sizeof b);
  return b;
}


// the four attribute bit patterns of a keypoint, in key order
std::array<std::uint64_t, 4> bitsOf(const SiftPoint &p)
{
  return {bitsOf(p.x), bitsOf(p.y), bitsOf(p.scale), bitsOf(p.angle)};
}


// true when p precedes q in the order of their attribute bits (the tie-break of equal keys)
bool bitsBefore(const SiftPoint &p, const SiftPoint &q) { return bitsOf(p) < bitsOf(q); }


// true when the two keypoints are bit-identical (after -0 -> +0)
bool sameBits(const SiftPoint &p, const SiftPoint &q) { return bitsOf(p) == bitsOf(q); }

// the counting pass uses up to 2^kMaxBucketBits buckets (16 M: 64 MiB of counts at most)
constexpr unsigned int kMaxBucketBits = 24;
// buckets up to this size are insertion-sorted, larger ones std::sort-ed
constexpr std::uint32_t kInsertionSortMax = 16;


// at G = 2k+1 groups the ring holds every pair; below it, it would hold some twice
bool ringCoversAll(std::size_t k, std::size_t groups)
{
  return k == LineDistortionPairSelection::kAllPairs || k >= groups || groups <= 2 * k + 1;
}


// The strict total order of the keys: distinct keypoints by key then bits; the index only orders
// bit-identical ones, whose order does not matter (they form one group). Any correct sort gives
// this order.
template <typename Desired>
struct KeyBefore
{
  const Desired &desired;

  template <typename Key>
  bool operator()(const Key &a, const Key &b) const
  {
    if (a.hash != b.hash) {
      return a.hash < b.hash;
    }
    const SiftPoint &p = desired(a.index), &q = desired(b.index);
    if (!sameBits(p, q)) {
      return bitsBefore(p, q);
    }
    return a.index < b.index;
  }
};


// the counting pass's bucket bits: about one bucket per key (2^bits >= n), at most kMaxBucketBits
unsigned int bucketBits(std::size_t n)
{
  unsigned int bits = 1;
  while (bits < kMaxBucketBits && (std::size_t{1} << bits) < n) {
    ++bits;
  }
  return bits;
}


// bucket counts -> bucket starts (an exclusive prefix sum, in place)
void countsToStarts(std::vector<std::uint32_t> &buckets)
{
  std::uint32_t start = 0;
  for (std::uint32_t &c : buckets) {
    const std::uint32_t size = c;
    c = start;
    start += size;
  }
}


// insertion sort of [first, last): the buckets of a few keys
template <typename Iterator, typename Before>
void insertionSort(Iterator first, Iterator last, const Before &before)
{
  for (auto it = first + (first != last); it < last; ++it) {
    const auto key = *it;
    auto hole = it;
    for (; hole != first && before(key, *(hole - 1)); --hole) {
      *hole = *(hole - 1);
    }
    *hole = key;
  }
}

} // namespace


// hash of the four attribute bit patterns, one splitmix64 round per attribute
std::uint64_t LineDistortionPairSelection::keyOf(const SiftPoint &p)
{
  std::uint64_t h = 0;
  for (std::uint64_t b : bitsOf(p)) {
    h = detail::splitMix64(h ^ b);
  }
  return h;
}


// the rule on aligned correspondences: their desired keypoints
void LineDistortionPairSelection::select(const AlignedCorrespondences &aligned, std::size_t pairsPerKeypoint)
{
  selectFrom(
      aligned.size(), [&](std::size_t i) -> const SiftPoint & { return aligned.desiredKeypoint(i); }, pairsPerKeypoint);
}


// the rule on raw correspondences: their desired side
void LineDistortionPairSelection::select(const Correspondences &correspondences, std::size_t pairsPerKeypoint)
{
  selectFrom(
      correspondences.size(), [&](std::size_t i) -> const SiftPoint & { return correspondences[i].desired; },
      pairsPerKeypoint);
}


// n(n-1)/2, n k or the list's length
std::size_t LineDistortionPairSelection::pairCount() const
{
  switch (m_kind) {
  case Kind::AllPairs:
    return m_count < 2 ? 0 : m_count * (m_count - 1) / 2;
  case Kind::Ring:
    return m_count * m_offsets;
  case Kind::List:
    return m_pairs.size();
  }
  return 0;
}


// O(n) expected: the keys are uniform, so a counting pass on their top bits into about n buckets
// leaves about one key per bucket to sort. Kept over std::sort with KeyBefore (the same order, so the
// same selection): std::sort's O(n log n) compares of random keys are branches mispredicted about
// half the time, and select() took 1.3x (n = 1000), 1.8x (5000) and 3x (20000) as long with it.
// Leaves the keys in m_keys in the order of KeyBefore.
template <typename Desired>
void LineDistortionPairSelection::sortKeys(std::size_t n, const Desired &desired)
{
  const unsigned int bits = bucketBits(n);
  const unsigned int shift = 64u - bits;
  m_keys.resize(n);
  m_sorted.resize(n);
  m_bucketEnds.assign(std::size_t{1} << bits, 0u);
  for (std::size_t i = 0; i < n; ++i) {
    m_keys[i] = Key{keyOf(desired(i)), static_cast<std::uint32_t>(i)};
    ++m_bucketEnds[m_keys[i].hash >> shift];
  }
  countsToStarts(m_bucketEnds);
  for (const Key &key : m_keys) { // stable scatter; afterwards m_bucketEnds[b] is the end of bucket b
    m_sorted[m_bucketEnds[key.hash >> shift]++] = key;
  }
  sortBuckets(KeyBefore<Desired>{desired});
  std::swap(m_keys, m_sorted);
}


// each bucket of m_sorted in key order: an insertion sort of its few keys, std::sort for a bucket
// of many (many equal top bits: duplicated keypoints)
template <typename Before>
void LineDistortionPairSelection::sortBuckets(const Before &before)
{
  std::uint32_t bucketBegin = 0;
  for (std::uint32_t bucketEnd : m_bucketEnds) {
    const auto first = m_sorted.begin() + bucketBegin, last = m_sorted.begin() + bucketEnd;
    if (bucketEnd - bucketBegin > kInsertionSortMax) {
      std::sort(first, last, before);
    }
    else {
      insertionSort(first, last, before);
    }
    bucketBegin = bucketEnd;
  }
}


// the ring order from the sorted keys, and where each group of bit-identical keypoints starts
template <typename Desired>
void LineDistortionPairSelection::groupRing(std::size_t n, const Desired &desired)
{
  m_order.resize(n);
  m_groupStarts.clear();
  for (std::size_t r = 0; r < n; ++r) {
    m_order[r] = m_keys[r].index;
    if (r == 0 || m_keys[r].hash != m_keys[r - 1].hash || !sameBits(desired(m_order[r]), desired(m_order[r - 1]))) {
      m_groupStarts.push_back(static_cast<std::uint32_t>(r));
    }
  }
}


// duplicates: the ring over groups, every member of a group paired with every member of the
// same group and of its k successor groups
void LineDistortionPairSelection::listGroupRingPairs(std::size_t k)
{
  const std::size_t groups = m_groupStarts.size();
  m_groupStarts.push_back(static_cast<std::uint32_t>(m_count));
  for (std::size_t a = 0; a < groups; ++a) {
    const std::uint32_t aBegin = m_groupStarts[a], aEnd = m_groupStarts[a + 1];
    for (std::uint32_t s = aBegin; s < aEnd; ++s) {
      for (std::uint32_t t = s + 1; t < aEnd; ++t) {
        m_pairs.emplace_back(m_order[s], m_order[t]);
      }
    }
    for (std::size_t d = 1; d <= k; ++d) {
      const std::size_t b = (a + d) % groups;
      for (std::uint32_t s = aBegin; s < aEnd; ++s) {
        for (std::uint32_t t = m_groupStarts[b]; t < m_groupStarts[b + 1]; ++t) {
          m_pairs.emplace_back(m_order[s], m_order[t]);
        }
      }
    }
  }
  m_kind = Kind::List;
}


// sort by key, group equal keypoints, then all pairs, the ring, or the group ring as a list
template <typename Desired>
void LineDistortionPairSelection::selectFrom(std::size_t n, const Desired &desired, std::size_t pairsPerKeypoint)
{
  if (n > std::numeric_limits<std::uint32_t>::max()) {
    throw Exception(Exception::Code::InvalidArgument, "LineDistortionPairSelection: more than 2^32 correspondences");
  }
  const std::size_t k = pairsPerKeypoint;
  m_count = n;
  m_offsets = 0;
  m_pairs.clear();
  m_kind = Kind::AllPairs;
  if (ringCoversAll(k, n)) {
    return;
  }
  sortKeys(n, desired);
  groupRing(n, desired);
  const std::size_t groups = m_groupStarts.size();
  if (groups == n) {
    m_kind = Kind::Ring;
    m_offsets = k;
    return;
  }
  if (!ringCoversAll(k, groups)) {
    listGroupRingPairs(k);
  }
}

} // namespace siftvs
