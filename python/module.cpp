// The opensim Python module: exceptions keep the C++ message (ParamError is a ValueError),
// and long loops check for Ctrl-C between frames.
#include "demos/params.h"
#include "image/compare.h"
#include "python/bindings.h"
#include "render/error.h"
#include "sim/simulation.h"

namespace py = pybind11;

namespace opensim::python {

void checkSignals() {
  if (PyErr_CheckSignals() != 0) throw py::error_already_set();
}

}  // namespace opensim::python

PYBIND11_MODULE(_opensim, m) {
  using namespace opensim;
  m.doc() = "OpenSIM: the thesis's particle systems, simulated and rendered off-screen.";
  py::register_exception<demos::ParamError>(m, "ParamError", PyExc_ValueError);
  py::register_exception<sim::SimulationError>(m, "SimulationError", PyExc_RuntimeError);
  py::register_exception<render::RenderError>(m, "RenderError", PyExc_RuntimeError);
  py::register_exception<image::ImageError>(m, "ImageError", PyExc_OSError);
  py::register_exception<image::CompareError>(m, "CompareError", PyExc_ValueError);
  python::bindSim(m);
  python::bindImage(m);
  python::bindScene(m);
}
