#include <siftvs/control/RouteFollower.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>
#include <utility>

#include <siftvs/Exception.h>

namespace siftvs::control
{
namespace
{

// InvalidArgument from the constructor
[[noreturn]] void invalid(const std::string &what)
{
  throw Exception(Exception::Code::InvalidArgument, "RouteFollower: " + what);
}


// thresholds a comparison can use: finite and >= 0
void requireOptions(const HandOverOptions &o)
{
  if (!(std::isfinite(o.nearTranslation) && o.nearTranslation >= 0.0 && std::isfinite(o.nearRotation) &&
        o.nearRotation >= 0.0)) {
    invalid("the near thresholds must be finite and >= 0");
  }
  if (o.blendIterations < 0) {
    invalid("the blend takes >= 0 iterations");
  }
  if (o.maxWaitIterations < 1) {
    invalid("the wait at a view takes >= 1 iteration");
  }
}


// norm of three consecutive entries of a 6-vector
double norm3(const vpColVector &v, unsigned int first)
{
  return std::sqrt(v[first] * v[first] + v[first + 1] * v[first + 1] + v[first + 2] * v[first + 2]);
}


// adds the times of one observation to an iteration's
void addTimes(StageTimes &sum, const StageTimes &t)
{
  sum.render += t.render;
  sum.extract += t.extract;
  sum.match += t.match;
  sum.verify += t.verify;
}

} // namespace


//! The follower's state; the two adapters are views of it for ServoLoop.
class RouteFollower::Impl
{
public:
  // the Observer side
  class RouteObserver : public Observer
  {
  public:
    explicit RouteObserver(Impl &impl) : m_impl(impl) {}
    void observe(Correspondences &out) override { m_impl.observe(out); }
    const ObservationStats &lastStats() const override { return m_impl.m_stats; }

  private:
    Impl &m_impl;
  };

  // the TwistController side
  class RouteController : public TwistController
  {
  public:
    explicit RouteController(Impl &impl) : m_impl(impl) {}
    const vpColVector &computeControlLaw(const Correspondences &c) override { return m_impl.computeControlLaw(c); }
    const vpColVector &error() const override { return m_impl.error(); }
    std::vector<std::string> featureNames() const override { return m_impl.featureNames(); }
    ControllerTimings lastTimings() const override { return m_impl.m_timings; }
    double gain() const override { return m_impl.gain(); }
    bool maySettle() const override { return !m_impl.hasNext(); } // only at the goal view
    void startRun() override { m_impl.reset(); }

  private:
    Impl &m_impl;
  };

  Impl(ViewObserver &views, ControllerFactory factory, const RouteCost &cost, const HandOverOptions &handOver)
    : m_views(views),
      m_factory(std::move(factory)),
      m_cost(cost),
      m_handOver(handOver),
      m_controllers(views.viewCount()),
      m_observer(*this),
      m_controller(*this)
  {
    if (!m_factory) {
      invalid("no controller factory");
    }
    if (views.viewCount() == 0) {
      invalid("the memory has no key view");
    }
    if (views.goal() >= views.viewCount()) {
      invalid("the goal view is out of range");
    }
    requireOptions(handOver);
    (void)planRoute(views.graph(), {}, views.goal(), cost); // checks the cost's weights
  }

  //! Back to the state before a run.
  void reset()
  {
    m_localized = false;
    m_route.clear();
    m_candidates.clear();
    m_handOvers.clear();
    m_leg = 0;
    m_iteration = 0;
    m_blendStep = 0;
    m_weight = 0.0;
    m_near = false;
    m_waited = 0;
    m_nextMatched = false;
    m_views.reset();
    for (const std::unique_ptr<TwistController> &c : m_controllers) {
      if (c) {
        c->startRun(); // what a leg's controller kept from the last run (a final stage taken) goes too
      }
    }
  }

  //! The first image: candidates, the route, the controllers on it.
  void localize(StageTimes &times)
  {
    m_views.reset();
    m_views.capture();
    const auto start = std::chrono::steady_clock::now();
    m_candidates = m_views.localize();
    times.match += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    m_route = planRoute(m_views.graph(), m_candidates, m_views.goal(), m_cost).views;
    if (m_route.empty() && std::any_of(m_candidates.begin(), m_candidates.end(),
                                       [this](const ViewCandidate &c) { return c.view == m_views.goal(); })) {
      m_route = {m_views.goal()}; // it verified as a single reference's first frame does: never worse than it alone
    }
    if (m_route.empty()) {
      throw Exception(Exception::Code::TooFewCorrespondences,
                      m_candidates.empty() ? std::string("no key view matches the first image")
                                           : "no usable route from the " + std::to_string(m_candidates.size()) +
                                                 " key views the first image matches (best: view " +
                                                 std::to_string(m_candidates.front().view) + ", " +
                                                 std::to_string(m_candidates.front().matches) +
                                                 " matches) to the goal view " + std::to_string(m_views.goal()));
    }
    for (const std::size_t view : m_route) {
      controllerOf(view);
    }
    m_localized = true;
  }

