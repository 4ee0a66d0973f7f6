// The parts of the siftvs Python module, each defined in its own file and called by Module.cpp.
#ifndef SIFTVS_PYTHON_BINDINGS_H
#define SIFTVS_PYTHON_BINDINGS_H

#include <pybind11/pybind11.h>

namespace siftvs::python
{

//! siftvs.Camera and siftvs.SiftMatcher (BindPerception.cpp).
void bindPerception(pybind11::module_ &module);
//! Controllers, MomentServo, Observer, Robot, ServoLoop (BindControl.cpp).
void bindControl(pybind11::module_ &module);
//! siftvs.sim: Simulation, the samplers, the texture perturbation (BindSim.cpp).
void bindSim(pybind11::module_ &module);

} // namespace siftvs::python

#endif
