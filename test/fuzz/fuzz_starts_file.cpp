// libFuzzer target: the benchmark's start parser (readStartsFile, and through it parseDisplacement)
// on arbitrary file contents. Invariant: finite displacements, or a siftvs::Exception with a message.
#include "StartGenerator.h"

#include "FuzzInvariants.h"
#include "FuzzTempFile.h"

#include <cmath>

using namespace siftvs;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
  static const std::string path = fuzz::temporaryPath("starts.csv");
  fuzz::writeFile(path, data, size);
  try {
    for (const sim::Displacement &start : benchmark::readStartsFile(path)) {
      const double values[] = {start.dx_mm, start.dy_mm, start.dz_mm, start.rx_deg, start.ry_deg, start.rz_deg};
      for (double value : values) {
        fuzz::require(std::isfinite(value), "non-finite start");
      }
    }
  }
  catch (const siftvs::Exception &e) {
    fuzz::requireClearReason(e);
  }
  return 0;
}
