// The files the fuzz targets that read files write each input to: one directory per process, removed at exit.
#ifndef SIFTVS_TEST_FUZZ_FUZZTEMPFILE_H
#define SIFTVS_TEST_FUZZ_FUZZTEMPFILE_H

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <string>

#include "../common/TemporaryDirectory.h"

namespace siftvs::fuzz
{

//! \p name in a directory of this process's own (mkdtemp), removed with its files at exit.
inline std::string temporaryPath(const std::string &name)
{
  static const test::TemporaryDirectory directory("fuzz");
  return (directory / name).string();
}

//! Writes \p size bytes to \p path, replacing it; aborts if that fails (the target could not test).
inline void writeFile(const std::string &path, const std::uint8_t *data, std::size_t size)
{
  std::ofstream file(path, std::ios::binary | std::ios::trunc);
  file.write(reinterpret_cast<const char *>(data), static_cast<std::streamsize>(size));
  if (!file) {
    std::abort();
  }
}

} // namespace siftvs::fuzz

#endif
