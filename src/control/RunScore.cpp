#include <siftvs/control/RunScore.h>

#include <algorithm>
#include <cmath>

#include "Numeric.h"

namespace siftvs::control
{
namespace
{

// Euclidean norm of a 3-vector
double norm(const std::array<double, 3> &v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }


// distance of p from the segment from s to the origin (the goal)
double distanceFromSegment(const std::array<double, 3> &p, const std::array<double, 3> &s)
{
  const double ss = s[0] * s[0] + s[1] * s[1] + s[2] * s[2];
  const double u = ss > 0.0 ? std::clamp((p[0] * s[0] + p[1] * s[1] + p[2] * s[2]) / ss, 0.0, 1.0) : 0.0;
  return std::hypot(p[0] - u * s[0], p[1] - u * s[1], p[2] - u * s[2]);
}

} // namespace


// relative to the start, or absolute near the goal
bool vitvsSuccess(double initialTranslation, double initialRotation, double finalTranslation, double finalRotation)
{
  constexpr double kRelative = 0.1;
  constexpr double kTranslation = 0.01;              // m
  constexpr double kRotation = detail::radians(1.0); // rad
  const bool relative =
      finalTranslation < kRelative * initialTranslation && finalRotation < kRelative * initialRotation;
  const bool absolute = finalTranslation < kTranslation && finalRotation < kRotation;
  return relative || absolute;
}


// median of the values (reordered), 0 for none
double medianOf(std::vector<double> &values)
{
  if (values.empty()) {
    return 0.0;
  }
  const std::size_t n = values.size();
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(n / 2), values.end());
  const double upper = values[n / 2];
  if (n % 2 == 1) {
    return upper;
  }
  const double lower = *std::max_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(n / 2));
  return 0.5 * (lower + upper);
}


// a scorer with its strict criterion
RunScorer::RunScorer(const ConvergenceCriterion &strict) : m_strict(strict) {}


// a fresh score; room for every iteration's times
void RunScorer::onStart(const LoopStart &start)
{
  m_score = RunScore{};
  m_started = false;
  m_stopped = false;
  m_lastOutside = -1;
  m_lastPoseIteration = -1;
  m_inlierSum = 0.0;
  m_observed = 0;
  m_times.clear();
  m_times.reserve(static_cast<std::size_t>(std::max(0, start.maxIterations)) + 1);
}


// path statistics of one ground-truth pose
void RunScorer::addPose(const IterationRecord &record)
{
  const std::array<double, 3> &t = record.translation;
  const double distance = norm(t);
  const double rotation = norm(record.thetaU);
  if (!m_started) {
    m_started = true;
    m_start = t;
    m_score.hasGroundTruth = true;
    m_score.initialTranslation = distance;
    m_score.initialRotation = rotation;
  }
  else {
    m_score.pathLength += std::hypot(t[0] - m_previous[0], t[1] - m_previous[1], t[2] - m_previous[2]);
  }
  m_previous = t;
  for (int i = 0; i < 3; ++i) {
    m_score.maxAbsT[i] = std::max(m_score.maxAbsT[i], std::abs(t[i]));
    m_score.maxAbsThetaU[i] = std::max(m_score.maxAbsThetaU[i], std::abs(record.thetaU[i]));
  }
  m_score.maxDistance = std::max(m_score.maxDistance, distance);
  m_score.maxDeviation = std::max(m_score.maxDeviation, distanceFromSegment(t, m_start));
  if (!m_strict.reached(distance, rotation)) {
    m_lastOutside = record.iteration;
  }
  m_score.finalT = t;
  m_score.finalThetaU = record.thetaU;
  m_score.finalTranslation = distance;
  m_score.finalRotation = rotation;
  m_lastPoseIteration = record.iteration;
}


// one iteration: its pose, matches and times
void RunScorer::onIteration(const IterationRecord &record)
{
  if (record.hasGroundTruth) {
    addPose(record);
  }
  if (record.observed) {
    m_inlierSum += static_cast<double>(record.observation.inliers);
    ++m_observed;
  }
  if (record.commanded) {
    m_times.push_back(record.times);
  }
}


// the final pose, then the verdicts and medians
void RunScorer::onStop(const LoopOutcome &outcome, const IterationRecord &finalState)
{
  if (finalState.hasGroundTruth && finalState.iteration > m_lastPoseIteration) { // a new pose: the robot moved
    addPose(finalState);
  }
  m_stopped = true;
  m_score.stopReason = outcome.reason;
  m_score.stopMessage = outcome.message;
  m_score.iterations = outcome.iterations;
  if (m_score.hasGroundTruth) {
    m_score.pathRatio = m_score.initialTranslation > 0.0 ? m_score.pathLength / m_score.initialTranslation : 0.0;
    m_score.strictSuccess = m_strict.reached(m_score.finalTranslation, m_score.finalRotation);
    m_score.cnsSuccess =
        ConvergenceCriterion::cns(m_score.initialTranslation).reached(m_score.finalTranslation, m_score.finalRotation);
    m_score.vitvsSuccess = vitvsSuccess(m_score.initialTranslation, m_score.initialRotation, m_score.finalTranslation,
                                        m_score.finalRotation);
    m_score.iterationsToConverge = m_score.strictSuccess ? m_lastOutside + 1 : -1;
  }
  m_score.meanInliers = m_observed > 0 ? m_inlierSum / m_observed : 0.0;
  std::vector<double> values;
  values.reserve(m_times.size());
  const auto median = [&](double StageTimes::*stage) {
    values.clear();
    for (const StageTimes &t : m_times) {
      values.push_back(t.*stage);
    }
    return medianOf(values);
  };
  m_score.medianTimes = {median(&StageTimes::render), median(&StageTimes::extract),  median(&StageTimes::match),
                         median(&StageTimes::verify), median(&StageTimes::features), median(&StageTimes::control)};
}

} // namespace siftvs::control
