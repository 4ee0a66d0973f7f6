// Pick then place: two goals taught in one visual memory, servoed to one after the other without a new teach.
//
// The tabletop scene (siftvs' MuJoCo simulator, models/scene_tabletop.xml): ten distinct objects with relief on a
// plain table and a free-flying 640x480 camera.
//  1. The teach: key views on two rings 25 and 45 deg about the package at the table's centre, and two goal
//     views with labels: "package" (the reference view, 0.50 m above the package) and "book" (0.35 m above
//     the book beside it). One memory holds them all: their SIFT references and the graph of which views match.
//  2. Each start: the camera somewhere in a 0.5 x 0.5 x 0.2 m box about the reference view, looking at the
//     package, rolled up to 60 deg. The servo localizes the first image among all key views, plans a route to
//     the first goal (--first, a label) and follows it; then, from where it stopped, a route to the second goal
//     (--then) through the same memory (VisualMemory::withGoal()). Every decision comes from the images and the
//     arm's reports; the simulator's truth only scores: the camera within 0.5 mm and 0.5 deg of each goal's
//     teach pose.
// Prints one line per start and the count; exits 0 when at least 90 % of the starts reach both goals.
// Usage: pick_then_place [--starts N] [--first LABEL] [--then LABEL] [--seed S]
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <visp3/core/vpThetaUVector.h>

#include <siftvs/Exception.h>
#include <siftvs/control/ControllerFactory.h>
#include <siftvs/control/RouteFollower.h>
#include <siftvs/control/ServoLoop.h>
#include <siftvs/experiments/KeyViews.h>
#include <siftvs/experiments/SimulatedServo.h>
#include <siftvs/sim/PoseDisplacement.h>

namespace
{

constexpr double kDeg = M_PI / 180.0;
constexpr double kStrictMm = 0.5; // the paper's precision
constexpr double kStrictDeg = 0.5;
constexpr double kRequiredShare = 0.9;

struct Arguments
{
  int starts = 5;
  std::string first = "package";
  std::string then = "book";
  unsigned int seed = 1;
};

// the goals a user teaches: the reference view, and 0.35 m above the book (mm, deg, the reference camera's frame)
const std::vector<siftvs::experiments::GoalView> kGoals = {{"package", {}}, {"book", {60, -200, 180, 0, 0, 0}}};

[[noreturn]] void usageError(const std::string &what)
{
  std::cerr << "pick_then_place: " << what << "; run with --help\n";
  std::exit(2);
}

bool isGoal(const std::string &label)
{
  for (const auto &g : kGoals) {
    if (g.label == label) {
      return true;
    }
  }
  return false;
}

// "package, book"
std::string goalLabels()
{
  std::string list;
  for (const auto &g : kGoals) {
    list += (list.empty() ? "" : ", ") + g.label;
  }
  return list;
}

// a whole number in [lo, hi] written in full ("5abc", "-1", "" refused), or a usage error naming the option
unsigned long wholeNumber(const std::string &option, const std::string &value, unsigned long lo, unsigned long hi)
{
  const bool digits = !value.empty() && value.find_first_not_of("0123456789") == std::string::npos;
  unsigned long n = 0;
  try {
    n = digits ? std::stoul(value) : 0;
  }
  catch (const std::out_of_range &) {
    usageError(option + " must be a whole number from " + std::to_string(lo) + " to " + std::to_string(hi) + ", got '" +
               value + "'");
  }
  if (!digits || n < lo || n > hi) {
    usageError(option + " must be a whole number from " + std::to_string(lo) + " to " + std::to_string(hi) + ", got '" +
               value + "'");
  }
  return n;
}

// --starts N, --first LABEL, --then LABEL, --seed S; a label checked against the teach's before anything moves
Arguments parse(int argc, char **argv)
{
  Arguments a;
  for (int k = 1; k < argc; ++k) {
    const std::string arg = argv[k];
    if (arg == "--help" || arg == "-h") {
      std::cout << "Usage: pick_then_place [--starts N] [--first LABEL] [--then LABEL] [--seed S]\n"
                   "  labels: "
                << goalLabels() << " (the goal views taught)\n";
      std::exit(0);
    }
    if (arg != "--starts" && arg != "--seed" && arg != "--first" && arg != "--then") {
      usageError("unknown option " + arg);
    }
    if (k + 1 >= argc) {
      usageError(arg + " needs a value");
    }
    const std::string value = argv[++k];
    if (arg == "--starts") {
      a.starts = static_cast<int>(wholeNumber(arg, value, 1, 100000));
    }
    else if (arg == "--seed") {
      a.seed = static_cast<unsigned int>(wholeNumber(arg, value, 0, 4294967295UL));
    }
    else if (arg == "--first") {
      a.first = value;
    }
    else {
      a.then = value;
    }
  }
  for (const std::string *label : {&a.first, &a.then}) {
    if (!isGoal(*label)) {
      usageError("no goal view is labelled '" + *label + "' (the labels are: " + goalLabels() + ")");
    }
  }
  if (a.first == a.then) {
    usageError("--first and --then name the same goal");
  }
  return a;
}

// the camera in a box about the reference view, looking at the package (its centre 0.50 m ahead), rolled
siftvs::sim::Displacement drawStart(std::mt19937 &rng)
{
  std::uniform_real_distribution<double> xy(-0.25, 0.25), z(-0.1, 0.1), aim(-0.05, 0.05), roll(-60.0, 60.0);
  const vpColVector centre({xy(rng), xy(rng), z(rng)});
  const vpColVector target({aim(rng), aim(rng), 0.5});
  return siftvs::sim::poseToDisplacement(siftvs::sim::lookAtPose(centre, target, roll(rng) * kDeg, "the start"));
}

// the camera's error to a goal's teach pose: mm and deg
std::pair<double, double> errorTo(const vpHomogeneousMatrix &wMgoal, const vpHomogeneousMatrix &wMc)
{
  const vpHomogeneousMatrix gMc = wMgoal.inverse() * wMc;
  return {1e3 * gMc.getTranslationVector().frobeniusNorm(), vpThetaUVector(gMc).getTheta() / kDeg};
}

// one leg: route to the memory's goal from where the camera is now (or from \p start), scored on the teach pose
struct Leg
{
  siftvs::control::LoopOutcome outcome;
  double errorMm = 0.0;
  double errorDeg = 0.0;
  bool strict() const { return errorMm < kStrictMm && errorDeg < kStrictDeg; }
};

Leg runLeg(siftvs::experiments::SimulatedServo &servo, siftvs::control::RouteFollower &route,
           const siftvs::sim::Displacement &start, const vpHomogeneousMatrix &wMgoal, unsigned int seed)
{
  siftvs::control::LoopOptions options;
  options.maxIterations = 300;
  route.reset();
  Leg leg;
  leg.outcome = servo.run(start, route.controller(), options, {}, seed, &route.observer());
  std::tie(leg.errorMm, leg.errorDeg) = errorTo(wMgoal, servo.scene().cameraPose());
  return leg;
}

} // namespace

