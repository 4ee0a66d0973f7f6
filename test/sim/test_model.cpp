// Every shipped model loads without warnings and stays stable under random controls; the models
// directory is found and can be overridden.
#include <siftvs/sim/Model.h>

#include "ErrorHandler.h"
#include "ModelPaths.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>

namespace
{

constexpr double kStableSeconds = 5.0;    // simulated time under random controls
constexpr double kControlHold = 0.05;     // s between random control changes
constexpr double kJointRangeSlack = 0.05; // rad a soft joint limit may be pushed past by a jump
constexpr double kMaxJointSpeed = 50.0;   // rad/s; anything faster means an unstable simulation
constexpr unsigned kSeed = 12345;

namespace fs = std::filesystem;
using siftvs::sim::Model;

// Paths of every XML in models/.
std::vector<std::string> allModels()
{
  std::vector<std::string> paths;
  for (const char *file :
       {"katana_6m180.xml", "environment.xml", "scene_katana.xml", "scene_free_camera.xml", "scene_poster.xml"}) {
    paths.push_back((fs::path(siftvs::sim::defaultModelsDir()) / file).string());
  }
  return paths;
}

TEST(ModelPaths, DefaultDirectoryHoldsTheScenes)
{
  EXPECT_TRUE(fs::exists(siftvs::sim::scenePath(siftvs::sim::SceneKind::Katana)));
  EXPECT_TRUE(fs::exists(siftvs::sim::scenePath(siftvs::sim::SceneKind::FreeCamera)));
  EXPECT_TRUE(fs::exists(siftvs::sim::scenePath(siftvs::sim::SceneKind::Poster)));
  EXPECT_TRUE(fs::exists(siftvs::sim::defaultTexturePath()));
}

TEST(ModelPaths, EnvironmentVariableOverrides)
{
  ::setenv("SIFTVS_MODELS_DIR", "/some/where", 1);
  EXPECT_EQ(siftvs::sim::defaultModelsDir(), "/some/where");
  EXPECT_EQ(siftvs::sim::scenePath(siftvs::sim::SceneKind::Katana), "/some/where/scene_katana.xml");
  ::setenv("SIFTVS_MODELS_DIR", "", 1);
  EXPECT_NE(siftvs::sim::defaultModelsDir(), "");
  ::unsetenv("SIFTVS_MODELS_DIR");
}

TEST(Models, EveryModelLoadsWithoutWarnings)
{
  for (const std::string &path : allModels()) {
    siftvs::sim::clearWarnings();
    Model model(path);
    EXPECT_EQ(model.loadWarning(), "") << path;
    EXPECT_EQ(siftvs::sim::warningCount(), 0u) << path;
    EXPECT_EQ(model.simulationWarnings(), 0) << path;
  }
}

TEST(Models, KatanaHasTheDocumentedStructure)
{
  Model model(siftvs::sim::scenePath(siftvs::sim::SceneKind::Katana));
  const mjModel *m = model.model();
  EXPECT_EQ(m->nq, 7);  // 5 arm joints + 2 fingers
  EXPECT_EQ(m->nu, 11); // 6 position + 5 velocity servos
  EXPECT_GE(model.findId(mjOBJ_KEY, "home"), 0);
  EXPECT_GE(model.findId(mjOBJ_KEY, "reference"), 0);
  EXPECT_GE(model.findId(mjOBJ_CAMERA, "eye_in_hand"), 0);
  // Total arm mass of the reference (section 5): 4.800 kg.
  double armMass = 0.0;
  for (int b = 0; b < m->nbody; ++b) {
    const std::string name = mj_id2name(m, mjOBJ_BODY, b) ? mj_id2name(m, mjOBJ_BODY, b) : "";
    if (name.rfind("katana/", 0) == 0) {
      armMass += m->body_mass[b];
    }
  }
  EXPECT_NEAR(armMass, 4.8002, 1e-3);
  // A default class holds one actuator: each servo must have its own kind of gain and bias.
  for (int a = 0; a < m->nu; ++a) {
    const std::string name = mj_id2name(m, mjOBJ_ACTUATOR, a);
    const mjtNum *gain = m->actuator_gainprm + mjNGAIN * a;
    const mjtNum *bias = m->actuator_biasprm + mjNBIAS * a;
    const int joint = m->actuator_trnid[2 * a];
    if (name.size() > 9 && name.compare(name.size() - 9, 9, "_velocity") == 0) {
      EXPECT_EQ(bias[1], 0.0) << name;
      EXPECT_EQ(bias[2], -gain[0]) << name;
    }
    else {
      EXPECT_EQ(bias[1], -gain[0]) << name;
      EXPECT_EQ(bias[2], 0.0) << name;
      EXPECT_EQ(m->actuator_ctrlrange[2 * a], m->jnt_range[2 * joint]) << name;
      EXPECT_EQ(m->actuator_ctrlrange[2 * a + 1], m->jnt_range[2 * joint + 1]) << name;
    }
  }
}

TEST(Models, GravityTorquesMatchTheReference)
{
  // Reference section 9: arm horizontal (q = 0), no payload: J2 7.02, J3 2.85, J4 0.96 N m.
  Model model((fs::path(siftvs::sim::defaultModelsDir()) / "katana_6m180.xml").string());
  EXPECT_NEAR(std::fabs(model.data()->qfrc_bias[1]), 7.02, 0.02);
  EXPECT_NEAR(std::fabs(model.data()->qfrc_bias[2]), 2.85, 0.02);
  EXPECT_NEAR(std::fabs(model.data()->qfrc_bias[3]), 0.96, 0.02);
}

// Menagerie's model test, for 5 s: random controls within ctrlrange, no warning, finite state.
TEST(Models, EverySceneIsStableUnderRandomControls)
{
  std::mt19937 rng(kSeed);
  for (const std::string &path : allModels()) {
    siftvs::sim::clearWarnings();
    Model model(path);
    const mjModel *m = model.model();
    mjData *d = model.data();
    if (model.findId(mjOBJ_KEY, "reference") >= 0) {
      model.resetToKeyframe("reference");
    }
    const int stepsPerHold = static_cast<int>(std::lround(kControlHold / model.timestep()));
    const int holds = static_cast<int>(std::lround(kStableSeconds / kControlHold));
    for (int h = 0; h < holds; ++h) {
      for (int i = 0; i < m->nu; ++i) {
        std::uniform_real_distribution<double> u(m->actuator_ctrlrange[2 * i], m->actuator_ctrlrange[2 * i + 1]);
        d->ctrl[i] = u(rng);
      }
      model.step(stepsPerHold);
    }
    EXPECT_EQ(model.simulationWarnings(), 0) << path;
    EXPECT_EQ(siftvs::sim::warningCount(), 0u) << path;
    EXPECT_NEAR(d->time, kStableSeconds, 1e-6) << path;
    for (int j = 0; j < m->njnt; ++j) {
      const double q = d->qpos[m->jnt_qposadr[j]];
      ASSERT_TRUE(std::isfinite(q)) << path;
      if (m->jnt_limited[j]) {
        EXPECT_GE(q, m->jnt_range[2 * j] - kJointRangeSlack) << path << " joint " << j;
        EXPECT_LE(q, m->jnt_range[2 * j + 1] + kJointRangeSlack) << path << " joint " << j;
      }
    }
    for (int i = 0; i < m->nv; ++i) {
      EXPECT_LT(std::fabs(d->qvel[i]), kMaxJointSpeed) << path;
    }
  }
}

TEST(Models, ResetToKeyframeRestoresItsQpos)
{
  Model model(siftvs::sim::scenePath(siftvs::sim::SceneKind::Katana));
  model.step(100);
  model.resetToKeyframe("home");
  const mjModel *m = model.model();
  const int key = model.id(mjOBJ_KEY, "home");
  for (int i = 0; i < m->nq; ++i) {
    EXPECT_DOUBLE_EQ(model.data()->qpos[i], m->key_qpos[key * m->nq + i]);
  }
  EXPECT_DOUBLE_EQ(model.data()->time, 0.0);
}

} // namespace
