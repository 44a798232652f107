// opensim.Scene and the builtin demos' table.
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cstdio>

#include "demos/demo.h"
#include "python/arrays.h"
#include "python/bindings.h"
#include "python/scene.h"
#include "sim/particle_system.h"

namespace opensim::python {

namespace {

// Python keyword arguments as the "key=value" assignments `opensim render --set` takes.
std::vector<std::string> assignmentsOf(const py::kwargs& params) {
  std::vector<std::string> out;
  for (const auto& [key, value] : params) {
    std::string text;
    if (py::isinstance<py::bool_>(value)) {
      throw demos::ParamError("Scene: parameter " + std::string(py::str(key)) +
                              " takes a number or a name, not True/False");
    } else if (py::isinstance<py::float_>(value)) {
      char buf[40];
      std::snprintf(buf, sizeof buf, "%.17g", value.cast<double>());
      text = buf;
    } else {
      text = py::str(value);
    }
    out.push_back(std::string(py::str(key)) + "=" + text);
  }
  return out;
}

RenderRequest requestOf(int width, int height, int samples, std::optional<std::string> show) {
  return RenderRequest{width, height, samples, std::move(show)};
}

py::dict describe(const demos::DemoInfo& d) {
  py::list params;
  for (const auto& p : d.params) {
    py::dict e;
    e["key"] = p.key;
    e["default"] = p.defaultText();
    e["range"] = p.rangeText();
    e["help"] = p.help;
    params.append(e);
  }
  py::dict out;
  out["name"] = d.name;
  out["title"] = d.title;
  out["description"] = d.description;
  out["section"] = d.section;
  out["seconds"] = d.defaultSeconds;
  out["error_measure"] = d.accuracy.what;
  out["tolerance"] = d.accuracy.tolerance;
  out["params"] = params;
  return out;
}

}  // namespace

void bindScene(py::module_& m) {
  m.def(
      "demos",
      [] {
        std::vector<std::string> names;
        for (const auto& d : demos::registry()) names.push_back(d.name);
        return names;
      },
      "The builtin demos' names, in the thesis's order.");
  m.def(
      "demo_info", [](const std::string& name) { return describe(demos::findDemo(name)); },
      py::arg("name"), "A builtin demo's title, thesis section, parameters and error measure.");

  py::class_<Scene>(m, "Scene", R"(A scene run frame by frame: Scene("rope", ks=200) makes a builtin
demo with parameters (demo_info(name)["params"] lists them), Scene(simulation) runs a
Simulation built in Python. Frame i shows t = i / fps.)")
      .def(py::init([](const std::string& name, int fps, const py::kwargs& params) {
             return std::make_unique<Scene>(name, assignmentsOf(params), fps);
           }),
           py::arg("name"), py::kw_only(), py::arg("fps") = 30)
      .def(py::init([](std::shared_ptr<sim::Simulation> simulation, int fps,
                       std::optional<double> dt, std::string title) {
             return std::make_unique<Scene>(std::move(simulation), dt.value_or(1.0 / fps),
                                            std::move(title), fps);
           }),
           py::arg("simulation"), py::kw_only(), py::arg("fps") = 30, py::arg("dt") = py::none(),
           py::arg("title") = "Python scene", py::keep_alive<1, 2>())
      .def("step", &Scene::step, py::arg("frames") = 1, "Advances `frames` video frames.")
      .def_property_readonly("time", [](const Scene& s) { return s.demo().time(); })
      .def_property_readonly("frame", &Scene::frame)
      .def_property_readonly("fps", &Scene::fps)
      .def_property_readonly("name", [](const Scene& s) { return s.info().name; })
      .def_property_readonly("title", [](const Scene& s) { return s.info().title; })
      .def_property_readonly("params", &Scene::assignments, "The key=value settings given")
      .def_property_readonly("solver", [](const Scene& s) { return s.demo().solverLabel(); })
      .def_property_readonly(
          "positions",
          [](py::object self) {
            return particleView(self.cast<const Scene&>().demo().particles().positions(), self,
                                false);
          },
          "(n, 3) read-only view of the particles' positions (no copy)")
      .def_property_readonly(
          "velocities",
          [](py::object self) {
            return particleView(self.cast<const Scene&>().demo().particles().velocities(), self,
                                false);
          },
          "(n, 3) read-only view of the particles' velocities (no copy)")
      .def_property_readonly(
          "masses",
          [](py::object self) {
            return vectorView(self.cast<const Scene&>().demo().particles().masses(), self, false);
          })
      .def_property_readonly("kinetic_energy",
                             [](const Scene& s) { return s.simulation().kineticEnergy(); })
      .def_property_readonly(
          "potential_energy", [](const Scene& s) { return s.simulation().potentialEnergy(); },
          "Sum over the forces that have a potential (gravity, springs, ...)")
      .def_property_readonly(
          "potential_energies", [](const Scene& s) { return potentialEnergies(s.simulation()); },
          "Each force's potential energy by name; None where it has none")
      .def_property_readonly("energy",
                             [](const Scene& s) {
                               return s.simulation().kineticEnergy() +
                                      s.simulation().potentialEnergy();
                             })
      .def_property_readonly(
          "state_hash", [](const Scene& s) { return s.simulation().stateHash(); },
          "FNV-1a of the positions then velocities (tests/golden/state_hashes.txt)")
      .def_property_readonly("error_measure",
                             [](const Scene& s) {
                               py::dict d;
                               d["what"] = s.info().accuracy.what;
                               d["tolerance"] = s.info().accuracy.tolerance;
                               return d;
                             })
      .def("error", &Scene::error,
           "The demo's own error measure at the current frame (against a fine RK4 run)")
      .def(
          "still",
          [](Scene& s, int width, int height, int samples, std::optional<std::string> show) {
            return s.still(requestOf(width, height, samples, std::move(show)));
          },
          py::kw_only(), py::arg("width") = 1280, py::arg("height") = 720, py::arg("samples") = 4,
          py::arg("show") = py::none(), "The current frame as an Image")
      .def(
          "_render",
          [](Scene& s, const std::filesystem::path& path, std::optional<double> seconds, int width,
             int height, int samples, std::optional<std::string> show) {
            s.render(path, seconds, requestOf(width, height, samples, std::move(show)));
          },
          py::arg("path"), py::kw_only(), py::arg("seconds") = py::none(), py::arg("width") = 1280,
          py::arg("height") = 720, py::arg("samples") = 4, py::arg("show") = py::none());
}

}  // namespace opensim::python
