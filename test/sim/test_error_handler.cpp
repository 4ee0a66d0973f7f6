// MuJoCo's default error handler is replaced: errors become siftvs::Exception with MuJoCo's
// message, warnings are counted, nothing blocks, exits or writes MUJOCO_LOG.TXT.
#include <siftvs/Exception.h>
#include <siftvs/sim/Model.h>

#include "ErrorHandler.h"
#include "ModelPaths.h"

#include <stdexcept>

#include <gtest/gtest.h>

#include "../common/TemporaryDirectory.h"
#include <mujoco/mujoco.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace
{

using siftvs::Exception;
namespace fs = std::filesystem;

// The unique directory this test binary writes its model files into.
const siftvs::test::TemporaryDirectory &filesDirectory()
{
  static const siftvs::test::TemporaryDirectory dir("sim_error");
  return dir;
}

// Writes text to a fresh file in this binary's temporary directory and returns its path.
fs::path writeFile(const std::string &name, const std::string &text)
{
  const fs::path path = filesDirectory() / name;
  std::ofstream(path) << text;
  return path;
}

// Runs f with the working directory set to the empty directory dir.
template <class F>
void inEmptyDirectory(const fs::path &dir, F &&f)
{
  const fs::path old = fs::current_path();
  fs::current_path(dir);
  try {
    f();
  }
  catch (...) {
    fs::current_path(old);
    throw;
  }
  fs::current_path(old);
}

// Expects code and a message containing every given fragment.
template <class F>
void expectError(F &&f, Exception::Code code, std::initializer_list<std::string> fragments)
{
  try {
    f();
    FAIL() << "no exception";
  }
  catch (const Exception &e) {
    EXPECT_EQ(e.code(), code) << e.what();
    for (const std::string &fragment : fragments) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << "'" << fragment << "' not in: " << e.what();
    }
  }
}

TEST(ErrorHandler, MissingModelFileIsIoErrorWithMujocosMessage)
{
  const siftvs::test::TemporaryDirectory dir("sim_cwd_missing");
  inEmptyDirectory(dir.path(), [] {
    expectError([] { siftvs::sim::Model model("does/not/exist.xml"); }, Exception::Code::IoError,
                {"does/not/exist.xml", "cannot load model"});
  });
  EXPECT_FALSE(fs::exists(dir / "MUJOCO_LOG.TXT"));
}

TEST(ErrorHandler, MalformedXmlIsModelError)
{
  const fs::path path = writeFile("malformed.xml", "<mujoco><worldbody><body></worldbody></mujoco>");
  expectError([&] { siftvs::sim::Model model(path.string()); }, Exception::Code::ModelError, {path.string(), "XML"});
}

TEST(ErrorHandler, InvalidSchemaIsModelError)
{
  const fs::path path = writeFile("schema.xml", "<mujoco><worldbody><geom type=\"box\" size=\"-1\"/>"
                                                "<nonsense/></worldbody></mujoco>");
  expectError([&] { siftvs::sim::Model model(path.string()); }, Exception::Code::ModelError, {"nonsense"});
}

TEST(ErrorHandler, MissingTextureIsModelErrorWithMujocosMessage)
{
  const fs::path path = writeFile("texture.xml", R"(<mujoco><asset>
      <texture name="t" type="2d" file="no_such_texture.png"/>
      <material name="m" texture="t"/></asset>
      <worldbody><geom type="plane" size="1 1 0.1" material="m"/></worldbody></mujoco>)");
  const siftvs::test::TemporaryDirectory dir("sim_cwd_texture");
  inEmptyDirectory(dir.path(), [&] {
    // MuJoCo 2.2.2 names the texture object, not the file.
    expectError([&] { siftvs::sim::Model model(path.string()); }, Exception::Code::ModelError,
                {path.string(), "PNG file load error", "Object name = t"});
  });
  EXPECT_FALSE(fs::exists(dir / "MUJOCO_LOG.TXT"));
}

