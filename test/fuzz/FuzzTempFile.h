// A file the fuzz targets that read files write each input to: one per process, in TMPDIR.
#ifndef SIFTVS_TEST_FUZZ_FUZZTEMPFILE_H
#define SIFTVS_TEST_FUZZ_FUZZTEMPFILE_H

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <string>

#include <unistd.h>

namespace siftvs::fuzz
{

//! TMPDIR (or /tmp) joined with \p name and this process's id, so parallel fuzzers do not collide.
inline std::string temporaryPath(const std::string &name)
{
  const char *dir = std::getenv("TMPDIR");
  return std::string(dir != nullptr && *dir != '\0' ? dir : "/tmp") + "/siftvs-fuzz-" + std::to_string(getpid()) + "-" +
         name;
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
