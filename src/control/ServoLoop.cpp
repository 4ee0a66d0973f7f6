#include <siftvs/control/ServoLoop.h>

#include <chrono>
#include <cmath>
#include <exception>
#include <iomanip>
#include <sstream>
#include <string>

#include <visp3/core/vpThetaUVector.h>

#include <siftvs/Exception.h>
#include <siftvs/TwistLimits.h>

#include "Numeric.h"

namespace siftvs::control
{
namespace
{

using Clock = std::chrono::steady_clock;

// ms since a time point
double msSince(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }


// iterate()'s observe step, apart so its two failure reasons read in one place: false with outcome filled on a throw;
// the image instead of correspondences for a controller that servoes on it
bool observeInto(Observer &observer, bool image, Correspondences &correspondences, vpImage<unsigned char> &current,
                 IterationRecord &record, LoopOutcome &outcome)
{
  try {
    if (image) {
      observer.observeImage(current);
    }
    else {
      observer.observe(correspondences);
    }
    record.observation = observer.lastStats();
  }
  catch (const Exception &e) {
    record.observation = observer.lastStats();
    outcome.reason = e.code() == Exception::Code::TooFewCorrespondences ? StopReason::TooFewMatches
                     : e.code() == Exception::Code::EndOfInput          ? StopReason::InputEnded
                                                                        : StopReason::PerceptionError;
    outcome.message = e.what();
    return false;
  }
  catch (const std::exception &e) { // e.g. an OpenCV or ViSP error inside a user's observer
    record.observation = observer.lastStats();
    outcome.reason = StopReason::PerceptionError;
    outcome.message = e.what();
    return false;
  }
  record.observed = true;
  record.times = record.observation.times;
  return true;
}


// iterate()'s control step, apart so all the controller's failures read in one place: nullptr with outcome filled
const vpColVector *controlledTwist(TwistController &controller, bool image, const Correspondences &correspondences,
                                   const vpImage<unsigned char> &current, LoopOutcome &outcome)
{
  const vpColVector *twist = nullptr;
  try {
    twist = image ? &controller.computeImageControlLaw(current) : &controller.computeControlLaw(correspondences);
  }
  catch (const Exception &e) { // too few left after the controller's own checks: the view is lost
    outcome.reason =
        e.code() == Exception::Code::TooFewCorrespondences ? StopReason::TooFewMatches : StopReason::ControllerError;
    outcome.message = e.what();
    return nullptr;
  }
  catch (const std::exception &e) { // ViSP inside a baseline, or a user's controller
    outcome.reason = StopReason::ControllerError;
    outcome.message = e.what();
    return nullptr;
  }
  bool finite = twist->size() == 6;
  for (unsigned int i = 0; finite && i < 6; ++i) {
    finite = std::isfinite((*twist)[i]);
  }
  if (!finite) { // the controllers guarantee it; the loop does not trust a user's controller
    outcome.reason = StopReason::ControllerError;
    outcome.message = "the controller returned a twist that is not six finite numbers";
    return nullptr;
  }
  return twist;
}


// iterate()'s move step, apart so a throwing robot reads as a refusing one: the status of v held for one period
RobotStatus applyForOnePeriod(Robot &robot, const vpColVector &v, double period)
{
  try {
    return robot.applyTwist(v, period);
  }
  catch (const std::exception &e) {
    return {RobotStop::Fault, e.what()};
  }
}


// the Settled message, apart because iterate() builds it only once, when the run ends: thresholds in mm and deg
std::string settledMessage(const SettleCriterion &settle)
{
  std::ostringstream message;
  message << std::setprecision(3) << "the commanded motion averaged below " << 1e3 * settle.translation << " mm and "
          << detail::degrees(settle.rotation) << " deg over " << settle.iterations << " iterations";
  return message.str();
}

} // namespace


// checks the options
ServoLoop::ServoLoop(Observer &observer, TwistController &controller, Robot &robot, const LoopOptions &options)
  : m_observer(observer), m_controller(controller), m_robot(robot), m_options(options)
{
  if (options.maxIterations < 0 || !detail::isPositiveFinite(options.period)) {
    throw Exception(Exception::Code::InvalidArgument, "ServoLoop: maxIterations must be >= 0 and the period > 0 s");
  }
  if (!(options.safetyMaxLinear > 0.0) || !std::isfinite(options.safetyMaxLinear) ||
      !(options.safetyMaxAngular > 0.0) || !std::isfinite(options.safetyMaxAngular)) {
    throw Exception(Exception::Code::InvalidArgument, "ServoLoop: the safety twist limits must be finite and > 0");
  }
  const SettleCriterion &s = options.settle;
  if (s.iterations < 0 || s.iterations > SettleCriterion::kMaxWindow || !(s.translation >= 0.0) ||
      !(s.rotation >= 0.0) || !(s.spread >= 1.0)) {
    throw Exception(Exception::Code::InvalidArgument, "ServoLoop: settle thresholds must be >= 0, the window 0.." +
                                                          std::to_string(SettleCriterion::kMaxWindow) +
                                                          " and the spread >= 1");
  }
}


// listeners are called in the order added
void ServoLoop::addListener(LoopListener &listener) { m_listeners.push_back(&listener); }


// the camera in the desired camera frame, from the ground truth if any
void ServoLoop::recordGroundTruth(IterationRecord &record) const
{
  record.hasGroundTruth = static_cast<bool>(m_groundTruth);
  if (!record.hasGroundTruth) {
    return;
  }
  const vpHomogeneousMatrix cdMc = m_groundTruth();
  const vpThetaUVector tu(cdMc.getRotationMatrix());
  for (unsigned int i = 0; i < 3; ++i) {
    record.translation[i] = cdMc[i][3];
    record.thetaU[i] = tu[i];
  }
}


// a small mean twist (relative to the gain) over the window, and no large one in it
bool ServoLoop::settled(const vpColVector &v)
{
  const SettleCriterion &c = m_options.settle;
  if (c.iterations == 0) {
    return false;
  }
  const double lambda = m_controller.gain();
  Twist &slot = m_window[static_cast<std::size_t>(m_windowCount % c.iterations)];
  for (unsigned int i = 0; i < 6; ++i) {
    slot[i] = v[i] / lambda;
  }
  ++m_windowCount;
  if (m_windowCount < c.iterations) {
    return false;
  }
  Twist mean = Twist::Zero();
  for (int k = 0; k < c.iterations; ++k) {
    const Twist &t = m_window[static_cast<std::size_t>(k)];
    if (t.head<3>().norm() >= c.spread * c.translation || t.tail<3>().norm() >= c.spread * c.rotation) {
      return false;
    }
    mean += t;
  }
  mean /= static_cast<double>(c.iterations);
  return mean.head<3>().norm() < c.translation && mean.tail<3>().norm() < c.rotation;
}


// observe, control, move: fills record and, when the run ends, outcome
bool ServoLoop::iterate(IterationRecord &record, LoopOutcome &outcome)
{
  const bool image = m_controller.servoesOnImage();
  if (!observeInto(m_observer, image, m_correspondences, m_image, record, outcome)) {
    return true;
  }
  const vpColVector *twist = controlledTwist(m_controller, image, m_correspondences, m_image, outcome);
  if (twist == nullptr) {
    return true;
  }
  detail::copyComponents(m_twist, *twist);
  saturateTwist(m_twist, m_options.safetyMaxLinear, m_options.safetyMaxAngular); // a no-op within the limits
  const vpColVector &v = m_twist;
  const ControllerTimings timings = m_controller.lastTimings();
  record.times.features = timings.features;
  record.error = &m_controller.error();
  detail::copyComponents(record.twist, v);

  const auto t0 = Clock::now();
  const RobotStatus status = applyForOnePeriod(m_robot, v, m_period);
  record.times.control = timings.control + msSince(t0);
  record.commanded = true;
  ++outcome.iterations;
  if (!status.ok()) {
    outcome.reason = StopReason::RobotLimit;
    outcome.robotStop = status.stop;
    outcome.message = std::string(toString(status.stop)) + ": " + status.message;
    return true;
  }
  if (settled(v) && m_controller.maySettle()) {
    outcome.reason = StopReason::Settled;
    outcome.message = settledMessage(m_options.settle);
    return true;
  }
  return false;
}


// the loop; the robot is stopped whatever ends it
LoopOutcome ServoLoop::run()
{
  m_windowCount = 0;
  m_period = m_robot.imposedPeriod().value_or(m_options.period);
  if (!detail::isPositiveFinite(m_period)) {
    throw Exception(Exception::Code::InvalidArgument, "ServoLoop: the robot imposes a period that is not > 0 s");
  }
  LoopOutcome outcome;
  IterationRecord record;
  try {
    m_controller.startRun(); // inside: a controller that throws here still leaves the robot stopped
    const LoopStart start{m_options.maxIterations, m_period, m_controller.featureNames()};
    for (LoopListener *listener : m_listeners) {
      listener->onStart(start);
    }
    int k = 0;
    bool moved = false; // a twist was applied in the last recorded iteration
    for (;; ++k) {
      record = IterationRecord{};
      record.iteration = k;
      record.time = k * m_period;
      recordGroundTruth(record);
      if (m_options.interrupt != nullptr && m_options.interrupt->load()) {
        outcome.reason = StopReason::Interrupted;
        outcome.message = "interrupted after " + std::to_string(k) + " iterations";
        break;
      }
      if (k >= m_options.maxIterations) {
        outcome.reason = StopReason::IterationLimit;
        outcome.message = "iteration limit (" + std::to_string(m_options.maxIterations) + ")";
        break;
      }
      const bool ends = iterate(record, outcome);
      moved = record.commanded;
      for (LoopListener *listener : m_listeners) {
        listener->onIteration(record);
      }
      if (ends) {
        ++k;
        break;
      }
    }
    m_robot.stop();
    // the final state: the pose after the last command (the same as the last record's when none moved it)
    IterationRecord finalState;
    finalState.iteration = moved || k == 0 ? k : k - 1;
    finalState.time = finalState.iteration * m_period;
    recordGroundTruth(finalState);
    for (LoopListener *listener : m_listeners) {
      listener->onStop(outcome, finalState);
    }
  }
  catch (...) { // a listener, the ground truth or startRun() threw: stop the robot, then let the caller know
    m_robot.stop();
    throw;
  }
  return outcome;
}

} // namespace siftvs::control
