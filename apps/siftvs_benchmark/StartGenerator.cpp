#include "StartGenerator.h"

#include <array>
#include <cmath>
#include <fstream>
#include <random>


#include <siftvs/Exception.h>

#include "Numeric.h"

namespace siftvs::benchmark
{
namespace
{

// uniform in [-1, 1) from 53 random bits
double symmetricUnit(std::mt19937_64 &engine)
{
  const double unit = detail::unitFrom53Bits(engine()); // [0, 1)
  return 2.0 * unit - 1.0;
}


// the stream of one (seed, start, attempt)
std::mt19937_64 streamOf(std::uint64_t seed, std::size_t index, unsigned int attempt)
{
  return std::mt19937_64(
      detail::splitMix64(detail::splitMix64(detail::splitMix64(seed) ^ static_cast<std::uint64_t>(index)) ^ attempt));
}


// uniform in [lo, hi] from 53 random bits
double uniformIn(std::mt19937_64 &engine, double lo, double hi)
{
  return lo + (hi - lo) * detail::unitFrom53Bits(engine());
}


// a point on circle (1 + index mod circles) * step of the target plane, at a uniform angle
vpColVector circlePoint(std::mt19937_64 &engine, std::size_t index, int circles, double step)
{
  const double radius = step * static_cast<double>(1 + index % static_cast<std::size_t>(circles));
  const double angle = detail::kPi * symmetricUnit(engine);
  vpColVector p(4, 0.0);
  p[0] = radius * std::cos(angle);
  p[1] = radius * std::sin(angle);
  p[3] = 1.0;
  return p;
}

} // namespace


// from the name table
std::string toString(Sampler sampler) { return nameOf(sampler); }


// the ranges must be usable
LookAtSampler::LookAtSampler(const LookAtRanges &ranges, std::uint64_t seed) : m_ranges(ranges), m_seed(seed)
{
  for (double r : {ranges.boxXM, ranges.boxYM, ranges.boxZM, ranges.circleStepM, ranges.rollDeg}) {
    if (!(r >= 0.0) || !std::isfinite(r)) {
      throw Exception(Exception::Code::InvalidArgument, "look-at sampler: sizes and the roll must be finite and >= 0");
    }
  }
  if (ranges.circles < 1) {
    throw Exception(Exception::Code::InvalidArgument, "look-at sampler: needs at least one circle");
  }
}


// the circle of the start, a uniform angle on it (the stream's first draws after the box)
vpColVector LookAtSampler::lookAtPoint(std::size_t index, unsigned int attempt) const
{
  std::mt19937_64 engine = streamOf(m_seed, index, attempt);
  for (int k = 0; k < 3; ++k) {
    engine(); // the box's three draws come first
  }
  return circlePoint(engine, index, m_ranges.circles, m_ranges.circleStepM);
}


// centre in the box, axis through the circle point, x from the desired camera's, then the roll
sim::Displacement LookAtSampler::draw(std::size_t index, unsigned int attempt, const vpHomogeneousMatrix &cdMo) const
{
  std::mt19937_64 engine = streamOf(m_seed, index, attempt);
  const double cx = 0.5 * m_ranges.boxXM * symmetricUnit(engine);
  const double cy = 0.5 * m_ranges.boxYM * symmetricUnit(engine);
  const double cz = 0.5 * m_ranges.boxZM * symmetricUnit(engine);
  const vpColVector target = cdMo * lookAtPoint(index, attempt);
  engine(); // the look-at angle's draw (lookAtPoint read it from its own copy of the stream)
  const double roll = detail::radians(m_ranges.rollDeg) * symmetricUnit(engine);
  const vpColVector centre({cx, cy, cz});
  return sim::poseToDisplacement(sim::lookAtPose(centre, target, roll, "look-at sampler"));
}


// the ranges must be usable
StartGenerator::StartGenerator(const StartRanges &ranges, std::uint64_t seed) : m_ranges(ranges), m_seed(seed)
{
  for (double r : {ranges.translationMm, ranges.tiltDeg, ranges.rollDeg}) {
    if (!(r >= 0.0) || !std::isfinite(r)) {
      throw Exception(Exception::Code::InvalidArgument, "start ranges must be finite and >= 0");
    }
  }
}


// one stream per (seed, start, attempt)
sim::Displacement StartGenerator::draw(std::size_t index, unsigned int attempt) const
{
  std::mt19937_64 engine = streamOf(m_seed, index, attempt);
  sim::Displacement d;
  d.dx_mm = m_ranges.translationMm * symmetricUnit(engine);
  d.dy_mm = m_ranges.translationMm * symmetricUnit(engine);
  d.dz_mm = m_ranges.translationMm * symmetricUnit(engine);
  d.rx_deg = m_ranges.tiltDeg * symmetricUnit(engine);
  d.ry_deg = m_ranges.tiltDeg * symmetricUnit(engine);
  d.rz_deg = m_ranges.rollDeg * symmetricUnit(engine);
  return d;
}


// one displacement per data line
std::vector<sim::Displacement> readStartsFile(const std::string &path)
{
  std::ifstream in(path);
  if (!in) {
    throw Exception(Exception::Code::IoError, "cannot read the starts file " + path);
  }
  std::vector<sim::Displacement> starts;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    const std::size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') {
      continue;
    }
    const bool header = starts.empty() && std::isalpha(static_cast<unsigned char>(line[first]));
    if (header) {
      continue;
    }
    try {
      starts.push_back(sim::parseDisplacement(line));
    }
    catch (const Exception &e) {
      throw Exception(Exception::Code::InvalidArgument, path + ":" + std::to_string(number) + ": " + e.what());
    }
  }
  if (starts.empty()) {
    throw Exception(Exception::Code::InvalidArgument, "the starts file " + path + " holds no start");
  }
  return starts;
}


