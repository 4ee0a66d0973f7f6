// The programs' enum flags read the enums' name tables: each name a log writes (nameOf, as
// summary.json and protocol.json write it) is accepted back by its flag and sets that value; other
// spellings are refused.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <CLI/CLI.hpp>

#include <siftvs/EnumNames.h>

#include "CommandLine.h"

namespace siftvs::apps
{
namespace
{

// every option group of the programs on one App, into \p spec, \p controller and \p loop
struct Parsed
{
  experiments::SimulatedServoSpec spec;
  control::ControllerConfig controller;
  control::LoopOptions loop;
  DeferredOptions deferred;
  CLI::App app{"test"};

  Parsed()
  {
    addSceneOptions(app, spec, deferred);
    addControllerOptions(app, controller);
    addLoopOptions(app, loop, deferred);
    addPerceptionOptions(app, spec);
    addPerturbationOptions(app, spec.perturbations, deferred);
  }
  // parses the required options plus \p extra; throws CLI11's errors
  void parse(const std::vector<std::string> &extra)
  {
    std::vector<std::string> args = {"--scene", "free", "--dof", "6"};
    args.insert(args.end(), extra.begin(), extra.end());
    std::vector<const char *> argv = {"test"};
    for (const std::string &a : args) {
      argv.push_back(a.c_str());
    }
    app.parse(static_cast<int>(argv.size()), argv.data());
  }
};

// each name of Enum's table given to \p flag reaches the field \p read returns, and is the name logged back
template <typename Enum, typename Read>
void expectEveryNameAccepted(const std::string &flag, Read read)
{
  for (const std::string &name : namesOf<Enum>()) {
    Parsed p;
    ASSERT_NO_THROW(p.parse({flag, name})) << flag << " " << name;
    EXPECT_EQ(read(p), parseName<Enum>(name)) << flag << " " << name;
    EXPECT_EQ(nameOf(read(p)), name) << flag << ": the logged value is the one given";
  }
  Parsed p;
  EXPECT_THROW(p.parse({flag, "no-such-name"}), CLI::ValidationError) << flag;
}

TEST(CommandLine, DepthFlagsTakeTheLoggedNames)
{
  expectEveryNameAccepted<DepthMode>("--depth", [](const Parsed &p) { return p.controller.depth; });
  expectEveryNameAccepted<ScaleMode>("--depth-feature", [](const Parsed &p) { return p.controller.depthFeature; });
}

TEST(CommandLine, PerturbationFlagTakesTheLoggedNames)
{
  expectEveryNameAccepted<experiments::TexturePerturbation>(
      "--perturbation", [](const Parsed &p) { return p.spec.perturbations.texture; });
}

TEST(CommandLine, PerceptionFlagsTakeTheLoggedNames)
{
  expectEveryNameAccepted<perception::Geometry>("--geometry", [](const Parsed &p) { return p.spec.match.geometry; });
  expectEveryNameAccepted<perception::FullMatcher>("--full-matcher",
                                                   [](const Parsed &p) { return p.spec.match.fullMatcher; });
  expectEveryNameAccepted<perception::Estimator>("--estimator", [](const Parsed &p) { return p.spec.match.estimator; });
}

TEST(CommandLine, DefaultsAreTheLibrarysOwn)
{
  Parsed p;
  p.parse({});
  EXPECT_EQ(p.controller.depthFeature, control::ControllerConfig().depthFeature);
  EXPECT_EQ(p.controller.depth, control::ControllerConfig().depth);
  EXPECT_EQ(p.spec.perturbations.texture, experiments::Perturbations().texture);
  EXPECT_EQ(p.spec.match.fullMatcher, perception::MatchOptions().fullMatcher);
  EXPECT_EQ(p.spec.match.estimator, perception::MatchOptions().estimator);
}

} // namespace
} // namespace siftvs::apps
