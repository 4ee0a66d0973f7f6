// The benchmark's starts: displacements from the reference pose drawn uniformly within ranges or by
// the look-at protocol of ViT-VS, the same on every machine, or read from a CSV file.
#ifndef SIFTVS_APPS_BENCHMARK_STARTGENERATOR_H
#define SIFTVS_APPS_BENCHMARK_STARTGENERATOR_H

#include <cstdint>
#include <string>
#include <vector>

#include <visp3/core/vpHomogeneousMatrix.h>

#include <siftvs/EnumNames.h>
#include <siftvs/sim/PoseDisplacement.h>

namespace siftvs::benchmark
{

//! Where starts are drawn: each component uniform in [-range, range].
struct StartRanges
{
  double translationMm = 60.0; //!< dx, dy, dz, mm
  double tiltDeg = 20.0;       //!< rx, ry (about x and y), deg
  double rollDeg = 180.0;      //!< rz (about the optical axis), deg
};

/*!
  \brief Draws start i (attempt j, for starts a robot cannot reach and that are redrawn) from its
  own stream, a SplitMix64 hash of (seed, i, j) feeding std::mt19937_64, whose output the C++
  standard fixes, turned into doubles by bit arithmetic (not std::uniform_real_distribution, which
  the standard leaves to each library). So start i is the same for any count, shard, job count or
  machine.
*/
class StartGenerator
{
public:
  //! \throw siftvs::Exception InvalidArgument for a negative or non-finite range.
  StartGenerator(const StartRanges &ranges, std::uint64_t seed);

  //! Attempt \p attempt of start \p index, in the reference camera frame (mm, deg).
  sim::Displacement draw(std::size_t index, unsigned int attempt = 0) const;

  //! The ranges.
  const StartRanges &ranges() const { return m_ranges; }

private:
  StartRanges m_ranges;
  std::uint64_t m_seed;
};

//! How random starts are drawn.
enum class Sampler
{
  Uniform,   //!< each displacement component uniform within StartRanges (the default)
  LookAt,    //!< the look-at protocol of ViT-VS (LookAtRanges)
  Hemisphere //!< far around the target, off its normal (HemisphereRanges)
};

} // namespace siftvs::benchmark

//! The names of Sampler, as `--sampler` takes them and protocol.json writes them.
template <>
struct siftvs::EnumNames<siftvs::benchmark::Sampler>
{
  using E = siftvs::benchmark::Sampler;          //!< the enum named
  static constexpr const char *what = "sampler"; //!< for error messages
  static constexpr std::array<EnumName<E>, 3> table = {
      {{E::Uniform, "uniform"}, {E::LookAt, "look-at"}, {E::Hemisphere, "hemisphere"}}}; //!< one name each
};

namespace siftvs::benchmark
{

//! Name of a sampler (EnumNames<Sampler>).
std::string toString(Sampler sampler);

//! Where the look-at protocol draws (the defaults are ViT-VS's).
struct LookAtRanges
{
  double boxXM = 1.2;        //!< camera centre: extent of the box along the desired camera's x, m
  double boxYM = 1.2;        //!< ... along its y, m
  double boxZM = 0.3;        //!< ... along its optical axis (depth), m
  int circles = 4;           //!< look-at circles about the target's centre, radii circleStepM, 2 circleStepM, ...
  double circleStepM = 0.08; //!< radius step of the circles, m
  double rollDeg = 120.0;    //!< roll about the new optical axis uniform in +-rollDeg, deg
};

/*!
  \brief The look-at protocol of ViT-VS (after the Siame-se(3) and AEVS work): the camera centre
  uniform in a box centred on the desired camera centre (axes of the desired camera); the optical
  axis through a point of the target plane on one of LookAtRanges::circles circles about the
  target's centre (start i on circle i mod circles, radius (1 + i mod circles) circleStepM, at a
  uniform angle); the camera's x axis the desired camera's x made orthogonal to the new axis; then a
  roll uniform in +-rollDeg about that axis. Each start from its own stream as StartGenerator's.
*/
class LookAtSampler
{
public:
  //! \throw siftvs::Exception InvalidArgument for a negative or non-finite size, or fewer than one circle.
  LookAtSampler(const LookAtRanges &ranges, std::uint64_t seed);

  /*!
    \brief Attempt \p attempt of start \p index as a displacement from the desired pose, with the target
    at \p cdMo in the desired camera frame (its plane z = 0, its centre the origin).
    \throw siftvs::Exception InvalidArgument when the look-at point coincides with the camera centre.
  */
  sim::Displacement draw(std::size_t index, unsigned int attempt, const vpHomogeneousMatrix &cdMo) const;

  //! The look-at point of start \p index and attempt \p attempt in the target frame (z = 0), m.
  vpColVector lookAtPoint(std::size_t index, unsigned int attempt) const;

  //! The ranges.
  const LookAtRanges &ranges() const { return m_ranges; }

private:
  LookAtRanges m_ranges;
  std::uint64_t m_seed;
};

//! Where the hemisphere protocol draws.
struct HemisphereRanges
{
  double offAxisMinDeg = 50.0; //!< camera centre: angle from the target's normal, uniform in [min, max], deg
  double offAxisMaxDeg = 80.0; //!< ... (< 90), deg
  double distanceMinM = 0.5;   //!< distance from the target's centre, uniform in [min, max], m
  double distanceMaxM = 0.8;   //!< ..., m
  int circles = 4;             //!< look-at circles as LookAtRanges'
  double circleStepM = 0.08;   //!< their radius step, m
  double rollDeg = 180.0;      //!< roll about the new optical axis uniform in +-rollDeg, deg
};

/*!
  \brief Starts far around the target: the camera centre at an off-axis angle uniform in
  [offAxisMinDeg, offAxisMaxDeg] from the target's normal through its centre (its z, on the desired
  camera's side), at a uniform azimuth about it (0 towards the desired camera's x) and a distance uniform in
  [distanceMinM, distanceMaxM] from the centre; then the optical axis, x axis and roll as LookAtSampler's
  (the axis through a point of its circles). Each start from its own stream as StartGenerator's.
*/
class HemisphereSampler
{
public:
  //! \throw siftvs::Exception InvalidArgument for a negative, non-finite or empty range, 90 deg off axis, or no circle.
  HemisphereSampler(const HemisphereRanges &ranges, std::uint64_t seed);

  //! Attempt \p attempt of start \p index, with the target at \p cdMo in the desired camera frame.
  sim::Displacement draw(std::size_t index, unsigned int attempt, const vpHomogeneousMatrix &cdMo) const;

  //! The camera centre, desired camera frame (m), at these angles (rad) and distance (m) from the target's centre.
  static vpColVector cameraCentre(double offAxis, double azimuth, double distance, const vpHomogeneousMatrix &cdMo);

  //! The ranges.
  const HemisphereRanges &ranges() const { return m_ranges; }

private:
  HemisphereRanges m_ranges;
  std::uint64_t m_seed;
};

/*!
  \brief Reads starts from a CSV file: one start per line "dx dy dz rx ry rz" (mm, deg; commas or
  blanks between the numbers), a first line of column names allowed, '#' comments and blank lines
  skipped.
  \throw siftvs::Exception IoError (unreadable), InvalidArgument (a line that is not six finite numbers, naming it).
*/
std::vector<sim::Displacement> readStartsFile(const std::string &path);

} // namespace siftvs::benchmark

#endif
