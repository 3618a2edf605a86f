// stplan._core: the compiled half of the stplan package. The pure-Python
// layer (stplan/*.py) wraps it; use that, not this module directly.
#include "bindings.h"

PYBIND11_MODULE(_core, m) {
  m.doc() = "stplan's C++ core (planner, exact checker, Box2D replay, renderer, stress runner)";
  stplan::python::bindErrors(m);
  stplan::python::bindScenario(m);
  stplan::python::bindPlan(m);
  stplan::python::bindCheck(m);
  stplan::python::bindReplay(m);
  stplan::python::bindRender(m);
  stplan::python::bindGenerate(m);
  stplan::python::bindStress(m);
}
