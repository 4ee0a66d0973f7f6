// ViewGraph and planRoute on known graphs: links are checked and replaced, a route takes the fewest
// hops and then the best overlap, never an unusable link, starts at a candidate and ends at the goal.
#include <cmath>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include <siftvs/Exception.h>
#include <siftvs/control/ViewGraph.h>

namespace siftvs::control
{
namespace
{

using Views = std::vector<std::size_t>;

// a link of m matches and inlier ratio 0.8
ViewLink link(std::size_t a, std::size_t b, std::size_t m, double ratio = 0.8) { return ViewLink{a, b, m, ratio}; }


TEST(ViewGraph, AddsReplacesAndListsLinks)
{
  ViewGraph g(3);
  g.addLink(link(0, 1, 100));
  g.addLink(link(1, 2, 50));
  g.addLink(link(1, 0, 70)); // the same pair, the other way round: replaces
  ASSERT_EQ(g.links().size(), 2u);
  EXPECT_EQ(g.links()[0].matches, 70u);
  EXPECT_EQ(g.linksOf(1).size(), 2u);
  EXPECT_EQ(g.linksOf(0).size(), 1u);
  EXPECT_EQ(ViewGraph::otherEnd(g.links()[0], 0), 1u);
  EXPECT_EQ(ViewGraph::otherEnd(g.links()[0], 1), 0u);
}


TEST(ViewGraph, RefusesBadLinks)
{
  ViewGraph g(2);
  EXPECT_THROW(g.addLink(link(0, 2, 10)), Exception);
  EXPECT_THROW(g.addLink(link(1, 1, 10)), Exception);
  EXPECT_THROW(g.addLink(link(0, 1, 10, std::numeric_limits<double>::quiet_NaN())), Exception);
  EXPECT_THROW(g.addLink(link(0, 1, 10, 1.5)), Exception);
  EXPECT_THROW(g.linksOf(2), Exception);
  EXPECT_TRUE(g.links().empty()); // nothing half-added
}


TEST(LinkCost, OneHopPlusTheOverlapPenalty)
{
  const RouteCost cost; // m0 = 60, kappa = 0.5
  EXPECT_DOUBLE_EQ(linkCost(60, 0.5, cost.minMatches, cost), 1.5);
  EXPECT_DOUBLE_EQ(linkCost(120, 0.5, cost.minMatches, cost), 1.25);
  EXPECT_TRUE(std::isinf(linkCost(59, 0.5, cost.minMatches, cost)));
  EXPECT_TRUE(std::isinf(linkCost(100, 0.2, cost.minMatches, cost)));
  EXPECT_TRUE(std::isinf(linkCost(100, std::numeric_limits<double>::quiet_NaN(), cost.minMatches, cost)));
  EXPECT_TRUE(std::isinf(linkCost(0, 0.5, 0, cost)));
}


// 0 the goal; a chain 3 - 2 - 1 - 0 of strong links, a weak shortcut 3 - 0 and a strong detour 2 - 4 - 0
ViewGraph chain()
{
  ViewGraph g(5);
  g.addLink(link(3, 2, 200));
  g.addLink(link(2, 1, 200));
  g.addLink(link(1, 0, 200));
  g.addLink(link(3, 0, 40)); // below minMatches (60): unusable
  g.addLink(link(2, 4, 80));
  g.addLink(link(4, 0, 80));
  return g;
}


TEST(PlanRoute, TakesTheFewestHopsThenTheBestOverlap)
{
  const ViewGraph g = chain();
  const Route r = planRoute(g, {{3, 100, 0.7}}, 0);
  // 3 -> 2 -> {1 or 4} -> 0: both three links; through 1 (200 + 200) beats through 4 (80 + 80)
  EXPECT_EQ(r.views, (Views{3, 2, 1, 0}));
  const RouteCost cost;
  const double expected =
      linkCost(100, 0.7, cost.minStartMatches, cost) + 3 * linkCost(200, 0.8, cost.minMatches, cost);
  EXPECT_NEAR(r.cost, expected, 1e-12);
}


TEST(PlanRoute, PrefersAFewerHopRouteOverStrongerLinks)
{
  ViewGraph g(3);
  g.addLink(link(2, 1, 1000));
  g.addLink(link(1, 0, 1000));
  g.addLink(link(2, 0, 60)); // the weakest usable link still beats two of the strongest
  EXPECT_EQ(planRoute(g, {{2, 100, 0.7}}, 0).views, (Views{2, 0}));
}


TEST(PlanRoute, StartsFromTheBestPlacedCandidate)
{
  const ViewGraph g = chain();
  // the image matches view 3 well and view 1 just enough to start there: view 1 is one link from the goal
  EXPECT_EQ(planRoute(g, {{3, 300, 0.9}, {1, 25, 0.5}}, 0).views, (Views{1, 0}));
  // a candidate below minStartMatches is not a start
  EXPECT_EQ(planRoute(g, {{3, 300, 0.9}, {1, 19, 0.5}}, 0).views, (Views{3, 2, 1, 0}));
  // the goal itself matched: no intermediate view
  EXPECT_EQ(planRoute(g, {{3, 300, 0.9}, {0, 30, 0.5}}, 0).views, (Views{0}));
}


TEST(PlanRoute, EmptyWithoutAUsableRoute)
{
  ViewGraph g(3);
  g.addLink(link(2, 1, 200));
  g.addLink(link(1, 0, 29)); // unusable, even as a fallback (30)
  EXPECT_TRUE(planRoute(g, {{2, 100, 0.7}}, 0).views.empty());
  EXPECT_TRUE(planRoute(g, {}, 0).views.empty());
  EXPECT_TRUE(planRoute(g, {{2, 100, 0.1}}, 0).views.empty()); // the start link's inlier ratio too low
}


TEST(PlanRoute, WeakLinksOnlyWhenNoStrongRouteExists)
{
  // the strong links reach the goal in three: the 40-match shortcut 3 - 0 stays unused
  EXPECT_EQ(planRoute(chain(), {{3, 100, 0.7}}, 0).views, (Views{3, 2, 1, 0}));
  // a cluster {2, 3} linked to the goal's side by 35 matches only: the route takes that link
  ViewGraph g(4);
  g.addLink(link(3, 2, 200));
  g.addLink(link(2, 1, 35));
  g.addLink(link(1, 0, 200));
  const RouteCost cost;
  const Route r = planRoute(g, {{3, 100, 0.7}}, 0, cost);
  EXPECT_EQ(r.views, (Views{3, 2, 1, 0}));
  EXPECT_NEAR(r.cost,
              linkCost(100, 0.7, cost.minStartMatches, cost) + 2 * linkCost(200, 0.8, cost.minMatches, cost) +
                  linkCost(35, 0.8, cost.fallbackMinMatches, cost),
              1e-12);
  RouteCost strict;
  strict.fallbackMinMatches = strict.minMatches; // no fallback
  EXPECT_TRUE(planRoute(g, {{3, 100, 0.7}}, 0, strict).views.empty());
}


TEST(PlanRoute, CountsHopsOnlyWithoutOverlapWeight)
{
  const ViewGraph g = chain();
  RouteCost hops;
  hops.overlapWeight = 0.0;
  const Route r = planRoute(g, {{3, 100, 0.7}}, 0, hops);
  EXPECT_EQ(r.views.size(), 4u);
  EXPECT_DOUBLE_EQ(r.cost, 4.0);
}


TEST(PlanRoute, RefusesBadArguments)
{
  const ViewGraph g = chain();
  EXPECT_THROW(planRoute(g, {{3, 100, 0.7}}, 5), Exception);
  EXPECT_THROW(planRoute(g, {{7, 100, 0.7}}, 0), Exception);
  RouteCost bad;
  bad.overlapWeight = -1.0;
  EXPECT_THROW(planRoute(g, {}, 0, bad), Exception);
  bad = RouteCost();
  bad.overlapWeight = std::numeric_limits<double>::infinity();
  EXPECT_THROW(planRoute(g, {}, 0, bad), Exception);
  bad = RouteCost();
  bad.referenceMatches = 0;
  EXPECT_THROW(planRoute(g, {}, 0, bad), Exception);
  bad = RouteCost();
  bad.minInlierRatio = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(planRoute(g, {}, 0, bad), Exception);
  for (const std::size_t fallback : {std::size_t{0}, RouteCost().minMatches + 1}) {
    bad = RouteCost();
    bad.fallbackMinMatches = fallback;
    EXPECT_THROW(planRoute(g, {}, 0, bad), Exception) << fallback;
  }
}

} // namespace
} // namespace siftvs::control
