#include <siftvs/experiments/KeyViews.h>

#include <chrono>
#include <cmath>
#include <sstream>

#include <opencv2/core.hpp>
#include <visp3/core/vpImageConvert.h>
#include <visp3/core/vpThetaUVector.h>

#include <siftvs/Exception.h>
#include <siftvs/perception/SiftMatcher.h>

namespace siftvs::experiments
{
namespace
{

constexpr double kPi = 3.14159265358979323846;

// the form the error names
[[noreturn]] void badRings(const std::string &text, const std::string &why)
{
  throw Exception(Exception::Code::InvalidArgument,
                  "key views '" + text + "': " + why +
                      " (expected rings:E1,E2,...:N or rings:E1,E2,...:N1,N2,..., angles in (0, 90) deg, N >= 1)");
}


// a number of the whole text, or nothing
bool parseNumber(const std::string &text, double &value)
{
  std::istringstream in(text);
  in >> value;
  return !in.fail() && in.eof() && std::isfinite(value);
}


// "a,b,c" as numbers in (lo, hi), or the error naming what
std::vector<double> numberList(const std::string &text, const std::string &list, double lo, double hi, const char *what)
{
  if (list.empty() || list.front() == ',' || list.back() == ',' || list.find(",,") != std::string::npos) {
    badRings(text, std::string("an empty ") + what);
  }
  std::vector<double> values;
  std::istringstream in(list);
  for (std::string item; std::getline(in, item, ',');) {
    double value = 0.0;
    if (!parseNumber(item, value) || !(value > lo && value < hi)) {
      std::ostringstream range;
      range << "'" << item << "' is not " << what << " in (" << lo << ", " << hi << ")";
      badRings(text, range.str());
    }
    values.push_back(value);
  }
  return values;
}


// whether a view has keypoints enough to be a reference
bool textured(const vpImage<unsigned char> &I, const vpCameraParameters &cam, const SimulatedServoSpec &spec)
{
  perception::SiftMatcher matcher(cam, spec.sift, spec.match);
  try {
    matcher.setReference(I);
  }
  catch (const Exception &e) {
    if (e.code() == Exception::Code::TooFewCorrespondences) {
      return false;
    }
    throw;
  }
  return true;
}

} // namespace


// "rings:20,40:8" or "rings:20,40:8:0.6,0.8"
RingViews parseRingViews(const std::string &text)
{
  std::vector<std::string> parts;
  std::istringstream in(text);
  for (std::string part; std::getline(in, part, ':');) {
    parts.push_back(part);
  }
  if (!text.empty() && text.back() == ':') {
    parts.emplace_back();
  }
  if (parts.empty() || parts[0] != "rings") {
    badRings(text, "no 'rings:'");
  }
  if (parts.size() < 3 || parts.size() > 4) {
    badRings(text, "not three or four ':'-separated parts");
  }
  RingViews rings;
  rings.offAxisDeg = numberList(text, parts[1], 0.0, 90.0, "an angle");
  rings.azimuths.clear();
  for (const double n : numberList(text, parts[2], 0.0, 361.0, "a count")) {
    if (n != std::floor(n)) {
      badRings(text, "N must be a whole number in [1, 360]");
    }
    rings.azimuths.push_back(static_cast<int>(n));
  }
  if (rings.azimuths.size() != 1 && rings.azimuths.size() != rings.offAxisDeg.size()) {
    badRings(text, "one N for every ring, or one per ring");
  }
  if (parts.size() == 4) {
    rings.distancesM = numberList(text, parts[3], 0.0, 100.0, "a distance");
  }
  return rings;
}


// the text parseRingViews() reads
std::string toString(const RingViews &rings)
{
  std::ostringstream out;
  out << "rings:";
  for (std::size_t i = 0; i < rings.offAxisDeg.size(); ++i) {
    out << (i == 0 ? "" : ",") << rings.offAxisDeg[i];
  }
  for (std::size_t i = 0; i < rings.azimuths.size(); ++i) {
    out << (i == 0 ? ":" : ",") << rings.azimuths[i];
  }
  for (std::size_t i = 0; i < rings.distancesM.size(); ++i) {
    out << (i == 0 ? ":" : ",") << rings.distancesM[i];
  }
  return out.str();
}


// orbits of the goal camera about the target's centre, at its distance or the ones given
std::vector<vpHomogeneousMatrix> ringPoses(const RingViews &rings, const vpHomogeneousMatrix &cdMo)
{
  const vpTranslationVector o = cdMo.getTranslationVector();
  vpColVector centre(3), n(3), u(3, 0.0);
  double side = 0.0; // the normal's sign that points to the goal camera (the origin)
  for (unsigned int i = 0; i < 3; ++i) {
    centre[i] = o[i];
    n[i] = cdMo[i][2]; // the target's z
    side -= n[i] * o[i];
  }
  if (side < 0.0) {
    n = -n;
  }
  const std::vector<double> distances =
      rings.distancesM.empty() ? std::vector<double>{o.frobeniusNorm()} : rings.distancesM;
  u[0] = 1.0;
  u -= vpColVector::dotProd(u, n) * n;
  u /= u.frobeniusNorm();
  const vpColVector v = vpColVector::crossProd(n, u);
  std::vector<vpHomogeneousMatrix> poses{vpHomogeneousMatrix()};
  for (const double distance : distances) {
    for (std::size_t ring = 0; ring < rings.offAxisDeg.size(); ++ring) {
      const double offAxis = rings.offAxisDeg[ring] * kPi / 180.0;
      const int count = rings.azimuths.size() == 1 ? rings.azimuths[0] : rings.azimuths[ring];
      for (int k = 0; k < count; ++k) {
        const double azimuth = 2.0 * kPi * k / count;
        vpColVector c(3);
        for (unsigned int i = 0; i < 3; ++i) {
          c[i] = centre[i] + distance * (std::sin(offAxis) * (std::cos(azimuth) * u[i] + std::sin(azimuth) * v[i]) +
                                         std::cos(offAxis) * n[i]);
        }
        poses.push_back(sim::lookAtPose(c, centre, 0.0, "ring key views"));
      }
    }
  }
  return poses;
}


// render each reachable ring pose, then link them; Z* from the teach poses or the SIFT scales
std::shared_ptr<const perception::VisualMemory> teachRingViews(SimulatedServo &servo, const SimulatedServoSpec &spec,
                                                               const RingViews &rings, KeyViewDepth depth,
                                                               const std::vector<GoalView> &goals)
{
  const vpHomogeneousMatrix &wMgoal = servo.referencePose();
  const vpHomogeneousMatrix cdMo = wMgoal.inverse() * servo.scene().target().wMo;
  std::vector<vpHomogeneousMatrix> poses = ringPoses(rings, cdMo);
  std::vector<std::string> labels(poses.size());
  std::size_t next = 1; // the labelled goals go right after the goal view, which keeps index 0
  for (const GoalView &g : goals) {
    if (g.label.empty()) {
      throw Exception(Exception::Code::InvalidArgument, "teachRingViews: a goal view without a label");
    }
    const vpHomogeneousMatrix cdMk = sim::displacementToPose(g.pose);
    if (cdMk.getTranslationVector().frobeniusNorm() == 0.0 && vpThetaUVector(cdMk).getTheta() == 0.0) {
      labels[0] = g.label; // the reference view itself
      continue;
    }
    poses.insert(poses.begin() + static_cast<std::ptrdiff_t>(next), cdMk);
    labels.insert(labels.begin() + static_cast<std::ptrdiff_t>(next), g.label);
    ++next;
  }
  std::vector<perception::KeyView> views;
  for (std::size_t k = 0; k < poses.size(); ++k) {
    const vpHomogeneousMatrix &cdMk = poses[k];
    if (!servo.moveToStart(sim::poseToDisplacement(cdMk))) {
      if (!labels[k].empty()) {
        throw Exception(Exception::Code::InvalidArgument,
                        "teachRingViews: the robot cannot reach goal view '" + labels[k] + "'");
      }
      continue; // the robot cannot teach this one
    }
    perception::KeyView view;
    const vpHomogeneousMatrix wMk = servo.scene().cameraPose(); // what the robot reports
    vpImageConvert::convert(servo.observer().renderGray(false), view.image);
    view.label = labels[k];
    if (!views.empty() && view.label.empty() && !textured(view.image, servo.controllerIntrinsics(), spec)) {
      continue; // a view that sees too little of the scene (beside an object, past the card) teaches nothing
    }
    view.wMc = wMk;
    view.plane = perception::desiredPlaneFromPoses(wMgoal, servo.desiredDepth(), wMk);
    view.desiredDepth = 1.0 / view.plane->C;
    views.push_back(std::move(view));
  }
  servo.moveToStart(sim::Displacement());
  std::shared_ptr<const perception::VisualMemory> memory =
      perception::VisualMemory::build(std::move(views), 0, servo.controllerIntrinsics(), spec.sift, spec.match);
  if (depth == KeyViewDepth::Scale) {
    std::vector<double> z = memory->scaleDepths(spec.match);
    for (std::size_t i = 0; i < z.size(); ++i) {
      if (!(std::isfinite(z[i]) && z[i] > 0.0)) {
        z[i] = memory->view(i).desiredDepth; // no route from the goal: never on a route either
      }
    }
    memory = memory->withDesiredDepths(z);
  }
  return memory;
}


// a MemoryObserver whose camera is the servo's renderer
std::unique_ptr<perception::MemoryObserver>
renderedMemoryObserver(SimulatedServo &servo, std::shared_ptr<const perception::VisualMemory> memory,
                       const perception::MatchOptions &match)
{
  SimulatedServo *s = &servo;
  return std::make_unique<perception::MemoryObserver>(
      std::move(memory), [s](vpImage<unsigned char> &I) { vpImageConvert::convert(s->observer().renderGray(true), I); },
      match);
}

} // namespace siftvs::experiments