// the ranges must be usable
HemisphereSampler::HemisphereSampler(const HemisphereRanges &ranges, std::uint64_t seed)
  : m_ranges(ranges), m_seed(seed)
{
  const HemisphereRanges &r = ranges;
  for (double v : {r.offAxisMinDeg, r.offAxisMaxDeg, r.distanceMinM, r.distanceMaxM, r.circleStepM, r.rollDeg}) {
    if (!(v >= 0.0) || !std::isfinite(v)) {
      throw Exception(Exception::Code::InvalidArgument,
                      "hemisphere sampler: angles, distances and the roll must be finite and >= 0");
    }
  }
  if (!(r.offAxisMinDeg <= r.offAxisMaxDeg && r.offAxisMaxDeg < 90.0)) {
    throw Exception(Exception::Code::InvalidArgument, "hemisphere sampler: the off-axis range must be A <= B < 90 deg");
  }
  if (!(r.distanceMinM <= r.distanceMaxM && r.distanceMinM > 0.0)) {
    throw Exception(Exception::Code::InvalidArgument, "hemisphere sampler: the distance range must be 0 < D1 <= D2");
  }
  if (r.circles < 1) {
    throw Exception(Exception::Code::InvalidArgument, "hemisphere sampler: needs at least one circle");
  }
}


// the centre on the hemisphere, the axis through a circle point, x from the desired camera's, the roll
sim::Displacement HemisphereSampler::draw(std::size_t index, unsigned int attempt,
                                          const vpHomogeneousMatrix &cdMo) const
{
  std::mt19937_64 engine = streamOf(m_seed, index, attempt);
  const double offAxis = detail::radians(uniformIn(engine, m_ranges.offAxisMinDeg, m_ranges.offAxisMaxDeg));
  const double azimuth = detail::kPi * symmetricUnit(engine);
  const double distance = uniformIn(engine, m_ranges.distanceMinM, m_ranges.distanceMaxM);
  const vpColVector target = cdMo * circlePoint(engine, index, m_ranges.circles, m_ranges.circleStepM);
  const double roll = detail::radians(m_ranges.rollDeg) * symmetricUnit(engine);
  const vpColVector c = cameraCentre(offAxis, azimuth, distance, cdMo);
  return sim::poseToDisplacement(sim::lookAtPose(c, target, roll, "hemisphere sampler"));
}


// the target's normal on the desired camera's side, and the desired camera's x made orthogonal to it
vpColVector HemisphereSampler::cameraCentre(double offAxis, double azimuth, double distance,
                                            const vpHomogeneousMatrix &cdMo)
{
  const vpTranslationVector o = cdMo.getTranslationVector();
  vpColVector n(3), u(3, 0.0), centre(3);
  double side = 0.0; // the normal's sign that points to the desired camera (the origin)
  for (unsigned int i = 0; i < 3; ++i) {
    n[i] = cdMo[i][2]; // the target's z
    side -= n[i] * o[i];
  }
  if (side < 0.0) {
    n = -n;
  }
  u[0] = 1.0;
  u -= vpColVector::dotProd(u, n) * n;
  u /= u.frobeniusNorm();
  const vpColVector v = vpColVector::crossProd(n, u);
  for (unsigned int i = 0; i < 3; ++i) {
    centre[i] = o[i] + distance * (std::sin(offAxis) * (std::cos(azimuth) * u[i] + std::sin(azimuth) * v[i]) +
                                   std::cos(offAxis) * n[i]);
  }
  return centre;
}

} // namespace siftvs::benchmark
