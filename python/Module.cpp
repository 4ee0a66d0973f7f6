// The siftvs Python module: the library's features, matcher, controllers and loop, and the simulator.
#include <pybind11/pybind11.h>

#include "Bindings.h"
#include "Errors.h"

PYBIND11_MODULE(siftvs, m)
{
  m.doc() = R"doc(siftvs: decoupled visual servoing with weighted moments of SIFT features (C++ library, ViSP).

SiftMatcher turns numpy grey images into correspondences (two N x 4 arrays: x, y, scale, angle);
make_controller() or MomentServo turns them into a camera twist (a numpy 6-vector); ServoLoop runs an
Observer (a camera) and a Robot (an arm), both subclassable in Python, until the servo settles; siftvs.sim
renders the project's MuJoCo scenes. Errors are siftvs.Error, whose kind is one of siftvs.ERROR_KINDS.
Guide: docs/python.md.)doc";
  m.attr("__version__") = SIFTVS_VERSION;
  siftvs::python::bindErrors(m);
  siftvs::python::bindPerception(m);
  siftvs::python::bindControl(m);
  siftvs::python::bindSim(m);
}
