// The invariants every fuzz target checks. A violation aborts, which libFuzzer reports as a crash
// and keeps the input; any exception other than siftvs::Exception escapes and does the same.
#ifndef SIFTVS_TEST_FUZZ_FUZZINVARIANTS_H
#define SIFTVS_TEST_FUZZ_FUZZINVARIANTS_H

#include <siftvs/Exception.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace siftvs::fuzz
{

//! Aborts with \p what on stderr when \p ok is false.
inline void require(bool ok, const char *what)
{
  if (!ok) {
    std::fprintf(stderr, "fuzz invariant violated: %s\n", what);
    std::abort();
  }
}

//! A siftvs::Exception must say why: a non-empty message.
inline void requireClearReason(const siftvs::Exception &e)
{
  require(e.what() != nullptr && std::strlen(e.what()) > 0, "siftvs::Exception without a message");
}

//! Every entry of \p v (anything with size() and operator[]) finite.
template <class Vector>
void requireFinite(const Vector &v, const char *what)
{
  for (unsigned int i = 0; i < static_cast<unsigned int>(v.size()); ++i) {
    require(std::isfinite(v[i]), what);
  }
}

//! Every entry of \p M (anything with getRows(), getCols() and M[i][j], as vpMatrix) finite.
template <class Matrix>
void requireFiniteMatrix(const Matrix &M, const char *what)
{
  for (unsigned int i = 0; i < M.getRows(); ++i) {
    for (unsigned int j = 0; j < M.getCols(); ++j) {
      require(std::isfinite(M[i][j]), what);
    }
  }
}

} // namespace siftvs::fuzz

#endif
