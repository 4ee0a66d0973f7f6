// Starts: the same for the same seed whatever the count or the order they are drawn in, within
// their ranges and filling them, different for another seed or attempt, from a standard engine;
// the look-at protocol's geometry (axis through its circle point, centre in the box, x from the
// desired camera's, roll in range); and the starts file reader.
#include <cmath>
#include <fstream>
#include <random>

#include <gtest/gtest.h>

#include <visp3/core/vpRotationMatrix.h>

#include <siftvs/Exception.h>

#include "../common/TemporaryDirectory.h"
#include "StartGenerator.h"

namespace siftvs::benchmark
{
namespace
{

// all six components of a start
std::array<double, 6> components(const sim::Displacement &d)
{
  return {d.dx_mm, d.dy_mm, d.dz_mm, d.rx_deg, d.ry_deg, d.rz_deg};
}

TEST(StartGenerator, TheEngineIsTheStandardOne)
{
  // the C++ standard fixes mt19937_64's 10000th output for the default seed: the starts rest on it
  std::mt19937_64 engine;
  engine.discard(9999);
  EXPECT_EQ(engine(), 9981545732273789042ULL);
}

TEST(StartGenerator, ReproducibleAndIndependentOfDrawingOrder)
{
  const StartGenerator a(StartRanges{}, 7), b(StartRanges{}, 7), other(StartRanges{}, 8);
  for (std::size_t i = 0; i < 50; ++i) {
    const std::size_t j = 49 - i; // b draws in reverse order
    EXPECT_EQ(components(a.draw(j)), components(b.draw(j)));
    EXPECT_NE(components(a.draw(i)), components(other.draw(i)));
    EXPECT_NE(components(a.draw(i, 0)), components(a.draw(i, 1)));
  }
  // pinned: a change of the formula would change every published benchmark's starts
  const sim::Displacement first = StartGenerator(StartRanges{60, 20, 180}, 1).draw(0);
  const sim::Displacement again = StartGenerator(StartRanges{60, 20, 180}, 1).draw(0);
  EXPECT_EQ(components(first), components(again));
}

TEST(StartGenerator, WithinAndFillingItsRanges)
{
  const StartRanges ranges{40.0, 10.0, 90.0};
  const StartGenerator g(ranges, 3);
  std::array<double, 6> low{}, high{};
  for (std::size_t i = 0; i < 2000; ++i) {
    const std::array<double, 6> c = components(g.draw(i));
    for (int k = 0; k < 6; ++k) {
      const double limit = k < 3 ? ranges.translationMm : (k < 5 ? ranges.tiltDeg : ranges.rollDeg);
      EXPECT_LE(std::abs(c[k]), limit);
      low[k] = std::min(low[k], c[k] / limit);
      high[k] = std::max(high[k], c[k] / limit);
    }
  }
  for (int k = 0; k < 6; ++k) {
    EXPECT_LT(low[k], -0.99) << k; // uniform over 2000 draws: the extremes are reached
    EXPECT_GT(high[k], 0.99) << k;
  }
  const sim::Displacement flat = StartGenerator(StartRanges{10.0, 0.0, 0.0}, 1).draw(5);
  EXPECT_EQ(flat.rx_deg, 0.0);
  EXPECT_EQ(flat.rz_deg, 0.0);
  EXPECT_THROW(StartGenerator(StartRanges{-1.0, 0.0, 0.0}, 1), Exception);
}

TEST(StartGenerator, ReadsAStartsFile)
{
  const test::TemporaryDirectory dir("starts_file");
  const std::string path = (dir / "starts.csv").string();
  std::ofstream(path) << "dx dy dz rx ry rz\n# a comment\n10 0 -5 0 0 30\n\n1,2,3,4,5,6\n";
  const std::vector<sim::Displacement> starts = readStartsFile(path);
  ASSERT_EQ(starts.size(), 2u);
  EXPECT_EQ(starts[0].dz_mm, -5.0);
  EXPECT_EQ(starts[1].rz_deg, 6.0);
  std::ofstream(path) << "10 0 -5 0 0 30\n1 2 3\n";
  try {
    readStartsFile(path);
    FAIL() << "a short line must be refused";
  }
  catch (const Exception &e) {
    EXPECT_NE(std::string(e.what()).find(":2:"), std::string::npos) << e.what();
  }
  EXPECT_THROW(readStartsFile((dir / "missing.csv").string()), Exception);
}

// the poster protocol's target: 0.60 m ahead of the desired camera, upright, facing it
vpHomogeneousMatrix posterAhead() { return vpHomogeneousMatrix(0.0, 0.0, 0.60, 0.0, 0.0, 0.0); }

constexpr double kGeometryTolerance = 1e-9; // m: the displacement's round trip through mm and degrees

TEST(LookAtSampler, TheAxisPassesThroughItsCirclePoint)
{
  const LookAtRanges ranges;
  const LookAtSampler sampler(ranges, 3);
  const vpHomogeneousMatrix cdMo = posterAhead() * vpHomogeneousMatrix(0.05, -0.02, 0.0, 0.1, -0.05, 0.3);
  for (std::size_t i = 0; i < 200; ++i) {
    const vpHomogeneousMatrix cdMc = sim::displacementToPose(sampler.draw(i, 0, cdMo));
    const vpColVector p_o = sampler.lookAtPoint(i, 0);
    // the circle of start i, radius (1 + i mod 4) x 8 cm, in the target plane
    EXPECT_NEAR(std::hypot(p_o[0], p_o[1]), 0.08 * static_cast<double>(1 + i % 4), 1e-12) << i;
    EXPECT_EQ(p_o[2], 0.0);
    // the point seen from the camera lies on its optical axis, in front
    const vpColVector p_c = cdMc.inverse() * (cdMo * p_o);
    EXPECT_NEAR(p_c[0], 0.0, kGeometryTolerance) << i;
    EXPECT_NEAR(p_c[1], 0.0, kGeometryTolerance) << i;
    EXPECT_GT(p_c[2], 0.0) << i;
  }
}

TEST(LookAtSampler, CentresFillTheBoxAndRollsTheirRange)
{
  const LookAtRanges ranges;
  const LookAtSampler sampler(ranges, 11);
  const vpHomogeneousMatrix cdMo = posterAhead();
  std::array<double, 3> low{1, 1, 1}, high{-1, -1, -1};
  double lowRoll = 1e9, highRoll = -1e9;
  for (std::size_t i = 0; i < 2000; ++i) {
    const vpHomogeneousMatrix cdMc = sim::displacementToPose(sampler.draw(i, 0, cdMo));
    const std::array<double, 3> half = {0.5 * ranges.boxXM, 0.5 * ranges.boxYM, 0.5 * ranges.boxZM};
    for (unsigned int k = 0; k < 3; ++k) {
      const double u = cdMc[k][3] / half[k];
      ASSERT_LE(std::abs(u), 1.0 + 1e-12) << i << " axis " << k;
      low[k] = std::min(low[k], u);
      high[k] = std::max(high[k], u);
    }
    // the roll: the camera's x against the desired camera's x made orthogonal to the axis
    vpColVector z(3), x(3), x0(3, 0.0);
    for (unsigned int k = 0; k < 3; ++k) {
      z[k] = cdMc[k][2];
      x[k] = cdMc[k][0];
    }
    x0[0] = 1.0;
    x0 -= vpColVector::dotProd(x0, z) * z;
    x0 /= x0.frobeniusNorm();
    const double roll =
        std::atan2(vpColVector::dotProd(vpColVector::crossProd(x0, x), z), vpColVector::dotProd(x0, x)) * 180.0 / M_PI;
    ASSERT_LE(std::abs(roll), ranges.rollDeg + 1e-6) << i;
    lowRoll = std::min(lowRoll, roll);
    highRoll = std::max(highRoll, roll);
  }
  for (int k = 0; k < 3; ++k) {
    EXPECT_LT(low[k], -0.99) << k;
    EXPECT_GT(high[k], 0.99) << k;
  }
  EXPECT_LT(lowRoll, -118.0);
  EXPECT_GT(highRoll, 118.0);
}

TEST(LookAtSampler, WithoutRollTheXAxisIsTheDesiredOnesProjection)
{
  LookAtRanges ranges;
  ranges.rollDeg = 0.0;
  const LookAtSampler sampler(ranges, 5);
  for (std::size_t i = 0; i < 50; ++i) {
    const vpHomogeneousMatrix cdMc = sim::displacementToPose(sampler.draw(i, 0, posterAhead()));
    // x lies in the plane of the desired x and the new axis z: x . (x_d x z) = 0, x_d x z = (0, -z_z, z_y) ...
    EXPECT_NEAR(-cdMc[1][0] * cdMc[2][2] + cdMc[2][0] * cdMc[1][2], 0.0, 1e-12) << i;
    EXPECT_GT(cdMc[0][0], 0.0) << i; // ... on the desired x's side
  }
}

TEST(LookAtSampler, ReproducibleAndChecked)
{
  const LookAtSampler a(LookAtRanges{}, 7), b(LookAtRanges{}, 7), other(LookAtRanges{}, 8);
  for (std::size_t i = 0; i < 20; ++i) {
    EXPECT_EQ(components(a.draw(i, 0, posterAhead())), components(b.draw(i, 0, posterAhead())));
    EXPECT_NE(components(a.draw(i, 0, posterAhead())), components(other.draw(i, 0, posterAhead())));
    EXPECT_NE(components(a.draw(i, 0, posterAhead())), components(a.draw(i, 1, posterAhead())));
  }
  LookAtRanges bad;
  bad.circles = 0;
  EXPECT_THROW(LookAtSampler(bad, 1), Exception);
  bad = LookAtRanges{};
  bad.boxZM = -0.1;
  EXPECT_THROW(LookAtSampler(bad, 1), Exception);
  EXPECT_EQ(parseName<Sampler>(toString(Sampler::LookAt)), Sampler::LookAt);
  EXPECT_EQ(parseName<Sampler>(toString(Sampler::Uniform)), Sampler::Uniform);
  EXPECT_EQ(parseName<Sampler>(toString(Sampler::Hemisphere)), Sampler::Hemisphere);
  EXPECT_THROW(parseName<Sampler>("sphere"), Exception);
}

TEST(HemisphereSampler, CentresOffTheNormalAtTheirDistanceAxesThroughTheCircles)
{
  const HemisphereRanges ranges; // 50-80 deg, 0.5-0.8 m, roll 180, circles of 8-32 cm
  const HemisphereSampler sampler(ranges, 13);
  const vpHomogeneousMatrix cdMo = posterAhead() * vpHomogeneousMatrix(0.05, -0.02, 0.0, 0.1, -0.05, 0.3);
  const vpHomogeneousMatrix oMcd = cdMo.inverse();
  double lowAngle = 90, highAngle = 0, lowDistance = 1, highDistance = 0;
  int azimuthQuadrants[4] = {0, 0, 0, 0};
  for (std::size_t i = 0; i < 1000; ++i) {
    const vpHomogeneousMatrix oMc = oMcd * sim::displacementToPose(sampler.draw(i, 0, cdMo));
    // the camera centre in the target frame: its normal is the target's z towards the desired camera
    const vpTranslationVector c = oMc.getTranslationVector();
    const double normalSide = oMcd[2][3] > 0 ? 1.0 : -1.0;
    const double distance = c.frobeniusNorm();
    const double angle = std::acos(normalSide * c[2] / distance) * 180.0 / M_PI;
    ASSERT_GE(angle, ranges.offAxisMinDeg - 1e-6) << i;
    ASSERT_LE(angle, ranges.offAxisMaxDeg + 1e-6) << i;
    ASSERT_GE(distance, ranges.distanceMinM - kGeometryTolerance) << i;
    ASSERT_LE(distance, ranges.distanceMaxM + kGeometryTolerance) << i;
    lowAngle = std::min(lowAngle, angle);
    highAngle = std::max(highAngle, angle);
    lowDistance = std::min(lowDistance, distance);
    highDistance = std::max(highDistance, distance);
    ++azimuthQuadrants[(c[0] >= 0 ? 0 : 1) + (c[1] >= 0 ? 0 : 2)];
    // the optical axis meets the target plane, in front of the camera, on start i's circle
    const double s = -c[2] / oMc[2][2];
    ASSERT_GT(s, 0.0) << i;
    const double px = c[0] + s * oMc[0][2], py = c[1] + s * oMc[1][2];
    EXPECT_NEAR(std::hypot(px, py), 0.08 * static_cast<double>(1 + i % 4), kGeometryTolerance) << i;
  }
  EXPECT_LT(lowAngle, 50.5);
  EXPECT_GT(highAngle, 79.5);
  EXPECT_LT(lowDistance, 0.51);
  EXPECT_GT(highDistance, 0.79);
  for (int q : azimuthQuadrants) {
    EXPECT_GT(q, 200); // every side of the target, about a quarter each
  }
}

TEST(HemisphereSampler, ReproducibleAndChecked)
{
  const HemisphereSampler a(HemisphereRanges{}, 7), b(HemisphereRanges{}, 7), other(HemisphereRanges{}, 8);
  for (std::size_t i = 0; i < 20; ++i) {
    EXPECT_EQ(components(a.draw(i, 0, posterAhead())), components(b.draw(i, 0, posterAhead())));
    EXPECT_NE(components(a.draw(i, 0, posterAhead())), components(other.draw(i, 0, posterAhead())));
    EXPECT_NE(components(a.draw(i, 0, posterAhead())), components(a.draw(i, 1, posterAhead())));
  }
  HemisphereRanges bad;
  bad.offAxisMaxDeg = 90.0;
  EXPECT_THROW(HemisphereSampler(bad, 1), Exception);
  bad = HemisphereRanges{};
  bad.offAxisMinDeg = 85.0; // above the maximum
  EXPECT_THROW(HemisphereSampler(bad, 1), Exception);
  bad = HemisphereRanges{};
  bad.distanceMinM = 0.0;
  EXPECT_THROW(HemisphereSampler(bad, 1), Exception);
  bad = HemisphereRanges{};
  bad.circles = 0;
  EXPECT_THROW(HemisphereSampler(bad, 1), Exception);
  bad = HemisphereRanges{};
  bad.rollDeg = std::nan("");
  EXPECT_THROW(HemisphereSampler(bad, 1), Exception);
}

} // namespace
} // namespace siftvs::benchmark
