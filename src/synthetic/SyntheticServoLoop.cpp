#include <siftvs/synthetic/SyntheticServoLoop.h>

#include <memory>
#include <utility>

#include <siftvs/control/ControllerFactory.h>
#include <siftvs/control/SimulatorCameraRobot.h>
#include <siftvs/synthetic/SyntheticObserver.h>

#include "Numeric.h"

namespace siftvs::synthetic
{
namespace
{

// a 3-vector as a vpColVector
vpColVector toVector(const std::array<double, 3> &a)
{
  vpColVector v(3);
  for (unsigned int i = 0; i < 3; ++i) {
    v[i] = a[i];
  }
  return v;
}


// keeps every iteration as a SyntheticLoopSample (a test bench: allocation per sample is fine here)
class HistoryRecorder : public control::LoopListener
{
public:
  explicit HistoryRecorder(std::vector<SyntheticLoopSample> &history) : m_history(history) {}

  // one sample per iteration
  void onIteration(const control::IterationRecord &r) override
  {
    SyntheticLoopSample sample = poseSample(r);
    sample.matches = r.observation.inliers;
    if (r.commanded) {
      sample.error = *r.error;
      sample.velocity = vpColVector(6);
      detail::copyComponents(sample.velocity, r.twist);
    }
    m_history.push_back(std::move(sample));
  }

  // the final state, unless it is the last sample's pose
  void onStop(const control::LoopOutcome &, const control::IterationRecord &finalState) override
  {
    if (m_history.empty() || finalState.iteration > m_history.back().iteration) {
      m_history.push_back(poseSample(finalState));
    }
  }

private:
  // iteration and ground-truth pose of a record
  static SyntheticLoopSample poseSample(const control::IterationRecord &r)
  {
    SyntheticLoopSample sample;
    sample.iteration = r.iteration;
    sample.translation = toVector(r.translation);
    sample.thetaU = toVector(r.thetaU);
    return sample;
  }

  std::vector<SyntheticLoopSample> &m_history;
};

} // namespace


// observer, robot and loop around the controller
SyntheticLoopResult runSyntheticServo(const SyntheticScene &scene, control::TwistController &controller,
                                      const vpHomogeneousMatrix &cdMo, const vpHomogeneousMatrix &cMoStart,
                                      const SyntheticLoopOptions &options)
{
  // world = object frame: wMc = cMo^-1
  control::SimulatorCameraRobot robot(cMoStart.inverse());
  SyntheticObserver observer(
      scene, cdMo, [&robot] { return robot.pose().inverse(); }, options.noise, options.seed, options.minMatches);
  observer.scene().setFieldOfView(options.fieldOfViewHalfX, options.fieldOfViewHalfY);

  control::LoopOptions loopOptions;
  loopOptions.maxIterations = options.maxIterations;
  loopOptions.period = options.samplingTime;
  loopOptions.settle = options.settle;
  control::ServoLoop loop(observer, controller, robot, loopOptions);
  loop.setGroundTruth([&robot, cdMo] { return cdMo * robot.pose(); }); // cdMc = cdMo oMw wMc, w = o

  SyntheticLoopResult result;
  control::RunScorer scorer(control::ConvergenceCriterion{options.convergedTranslation, options.convergedRotation});
  HistoryRecorder history(result.history);
  loop.addListener(scorer);
  loop.addListener(history);
  const control::LoopOutcome outcome = loop.run();

  const control::RunScore &score = scorer.score();
  result.score = score;
  result.converged = score.strictSuccess;
  result.reason = outcome.reason;
  result.stopReason = std::string(control::toString(outcome.reason)) + ": " + outcome.message;
  result.iterations = outcome.iterations;
  result.iterationsToConverge = score.iterationsToConverge;
  result.pathLength = score.pathLength;
  result.straightDistance = score.initialTranslation;
  return result;
}


// a MomentServo through its TwistController adapter
SyntheticLoopResult runSyntheticServo(const SyntheticScene &scene, MomentServo &servo, const vpHomogeneousMatrix &cdMo,
                                      const vpHomogeneousMatrix &cMoStart, const SyntheticLoopOptions &options)
{
  const std::unique_ptr<control::TwistController> controller = control::makeController(servo);
  return runSyntheticServo(scene, *controller, cdMo, cMoStart, options);
}

} // namespace siftvs::synthetic
