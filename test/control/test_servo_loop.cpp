// ServoLoop with scripted parts: it ends on what the observer, the controller and the robot do
// (settled, too few matches, controller error, a NaN twist, a robot limit, the iteration limit, an
// interrupt), always stops the robot, never sends a bad twist, gives a controller of images the image
// (and a clear stop when the observer has none), hands every iteration and the final
// state to its listeners in order, and never lets the ground truth decide anything.
#include <atomic>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <siftvs/Exception.h>
#include <siftvs/control/ServoLoop.h>

namespace siftvs::control
{
namespace
{

// gives three correspondences, or throws at a chosen iteration
class ScriptedObserver : public Observer
{
public:
  int calls = 0;
  int throwAt = -1;
  bool tooFew = true; // TooFewCorrespondences, else another siftvs::Exception (\p code)
  Exception::Code code = Exception::Code::InvalidArgument;

  void observe(Correspondences &out) override
  {
    m_stats = ObservationStats{};
    m_stats.inliers = 3;
    m_stats.times.render = 1.0;
    if (calls++ == throwAt) {
      m_stats.inliers = 1;
      throw Exception(tooFew ? Exception::Code::TooFewCorrespondences : code, tooFew ? "only 1 match" : "bad image");
    }
    out.assign(3, Correspondence{});
  }
  const ObservationStats &lastStats() const override { return m_stats; }

private:
  ObservationStats m_stats;
};


// twists halving every call along x, or a NaN / an exception at a chosen iteration
class ScriptedController : public TwistController
{
public:
  int calls = 0;
  int throwAt = -1;
  int nanAt = -1;
  bool tooFew = false; // throw TooFewCorrespondences, else DegeneratePointSet
  double first = 0.01; // m/s
  double ratio = 0.5;
  double wz = 0.0;    // rad/s, every call
  int settleFrom = 0; // maySettle() from this call on

  const vpColVector &computeControlLaw(const Correspondences &) override
  {
    const int k = calls++;
    if (k == throwAt) {
      throw Exception(tooFew ? Exception::Code::TooFewCorrespondences : Exception::Code::DegeneratePointSet,
                      tooFew ? "4 left after outlier rejection" : "degenerate");
    }
    m_twist = vpColVector(6, 0.0);
    m_twist[0] = k == nanAt ? std::nan("") : first * std::pow(ratio, k);
    m_twist[5] = wz;
    m_error = vpColVector(2, 0.5);
    return m_twist;
  }
  const vpColVector &error() const override { return m_error; }
  bool maySettle() const override { return calls > settleFrom; }
  std::vector<std::string> featureNames() const override { return {"a", "b"}; }
  ControllerTimings lastTimings() const override { return {0.25, 0.5}; }
  double gain() const override { return 1.0; }

private:
  vpColVector m_twist = vpColVector(6, 0.0);
  vpColVector m_error;
};


// integrates translations, records what it was sent, refuses at a chosen iteration
class RecordingRobot : public Robot
{
public:
  std::vector<vpColVector> applied;
  std::vector<double> periods;
  int stops = 0;
  int refuseAt = -1;
  std::optional<double> imposed;
  vpHomogeneousMatrix wMc;

  RobotStatus applyTwist(const vpColVector &v, double period) override
  {
    applied.push_back(v);
    periods.push_back(period);
    if (static_cast<int>(applied.size()) - 1 == refuseAt) {
      return {RobotStop::JointLimit, "J3 at its limit"};
    }
    wMc[0][3] += v[0] * period;
    return {};
  }
  vpHomogeneousMatrix pose() const override { return wMc; }
  RobotStatus moveTo(const vpHomogeneousMatrix &pose) override
  {
    wMc = pose;
    return {};
  }
  void stop() override { ++stops; }
  std::optional<double> imposedPeriod() const override { return imposed; }
};


// keeps what it is told
class Recorder : public LoopListener
{
public:
  std::vector<IterationRecord> records;
  std::vector<std::vector<double>> errors;
  int starts = 0;
  LoopStart start;
  LoopOutcome outcome;
  IterationRecord finalState;
  bool stopped = false;

