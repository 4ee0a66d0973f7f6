// PatchFollower: the candidate order spreads over the reference, the selection keeps patches predicted inside the
// image within the budget, a followed point moves with the predicted motion or its own, and reset() forgets.
#include <algorithm>
#include <set>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "PatchFollower.h"

namespace
{

using namespace siftvs::perception;

const cv::Size kImage(640, 480);
constexpr int kHalfSize = 8;      // RefineOptions' default patch half side
constexpr double kExactPx = 1e-9; // guesses are arithmetic on the inputs: exact up to rounding

// a keypoint at (u, v) with a response
cv::KeyPoint keypoint(float u, float v, float response)
{
  cv::KeyPoint k(cv::Point2f(u, v), 10.0f);
  k.response = response;
  return k;
}

// a grid of keypoints: in each 80 px cell, four of decreasing response
std::vector<cv::KeyPoint> gridKeypoints()
{
  std::vector<cv::KeyPoint> kps;
  for (int cy = 0; cy < 6; ++cy) {
    for (int cx = 0; cx < 8; ++cx) {
      for (int k = 0; k < 4; ++k) {
        kps.push_back(keypoint(80.0f * static_cast<float>(cx) + 20.0f + 10.0f * static_cast<float>(k),
                               80.0f * static_cast<float>(cy) + 40.0f, 1.0f - 0.1f * static_cast<float>(k)));
      }
    }
  }
  return kps;
}

// a follower of the grid's keypoints with a budget of \p maxPatches
PatchFollower gridFollower(const std::vector<cv::KeyPoint> &kps, int maxPatches)
{
  FollowOptions options;
  options.maxPatches = maxPatches;
  PatchFollower follower(options, kHalfSize);
  follower.setReference(kps, kImage);
  return follower;
}

// the first candidates are the strongest keypoint of every cell, then the second of every cell, ...
TEST(PatchFollower, OrderTakesEveryCellBeforeASecondOfAny)
{
  const std::vector<cv::KeyPoint> kps = gridKeypoints();
  PatchFollower follower = gridFollower(kps, 1000);
  follower.select(FollowPrediction(), kImage); // identity: every keypoint where it is in the reference
  const std::vector<int> &order = follower.indices();
  ASSERT_EQ(order.size(), kps.size());
  const std::size_t cells = 48;
  for (std::size_t rank = 0; rank < 4; ++rank) {
    std::set<std::pair<int, int>> seen;
    for (std::size_t k = rank * cells; k < (rank + 1) * cells; ++k) {
      const cv::KeyPoint &kp = kps[static_cast<std::size_t>(order[k])];
      EXPECT_FLOAT_EQ(kp.response, 1.0f - 0.1f * static_cast<float>(rank)) << "candidate " << k;
      seen.insert({static_cast<int>(kp.pt.x / 80.0f), static_cast<int>(kp.pt.y / 80.0f)});
    }
    EXPECT_EQ(seen.size(), cells) << "rank " << rank << " covers every cell once";
  }
}

// the budget caps the candidates; a patch predicted across the border is no candidate
TEST(PatchFollower, SelectsInsideTheImageWithinTheBudget)
{
  const std::vector<cv::KeyPoint> kps = gridKeypoints();
  PatchFollower follower = gridFollower(kps, 30);
  EXPECT_EQ(follower.select(FollowPrediction(), kImage), 0u); // nothing followed yet
  EXPECT_EQ(follower.indices().size(), 30u);
  const std::vector<int> first30 = follower.indices();
  follower.select(FollowPrediction(), kImage, 10); // a smaller limit: the first of the same order
  ASSERT_EQ(follower.indices().size(), 10u);
  EXPECT_TRUE(std::equal(follower.indices().begin(), follower.indices().end(), first30.begin()));

  PatchFollower all = gridFollower(kps, 1000);
  FollowPrediction shifted;
  shifted.H = cv::Matx33d(1, 0, -25, 0, 1, 0, 0, 0, 1); // 25 px left: the first column (u = 20…50) reaches the border
  all.select(shifted, kImage);
  const double reach = kHalfSize + 2.5 + FollowOptions().marginPx;
  for (std::size_t k = 0; k < all.indices().size(); ++k) {
    const PatchGuess &g = all.guesses()[k];
    EXPECT_GE(g.c.x - reach, 0.0);
    EXPECT_NEAR(g.c.x, all.targets()[k].x - 25.0, kExactPx);
  }
  EXPECT_LT(all.indices().size(), kps.size());
  EXPECT_GT(all.indices().size(), kps.size() - 6 * 4); // only the first column of cells loses keypoints
}

// a committed point is predicted from where it was, moved by the frame-to-frame motion M; the others from H
TEST(PatchFollower, FollowedPointsMoveFromWhereTheyWere)
{
  const std::vector<cv::KeyPoint> kps = gridKeypoints();
  PatchFollower follower = gridFollower(kps, 1000);
  follower.select(FollowPrediction(), kImage);

  // frame 1: keypoint 0 returned at (100, 50) with a zoomed local map
  RefinedPatch p;
  p.c = cv::Point2d(100.0, 50.0);
  p.A = cv::Matx22d(1.2, 0.0, 0.0, 1.2);
  follower.commit({{0, 0}}, {p});
  FollowPrediction motion;
  motion.H = cv::Matx33d(1, 0, 7, 0, 1, 3, 0, 0, 1);
  motion.M = cv::Matx33d(2, 0, 1, 0, 2, 1, 0, 0, 1); // this frame doubles the last one's image, then shifts
  follower.select(motion, kImage);
  bool found = false;
  for (std::size_t k = 0; k < follower.indices().size(); ++k) {
    const PatchGuess &g = follower.guesses()[k];
    if (follower.indices()[k] == 0) {
      found = true;
      EXPECT_TRUE(follower.wasFollowed(k));
      EXPECT_NEAR(g.c.x, 201.0, kExactPx);
      EXPECT_NEAR(g.c.y, 101.0, kExactPx);
      EXPECT_NEAR(g.A(0, 0), 2.4, kExactPx); // J_M · A_last
      EXPECT_NEAR(g.A(1, 1), 2.4, kExactPx);
    }
    else {
      EXPECT_FALSE(follower.wasFollowed(k));
      EXPECT_NEAR(g.c.x, follower.targets()[k].x + 7.0, kExactPx); // from the plane
    }
  }
  EXPECT_TRUE(found);
}

// reset() and a new reference forget the points; a frame without patches (unrefined) remembers none
TEST(PatchFollower, ResetForgets)
{
  const std::vector<cv::KeyPoint> kps = gridKeypoints();
  PatchFollower follower = gridFollower(kps, 1000);
  EXPECT_FALSE(follower.hasFrame());
  RefinedPatch p;
  p.c = cv::Point2d(100.0, 50.0);
  follower.commit({{0, 0}}, {p});
  EXPECT_TRUE(follower.hasFrame());
  EXPECT_EQ(follower.select(FollowPrediction(), kImage), 1u);
  follower.reset();
  EXPECT_FALSE(follower.hasFrame());
  EXPECT_EQ(follower.select(FollowPrediction(), kImage), 0u);
  follower.commit({{0, 0}}, {}); // matches without patches
  EXPECT_TRUE(follower.hasFrame());
  EXPECT_EQ(follower.select(FollowPrediction(), kImage), 0u);
}

} // namespace
