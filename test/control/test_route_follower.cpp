// RouteFollower with scripted key views and controllers: it localizes once per run, follows the
// planned route, hands over only when the current view is nearly reached and the next one matches,
// bounds the twist's change at a switch by the blend, never drops the twist to zero at an
// intermediate view, backs out of a blend when the next view is lost, and stops the loop with a
// clear reason when no route exists or a view reached has no next view matching.
#include <cmath>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <siftvs/Exception.h>
#include <siftvs/control/RouteFollower.h>
#include <siftvs/control/ServoLoop.h>
#include <siftvs/control/SimulatorCameraRobot.h>

namespace siftvs::control
{
namespace
{

constexpr double kLambda = 7.5;

// key views 0 (goal), 1 and 2, linked 2 - 1 - 0; matches each view gives per capture, scripted
class ScriptedViews : public ViewObserver
{
public:
  ScriptedViews() : m_graph(3)
  {
    m_graph.addLink(ViewLink{2, 1, 200, 0.8});
    m_graph.addLink(ViewLink{1, 0, 200, 0.8});
  }

  std::vector<ViewCandidate> candidates{{2, 150, 0.8}};
  std::function<std::size_t(std::size_t view, int capture)> matches = [](std::size_t, int) { return 100; };
  int captures = 0;
  int localizations = 0;
  int resets = 0;
  std::map<std::size_t, int> observed; // calls per view

  std::size_t viewCount() const override { return 3; }
  const ViewGraph &graph() const override { return m_graph; }
  std::size_t goal() const override { return 0; }
  void capture() override { ++captures; }
  std::vector<ViewCandidate> localize() override
  {
    ++localizations;
    return candidates;
  }
  void observe(std::size_t view, Correspondences &out) override
  {
    ++observed[view];
    const std::size_t n = matches(view, captures - 1);
    m_stats = ObservationStats{};
    m_stats.inliers = n;
    m_stats.times.match = 1.0;
    if (n < 5) {
      throw Exception(Exception::Code::TooFewCorrespondences, "only " + std::to_string(n) + " matches");
    }
    out.assign(n, Correspondence{});
    out[0].current.x = static_cast<double>(view); // tells the controller which view it got
  }
  const ObservationStats &lastStats() const override { return m_stats; }
  void reset() override { ++resets; }

private:
  ViewGraph m_graph;
  ObservationStats m_stats;
};


// the twist of one view: a function of its own call count; checks it gets that view's correspondences
class ScriptedController : public TwistController
{
public:
  ScriptedController(std::size_t view, std::function<vpColVector(int)> script)
    : m_view(view), m_script(std::move(script))
  {}

  int calls = 0;
  int runsStarted = 0; //!< startRun() calls

  void startRun() override { ++runsStarted; }
  const vpColVector &computeControlLaw(const Correspondences &c) override
  {
    EXPECT_DOUBLE_EQ(c.at(0).current.x, static_cast<double>(m_view));
    m_twist = m_script(calls++);
    return m_twist;
  }
  const vpColVector &error() const override { return m_twist; }
  std::vector<std::string> featureNames() const override { return {"a", "b", "c", "d", "e", "f"}; }
  ControllerTimings lastTimings() const override { return {0.5, 0.25}; }
  double gain() const override { return kLambda; }

private:
  std::size_t m_view;
  std::function<vpColVector(int)> m_script;
  vpColVector m_twist = vpColVector(6, 0.0);
};


// a twist along one axis
vpColVector along(unsigned int axis, double value)
{
  vpColVector v(6, 0.0);
  v[axis] = value;
  return v;
}


// every view's controller decays geometrically from 0.15 m/s along x (view 2), y (view 1), z (goal)
struct Fixture
{
  ScriptedViews views;
  std::map<std::size_t, ScriptedController *> made;
  int factoryCalls = 0;
  std::function<vpColVector(std::size_t, int)> script = [](std::size_t view, int k) {
    return along(view == 2 ? 0 : view == 1 ? 1 : 2, 0.15 * std::pow(0.8, k));
  };