  void onStart(const LoopStart &s) override
  {
    ++starts;
    start = s;
  }
  void onIteration(const IterationRecord &r) override
  {
    records.push_back(r);
    errors.emplace_back();
    if (r.error != nullptr) {
      for (unsigned int i = 0; i < r.error->size(); ++i) {
        errors.back().push_back((*r.error)[i]);
      }
    }
  }
  void onStop(const LoopOutcome &o, const IterationRecord &f) override
  {
    stopped = true;
    outcome = o;
    finalState = f;
  }
};

struct Parts
{
  ScriptedObserver observer;
  ScriptedController controller;
  RecordingRobot robot;
  Recorder recorder;
};

// runs a loop over the parts with options
LoopOutcome runLoop(Parts &p, const LoopOptions &options = {})
{
  ServoLoop loop(p.observer, p.controller, p.robot, options);
  loop.addListener(p.recorder);
  return loop.run();
}

TEST(ServoLoop, SettlesWhenTheCommandedMotionStaysSmall)
{
  Parts p;
  LoopOptions options;
  // 0.01 * 0.5^k: the mean over the window k-4..k is below 1e-4 from k = 10 (6.1e-5; 1.2e-4 at k = 9)
  options.settle.translation = 1e-4;
  const LoopOutcome o = runLoop(p, options);
  EXPECT_EQ(o.reason, StopReason::Settled) << o.message;
  EXPECT_EQ(o.iterations, 11);
  EXPECT_EQ(p.robot.applied.size(), 11u);
  EXPECT_EQ(p.robot.stops, 1);
  ASSERT_EQ(p.recorder.records.size(), 11u);
  EXPECT_TRUE(p.recorder.stopped);
  EXPECT_EQ(p.recorder.starts, 1);
  EXPECT_EQ(p.recorder.start.featureNames.size(), 2u);
  EXPECT_EQ(p.recorder.finalState.iteration, 11); // the pose after the last command
  for (std::size_t k = 0; k < p.recorder.records.size(); ++k) {
    const IterationRecord &r = p.recorder.records[k];
    EXPECT_EQ(r.iteration, static_cast<int>(k));
    EXPECT_DOUBLE_EQ(r.time, 0.04 * static_cast<double>(k));
    EXPECT_TRUE(r.observed && r.commanded);
    EXPECT_EQ(p.recorder.errors[k].size(), 2u);
    EXPECT_DOUBLE_EQ(r.times.render, 1.0);
    EXPECT_DOUBLE_EQ(r.times.features, 0.25);
    EXPECT_GE(r.times.control, 0.5);
    EXPECT_FALSE(r.hasGroundTruth);
  }
}

TEST(ServoLoop, AControllerWhoseGoalIsAheadDefersTheSettle)
{
  Parts p;
  p.controller.settleFrom = 20; // as a route still at an intermediate view until then
  LoopOptions options;
  options.settle.translation = 1e-4;
  const LoopOutcome o = runLoop(p, options); // would settle after 11 (above)
  EXPECT_EQ(o.reason, StopReason::Settled) << o.message;
  EXPECT_EQ(o.iterations, 21);
}

TEST(ServoLoop, JitterAboutZeroSettlesAndOscillationDoesNot)
{
  // +-0.4 mm/s of noise about zero (gain 1): each twist is 4 thresholds, the mean of five 0.8 of one
  Parts jitter;
  jitter.controller.first = 4e-4;
  jitter.controller.ratio = -1.0;
  LoopOptions options;
  options.maxIterations = 50;
  EXPECT_EQ(runLoop(jitter, options).reason, StopReason::Settled);
  // the same with 20 times the amplitude: each twist beyond the spread, however small the mean
  Parts oscillation;
  oscillation.controller.first = 1e-2;
  oscillation.controller.ratio = -1.0;
  EXPECT_EQ(runLoop(oscillation, options).reason, StopReason::IterationLimit);
}

TEST(ServoLoop, TooFewMatchesStopsTheRobotAndIsRecorded)
{
  Parts p;
  p.observer.throwAt = 2;
  const LoopOutcome o = runLoop(p);
  EXPECT_EQ(o.reason, StopReason::TooFewMatches);
  EXPECT_EQ(o.message, "only 1 match");
  EXPECT_EQ(o.iterations, 2);
  EXPECT_EQ(p.robot.applied.size(), 2u);
  EXPECT_EQ(p.robot.stops, 1);
  ASSERT_EQ(p.recorder.records.size(), 3u);
  EXPECT_FALSE(p.recorder.records[2].observed);
  EXPECT_EQ(p.recorder.records[2].observation.inliers, 1u); // the failed observation's counts
  EXPECT_EQ(p.recorder.records[2].error, nullptr);
  EXPECT_EQ(p.recorder.finalState.iteration, 2); // nothing moved in the failed iteration
}

TEST(ServoLoop, OtherPerceptionFailuresAreReportedAsSuch)
{
  Parts p;
  p.observer.throwAt = 0;
  p.observer.tooFew = false;
  EXPECT_EQ(runLoop(p).reason, StopReason::PerceptionError);
  EXPECT_TRUE(p.robot.applied.empty());
  EXPECT_EQ(p.robot.stops, 1);
}

TEST(ServoLoop, TheEndOfTheInputIsItsOwnStop)
{
  Parts p;
  p.observer.throwAt = 3;
  p.observer.tooFew = false;
  p.observer.code = Exception::Code::EndOfInput;
  const LoopOutcome o = runLoop(p);
  EXPECT_EQ(o.reason, StopReason::InputEnded);
  EXPECT_EQ(toString(o.reason), "input ended");
  EXPECT_EQ(o.iterations, 3);
  EXPECT_EQ(p.robot.stops, 1);
}

TEST(ServoLoop, ControllerFailureAndNonFiniteTwistsNeverReachTheRobot)
{
  Parts p;
  p.controller.throwAt = 1;
  LoopOutcome o = runLoop(p);
  EXPECT_EQ(o.reason, StopReason::ControllerError);
  EXPECT_EQ(o.message, "degenerate");
  EXPECT_EQ(p.robot.applied.size(), 1u);
  Parts q;
  q.controller.nanAt = 3;
  o = runLoop(q);
  EXPECT_EQ(o.reason, StopReason::ControllerError);
  ASSERT_EQ(q.robot.applied.size(), 3u);
  for (const vpColVector &v : q.robot.applied) {
    EXPECT_TRUE(std::isfinite(v[0]));
  }
  EXPECT_FALSE(q.recorder.records.back().commanded);
  EXPECT_EQ(q.robot.stops, 1);
}

TEST(ServoLoop, TooFewCorrespondencesInsideTheControllerIsTooFewMatches)
{
  Parts p;
  p.controller.throwAt = 2;
  p.controller.tooFew = true;
  const LoopOutcome o = runLoop(p);
  EXPECT_EQ(o.reason, StopReason::TooFewMatches);
  EXPECT_EQ(o.message, "4 left after outlier rejection");
  EXPECT_EQ(p.robot.applied.size(), 2u);
  EXPECT_EQ(p.robot.stops, 1);
}

TEST(ServoLoop, ATooFastTwistIsScaledDownWithItsDirectionKept)
{
  Parts p;
  p.controller.first = 3.0; // m/s, from a user's controller: 6x the default limit
  p.controller.wz = 1.0;    // rad/s
  LoopOptions options;
  options.maxIterations = 1;
  runLoop(p, options);
  ASSERT_EQ(p.robot.applied.size(), 1u);
  const vpColVector &v = p.robot.applied.front();
  EXPECT_NEAR(v[0], options.safetyMaxLinear, 1e-12);
  EXPECT_NEAR(v[5], options.safetyMaxLinear / 3.0, 1e-12);                          // the same factor on every axis
  EXPECT_NEAR(p.recorder.records.front().twist[0], options.safetyMaxLinear, 1e-12); // recorded as applied
  Parts q;                                                                          // within the limits: untouched
  runLoop(q, options);
  EXPECT_DOUBLE_EQ(q.robot.applied.front()[0], 0.01);
}

TEST(ServoLoop, RobotLimitEndsTheRun)
{
  Parts p;
  p.robot.refuseAt = 3;
  const LoopOutcome o = runLoop(p);
  EXPECT_EQ(o.reason, StopReason::RobotLimit);
  EXPECT_NE(o.message.find("joint limit"), std::string::npos) << o.message;
  EXPECT_NE(o.message.find("J3"), std::string::npos) << o.message;
  EXPECT_EQ(o.iterations, 4);
  EXPECT_EQ(o.robotStop, RobotStop::JointLimit);
  EXPECT_EQ(p.robot.stops, 1);
}

TEST(ServoLoop, ARobotsImposedPeriodReplacesTheOptions)
{
  Parts p;
  p.robot.imposed = 0.1;
  LoopOptions options;
  options.period = 0.04;
  options.maxIterations = 4;
  options.settle.iterations = 0; // never settles: four iterations
  const LoopOutcome o = runLoop(p, options);
  EXPECT_EQ(o.robotStop, RobotStop::None);
  EXPECT_EQ(p.recorder.start.period, 0.1);
  ASSERT_EQ(p.robot.periods.size(), 4u);
  for (const double period : p.robot.periods) {
    EXPECT_EQ(period, 0.1);
  }
  ASSERT_EQ(p.recorder.records.size(), 4u);
  EXPECT_DOUBLE_EQ(p.recorder.records[3].time, 0.3);
  EXPECT_DOUBLE_EQ(p.recorder.finalState.time, 0.4); // the pose after the fourth twist

  p.robot.imposed = 0.0; // a robot that imposes nonsense: refused before anything moves
  p.robot.applied.clear();
  ServoLoop loop(p.observer, p.controller, p.robot, options);
  try {
    loop.run();
    ADD_FAILURE() << "an imposed period of 0 s ran";
  }
  catch (const Exception &e) {
    EXPECT_EQ(e.code(), Exception::Code::InvalidArgument);
  }
  EXPECT_TRUE(p.robot.applied.empty());
}

TEST(ServoLoop, IterationLimitAndNoSettling)
{
  Parts p;
  p.controller.ratio = 1.0; // a constant twist: never settles
  LoopOptions options;
  options.maxIterations = 7;
  const LoopOutcome o = runLoop(p, options);
  EXPECT_EQ(o.reason, StopReason::IterationLimit);
  EXPECT_EQ(o.iterations, 7);
  EXPECT_EQ(p.recorder.finalState.iteration, 7);
  Parts q;
  options.maxIterations = 40;
  options.settle.iterations = 0; // never settles, however small the twist
  EXPECT_EQ(runLoop(q, options).reason, StopReason::IterationLimit);
}

TEST(ServoLoop, AnInterruptStopsBeforeTheNextIteration)
{
  Parts p;
  std::atomic<bool> interrupt{true};
  LoopOptions options;
  options.interrupt = &interrupt;
  const LoopOutcome o = runLoop(p, options);
  EXPECT_EQ(o.reason, StopReason::Interrupted);
  EXPECT_TRUE(p.robot.applied.empty());
  EXPECT_EQ(p.robot.stops, 1);
}

TEST(ServoLoop, GroundTruthIsRecordedButDecidesNothing)
{
  Parts with, without;
  ServoLoop loop(with.observer, with.controller, with.robot);
  loop.addListener(with.recorder);
  loop.setGroundTruth([] { return vpHomogeneousMatrix(); }); // "at the goal" from the start
  const LoopOutcome a = loop.run();
  const LoopOutcome b = runLoop(without);
  EXPECT_EQ(a.reason, b.reason);
  EXPECT_EQ(a.iterations, b.iterations);
  EXPECT_GT(a.iterations, 1);
  EXPECT_TRUE(with.recorder.records.front().hasGroundTruth);
  EXPECT_TRUE(with.recorder.finalState.hasGroundTruth);
}

TEST(ServoLoop, AThrowingListenerStillStopsTheRobot)
{
  struct Throwing : LoopListener
  {
    void onIteration(const IterationRecord &) override { throw std::runtime_error("disk full"); }
  } throwing;
  Parts p;
  ServoLoop loop(p.observer, p.controller, p.robot);
  loop.addListener(throwing);
  EXPECT_THROW(loop.run(), std::runtime_error);
  EXPECT_EQ(p.robot.stops, 1);
}

TEST(ServoLoop, RejectsBadOptions)
{
  Parts p;
  LoopOptions options;
  options.period = 0.0;
  EXPECT_THROW(ServoLoop(p.observer, p.controller, p.robot, options), Exception);
  options.period = 0.04;
  options.maxIterations = -1;
  EXPECT_THROW(ServoLoop(p.observer, p.controller, p.robot, options), Exception);
  options.maxIterations = 10;
  options.safetyMaxAngular = std::numeric_limits<double>::infinity();
  EXPECT_THROW(ServoLoop(p.observer, p.controller, p.robot, options), Exception);
  options.safetyMaxAngular = 1.0;
  options.safetyMaxLinear = 0.0;
  EXPECT_THROW(ServoLoop(p.observer, p.controller, p.robot, options), Exception);
}

// servoes on the image: the twist along x is the image's first pixel, in mm/s; counts startRun()
class ImageController : public ScriptedController
{
public:
  int runs = 0;
  int imageCalls = 0;

