// siftvs.Error: the library's siftvs::Exception in Python, with its kind (Exception::Code's name) and its
// message; and the way back, for a Python observer or robot whose error must reach the C++ loop.
#ifndef SIFTVS_PYTHON_ERRORS_H
#define SIFTVS_PYTHON_ERRORS_H

#include <pybind11/pybind11.h>

namespace siftvs::python
{

namespace py = pybind11;

//! Defines siftvs.Error (a RuntimeError with .kind) in \p module and translates siftvs::Exception into it.
void bindErrors(py::module_ &module);

/*!
  Rethrows the Python error \p error in C++ terms: a siftvs.Error as the siftvs::Exception of its kind (so
  that a Python observer's "too few correspondences" stops the loop as TooFewMatches), anything else as a
  std::runtime_error with Python's message. Call with the GIL held.
*/
[[noreturn]] void rethrowInCpp(const py::error_already_set &error);

} // namespace siftvs::python

#endif