  RouteFollower::ControllerFactory factory()
  {
    return [this](std::size_t view) {
      ++factoryCalls;
      auto c = std::make_unique<ScriptedController>(view, [this, view](int k) { return script(view, k); });
      made[view] = c.get();
      return c;
    };
  }
};


// runs the follower's two faces by hand for n iterations, recording the twists
std::vector<vpColVector> drive(RouteFollower &f, int n)
{
  std::vector<vpColVector> twists;
  Correspondences c;
  for (int k = 0; k < n; ++k) {
    f.observer().observe(c);
    twists.push_back(f.controller().computeControlLaw(c));
  }
  return twists;
}


// largest change of the twist between consecutive iterations
double largestJump(const std::vector<vpColVector> &twists)
{
  double jump = 0.0;
  for (std::size_t k = 1; k < twists.size(); ++k) {
    jump = std::max(jump, (twists[k] - twists[k - 1]).frobeniusNorm());
  }
  return jump;
}


TEST(RouteFollower, LocalizesOncePerRunAndFollowsThePlannedRoute)
{
  Fixture fx;
  RouteFollower f(fx.views, fx.factory());
  drive(f, 60);
  EXPECT_EQ(fx.views.localizations, 1);
  EXPECT_EQ(f.route(), (std::vector<std::size_t>{2, 1, 0}));
  EXPECT_EQ(f.currentView(), 0u); // reached the goal's leg
  ASSERT_EQ(f.handOvers().size(), 2u);
  EXPECT_EQ(f.handOvers()[0].from, 2u);
  EXPECT_EQ(f.handOvers()[0].to, 1u);
  EXPECT_EQ(f.handOvers()[1].from, 1u);
  EXPECT_EQ(f.handOvers()[1].to, 0u);
  for (const HandOver &h : f.handOvers()) {
    EXPECT_EQ(h.end - h.start, HandOverOptions().blendIterations - 1);
  }
  EXPECT_EQ(f.handOvers()[0].start, 1); // near from the first twist, the next view matched from the second
  EXPECT_EQ(fx.factoryCalls, 3);
  // a second run localizes again and reuses the controllers, each told that a new run starts (a final stage
  // taken in the last run is not kept)
  for (const auto &[view, c] : fx.made) {
    EXPECT_EQ(c->runsStarted, 0) << view;
  }
  f.reset();
  for (const auto &[view, c] : fx.made) {
    EXPECT_EQ(c->runsStarted, 1) << view;
  }
  drive(f, 5);
  EXPECT_EQ(fx.views.localizations, 2);
  EXPECT_EQ(fx.factoryCalls, 3);
  // its iterations count from 0 again: the first blend starts at the second one, as in the first run
  ASSERT_EQ(f.handOvers().size(), 1u);
  EXPECT_EQ(f.handOvers()[0].start, 1);
  EXPECT_EQ(f.handOvers()[0].end, -1); // still blending
}


TEST(RouteFollower, HandsOverOnlyNearTheViewAndWhenTheNextMatches)
{
  Fixture fx;
  // view 1 does not match before capture 20
  fx.views.matches = [](std::size_t view, int capture) { return view == 1 && capture < 20 ? 3 : 100; };
  HandOverOptions waitLonger;
  waitLonger.maxWaitIterations = 30; // near view 2 for 20 iterations before view 1 matches
  RouteFollower f(fx.views, fx.factory(), RouteCost(), waitLonger);
  Correspondences c;
  for (int k = 0; k < 30; ++k) {
    f.observer().observe(c);
    f.controller().computeControlLaw(c);
    // near from the first twist (0.15 m/s / 7.5 = 20 mm); view 1 matches from capture 20: blended
    // 20..24; then view 0 is matched from the iteration after view 1's first (near) twist, 26
    EXPECT_EQ(f.blendWeight() > 0.0, (k >= 20 && k <= 24) || k >= 26) << k;
  }
  ASSERT_FALSE(f.handOvers().empty());
  EXPECT_EQ(f.handOvers()[0].start, 20);
  EXPECT_EQ(f.handOvers()[0].end, 24);
}


TEST(RouteFollower, NotNearMeansTheNextViewIsNotEvenMatched)
{
  Fixture fx;
  fx.script = [](std::size_t, int) { return along(0, 0.2); }; // |v|/lambda = 26.7 mm > 20 mm, forever
  RouteFollower f(fx.views, fx.factory());
  drive(f, 20);
  EXPECT_TRUE(f.handOvers().empty());
  EXPECT_EQ(fx.views.observed[1], 0);
  EXPECT_EQ(f.currentView(), 2u);
}


TEST(RouteFollower, TheBlendBoundsTheTwistJump)
{
  for (const int n : {0, 1, 3, 5, 8}) {
    Fixture fx;
    // constant twists: 0.1 m/s along x towards view 2, 0.1 m/s along y towards view 1 (near: 13 mm < 20 mm)
    fx.script = [](std::size_t view, int) { return along(view == 2 ? 0 : 1, 0.1); };
    HandOverOptions o;
    o.blendIterations = n;
    RouteFollower f(fx.views, fx.factory(), RouteCost(), o);
    const std::vector<vpColVector> twists = drive(f, 12);
    ASSERT_FALSE(f.handOvers().empty()) << n;
    const double fullJump = std::sqrt(2.0) * 0.1;
    EXPECT_LE(largestJump(twists), fullJump / std::max(n, 1) + 1e-12) << n;
    if (n > 1) {
      EXPECT_LT(largestJump(twists), fullJump * 0.99) << n;
    }
    // never a stop at the intermediate view: the twist keeps at least the smaller of the two norms / sqrt 2
    for (const vpColVector &v : twists) {
      EXPECT_GE(v.frobeniusNorm(), 0.1 / std::sqrt(2.0) - 1e-12) << n;
    }
  }
}


TEST(RouteFollower, BacksOutOfABlendWhenTheNextViewIsLost)
{
  Fixture fx;
  fx.script = [](std::size_t view, int) { return along(view == 2 ? 0 : 1, 0.1); };
  // view 1 matches at captures 1 and 2 only: the blend starts, then loses it
  fx.views.matches = [](std::size_t view, int capture) { return view != 1 || capture == 1 || capture == 2 ? 100 : 0; };
  RouteFollower f(fx.views, fx.factory());
  const std::vector<vpColVector> twists = drive(f, 8);
  EXPECT_TRUE(f.handOvers().empty());
  EXPECT_EQ(f.currentView(), 2u);
  EXPECT_DOUBLE_EQ(f.blendWeight(), 0.0);
  EXPECT_DOUBLE_EQ(twists.back()[0], 0.1);
  EXPECT_DOUBLE_EQ(twists.back()[1], 0.0);
}


TEST(RouteFollower, NoCandidateOrNoRouteStopsTheLoopAsTooFewMatches)
{
  for (const bool anyCandidate : {false, true}) {
    Fixture fx;
    fx.views.candidates = anyCandidate ? std::vector<ViewCandidate>{{2, 10, 0.8}} // below minStartMatches
                                       : std::vector<ViewCandidate>{};
    RouteFollower f(fx.views, fx.factory());
    SimulatorCameraRobot robot;
    ServoLoop loop(f.observer(), f.controller(), robot);
    const LoopOutcome outcome = loop.run();
    EXPECT_EQ(outcome.reason, StopReason::TooFewMatches);
    EXPECT_NE(outcome.message.find(anyCandidate ? "no usable route" : "no key view matches"), std::string::npos)
        << outcome.message;
    EXPECT_EQ(outcome.iterations, 0);
  }
}


TEST(RouteFollower, AViewReachedWhoseNextNeverMatchesStopsTheLoop)
{
  Fixture fx;
  fx.views.matches = [](std::size_t view, int) { return view == 1 ? 3 : 100; }; // view 1 never matches
  // near view 2 from the first twist (13 mm), then still: the loop would settle there after a few iterations
  fx.script = [](std::size_t, int k) { return along(0, 0.1 * std::pow(0.3, k)); };
  RouteFollower f(fx.views, fx.factory());
  SimulatorCameraRobot robot;
  ServoLoop loop(f.observer(), f.controller(), robot);
  const LoopOutcome outcome = loop.run();
  EXPECT_EQ(outcome.reason, StopReason::TooFewMatches);
  EXPECT_NE(outcome.message.find("key view 2 reached, but the next view 1"), std::string::npos) << outcome.message;
  EXPECT_EQ(outcome.iterations, HandOverOptions().maxWaitIterations - 1); // the last twist was never sent
  EXPECT_EQ(f.currentView(), 2u);
  EXPECT_TRUE(f.handOvers().empty());
}


TEST(RouteFollower, AViewReachedWhoseNextGivesNoTwistStopsTheLoop)
{
  Fixture fx;
  struct Failing : ScriptedController
  {
    Failing() : ScriptedController(1, [](int) { return vpColVector(6, 0.0); }) {}
    const vpColVector &computeControlLaw(const Correspondences &) override
    {
      throw Exception(Exception::Code::DegeneratePointSet, "no twist");
    }
  };
  RouteFollower f(fx.views, [&fx](std::size_t view) -> std::unique_ptr<TwistController> {
    if (view == 1) {
      return std::make_unique<Failing>();
    }
    return std::make_unique<ScriptedController>(view, [](int) { return along(0, 0.1); });
  });
  SimulatorCameraRobot robot;
  ServoLoop loop(f.observer(), f.controller(), robot);
  const LoopOutcome outcome = loop.run();
  EXPECT_EQ(outcome.reason, StopReason::TooFewMatches);
  EXPECT_NE(outcome.message.find("gave no hand-over there"), std::string::npos) << outcome.message;
  EXPECT_EQ(f.currentView(), 2u);
}


TEST(RouteFollower, RunsInTheServoLoopToTheGoal)
{
  Fixture fx;
  RouteFollower f(fx.views, fx.factory());
  SimulatorCameraRobot robot;
  LoopOptions options;
  options.maxIterations = 200;
  ServoLoop loop(f.observer(), f.controller(), robot, options);
  const LoopOutcome outcome = loop.run();
  EXPECT_EQ(outcome.reason, StopReason::Settled) << outcome.message;
  EXPECT_EQ(f.currentView(), 0u);
  EXPECT_EQ(f.handOvers().size(), 2u);
  // the loop's next run starts the follower anew, its legs' controllers with it
  const LoopOutcome again = loop.run();
  EXPECT_EQ(again.reason, StopReason::Settled) << again.message;
  EXPECT_EQ(fx.views.localizations, 2);
  for (const auto &[view, c] : fx.made) {
    EXPECT_EQ(c->runsStarted, 1) << view; // made fresh in the first run, told at the second's start
  }
}


TEST(RouteFollower, BothViewsTimesAddUpDuringABlend)
{
  Fixture fx;
  RouteFollower f(fx.views, fx.factory());
  Correspondences c;
  std::vector<double> features, match;
  for (int k = 0; k < 8; ++k) {
    f.observer().observe(c);
    match.push_back(f.observer().lastStats().times.match);
    f.controller().computeControlLaw(c);
    features.push_back(f.controller().lastTimings().features);
  }
  EXPECT_DOUBLE_EQ(features[0], 0.5); // one controller (each scripted one reports 0.5 ms)
  EXPECT_DOUBLE_EQ(features[1], 1.0); // the blend from iteration 1 to 5: both
  EXPECT_DOUBLE_EQ(features[5], 1.0);
  EXPECT_DOUBLE_EQ(features[6], 0.5); // view 1 alone, before the next hand-over
  // each scripted observation takes 1 ms to match (the first also localizes, timed for real)
  EXPECT_DOUBLE_EQ(match[2], 2.0); // two views matched during the blend
  EXPECT_DOUBLE_EQ(match[6], 1.0); // one after it
}


TEST(RouteFollower, RefusesBadSettings)
{
  Fixture fx;
  EXPECT_THROW(RouteFollower(fx.views, nullptr), Exception);
  HandOverOptions o;
  o.blendIterations = -1;
  EXPECT_THROW(RouteFollower(fx.views, fx.factory(), RouteCost(), o), Exception);
  o = HandOverOptions();
  o.maxWaitIterations = 0;
  EXPECT_THROW(RouteFollower(fx.views, fx.factory(), RouteCost(), o), Exception);
  o = HandOverOptions();
  o.nearTranslation = std::nan("");
  EXPECT_THROW(RouteFollower(fx.views, fx.factory(), RouteCost(), o), Exception);
  RouteCost c;
  c.referenceMatches = 0;
  EXPECT_THROW(RouteFollower(fx.views, fx.factory(), c), Exception);
}

} // namespace
} // namespace siftvs::control

