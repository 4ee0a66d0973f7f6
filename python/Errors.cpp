#include "Errors.h"

#include <stdexcept>
#include <string>

#include <siftvs/EnumNames.h>
#include <siftvs/Exception.h>

namespace siftvs::python
{
namespace
{

// the Python class, made once by bindErrors()
py::handle &errorClass()
{
  static py::handle handle;
  return handle;
}

} // namespace


// a class with a kind attribute, and the translator that fills it
void bindErrors(py::module_ &module)
{
  static py::exception<Exception> error(module, "Error", PyExc_RuntimeError);
  error.doc() = "An error of the siftvs library. kind: what went wrong, one of siftvs.ERROR_KINDS (the C++ "
                "siftvs::Exception::Code); the message says why.";
  errorClass() = error;
  py::list kinds;
  for (const std::string &name : namesOf<Exception::Code>()) {
    kinds.append(name);
  }
  module.attr("ERROR_KINDS") = py::tuple(kinds);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) {
        std::rethrow_exception(p);
      }
    }
    catch (const Exception &e) {
      py::object instance = py::reinterpret_borrow<py::object>(errorClass())(e.what());
      instance.attr("kind") = nameOf(e.code());
      PyErr_SetObject(errorClass().ptr(), instance.ptr());
    }
  });
}


// a siftvs.Error keeps its kind across the C++ loop; the rest is a failure of the user's code
void rethrowInCpp(const py::error_already_set &error)
{
  if (error.matches(errorClass())) {
    const py::object value = error.value();
    Exception::Code code = Exception::Code::InvalidValue;
    if (py::hasattr(value, "kind")) {
      try {
        code = parseName<Exception::Code>(py::str(value.attr("kind")));
      }
      catch (const Exception &) { // an unknown kind keeps InvalidValue
      }
    }
    throw Exception(code, py::str(value));
  }
  throw std::runtime_error(error.what());
}

} // namespace siftvs::python
