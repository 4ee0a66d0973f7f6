// Small numeric helpers every siftvs library and program shares: pi and degree conversions, the
// positive-and-finite check of a setting, SplitMix64 (seeds and hashes) and the component copies
// between ViSP, Eigen and std::array vectors. Internal: built from
// src/common, never installed; each function keeps the arithmetic order of the code it replaced,
// so results stay bit-identical.
#ifndef SIFTVS_COMMON_NUMERIC_H
#define SIFTVS_COMMON_NUMERIC_H

#include <cmath>
#include <cstdint>

namespace siftvs::detail
{

constexpr double kPi = 3.14159265358979323846; //!< pi, the value of M_PI
constexpr double kDegPerRad = 180.0 / kPi;     //!< degrees in one radian

//! \p deg degrees in radians, computed as deg * pi / 180.
constexpr double radians(double deg) { return deg * kPi / 180.0; }
//! \p rad radians in degrees, computed as rad * 180 / pi.
constexpr double degrees(double rad) { return rad * 180.0 / kPi; }

//! Whether \p value is a usable length, period, gain...: > 0 and finite (false for NaN).
template <typename T>
bool isPositiveFinite(T value)
{
  return value > T(0) && std::isfinite(value);
}

//! SplitMix64's finalizer (Steele, Lea, Flood 2014): every input bit flips each output bit with probability ~1/2.
constexpr std::uint64_t splitMix64(std::uint64_t x)
{
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

/*!
  Copies components 0..n-1 of \p from into \p to through operator[]: the twist's and the error's copies
  between ViSP (vpColVector), Eigen (Twist) and std::array, written once. \p to must hold n.
*/
template <typename To, typename From>
void copyComponents(To &to, const From &from, unsigned int n = 6)
{
  for (unsigned int i = 0; i < n; ++i) {
    to[i] = from[i];
  }
}

//! Uniform in [0, 1) from the top 53 bits of \p bits (the standard fixes mt19937_64's output, not its distributions').
constexpr double unitFrom53Bits(std::uint64_t bits) { return static_cast<double>(bits >> 11) * 0x1.0p-53; }

} // namespace siftvs::detail

#endif
