#include <siftvs/experiments/KeyViews.h>

#include <chrono>
#include <cmath>
#include <sstream>

#include <opencv2/core.hpp>
#include <visp3/core/vpRotationMatrix.h>

#include <siftvs/Exception.h>

namespace siftvs::experiments
{
namespace
{

constexpr double kPi = 3.14159265358979323846;

// the form the error names
[[noreturn]] void badRings(const std::string &text, const std::string &why)
{
  throw Exception(Exception::Code::InvalidArgument,
                  "key views '" + text + "': " + why + " (expected rings:E1,E2,...:N, angles in (0, 90) deg, N >= 1)");
}


// a number of the whole text, or nothing
bool parseNumber(const std::string &text, double &value)
{
  std::istringstream in(text);
  in >> value;
  return !in.fail() && in.eof() && std::isfinite(value);
}


// the camera at centre c (goal camera frame) looking at the origin-of-target point o, x from the goal's
vpHomogeneousMatrix lookingAt(const vpColVector &c, const vpColVector &o)
{
  vpColVector z = o - c, x(3, 0.0);
  z /= z.frobeniusNorm();
  x[0] = 1.0;
  x -= vpColVector::dotProd(x, z) * z;
  x /= x.frobeniusNorm();
  const vpColVector y = vpColVector::crossProd(z, x);
  vpRotationMatrix R;
  for (unsigned int i = 0; i < 3; ++i) {
    R[i][0] = x[i];
    R[i][1] = y[i];
    R[i][2] = z[i];
  }
  return vpHomogeneousMatrix(vpTranslationVector(c[0], c[1], c[2]), R);
}


// a ViSP copy of a grey image
void copyInto(const cv::Mat &gray, vpImage<unsigned char> &I)
{
  I.resize(static_cast<unsigned int>(gray.rows), static_cast<unsigned int>(gray.cols), false);
  for (int r = 0; r < gray.rows; ++r) {
    std::copy_n(gray.ptr<unsigned char>(r), gray.cols, I[static_cast<unsigned int>(r)]);
  }
}

} // namespace


// "rings:20,40:8"
RingViews parseRingViews(const std::string &text)
{
  const std::string prefix = "rings:";
  if (text.compare(0, prefix.size(), prefix) != 0) {
    badRings(text, "no 'rings:'");
  }
  const std::size_t colon = text.rfind(':');
  if (colon <= prefix.size() - 1 || colon == text.size() - 1) {
    badRings(text, "no ':N'");
  }
  RingViews rings;
  double n = 0.0;
  if (!parseNumber(text.substr(colon + 1), n) || n < 1.0 || n != std::floor(n) || n > 360.0) {
    badRings(text, "N must be a whole number in [1, 360]");
  }
  rings.azimuths = static_cast<int>(n);
  const std::string angles = text.substr(prefix.size(), colon - prefix.size());
  if (angles.empty() || angles.front() == ',' || angles.back() == ',' || angles.find(",,") != std::string::npos) {
    badRings(text, "an empty angle");
  }
  std::istringstream list(angles);
  for (std::string item; std::getline(list, item, ',');) {
    double angle = 0.0;
    if (!parseNumber(item, angle) || !(angle > 0.0 && angle < 90.0)) {
      badRings(text, "'" + item + "' is not an angle in (0, 90)");
    }
    rings.offAxisDeg.push_back(angle);
  }
  if (rings.offAxisDeg.empty()) {
    badRings(text, "no ring");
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
  out << ":" << rings.azimuths;
  return out.str();
}


// orbits of the goal camera about the target's centre at its distance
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
  const double distance = o.frobeniusNorm();
  u[0] = 1.0;
  u -= vpColVector::dotProd(u, n) * n;
  u /= u.frobeniusNorm();
  const vpColVector v = vpColVector::crossProd(n, u);
  std::vector<vpHomogeneousMatrix> poses{vpHomogeneousMatrix()};
  for (const double e : rings.offAxisDeg) {
    const double offAxis = e * kPi / 180.0;
    for (int k = 0; k < rings.azimuths; ++k) {
      const double azimuth = 2.0 * kPi * k / rings.azimuths;
      vpColVector c(3);
      for (unsigned int i = 0; i < 3; ++i) {
        c[i] = centre[i] + distance * (std::sin(offAxis) * (std::cos(azimuth) * u[i] + std::sin(azimuth) * v[i]) +
                                       std::cos(offAxis) * n[i]);
      }
      poses.push_back(lookingAt(c, centre));
    }
  }
  return poses;
}


// render each reachable ring pose, then link them; Z* from the teach poses or the SIFT scales
std::shared_ptr<const perception::VisualMemory> teachRingViews(SimulatedServo &servo, const SimulatedServoSpec &spec,
                                                               const RingViews &rings, KeyViewDepth depth)
{
  const vpHomogeneousMatrix &wMgoal = servo.referencePose();
  const vpHomogeneousMatrix cdMo = wMgoal.inverse() * servo.scene().target().wMo;
  std::vector<perception::KeyView> views;
  for (const vpHomogeneousMatrix &cdMk : ringPoses(rings, cdMo)) {
    if (!servo.moveToStart(sim::poseToDisplacement(cdMk))) {
      continue; // the robot cannot teach this one
    }
    perception::KeyView view;
    const vpHomogeneousMatrix wMk = servo.scene().cameraPose(); // what the robot reports
    copyInto(servo.observer().renderGray(false), view.image);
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
      std::move(memory), [s](vpImage<unsigned char> &I) { copyInto(s->observer().renderGray(true), I); }, match);
}

} // namespace siftvs::experiments