  //! This iteration's image against the current view, and the next one near a hand-over.
  void observe(Correspondences &out)
  {
    StageTimes times;
    if (!m_localized) {
      localize(times);
    }
    else {
      m_views.capture();
    }
    try {
      m_views.observe(m_route[m_leg], out);
    }
    catch (const Exception &e) {
      if (e.code() != Exception::Code::TooFewCorrespondences || !handOverAtOnce(out, times)) {
        throw;
      }
      return;
    }
    m_stats = m_views.lastStats();
    addTimes(times, m_stats.times);
    m_nextMatched = false;
    if (hasNext() && (m_near || m_blendStep > 0)) {
      try {
        m_views.observe(m_route[m_leg + 1], m_next);
        m_nextMatched = m_next.size() >= m_handOver.minMatches;
      }
      catch (const Exception &e) {
        if (e.code() != Exception::Code::TooFewCorrespondences) {
          throw;
        }
      }
      addTimes(times, m_views.lastStats().times);
    }
    m_stats.times = times;
  }

  //! The current view lost its matches near it or during a blend: when the next view matches, it becomes the
  //! current one at once (its correspondences into \p out) and true; else false (the loss stops the run).
  bool handOverAtOnce(Correspondences &out, StageTimes &times)
  {
    if (!hasNext() || !(m_near || m_blendStep > 0)) {
      return false;
    }
    try {
      m_views.observe(m_route[m_leg + 1], out);
    }
    catch (const Exception &e) {
      if (e.code() != Exception::Code::TooFewCorrespondences) {
        throw;
      }
      return false;
    }
    if (out.size() < m_handOver.minMatches) {
      return false;
    }
    if (m_blendStep == 0) {
      m_handOvers.push_back(HandOver{m_route[m_leg], m_route[m_leg + 1], m_iteration, m_iteration});
    }
    else {
      m_handOvers.back().end = m_iteration;
    }
    m_blendStep = 0;
    ++m_leg;
    m_near = false;
    m_nextMatched = false;
    m_stats = m_views.lastStats();
    addTimes(times, m_stats.times);
    m_stats.times = times;
    return true;
  }

  //! The current view's twist, blended with the next's at a hand-over.
  const vpColVector &computeControlLaw(const Correspondences &correspondences)
  {
    const int iteration = m_iteration++;
    if (m_route.empty()) {
      throw Exception(Exception::Code::NotInitialized, "RouteFollower: no route (observe() first)");
    }
    TwistController &current = controllerOf(m_route[m_leg]);
    m_twist = current.computeControlLaw(correspondences);
    m_timings = current.lastTimings();
    m_near = nearlyReached(m_twist, current.gain());
    m_weight = 0.0;
    if (!hasNext() || !(m_blendStep > 0 || (m_near && m_nextMatched))) {
      return stayWithTheCurrentView();
    }
    if (!m_nextMatched) { // the next view was lost during the blend: back to the current one
      m_blendStep = 0;
      m_handOvers.pop_back();
      return m_twist;
    }
    const vpColVector *next = nullptr;
    try {
      TwistController &nextController = controllerOf(m_route[m_leg + 1]);
      next = &nextController.computeControlLaw(m_next);
      m_timings.features += nextController.lastTimings().features;
      m_timings.control += nextController.lastTimings().control;
    }
    catch (const Exception &) { // no sound twist towards the next view yet: stay with the current one
      if (m_blendStep > 0) {
        m_blendStep = 0;
        m_handOvers.pop_back();
      }
      return stayWithTheCurrentView();
    }
    m_waited = 0;
    if (m_blendStep == 0) {
      m_handOvers.push_back(HandOver{m_route[m_leg], m_route[m_leg + 1], iteration, -1});
    }
    ++m_blendStep;
    const int n = m_handOver.blendIterations;
    m_weight = n == 0 ? 1.0 : static_cast<double>(m_blendStep) / n;
    for (unsigned int i = 0; i < 6; ++i) { // in place: no temporaries per iteration
      m_twist[i] = (1.0 - m_weight) * m_twist[i] + m_weight * (*next)[i];
    }
    if (m_blendStep >= n) { // the next view is the current one from the next iteration on
      m_handOvers.back().end = iteration;
      m_blendStep = 0;
      ++m_leg;
      m_near = false;
    }
    return m_twist;
  }

