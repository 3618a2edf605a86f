// The parts of stplan._core, one concept per file; module.cpp calls each.
#pragma once

#include <pybind11/pybind11.h>

namespace stplan::python {

void bindErrors(pybind11::module_& m);
void bindScenario(pybind11::module_& m);
void bindPlan(pybind11::module_& m);
void bindCheck(pybind11::module_& m);
void bindReplay(pybind11::module_& m);
void bindRender(pybind11::module_& m);
void bindGenerate(pybind11::module_& m);
void bindStress(pybind11::module_& m);

}  // namespace stplan::python