namespace siftvs::control
{
namespace
{

TEST(RouteFollower, NoRouteButTheGoalVerifiedServoesToTheGoalAlone)
{
  Fixture fx;
  fx.views.candidates = {{0, 10, 0.8}}; // the goal, below minStartMatches: what one reference would servo from
  RouteFollower f(fx.views, fx.factory());
  drive(f, 1);
  EXPECT_EQ(f.route(), std::vector<std::size_t>{0});
  EXPECT_EQ(f.currentView(), 0u);
}


TEST(RouteFollower, AViewLostDuringABlendHandsOverAtOnceWhenTheNextMatches)
{
  Fixture fx;
  fx.script = [](std::size_t view, int) { return along(view == 2 ? 0 : 1, 1e-4); }; // near from the first twist
  // view 2 matches at captures 0 and 1 only; view 1 always
  fx.views.matches = [](std::size_t view, int capture) { return view != 2 || capture <= 1 ? 100 : 0; };
  HandOverOptions slow;
  slow.blendIterations = 5; // the blend still running when view 2 is lost
  RouteFollower f(fx.views, fx.factory(), RouteCost(), slow);
  const std::vector<vpColVector> twists = drive(f, 3); // captures 0, 1 and 2, where view 2 is lost
  EXPECT_EQ(f.currentView(), 1u);
  ASSERT_EQ(f.handOvers().size(), 1u);
  EXPECT_EQ(f.handOvers()[0].from, 2u);
  EXPECT_EQ(f.handOvers()[0].to, 1u);
  EXPECT_EQ(f.handOvers()[0].end, 2); // completed at the iteration view 2 was lost
  EXPECT_DOUBLE_EQ(twists.back()[1], 1e-4);
  EXPECT_DOUBLE_EQ(twists.back()[0], 0.0);

  // not near and not blending: the loss still ends the run
  Fixture far;
  far.script = [](std::size_t view, int) { return along(view == 2 ? 0 : 1, 0.5); }; // 67 mm from view 2
  far.views.matches = [](std::size_t view, int capture) { return view != 2 || capture <= 1 ? 100 : 0; };
  RouteFollower g(far.views, far.factory());
  Correspondences c;
  for (int k = 0; k < 2; ++k) {
    g.observer().observe(c);
    g.controller().computeControlLaw(c);
  }
  EXPECT_THROW(g.observer().observe(c), Exception);
}

} // namespace
} // namespace siftvs::control
