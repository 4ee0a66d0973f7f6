// LineDistortionPairSelection: the pairs depend on the desired keypoints only (same pairs for the
// current and desired sums, whatever the current keypoints and the input order), a match set that
// loses 10 % of its keypoints keeps its pairs, all pairs for small n, duplicated reference keypoints,
// well-mixed keys. (No allocation once warm: test_allocations, through FeatureLineDistortion.)
#include "LineDistortionPairSelection.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <iostream>
#include <numeric>
#include <random>
#include <set>
#include <tuple>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include <siftvs/FeatureLineDistortion.h>
#include <siftvs/synthetic/SyntheticScene.h>

#include "FeatureAccess.h"

namespace siftvs
{
using namespace siftvs::synthetic;
namespace
{

constexpr double kMinRetention = 0.75;   // pairs kept when 10 % of the keypoints drop out (expected 0.81)
constexpr double kDropFraction = 0.10;   // keypoints removed from the match set
constexpr std::size_t kK = 8;            // pairs per keypoint in these tests
constexpr int kRetentionTrials = 20;     // random removals per set size
constexpr double kRingUniformity = 0.05; // ring mean line length against all pairs' (kNN: far shorter)
using Kind = LineDistortionPairSelection::Kind;

// a desired keypoint as a comparable value (the identity of a reference keypoint)
using KeypointId = std::tuple<double, double, double, double>;
KeypointId idOf(const SiftPoint &p) { return {p.x, p.y, p.scale, p.angle}; }

// a correspondence as a comparable value (current then desired attributes)
using CorrespondenceId = std::pair<KeypointId, KeypointId>;
CorrespondenceId idOf(const Correspondence &c) { return {idOf(c.current), idOf(c.desired)}; }

// the selected pairs as an order-free set of unordered pairs of correspondence values
std::multiset<std::pair<CorrespondenceId, CorrespondenceId>> pairSet(const LineDistortionPairSelection &s,
                                                                     const Correspondences &c)
{
  std::multiset<std::pair<CorrespondenceId, CorrespondenceId>> out;
  s.forEachPair([&](std::size_t i, std::size_t j) {
    const CorrespondenceId a = idOf(c[i]), b = idOf(c[j]);
    out.insert(a < b ? std::make_pair(a, b) : std::make_pair(b, a));
  });
  return out;
}

// the selected pairs as unordered pairs of desired keypoint values (reference identity)
std::set<std::pair<KeypointId, KeypointId>> referencePairs(const LineDistortionPairSelection &s,
                                                           const Correspondences &c)
{
  std::set<std::pair<KeypointId, KeypointId>> out;
  s.forEachPair([&](std::size_t i, std::size_t j) {
    const KeypointId a = idOf(c[i].desired), b = idOf(c[j].desired);
    out.insert(a < b ? std::make_pair(a, b) : std::make_pair(b, a));
  });
  return out;
}

// the selected pairs as unordered pairs of input indices, each pair once
std::set<std::pair<std::size_t, std::size_t>> indexPairs(const LineDistortionPairSelection &s)
{
  std::set<std::pair<std::size_t, std::size_t>> out;
  s.forEachPair([&](std::size_t i, std::size_t j) { out.insert({std::min(i, j), std::max(i, j)}); });
  return out;
}

// correspondences of a random scene seen from a displaced pose
Correspondences sceneCorrespondences(std::size_t n, unsigned int seed)
{
  SceneOptions options;
  options.count = n;
  options.seed = seed;
  const SyntheticScene scene(options);
  const vpHomogeneousMatrix cdMo = frontoParallelPose(0.3);
  return scene.correspondences(displacedPose(cdMo, 0.01, -0.02, 0.03, 0.1, -0.05, 0.7), cdMo);
}

TEST(LineDistortionPairSelection, RingHasNkDistinctPairsEachKeypointIn2k)
{
  for (std::size_t n : {18u, 19u, 40u, 150u, 1000u}) {
    const Correspondences c = sceneCorrespondences(n, 3);
    LineDistortionPairSelection s;
    s.select(c, kK);
    ASSERT_EQ(s.kind(), Kind::Ring) << "n " << n;
    EXPECT_EQ(s.pairCount(), n * kK);
    const auto pairs = indexPairs(s);
    EXPECT_EQ(pairs.size(), n * kK) << "a pair appears twice";
    std::vector<std::size_t> degree(n, 0);
    for (const auto &[i, j] : pairs) {
      EXPECT_NE(i, j);
      ++degree[i];
      ++degree[j];
    }
    for (std::size_t i = 0; i < n; ++i) {
      EXPECT_EQ(degree[i], 2 * kK) << "keypoint " << i;
    }
  }
}

TEST(LineDistortionPairSelection, AllPairsWhenNIsAtMost2kPlus1)
{
  for (std::size_t n : {2u, 3u, 10u, 16u, 17u}) { // 17 = 2k+1: the ring would be all pairs already
    const Correspondences c = sceneCorrespondences(n, 4);
    LineDistortionPairSelection s;
    s.select(c, kK);
    EXPECT_EQ(s.kind(), Kind::AllPairs) << "n " << n;
    EXPECT_EQ(indexPairs(s).size(), n * (n - 1) / 2);
  }
  // and kAllPairs at any n
  const Correspondences c = sceneCorrespondences(300, 4);
  LineDistortionPairSelection s;
  s.select(c, LineDistortionPairSelection::kAllPairs);
  EXPECT_EQ(s.kind(), Kind::AllPairs);
  EXPECT_EQ(s.pairCount(), 300u * 299u / 2);
  // the ring at n = 2k+1 + 1 = 18 is a strict subset
  s.select(sceneCorrespondences(18, 4), kK);
  EXPECT_EQ(s.kind(), Kind::Ring);
  EXPECT_EQ(s.pairCount(), 18u * kK);
}

TEST(LineDistortionPairSelection, SamePairsForCurrentAndDesiredSums)
{
  // by construction the rule reads only the desired keypoints: replacing every current keypoint
  // (another pose, noise, even the desired keypoint itself as in the desired feature's own view)
  // leaves the pairs unchanged, index for index
  const Correspondences c = sceneCorrespondences(400, 5);
  Correspondences otherCurrent = c, desiredAsCurrent = c;
  std::mt19937 rng(1);
  std::normal_distribution<double> noise(0.0, 0.01);
  for (std::size_t i = 0; i < c.size(); ++i) {
    otherCurrent[i].current.x += noise(rng);
    otherCurrent[i].current.y += noise(rng);
    otherCurrent[i].current.angle += noise(rng);
    desiredAsCurrent[i].current = c[i].desired;
  }
  LineDistortionPairSelection a, b, d;
  a.select(c, kK);
  b.select(otherCurrent, kK);
  d.select(desiredAsCurrent, kK);
  EXPECT_EQ(a.order(), b.order());
  EXPECT_EQ(a.order(), d.order());
  EXPECT_EQ(indexPairs(a), indexPairs(b));

  // the feature: s and s* come from the same sums, so at the desired pose they are equal to the
  // last bit (different pairs would give different values); and the desired feature's own
  // interaction() selects the same pairs from its view of the desired keypoints
  FeatureLineDistortion s, sStar;
  s.setPairsPerKeypoint(kK);
  s.buildFrom(desiredAsCurrent, PlaneDepth::constant(0.3), sStar);
  EXPECT_EQ(s.get_alpha(), sStar.get_alpha());
  EXPECT_EQ(s.get_beta(), sStar.get_beta());
  EXPECT_EQ(sStar.pairsPerKeypoint(), kK);
  (void)sStar.interaction();
  EXPECT_EQ(lineDistortionPairs(sStar).kind(), Kind::Ring);
  EXPECT_EQ(lineDistortionPairs(sStar).order(), lineDistortionPairs(s).order());
  EXPECT_EQ(lineDistortionPairs(s).order(), a.order());
}

TEST(LineDistortionPairSelection, LosingTenPercentOfTheMatchesKeepsThePairs)
{
  // the ring order of the survivors is unchanged, so every pair whose two ends survive is kept:
  // about 0.9^2 = 81 % of the pairs; the new set's pairs are then about 90 % old ones
  std::mt19937 rng(7);
  double worst = 1.0, worstOfNew = 1.0;
  for (std::size_t n : {150u, 400u, 1000u}) {
    const Correspondences c = sceneCorrespondences(n, 6);
    LineDistortionPairSelection before;
    before.select(c, kK);
    ASSERT_EQ(before.kind(), Kind::Ring);
    const auto oldPairs = referencePairs(before, c);
    for (int trial = 0; trial < kRetentionTrials; ++trial) {
      std::vector<std::size_t> keep(n);
      std::iota(keep.begin(), keep.end(), 0);
      std::shuffle(keep.begin(), keep.end(), rng);
      keep.resize(n - static_cast<std::size_t>(kDropFraction * static_cast<double>(n)));
      std::sort(keep.begin(), keep.end());
      Correspondences subset;
      std::set<KeypointId> survivors;
      for (std::size_t i : keep) {
        subset.push_back(c[i]);
        survivors.insert(idOf(c[i].desired));
      }
      LineDistortionPairSelection after;
      after.select(subset, kK);
      const auto newPairs = referencePairs(after, subset);
      std::size_t kept = 0, bothEndsSurvive = 0;
      for (const auto &p : oldPairs) {
        const bool survive = survivors.count(p.first) && survivors.count(p.second);
        bothEndsSurvive += survive;
        const bool isKept = newPairs.count(p) > 0;
        kept += isKept;
        EXPECT_EQ(isKept, survive) << "a pair whose two ends survive must be kept, and only those";
      }
      const double retention = static_cast<double>(kept) / static_cast<double>(oldPairs.size());
      const double ofNew = static_cast<double>(kept) / static_cast<double>(newPairs.size());
      EXPECT_GE(retention, kMinRetention) << "n " << n << " trial " << trial;
      EXPECT_EQ(kept, bothEndsSurvive);
      worst = std::min(worst, retention);
      worstOfNew = std::min(worstOfNew, ofNew);
    }
  }
  std::cout << "[ pair selection ] 10 % of the keypoints removed: worst retention " << worst * 100.0
            << " % of the old pairs; the new pairs were old ones for at least " << worstOfNew * 100.0 << " %"
            << std::endl;
}

TEST(LineDistortionPairSelection, DeterministicAndIndependentOfTheInputOrder)
{
  const Correspondences c = sceneCorrespondences(500, 8);
  LineDistortionPairSelection a, b;
  a.select(c, kK);
  b.select(c, kK);
  EXPECT_EQ(a.order(), b.order());
  EXPECT_EQ(indexPairs(a), indexPairs(b));
  std::mt19937 rng(9);
  const auto reference = pairSet(a, c);
  for (int trial = 0; trial < 5; ++trial) {
    Correspondences shuffled = c;
    std::shuffle(shuffled.begin(), shuffled.end(), rng);
    LineDistortionPairSelection s;
    s.select(shuffled, kK);
    EXPECT_EQ(pairSet(s, shuffled), reference) << "trial " << trial;
  }
}

TEST(LineDistortionPairSelection, DuplicatedReferenceKeypointsFormOneGroup)
{
  // a reference keypoint matched twice (two current keypoints, one desired keypoint), a desired
  // -0 written as +0, and a keypoint repeated whole: the duplicates are one group, paired together
  // and with the same partners, so the pair set still depends on the desired side only and does not
  // change when the current keypoints or the input order change
  Correspondences c = sceneCorrespondences(200, 10);
  for (std::size_t i = 0; i < 10; ++i) {
    Correspondence dup = c[3 * i];
    dup.current.x += 0.01 * static_cast<double>(i + 1); // another current keypoint, same reference
    c.push_back(dup);
  }
  c.push_back(c[50]); // a whole correspondence twice
  Correspondence signedZero = c[60];
  signedZero.desired.angle = 0.0;
  c[60].desired.angle = -0.0;
  c.push_back(signedZero);
  LineDistortionPairSelection s;
  s.select(c, kK);
  ASSERT_EQ(s.kind(), Kind::List);
  std::set<std::pair<std::size_t, std::size_t>> pairs = indexPairs(s);
  EXPECT_EQ(pairs.size(), s.pairCount()) << "a pair appears twice";
  // each duplicate pair is in, and a duplicate has the same partners as its original
  for (std::size_t i = 0; i < 10; ++i) {
    const std::size_t original = 3 * i, copy = 200 + i;
    EXPECT_TRUE(pairs.count({original, copy})) << i;
    std::set<KeypointId> partnersOfOriginal, partnersOfCopy;
    s.forEachPair([&](std::size_t a, std::size_t b) {
      if (a == original || b == original) {
        partnersOfOriginal.insert(idOf(c[a == original ? b : a].desired));
      }
      if (a == copy || b == copy) {
        partnersOfCopy.insert(idOf(c[a == copy ? b : a].desired));
      }
    });
    EXPECT_EQ(partnersOfOriginal, partnersOfCopy) << i;
  }
  EXPECT_TRUE(pairs.count({60, c.size() - 1})) << "-0 and +0 are the same keypoint";

  std::mt19937 rng(11);
  const auto reference = pairSet(s, c);
  for (int trial = 0; trial < 5; ++trial) {
    Correspondences shuffled = c;
    std::shuffle(shuffled.begin(), shuffled.end(), rng);
    LineDistortionPairSelection t;
    t.select(shuffled, kK);
    EXPECT_EQ(pairSet(t, shuffled), reference) << "trial " << trial;
  }
  // moving the current keypoints changes nothing
  Correspondences moved = c;
  for (Correspondence &m : moved) {
    m.current.x = -m.current.x;
  }
  LineDistortionPairSelection t;
  t.select(moved, kK);
  EXPECT_EQ(indexPairs(t), pairs);
}

TEST(LineDistortionPairSelection, KeysAreWellMixed)
{
  // neighbouring keypoints (one ulp apart, or swapped attributes) get unrelated keys: each output
  // bit flips for about half of the one-bit input changes
  const SiftPoint p{0.1, -0.2, 0.01, 0.5};
  const std::uint64_t h = LineDistortionPairSelection::keyOf(p);
  int flips = 0, trials = 0;
  for (int attribute = 0; attribute < 4; ++attribute) {
    for (int bit = 0; bit < 52; ++bit) {
      SiftPoint q = p;
      double *v = attribute == 0 ? &q.x : attribute == 1 ? &q.y : attribute == 2 ? &q.scale : &q.angle;
      std::uint64_t b;
      std::memcpy(&b, v, sizeof b);
      b ^= std::uint64_t{1} << bit;
      std::memcpy(v, &b, sizeof b);
      flips += __builtin_popcountll(h ^ LineDistortionPairSelection::keyOf(q));
      trials += 64;
    }
  }
  const double fraction = static_cast<double>(flips) / static_cast<double>(trials);
  EXPECT_NEAR(fraction, 0.5, 0.02);
  EXPECT_NE(LineDistortionPairSelection::keyOf(SiftPoint{0.1, 0.2, 0.01, 0.5}),
            LineDistortionPairSelection::keyOf(SiftPoint{0.2, 0.1, 0.01, 0.5}));
  EXPECT_EQ(LineDistortionPairSelection::keyOf(SiftPoint{0.0, 0.1, 0.01, 0.5}),
            LineDistortionPairSelection::keyOf(SiftPoint{-0.0, 0.1, 0.01, 0.5}));
}

TEST(LineDistortionPairSelection, RingLinesHaveTheLengthsOfAllPairs)
{
  // the hash order is unrelated to position: the ring's mean desired line length is that of all
  // pairs (nearest neighbours would be far shorter)
  const Correspondences c = sceneCorrespondences(1000, 12);
  LineDistortionPairSelection ring, all;
  ring.select(c, kK);
  all.select(c, LineDistortionPairSelection::kAllPairs);
  const auto meanLength = [&](const LineDistortionPairSelection &s) {
    double sum = 0.0;
    s.forEachPair([&](std::size_t i, std::size_t j) {
      sum += std::hypot(c[i].desired.x - c[j].desired.x, c[i].desired.y - c[j].desired.y);
    });
    return sum / static_cast<double>(s.pairCount());
  };
  const double ringMean = meanLength(ring), allMean = meanLength(all);
  std::cout << "[ pair selection ] mean desired line length: ring " << ringMean << ", all pairs " << allMean
            << std::endl;
  EXPECT_NEAR(ringMean / allMean, 1.0, kRingUniformity);
}

} // namespace
} // namespace siftvs
