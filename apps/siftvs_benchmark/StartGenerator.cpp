#include "StartGenerator.h"

#include <array>
#include <cmath>
#include <fstream>
#include <random>

#include <visp3/core/vpRotationMatrix.h>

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
  const double radius =
      m_ranges.circleStepM * static_cast<double>(1 + index % static_cast<std::size_t>(m_ranges.circles));
  const double angle = detail::kPi * symmetricUnit(engine);
  vpColVector p(4, 0.0);
  p[0] = radius * std::cos(angle);
  p[1] = radius * std::sin(angle);
  p[3] = 1.0;
  return p;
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

  vpColVector z(3), x(3, 0.0);
  z[0] = target[0] - cx;
  z[1] = target[1] - cy;
  z[2] = target[2] - cz;
  const double distance = z.frobeniusNorm();
  if (!(distance > 1e-9)) {
    throw Exception(Exception::Code::InvalidArgument, "look-at sampler: the look-at point is the camera centre");
  }
  z /= distance;
  x[0] = 1.0;
  x -= vpColVector::dotProd(x, z) * z; // the desired camera's x, orthogonal to the new axis
  x /= x.frobeniusNorm();
  const vpColVector y = vpColVector::crossProd(z, x);
  vpRotationMatrix R;
  for (unsigned int i = 0; i < 3; ++i) {
    R[i][0] = x[i];
    R[i][1] = y[i];
    R[i][2] = z[i];
  }
  const vpRotationMatrix Rroll(vpThetaUVector(0.0, 0.0, roll));
  const vpHomogeneousMatrix cdMc(vpTranslationVector(cx, cy, cz), R * Rroll);
  return sim::poseToDisplacement(cdMc);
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

} // namespace siftvs::benchmark