  //! The current view's twist alone; near an intermediate view that counts as waiting, and too long a wait
  //! (the next view neither matches nor gives a twist there) ends the run.
  const vpColVector &stayWithTheCurrentView()
  {
    m_waited = hasNext() && m_near ? m_waited + 1 : 0;
    if (m_waited >= m_handOver.maxWaitIterations) {
      throw Exception(Exception::Code::TooFewCorrespondences,
                      "RouteFollower: key view " + std::to_string(m_route[m_leg]) + " reached, but the next view " +
                          std::to_string(m_route[m_leg + 1]) + " gave no hand-over there (fewer than " +
                          std::to_string(m_handOver.minMatches) + " verified matches, or no twist) for " +
                          std::to_string(m_waited) + " iterations: the route cannot go on");
    }
    return m_twist;
  }

  //! The current view's error (zeros before the first twist).
  const vpColVector &error() const
  {
    if (m_route.empty() || !m_controllers[m_route[m_leg]]) {
      return m_zeroError;
    }
    return m_controllers[m_route[m_leg]]->error();
  }

  //! The feature names of the route's controllers (those of the goal view's before a route exists).
  std::vector<std::string> featureNames()
  {
    return controllerOf(m_route.empty() ? m_views.goal() : m_route[m_leg]).featureNames();
  }

  //! The current view's gain.
  double gain() { return controllerOf(m_route.empty() ? m_views.goal() : m_route[m_leg]).gain(); }

  //! True while a next view exists on the route.
  bool hasNext() const { return m_leg + 1 < m_route.size(); }

  //! The controller of \p view, made on first use.
  TwistController &controllerOf(std::size_t view)
  {
    std::unique_ptr<TwistController> &c = m_controllers.at(view);
    if (!c) {
      c = m_factory(view);
      if (!c) {
        throw Exception(Exception::Code::InvalidArgument,
                        "RouteFollower: the factory made no controller for view " + std::to_string(view));
      }
    }
    return *c;
  }

  //! The remaining displacement the twist estimates is within the near thresholds.
  bool nearlyReached(const vpColVector &v, double lambda) const
  {
    return lambda > 0.0 && norm3(v, 0) / lambda <= m_handOver.nearTranslation &&
           norm3(v, 3) / lambda <= m_handOver.nearRotation;
  }

  ViewObserver &m_views;
  ControllerFactory m_factory;
  RouteCost m_cost;
  HandOverOptions m_handOver;
  std::vector<std::unique_ptr<TwistController>> m_controllers; // per key view, made on first use
  RouteObserver m_observer;
  RouteController m_controller;

  bool m_localized = false;
  std::vector<std::size_t> m_route;
  std::vector<ViewCandidate> m_candidates;
  std::vector<HandOver> m_handOvers;
  std::size_t m_leg = 0;
  int m_iteration = 0; // computeControlLaw() calls of this run
  int m_blendStep = 0; // 0: no blend; i: the i-th blended twist was the last
  double m_weight = 0.0;
  bool m_near = false;        // the last twist said the current view is nearly reached
  int m_waited = 0;           // iterations nearly at an intermediate view without a hand-over
  bool m_nextMatched = false; // this iteration's image matched the next view well enough
  Correspondences m_next;     // ... its correspondences
  ObservationStats m_stats;
  ControllerTimings m_timings;
  vpColVector m_twist = vpColVector(6, 0.0);
  vpColVector m_zeroError = vpColVector(6, 0.0);
};


// the state, checked
RouteFollower::RouteFollower(ViewObserver &views, ControllerFactory factory, const RouteCost &cost,
                             const HandOverOptions &handOver)
  : m_impl(std::make_unique<Impl>(views, std::move(factory), cost, handOver))
{}

RouteFollower::~RouteFollower() = default;

// forgets the run
void RouteFollower::reset() { m_impl->reset(); }

// the adapters
Observer &RouteFollower::observer() { return m_impl->m_observer; }
TwistController &RouteFollower::controller() { return m_impl->m_controller; }

// what the run did so far
const std::vector<std::size_t> &RouteFollower::route() const { return m_impl->m_route; }
const std::vector<ViewCandidate> &RouteFollower::candidates() const { return m_impl->m_candidates; }
std::size_t RouteFollower::leg() const { return m_impl->m_leg; }
std::size_t RouteFollower::currentView() const
{
  return m_impl->m_route.empty() ? m_impl->m_views.goal() : m_impl->m_route[m_impl->m_leg];
}
const std::vector<HandOver> &RouteFollower::handOvers() const { return m_impl->m_handOvers; }
double RouteFollower::blendWeight() const { return m_impl->m_weight; }

} // namespace siftvs::control