TEST(ErrorHandler, MujocoErrorInsideGuardBecomesException)
{
  siftvs::sim::installErrorHandlers();
  const siftvs::test::TemporaryDirectory dir("sim_cwd_guard");
  inEmptyDirectory(dir.path(), [] {
    expectError(
        [] { siftvs::sim::guardMujoco(Exception::Code::RenderError, "test call", [] { mju_error_i("boom %d", 42); }); },
        Exception::Code::RenderError, {"test call", "boom 42"});
  });
  EXPECT_FALSE(fs::exists(dir / "MUJOCO_LOG.TXT"));
  // MuJoCo stays usable after the jump.
  siftvs::sim::Model model(siftvs::sim::scenePath(siftvs::sim::SceneKind::Katana));
  EXPECT_NO_THROW(model.step(10));
}

TEST(ErrorHandler, NestedGuardsReportToTheInnermost)
{
  bool innerCaught = false;
  siftvs::sim::guardMujoco(Exception::Code::ModelError, "outer", [&innerCaught] {
    try {
      siftvs::sim::guardMujoco(Exception::Code::RenderError, "inner", [] { mju_error("inner failure"); });
    }
    catch (const Exception &e) {
      innerCaught = e.code() == Exception::Code::RenderError;
    }
  });
  EXPECT_TRUE(innerCaught);
}

TEST(ErrorHandler, GuardIsReleasedWhenTheCallableThrows)
{
  // a C++ exception leaving the guarded callable must not leave the guard armed: a later error
  // outside any guard is then recorded (and returns) instead of jumping into a dead frame
  siftvs::sim::installErrorHandlers();
  EXPECT_THROW(siftvs::sim::guardMujoco(Exception::Code::RenderError, "throwing call",
                                        [] { throw std::runtime_error("not MuJoCo"); }),
               std::runtime_error);
  mju_error_s("after %s", "the throw");
  EXPECT_EQ(siftvs::sim::lastUnguardedError(), "after the throw");
}

TEST(ErrorHandler, UnguardedErrorIsRecordedAndReturns)
{
  siftvs::sim::installErrorHandlers();
  mju_error_s("unguarded %s", "call");
  EXPECT_EQ(siftvs::sim::lastUnguardedError(), "unguarded call");
}

TEST(ErrorHandler, SimulationWarningsAreDetectable)
{
  siftvs::sim::Model model(siftvs::sim::scenePath(siftvs::sim::SceneKind::Katana));
  siftvs::sim::setWarningEcho(false);
  siftvs::sim::clearWarnings();
  EXPECT_EQ(model.simulationWarnings(), 0);
  model.data()->qpos[1] = std::nan("");
  model.step(1); // MuJoCo warns about the bad qpos and resets the state
  siftvs::sim::setWarningEcho(true);
  EXPECT_GT(model.simulationWarnings(), 0);
  EXPECT_GE(siftvs::sim::warningCount(), 1u);
  ASSERT_FALSE(siftvs::sim::recentWarnings().empty());
  EXPECT_NE(siftvs::sim::recentWarnings().back().find("Nan"), std::string::npos)
      << siftvs::sim::recentWarnings().back();
  siftvs::sim::clearWarnings();
  EXPECT_EQ(siftvs::sim::warningCount(), 0u);
}

TEST(ErrorHandler, UnknownNamesAreInvalidArgument)
{
  siftvs::sim::Model model(siftvs::sim::scenePath(siftvs::sim::SceneKind::FreeCamera));
  expectError([&] { model.resetToKeyframe("nope"); }, Exception::Code::InvalidArgument, {"nope"});
  expectError([&] { model.id(mjOBJ_CAMERA, "nope"); }, Exception::Code::InvalidArgument, {"nope"});
  EXPECT_EQ(model.findId(mjOBJ_BODY, "nope"), -1);
}

} // namespace
