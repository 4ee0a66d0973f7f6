// summary.json: a hand-made score comes out in the logs' units (mm, deg, ms) under the keys the
// plotting scripts read, with the settings and feature names beside it.
#include <fstream>

#include <gtest/gtest.h>

#include <siftvs/experiments/RunSummary.h>

#include "../common/TemporaryDirectory.h"

namespace siftvs::experiments
{
namespace
{

TEST(RunSummary, ScoreInTheUnitsOfTheLogs)
{
  control::RunScore s;
  s.stopReason = control::StopReason::Settled;
  s.stopMessage = "quiet";
  s.iterations = 21;
  s.iterationsToConverge = 17;
  s.hasGroundTruth = true;
  s.strictSuccess = true;
  s.cnsSuccess = true;
  s.initialTranslation = 0.05;
  s.initialRotation = M_PI / 18;
  s.finalT = {0.0001, -0.0002, 0.0};
  s.finalThetaU = {0.0, 0.0, M_PI / 1800};
  s.maxAbsT = {0.03, 0.001, 0.04};
  s.pathLength = 0.051;
  s.pathRatio = 1.02;
  s.maxDeviation = 0.002;
  s.meanInliers = 400.5;
  s.medianTimes.extract = 12.5;
  const test::TemporaryDirectory dir("run_summary");
  writeSummary(dir.string(), s, {"f_x", "f_y", "f_z", "f_gamma"}, nlohmann::json{{"dof", 4}});
  std::ifstream in((dir / "summary.json").string());
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_TRUE(j["converged"].get<bool>());
  EXPECT_EQ(j["stop_reason"].get<std::string>(), "settled");
  EXPECT_EQ(j["iterations"].get<int>(), 21);
  EXPECT_EQ(j["iterations_to_converge"].get<int>(), 17);
  EXPECT_DOUBLE_EQ(j["initial_task_error"]["t_mm"].get<double>(), 50.0);
  EXPECT_NEAR(j["initial_task_error"]["thetau_deg"].get<double>(), 10.0, 1e-12);
  EXPECT_DOUBLE_EQ(j["final_task_error"]["t_mm"][1].get<double>(), -0.2);
  EXPECT_NEAR(j["final_task_error"]["thetau_deg"][2].get<double>(), 0.1, 1e-12);
  EXPECT_DOUBLE_EQ(j["max_abs_task_error"]["t_mm"][2].get<double>(), 40.0);
  EXPECT_DOUBLE_EQ(j["path_length_ratio"].get<double>(), 1.02);
  EXPECT_DOUBLE_EQ(j["max_deviation_mm"].get<double>(), 2.0);
  EXPECT_DOUBLE_EQ(j["mean_matches"].get<double>(), 400.5);
  EXPECT_DOUBLE_EQ(j["median_times_ms"]["extract"].get<double>(), 12.5);
  EXPECT_EQ(j["config"]["dof"].get<int>(), 4);
  EXPECT_EQ(j["feature_names"].size(), 4u);
}

// the settings both programs log: non-default values come out in the logs' units, and every enum as the
// name its parser takes back
TEST(RunSummary, SettingsInOneLayoutThatParsesBack)
{
  SimulatedServoSpec servo;
  servo.scene.scene = "poster";
  servo.reference = {1.0, -2.0, 3.0, 4.0, -5.0, 6.0};
  servo.match.minMatches = 9;
  servo.match.fullMatcher = perception::FullMatcher::KdTree;
  servo.match.estimator = perception::Estimator::UsacDefault;
  control::ControllerConfig controller;
  controller.dof = 6;
  controller.depthFeature = ScaleMode::Mean;
  controller.depth = DepthMode::ScaleRatio;
  control::LoopOptions loop;
  loop.settle.rotation = M_PI / 1800;
  loop.safetyMaxLinear = 0.3;
  const nlohmann::json j = settingsJson(servo, controller, loop);
  EXPECT_EQ(j["scene"].get<std::string>(), "poster");
  ASSERT_EQ(j["reference"].size(), 6u);
  EXPECT_DOUBLE_EQ(j["reference"][1].get<double>(), -2.0);
  EXPECT_DOUBLE_EQ(j["reference"][4].get<double>(), -5.0);
  EXPECT_EQ(j["min_matches"].get<int>(), 9);
  EXPECT_EQ(j["dof"].get<int>(), 6);
  EXPECT_NEAR(j["settle_deg"].get<double>(), 0.1, 1e-12);
  EXPECT_DOUBLE_EQ(j["safety_max_linear_m_s"].get<double>(), 0.3);
  EXPECT_DOUBLE_EQ(j["max_linear_m_s"].get<double>(), controller.maxLinear);
  EXPECT_EQ(parseName<perception::FullMatcher>(j["full_matcher"].get<std::string>()), perception::FullMatcher::KdTree);
  EXPECT_EQ(parseName<perception::Estimator>(j["estimator"].get<std::string>()), perception::Estimator::UsacDefault);
  EXPECT_EQ(parseName<perception::Geometry>(j["geometry"].get<std::string>()), servo.match.geometry);
  EXPECT_EQ(parseName<ScaleMode>(j["depth_feature"].get<std::string>()), ScaleMode::Mean);
  EXPECT_EQ(parseName<DepthMode>(j["depth"].get<std::string>()), DepthMode::ScaleRatio);
  EXPECT_FALSE(j.contains("method")); // each program adds its own
}

} // namespace
} // namespace siftvs::experiments
