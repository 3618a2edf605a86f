// Scenario: parsed, validated and written by the io library's
// stplan-scenario/1 reader and writer, exactly as the CLI does.
#include "stplan/io/io.h"

#include "bindings.h"

namespace stplan::python {

namespace py = pybind11;
using planner::Scenario;

void bindScenario(py::module_& m) {
  py::class_<Scenario>(m, "Scenario", "A validated stplan-scenario/1 scenario (C++)")
      .def_static("parse", &io::parseScenario, py::arg("json_text"),
                  "Parses and validates stplan-scenario/1 text (InputError naming the JSON path)")
      .def_static("read", &io::readScenarioFile, py::arg("path"),
                  "Reads a scenario file (InputError naming the file and the JSON path)")
      .def("to_json", &io::scenarioToJson, "The scenario as stplan-scenario/1 text, as the CLI writes it")
      .def("save", [](const Scenario& s, const std::string& path) { io::writeFileAtomic(path, io::scenarioToJson(s)); },
           py::arg("path"))
      .def_property_readonly("dim", &Scenario::dim)
      .def_property_readonly("name", [](const Scenario& s) { return s.name; });
}

}  // namespace stplan::python
