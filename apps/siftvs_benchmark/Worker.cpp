#include "Worker.h"

#include <filesystem>

#include <siftvs/control/RunScore.h>
#include <siftvs/experiments/CsvLog.h>

namespace siftvs::benchmark
{
namespace
{

// a per-start seed for RANSAC, the same whichever worker runs the start
unsigned int runSeed(std::uint64_t seed, std::size_t index)
{
  return static_cast<unsigned int>((seed * 0x9e3779b97f4a7c15ULL) ^ (index * 0xbf58476d1ce4e5b9ULL));
}

} // namespace


// one attempt of a start
std::optional<sim::Displacement> StartSource::draw(std::size_t index, unsigned int attempt,
                                                   const vpHomogeneousMatrix &cdMo) const
{
  if (m_generator) {
    return m_generator->draw(index, attempt);
  }
  if (m_lookAt) {
    return m_lookAt->draw(index, attempt, cdMo);
  }
  if (m_hemisphere) {
    return m_hemisphere->draw(index, attempt, cdMo);
  }
  if (attempt > 0 || index >= m_starts.size()) {
    return std::nullopt;
  }
  return m_starts[index];
}


// the servo and a controller per method, with this scene's Z*; the memory and a route per method
Worker::Worker(const BenchmarkConfig &config, std::shared_ptr<const perception::VisualMemory> memory)
  : m_config(config), m_servo(config.servo)
{
  for (const control::Method &method : config.methods) {
    // one set of settings for every method: each baseline takes what configFor() leaves it
    m_controllers.push_back(m_servo.makeController(control::configFor(method, config.controller)));
  }
  if (config.keyViews.empty()) {
    return;
  }
  m_memory = memory ? std::move(memory)
             : config.keyViews.rfind("rings:", 0) == 0
                 ? experiments::teachRingViews(m_servo, config.servo, experiments::parseRingViews(config.keyViews),
                                               config.keyViewDepth)
                 : perception::VisualMemory::load(config.keyViews, config.servo.sift);
  m_views = experiments::renderedMemoryObserver(m_servo, m_memory, config.servo.match);
  for (const control::Method &method : config.methods) {
    m_routes.push_back(std::make_unique<control::RouteFollower>(
        *m_views,
        perception::routeControllers(m_memory, control::configFor(method, config.controller),
                                     config.servo.match.geometry), // a scene with relief: its legs on E
        control::RouteCost(), config.handOver));
  }
}

Worker::~Worker() = default;


namespace
{

// "12>4>0"
std::string routeText(const std::vector<std::size_t> &route)
{
  std::string text;
  for (const std::size_t view : route) {
    text += (text.empty() ? "" : ">") + std::to_string(view);
  }
  return text;
}


// "14-18;30-34"
std::string handOverText(const std::vector<control::HandOver> &handOvers)
{
  std::string text;
  for (const control::HandOver &h : handOvers) {
    text += (text.empty() ? "" : ";") + std::to_string(h.start) + "-" + std::to_string(h.end < 0 ? h.start : h.end);
  }
  return text;
}

} // namespace


// redraw until the robot reaches it
PreparedStart Worker::prepare(const StartSource &source, std::size_t index)
{
  PreparedStart p;
  p.index = index;
  const vpHomogeneousMatrix cdMo = m_servo.referencePose().inverse() * m_servo.scene().target().wMo;
  for (unsigned int attempt = 0; attempt <= m_config.maxRedraws; ++attempt) {
    const std::optional<sim::Displacement> d = source.draw(index, attempt, cdMo);
    if (!d) {
      break;
    }
    p.start = *d;
    p.redraws = attempt;
    if (m_servo.moveToStart(*d, &p.why)) {
      p.reachable = true;
      return p;
    }
  }
  p.reachable = false;
  return p;
}


// one method from one start
std::optional<RunRow> Worker::run(const PreparedStart &start, std::size_t method, const std::atomic<bool> &interrupt,
                                  const std::string &logDirectory)
{
  const std::string name = m_config.methods[method].name();
  const auto unscored = [&](const std::string &why) { // no loop ran: the robot could not get there
    control::RunScore score;
    score.stopReason = control::StopReason::RobotLimit;
    score.stopMessage = why;
    return RunRow::fromScore(start.index, name, start.start, start.redraws, score);
  };
  if (!start.reachable) {
    return unscored(start.why);
  }
  control::LoopOptions options = m_config.loop;
  options.interrupt = &interrupt;
  control::RunScorer scorer;
  std::vector<control::LoopListener *> listeners = {&scorer};
  std::unique_ptr<experiments::CsvLog> log;
  if (!logDirectory.empty()) {
    std::filesystem::create_directories(logDirectory);
    log = std::make_unique<experiments::CsvLog>(logDirectory);
    listeners.push_back(log.get());
  }
  const unsigned int seed = runSeed(m_config.seed, start.index); // the same for every method on this start
  control::Observer *observer = nullptr;
  if (m_config.observer == ObserverKind::Ideal) {
    if (!m_ideal) {
      m_ideal = std::make_unique<experiments::IdealObserver>(m_servo, m_config.idealKeypoints,
                                                             static_cast<unsigned int>(m_config.seed));
    }
    m_ideal->reseed(seed);
    observer = m_ideal.get();
  }
  control::TwistController *controller = m_controllers[method].get();
  control::RouteFollower *route = m_routes.empty() ? nullptr : m_routes[method].get();
  if (route != nullptr) { // the loop's run starts it anew (TwistController::startRun resets the follower)
    observer = &route->observer();
    controller = &route->controller();
  }
  const control::LoopOutcome outcome = m_servo.run(start.start, *controller, options, listeners, seed, observer);
  if (outcome.reason == control::StopReason::Interrupted) {
    return std::nullopt;
  }
  if (!scorer.scored()) { // the start pose was refused inside run()
    return unscored(outcome.message);
  }
  RunRow row = RunRow::fromScore(start.index, name, start.start, start.redraws, scorer.score());
  if (route != nullptr) {
    row.route = routeText(route->route());
    row.handOvers = handOverText(route->handOvers());
  }
  return row;
}

} // namespace siftvs::benchmark
