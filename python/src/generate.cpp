// generate(): the seeded random-field generator (`stplan generate`), its
// options checked as the stress runner checks them; stress() shares them.
#include "bindings.h"
#include "field_options.h"

namespace stplan::python {

namespace py = pybind11;

void bindGenerate(py::module_& m) {
  py::class_<FieldOptions>(m, "FieldOptions", "Options of the random-field generator (m, m/s)")
      .def(py::init<>())
      .def_readwrite("seed", &FieldOptions::seed)
      .def_readwrite("obstacles", &FieldOptions::obstacles)
      .def_readwrite("max_pieces", &FieldOptions::max_pieces)
      .def_readwrite("boxes", &FieldOptions::boxes)
      .def_readwrite("polygons", &FieldOptions::polygons)
      .def_readwrite("speed_ratio", &FieldOptions::speed_ratio)
      .def_readwrite("min_size", &FieldOptions::min_size)
      .def_readwrite("max_size", &FieldOptions::max_size)
      .def_readwrite("workspace", &FieldOptions::workspace)
      .def_readwrite("vmax", &FieldOptions::vmax)
      .def_readwrite("radius", &FieldOptions::radius)
      .def_readwrite("safety_margin", &FieldOptions::safety_margin);
  m.def(
      "generate",
      [](const FieldOptions& field) {
        // The stress runner's checks of the same options (io::InputError naming the option).
        stress::StressOptions options;
        options.field = field;
        options.count = 1;
        options.seed = field.seed;
        options.obstacles = {field.obstacles};
        stress::validate(options);
        return generateField(field);
      },
      py::arg("options"));
}

}  // namespace stplan::python