  bool servoesOnImage() const override { return true; }
  const vpColVector &computeImageControlLaw(const vpImage<unsigned char> &image) override
  {
    ++imageCalls;
    m_v = vpColVector(6, 0.0);
    m_v[0] = 1e-3 * image[0][0];
    return m_v;
  }
  void startRun() override { ++runs; }

private:
  vpColVector m_v;
};


// gives images of one grey level, falling by one per call, and counts the calls of each kind
class ImageObserver : public ScriptedObserver
{
public:
  int imageCalls = 0;
  unsigned char level = 5;

  void observeImage(vpImage<unsigned char> &out) override
  {
    ++imageCalls;
    if (out.getSize() == 0) {
      out.resize(4, 4);
    }
    out = level > 0 ? level-- : level;
  }
};

TEST(ServoLoop, AControllerOfImagesGetsTheImageAndNoCorrespondences)
{
  ImageObserver observer;
  ImageController controller;
  RecordingRobot robot;
  LoopOptions options;
  options.maxIterations = 3;
  options.settle.iterations = 0;
  ServoLoop loop(observer, controller, robot, options);
  EXPECT_EQ(loop.run().reason, StopReason::IterationLimit);
  EXPECT_EQ(observer.imageCalls, 3);
  EXPECT_EQ(observer.calls, 0) << "no correspondences asked for";
  EXPECT_EQ(controller.imageCalls, 3);
  EXPECT_EQ(controller.calls, 0);
  ASSERT_EQ(robot.applied.size(), 3u);
  EXPECT_DOUBLE_EQ(robot.applied[0][0], 5e-3); // the image of that iteration
  EXPECT_DOUBLE_EQ(robot.applied[2][0], 3e-3);
  EXPECT_EQ(controller.runs, 1);
  loop.run();
  EXPECT_EQ(controller.runs, 2) << "every run starts with startRun()";
}

TEST(ServoLoop, AControllerThrowingAtTheStartOfARunLeavesTheRobotStopped)
{
  struct Failing : ScriptedController
  {
    void startRun() override { throw Exception(Exception::Code::NotInitialized, "no reference yet"); }
  };
  ScriptedObserver observer;
  Failing controller;
  RecordingRobot robot;
  ServoLoop loop(observer, controller, robot);
  EXPECT_THROW(loop.run(), Exception);
  EXPECT_EQ(robot.stops, 1);
  EXPECT_TRUE(robot.applied.empty());
  EXPECT_EQ(observer.calls, 0);
}

TEST(ServoLoop, AnObserverWithoutImagesStopsAControllerOfImages)
{
  ScriptedObserver observer; // correspondences only: the interface's default observeImage() throws
  ImageController controller;
  RecordingRobot robot;
  ServoLoop loop(observer, controller, robot);
  const LoopOutcome outcome = loop.run();
  EXPECT_EQ(outcome.reason, StopReason::PerceptionError);
  EXPECT_NE(outcome.message.find("no image"), std::string::npos) << outcome.message;
  EXPECT_TRUE(robot.applied.empty());
  EXPECT_EQ(robot.stops, 1);
}

TEST(ServoLoop, RunsAgainFromScratch)
{
  Parts p;
  ServoLoop loop(p.observer, p.controller, p.robot);
  loop.addListener(p.recorder);
  loop.run();
  const std::size_t first = p.recorder.records.size();
  p.controller.calls = 0;
  const LoopOutcome o = loop.run();
  EXPECT_EQ(p.recorder.starts, 2);
  EXPECT_EQ(p.recorder.records.size(), 2 * first);
  EXPECT_EQ(o.reason, StopReason::Settled);
}

} // namespace
} // namespace siftvs::control
