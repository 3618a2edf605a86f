// io::InputError (bad user input, "<json path>: <problem>") as the Python
// exception stplan.InputError, a ValueError; the pure-Python layer adds its
// `path` and `problem` attributes.
#include "stplan/io/io.h"

#include "bindings.h"

namespace stplan::python {

void bindErrors(pybind11::module_& m) {
  pybind11::register_exception<io::InputError>(m, "InputError", PyExc_ValueError);
}

}  // namespace stplan::python
