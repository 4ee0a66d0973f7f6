// The search structures of the camera-rate pipeline one at a time: the point grid, the descriptor KD-tree
// and its ratio matcher, and guided matching.
#include <cmath>
#include <iostream>
#include <limits>
#include <set>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include <siftvs/Exception.h>

#include "DescriptorIndex.h"
#include "GeometricVerifier.h"
#include "GuidedMatcher.h"
#include "PointGrid.h"
#include "RatioMatcher.h"
#include "Reference.h"
#include "SiftExtractor.h"

#include "SyntheticImages.h"

namespace
{

using siftvs::Exception;
using namespace siftvs::perception;
using namespace siftvs::perception::test;

// --- point grid --------------------------------------------------------------------------------------

// radius queries return exactly what a scan of all points returns; outside and non-finite points are left out
TEST(PerceptionPointGrid, QueriesEqualBruteForce)
{
  const cv::Size area(200, 150);
  cv::RNG rng(5);
  std::vector<cv::Point2f> points;
  for (int k = 0; k < 500; ++k) {
    points.emplace_back(static_cast<float>(rng.uniform(-20.0, 220.0)), static_cast<float>(rng.uniform(-20.0, 170.0)));
  }
  points.emplace_back(std::numeric_limits<float>::quiet_NaN(), 10.0f);
  PointGrid grid;
  for (const float cell : {7.0f, 25.0f}) { // rebuilt in place with another cell size
    grid.build(points, area, cell);
    std::size_t inside = 0;
    for (const auto &p : points) {
      inside += (p.x >= 0 && p.x < 200 && p.y >= 0 && p.y < 150) ? 1 : 0;
    }
    EXPECT_EQ(grid.size(), inside);
    for (int q = 0; q < 100; ++q) {
      const cv::Point2f c(static_cast<float>(rng.uniform(-10.0, 210.0)), static_cast<float>(rng.uniform(-10.0, 160.0)));
      const float r = static_cast<float>(rng.uniform(0.5, 30.0));
      std::set<int> expected;
      for (std::size_t k = 0; k < points.size(); ++k) {
        const cv::Point2f &p = points[k];
        const bool in = p.x >= 0 && p.x < 200 && p.y >= 0 && p.y < 150;
        if (in && (p.x - c.x) * (p.x - c.x) + (p.y - c.y) * (p.y - c.y) <= r * r) {
          expected.insert(static_cast<int>(k));
        }
      }
      std::set<int> found;
      grid.forEachWithin(c, r, [&](int index, const cv::Point2f &p) {
        EXPECT_EQ(p, points[static_cast<std::size_t>(index)]);
        EXPECT_TRUE(found.insert(index).second); // each point once
      });
      EXPECT_EQ(found, expected) << "centre " << c << " radius " << r << " cell " << cell;
    }
  }
  EXPECT_THROW(grid.build(points, cv::Size(0, 10), 5.0f), Exception);
  EXPECT_THROW(grid.build(points, area, 0.0f), Exception);
}

// --- descriptor KD-tree ------------------------------------------------------------------------------

// uniform random descriptors
cv::Mat randomDescriptors(int rows, std::uint64_t seed)
{
  cv::Mat d(rows, 128, CV_32F);
  cv::RNG rng(seed);
  rng.fill(d, cv::RNG::UNIFORM, 0.0, 1.0);
  return d;
}

// exact two nearest rows by a scan
TwoNearest bruteForce(const float *q, const cv::Mat &data)
{
  TwoNearest best;
  for (int r = 0; r < data.rows; ++r) {
    const float d2 = static_cast<float>(
        cv::norm(cv::Mat(1, data.cols, CV_32F, const_cast<float *>(q)), data.row(r), cv::NORM_L2SQR));
    if (d2 < best.firstDist2) {
      best.second = best.first;
      best.secondDist2 = best.firstDist2;
      best.first = r;
      best.firstDist2 = d2;
    }
    else if (d2 < best.secondDist2) {
      best.second = r;
      best.secondDist2 = d2;
    }
  }
  return best;
}

// SIFT descriptors of two views of one texture (the realistic case for the approximate search)
struct SiftPairDescriptors
{
  cv::Mat reference, current;
};

// descriptors of a 640×480 pair rotated by 15° and zoomed 1.1
SiftPairDescriptors siftPair()
{
  const cv::Size size(640, 480);
  const WarpedPair pair = makePair(size, rotationZoom(size, 15.0, 1.1));
  SiftExtractor extractor;
  std::vector<cv::KeyPoint> kps;
  SiftPairDescriptors d;
  extractor.extract(pair.reference, kps, d.reference);
  extractor.extract(pair.current, kps, d.current);
  return d;
}

// a noisy copy of an indexed row is found as nearest, and the second neighbour is a real one
TEST(PerceptionDescriptorIndex, FindsNoisyCopies)
{
  const cv::Mat data = randomDescriptors(700, 1);
  const DescriptorIndex index(data);
  EXPECT_EQ(index.size(), 700);
  EXPECT_EQ(index.dims(), 128);
  DescriptorIndex::Scratch scratch;
  cv::RNG rng(2);
  cv::Mat q(1, 128, CV_32F);
  for (int k = 0; k < 700; k += 7) {
    rng.fill(q, cv::RNG::NORMAL, 0.0, 0.01);
    q += data.row(k);
    const TwoNearest nn = index.nearestTwo(q.ptr<float>(), 32, scratch);
    EXPECT_EQ(nn.first, k);
    EXPECT_NE(nn.second, k);
    EXPECT_GE(nn.second, 0);
    EXPECT_LE(nn.firstDist2, nn.secondDist2);
  }
}

// on real SIFT descriptors the approximate search agrees with the exact one, more so with more checks, and
// nearly always for the distinctive queries (those whose exact neighbours pass the 0.8 ratio test: the ones
// that can become matches); the reported distances are the true ones of the reported rows
TEST(PerceptionDescriptorIndex, ApproximatesExactSearchOnSiftDescriptors)
{
  const SiftPairDescriptors d = siftPair();
  const DescriptorIndex index(d.reference);
  DescriptorIndex::Scratch scratch;
  constexpr double kMinDistinctiveAgreement32 = 0.85; // measured 0.91 on this pair
  double previous = 0.0;
  for (const int checks : {8, 32, 256}) {
    int agree = 0, distinctive = 0, distinctiveAgree = 0;
    for (int r = 0; r < d.current.rows; ++r) {
      const float *q = d.current.ptr<float>(r);
      const TwoNearest nn = index.nearestTwo(q, checks, scratch);
      const TwoNearest exact = bruteForce(q, d.reference);
      agree += nn.first == exact.first ? 1 : 0;
      if (exact.firstDist2 < 0.64f * exact.secondDist2) {
        ++distinctive;
        distinctiveAgree += nn.first == exact.first ? 1 : 0;
      }
      ASSERT_GE(nn.first, 0);
      EXPECT_NEAR(nn.firstDist2, cv::norm(d.current.row(r), d.reference.row(nn.first), cv::NORM_L2SQR),
                  1e-3 * nn.firstDist2 + 1e-3);
      EXPECT_GE(nn.firstDist2, exact.firstDist2 * (1.0f - 1e-5f)); // never nearer than the truth
    }
    const double agreement = static_cast<double>(agree) / d.current.rows;
    const double distinctiveAgreement = static_cast<double>(distinctiveAgree) / distinctive;
    std::cout << "[measured] KD-tree " << checks << " checks: first neighbour exact for " << agreement
              << " of all queries, " << distinctiveAgreement << " of " << distinctive << " distinctive ones"
              << std::endl;
    EXPECT_GE(agreement, previous - 0.01);
    previous = agreement;
    if (checks == 32) {
      EXPECT_GE(distinctiveAgreement, kMinDistinctiveAgreement32);
    }
  }
}

// degenerate indexes: empty, one row, identical rows; bad arguments
TEST(PerceptionDescriptorIndex, DegenerateInputs)
{
  DescriptorIndex::Scratch scratch;
  const DescriptorIndex empty(cv::Mat{});
  EXPECT_EQ(empty.size(), 0);
  const cv::Mat q = randomDescriptors(1, 3);
  EXPECT_EQ(empty.nearestTwo(q.ptr<float>(), 8, scratch).first, -1);
  const DescriptorIndex one(randomDescriptors(1, 4));
  const TwoNearest nn1 = one.nearestTwo(q.ptr<float>(), 8, scratch);
  EXPECT_EQ(nn1.first, 0);
  EXPECT_EQ(nn1.second, -1);
  cv::Mat same(40, 128, CV_32F, cv::Scalar(0.5)); // no split can separate equal rows
  const DescriptorIndex flat(same);
  const TwoNearest nnFlat = flat.nearestTwo(q.ptr<float>(), 100, scratch);
  EXPECT_GE(nnFlat.first, 0);
  EXPECT_GE(nnFlat.second, 0);
  EXPECT_THROW(DescriptorIndex(cv::Mat(3, 128, CV_8U, cv::Scalar(0))), Exception);
  EXPECT_THROW(DescriptorIndex(randomDescriptors(3, 1), 0), Exception);
}

// the KD-tree matcher keeps (nearly) every match of the exhaustive one on real descriptors
TEST(PerceptionIndexRatioMatcher, AgreesWithExhaustiveMatching)
{
  const SiftPairDescriptors d = siftPair();
  const DescriptorIndex index(d.reference);
  std::vector<std::pair<int, int>> exact, approx;
  RatioMatcher(0.8, true).match(d.current, d.reference, exact);
  const RatioMatchCounts counts = IndexRatioMatcher(0.8, true, 32).match(d.current, index, approx);
  EXPECT_EQ(counts.raw, static_cast<std::size_t>(d.current.rows));
  EXPECT_LE(counts.mutual, counts.ratio);
  EXPECT_EQ(counts.mutual, approx.size());
  const std::set<std::pair<int, int>> approxSet(approx.begin(), approx.end());
  std::size_t shared = 0;
  for (const auto &m : exact) {
    shared += approxSet.count(m);
  }
  constexpr double kMinShared = 0.85; // measured 0.92
  const double fraction = static_cast<double>(shared) / static_cast<double>(exact.size());
  std::cout << "[measured] KD-tree matcher keeps " << fraction << " of " << exact.size() << " exhaustive matches, "
            << approx.size() << " in all" << std::endl;
  EXPECT_GE(fraction, kMinShared);
  // one-to-one: no reference row twice
  std::set<int> rows;
  for (const auto &[q, t] : approx) {
    EXPECT_TRUE(rows.insert(t).second);
  }
}

// ratio test and one-to-one check on constructed cases; degenerate inputs
TEST(PerceptionIndexRatioMatcher, RatioAndOneToOne)
{
  cv::Mat train = randomDescriptors(3, 3);
  train.row(0).copyTo(train.row(1));
  train.at<float>(1, 0) += 0.01f;
  cv::Mat query = train.row(0).clone();
  query.at<float>(0, 0) += 0.0045f; // distance ratio 0.82 > 0.8
  std::vector<std::pair<int, int>> matches;
  EXPECT_EQ(IndexRatioMatcher(0.8, false, 32).match(query, DescriptorIndex(train), matches).ratio, 0u);
  cv::Mat two(2, 128, CV_32F);
  train.row(2).copyTo(two.row(0));
  train.row(2).copyTo(two.row(1));
  two.at<float>(0, 5) += 0.02f;
  two.at<float>(1, 5) += 0.05f;
  const RatioMatchCounts counts = IndexRatioMatcher(0.8, true, 32).match(two, DescriptorIndex(train), matches);
  EXPECT_EQ(counts.ratio, 2u);
  ASSERT_EQ(matches.size(), 1u);
  EXPECT_EQ(matches[0], std::make_pair(0, 2));
  EXPECT_EQ(IndexRatioMatcher(0.8, true, 32).match(query, DescriptorIndex(), matches).raw, 0u);
  EXPECT_THROW(
      IndexRatioMatcher(0.8, true, 32).match(cv::Mat(1, 64, CV_32F, cv::Scalar(0)), DescriptorIndex(train), matches),
      Exception);
  EXPECT_THROW(IndexRatioMatcher(0.0, true, 32), Exception);
  EXPECT_THROW(IndexRatioMatcher(0.8, true, 0), Exception);
}

// --- guided matching ---------------------------------------------------------------------------------

// keypoints and descriptors of a pair, with the reference as a Reference
struct GuidedCase
{
  WarpedPair pair;
  std::shared_ptr<const Reference> reference;
  std::vector<cv::KeyPoint> keypoints;
  cv::Mat descriptors;
};

// a 640×480 pair (rotation 10°, zoom 1.05) extracted with the default options
GuidedCase guidedCase()
{
  const cv::Size size(640, 480);
  GuidedCase g{makePair(size, rotationZoom(size, 10.0, 1.05)), nullptr, {}, {}};
  g.reference = Reference::create(g.pair.reference, cameraFor(size));
  SiftExtractor().extract(g.pair.current, g.keypoints, g.descriptors);
  return g;
}

// share of matches that the true warp confirms within 1.5 px
double fractionCorrect(const GuidedCase &g, const std::vector<std::pair<int, int>> &matches)
{
  std::size_t ok = 0;
  for (const auto &[ic, ir] : matches) {
    const cv::Point2d p = apply(g.pair.H, cv::Point2d(g.reference->keypoints()[static_cast<std::size_t>(ir)].pt));
    ok += cv::norm(p - cv::Point2d(g.keypoints[static_cast<std::size_t>(ic)].pt)) < 1.5 ? 1 : 0;
  }
  return matches.empty() ? 0.0 : static_cast<double>(ok) / static_cast<double>(matches.size());
}

// with the true warp as prediction: about as many matches as full matching, nearly all correct; with a
// prediction 40 px off: almost nothing (what makes SiftMatcher fall back)
TEST(PerceptionGuidedMatcher, FindsTheTrueMatchesOnlyWhereThePredictionIs)
{
  const GuidedCase g = guidedCase();
  std::vector<std::pair<int, int>> full;
  RatioMatcher(0.8, true).match(g.descriptors, g.reference->descriptors(), full);
  cv::Mat model;
  GeometricVerifier verifier{MatchOptions()};
  verifier.verify(g.keypoints, g.reference->keypoints(), full, model);

  GuidedMatcher guided(0.8, true, 300.0);
  std::vector<std::pair<int, int>> matches;
  const RatioMatchCounts counts =
      guided.match(g.keypoints, g.descriptors, *g.reference, g.pair.H, 10.0, cv::Size(640, 480), matches);
  EXPECT_LE(counts.mutual, counts.ratio);
  EXPECT_LE(counts.ratio, counts.raw);
  EXPECT_EQ(matches.size(), counts.mutual);
  // unverified guided matches (SiftMatcher verifies them next); measured 0.95
  constexpr double kMinCorrectUnverified = 0.9;
  const double correct = fractionCorrect(g, matches);
  std::cout << "[measured] guided with the true warp: " << matches.size() << " matches (" << correct
            << " correct within 1.5 px), full matching verified " << full.size() << " (" << fractionCorrect(g, full)
            << " correct)" << std::endl;
  EXPECT_GE(correct, kMinCorrectUnverified);
  EXPECT_GE(static_cast<double>(matches.size()), 0.95 * static_cast<double>(full.size()));
  ASSERT_EQ(guided.predicted().size(), g.reference->size());
  const cv::Point2d p0 = apply(g.pair.H, cv::Point2d(g.reference->keypoints()[0].pt));
  EXPECT_NEAR(guided.predicted()[0].x, p0.x, 1e-3);

  const RatioMatchCounts off = guided.match(g.keypoints, g.descriptors, *g.reference, translation(40.0, 0.0) * g.pair.H,
                                            10.0, cv::Size(640, 480), matches);
  std::cout << "[measured] guided 40 px off: " << matches.size() << " matches of " << off.raw
            << " keypoints with candidates" << std::endl;
  EXPECT_LT(static_cast<double>(matches.size()), 0.05 * static_cast<double>(full.size()));
}

// the descriptor-distance gate judges single-candidate windows; arguments are checked
TEST(PerceptionGuidedMatcher, DistanceGateAndArguments)
{
  const GuidedCase g = guidedCase();
  std::vector<std::pair<int, int>> matches;
  GuidedMatcher strict(0.8, true, 1.0); // no real match is that close
  strict.match(g.keypoints, g.descriptors, *g.reference, g.pair.H, 10.0, cv::Size(640, 480), matches);
  EXPECT_TRUE(matches.empty());
  GuidedMatcher guided(0.8, true, 300.0);
  EXPECT_THROW(guided.match(g.keypoints, g.descriptors, *g.reference, g.pair.H, 0.0, cv::Size(640, 480), matches),
               Exception);
  EXPECT_THROW(guided.match(g.keypoints, g.descriptors.rowRange(0, 5), *g.reference, g.pair.H, 10.0, cv::Size(640, 480),
                            matches),
               Exception);
  // a prediction that sends everything behind the camera finds no candidates
  const cv::Matx33d behind(1, 0, 0, 0, 1, 0, 0, 0, -1);
  EXPECT_EQ(guided.match(g.keypoints, g.descriptors, *g.reference, behind, 10.0, cv::Size(640, 480), matches).raw, 0u);
  EXPECT_THROW(GuidedMatcher(0.0, true, 300.0), Exception);
  EXPECT_THROW(GuidedMatcher(0.8, true, 0.0), Exception);
}

} // namespace
