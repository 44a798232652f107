// The parts of the opensim module, each registered by its own function (module.cpp).
#pragma once

#include <pybind11/pybind11.h>

namespace opensim::sim {
class Simulation;
}

namespace opensim::python {

void bindSim(pybind11::module_& m);    // ParticleSystem, springs, forces, Simulation
void bindImage(pybind11::module_& m);  // Image, compare
void bindScene(pybind11::module_& m);  // Scene, the builtin demos, rendering

// Each force's potential energy at the current positions, by force name (a repeated name
// gets " 2", " 3"...); None for a force without one (drag, a voxel field).
pybind11::dict potentialEnergies(const opensim::sim::Simulation& simulation);

// Raises the pending Python exception (KeyboardInterrupt after Ctrl-C) if a signal arrived:
// called between frames and steps so a long loop in C++ can be stopped.
void checkSignals();

}  // namespace opensim::python
