// Turns a fuzzer's bytes into the awkward values the library must survive: finite numbers of any
// magnitude, zeros, repeats (duplicates, coincident points), NaN and infinities.
#ifndef SIFTVS_TEST_FUZZ_FUZZINPUT_H
#define SIFTVS_TEST_FUZZ_FUZZINPUT_H

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>

namespace siftvs::fuzz
{

//! Reads values from the front of a byte buffer; once it is empty every read gives 0.
class FuzzInput
{
public:
  FuzzInput(const std::uint8_t *data, std::size_t size) : m_data(data), m_size(size) {}

  //! One byte (0 when exhausted).
  std::uint8_t byte()
  {
    if (m_size == 0) {
      return 0;
    }
    --m_size;
    return *m_data++;
  }

  //! An integer in [0, count) (count > 0).
  unsigned int choice(unsigned int count) { return byte() % count; }

  //! A value in [lo, hi] with 16-bit resolution.
  double inRange(double lo, double hi)
  {
    const unsigned int raw = (static_cast<unsigned int>(byte()) << 8) | byte();
    return lo + (hi - lo) * raw / 65535.0;
  }

  /*!
    A number for a keypoint field: mostly in [lo, hi], sometimes the previous value again (a
    duplicate), zero, a huge or tiny magnitude, a raw 8-byte double, NaN or an infinity.
  */
  double awkward(double lo, double hi)
  {
    double value = 0.0;
    switch (choice(16)) {
    case 0:
      value = m_previous;
      break;
    case 1:
      value = 0.0;
      break;
    case 2:
      value = std::numeric_limits<double>::quiet_NaN();
      break;
    case 3:
      value = (byte() & 1) ? std::numeric_limits<double>::infinity() : -std::numeric_limits<double>::infinity();
      break;
    case 4:
      value = (byte() & 1) ? 1e300 : -1e-300;
      break;
    case 5: {
      std::uint64_t bits = 0;
      for (int i = 0; i < 8; ++i) {
        bits = (bits << 8) | byte();
      }
      std::memcpy(&value, &bits, sizeof value);
      break;
    }
    default:
      value = inRange(lo, hi);
      break;
    }
    m_previous = value;
    return value;
  }

  //! True while unread bytes remain.
  bool remaining() const { return m_size > 0; }

private:
  const std::uint8_t *m_data;
  std::size_t m_size;
  double m_previous = 0.0;
};

} // namespace siftvs::fuzz

#endif