int main(int argc, char **argv)
{
  const Arguments args = parse(argc, argv);
  try {
    siftvs::experiments::SimulatedServoSpec spec;
    spec.scene = siftvs::sim::SceneSpec{"tabletop", "", "", siftvs::sim::RenderOptions{640, 480, false, 2000}};
    siftvs::experiments::SimulatedServo servo(spec);

    // 1. the teach: rings about the package, and the two labelled goals
    const auto memory =
        siftvs::experiments::teachRingViews(servo, spec, siftvs::experiments::parseRingViews("rings:25,45:8"),
                                            siftvs::experiments::KeyViewDepth::Teach, kGoals);
    const auto toFirst = memory->withGoal(memory->viewLabelled(args.first));
    const auto toThen = memory->withGoal(memory->viewLabelled(args.then));
    std::cout << "pick_then_place: " << memory->size() << " key views, " << memory->graph().links().size()
              << " links; goals " << args.first << " (view " << toFirst->goal() << ") then " << args.then << " (view "
              << toThen->goal() << ")\n";

    // 2. a route follower per goal, over the same key views
    siftvs::control::ControllerConfig config =
        siftvs::control::configFor(siftvs::control::Method::parse("decoupled:full"), {});
    config.dof = 6;
    const auto viewsFirst = siftvs::experiments::renderedMemoryObserver(servo, toFirst, spec.match);
    const auto viewsThen = siftvs::experiments::renderedMemoryObserver(servo, toThen, spec.match);
    siftvs::control::RouteFollower routeFirst(
        *viewsFirst, siftvs::perception::routeControllers(toFirst, config, spec.match.geometry));
    siftvs::control::RouteFollower routeThen(*viewsThen,
                                             siftvs::perception::routeControllers(toThen, config, spec.match.geometry));
    const vpHomogeneousMatrix wMfirst = *toFirst->view(toFirst->goal()).wMc;
    const vpHomogeneousMatrix wMthen = *toThen->view(toThen->goal()).wMc;

    std::mt19937 rng(args.seed);
    int both = 0;
    for (int s = 0; s < args.starts; ++s) {
      const siftvs::sim::Displacement start = drawStart(rng);
      const unsigned int seed = args.seed * 1000U + static_cast<unsigned int>(s);
      const Leg first = runLeg(servo, routeFirst, start, wMfirst, seed);
      // from where the first leg stopped: the arm's pose, in the reference frame the runs start from
      const siftvs::sim::Displacement here =
          siftvs::sim::poseToDisplacement(servo.referencePose().inverse() * servo.scene().cameraPose());
      const Leg then = runLeg(servo, routeThen, here, wMthen, seed);
      const bool ok = first.strict() && then.strict();
      both += ok ? 1 : 0;
      std::cout << "start " << s << ": " << args.first << " " << first.errorMm << " mm " << first.errorDeg << " deg ("
                << siftvs::control::toString(first.outcome.reason) << ", " << first.outcome.iterations << " it), "
                << args.then << " " << then.errorMm << " mm " << then.errorDeg << " deg ("
                << siftvs::control::toString(then.outcome.reason) << ", " << then.outcome.iterations << " it)"
                << (ok ? "" : "  MISSED") << '\n';
    }
    std::cout << "pick_then_place: both goals within " << kStrictMm << " mm and " << kStrictDeg << " deg from " << both
              << " of " << args.starts << " starts\n";
    return both >= kRequiredShare * args.starts ? 0 : 1;
  }
  catch (const siftvs::Exception &e) {
    std::cerr << "pick_then_place: " << e.getStringMessage() << '\n';
    return 1;
  }
}
