// The sim layer from Python: particle systems, springs, forces, colliders and the
// simulation that steps them (sim/particle_system.h, sim/spring.h, sim/forces.h,
// sim/collision.h, sim/simulation.h). Arrays are views on the C++ storage (python/arrays.h).
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "python/arrays.h"
#include "python/bindings.h"
#include "sim/forces.h"
#include "sim/simulation.h"

namespace opensim::python {

using namespace sim;

namespace {

Integrator integratorArg(const std::string& name) {
  return parseIntegrator(name);
}

void bindParticleSystem(py::module_& m) {
  py::class_<ParticleSystem>(m, "ParticleSystem",
                             "Particles stored as columns (thesis 3.2): positions, velocities, "
                             "masses, charges. Array properties are views, not copies.")
      .def(py::init<>())
      .def("add", &ParticleSystem::add, py::arg("position"),
           py::arg("velocity") = Eigen::Vector3d::Zero(), py::arg("mass") = 1.0,
           py::arg("charge") = 0.0, "Appends a particle; returns its index.")
      .def(
          "add_many",
          [](ParticleSystem& ps, const py::handle& positions, double mass) {
            return ps.addMany(toMatrix3X(positions, "add_many"), mass);
          },
          py::arg("positions"), py::arg("mass") = 1.0,
          "Appends one particle at rest per row of an (n, 3) array; returns the first index.")
      .def("__len__", &ParticleSystem::size)
      .def_property_readonly("size", &ParticleSystem::size)
      .def("block", &ParticleSystem::block, "Pins particle i: it never moves.")
      .def("unblock", &ParticleSystem::unblock)
      .def("is_blocked", &ParticleSystem::isBlocked)
      .def_property_readonly(
          "positions",
          [](py::object self) {
            return particleView(self.cast<ParticleSystem&>().positions(), self, true);
          },
          "(n, 3) writable view of the positions")
      .def_property_readonly(
          "velocities",
          [](py::object self) {
            return particleView(self.cast<ParticleSystem&>().velocities(), self, true);
          },
          "(n, 3) writable view of the velocities (keep a pinned particle's at zero)")
      .def_property_readonly(
          "masses",
          [](py::object self) {
            return vectorView(self.cast<ParticleSystem&>().masses(), self, false);
          },
          "(n,) read-only view; set_mass changes one")
      .def_property_readonly("charges",
                             [](py::object self) {
                               return vectorView(self.cast<ParticleSystem&>().charges(), self,
                                                 false);
                             })
      .def_property_readonly("lifetimes",
                             [](py::object self) {
                               return vectorView(self.cast<ParticleSystem&>().lifetimes(), self,
                                                 false);
                             })
      .def("position", &ParticleSystem::position)
      .def("velocity", &ParticleSystem::velocity)
      .def("mass", &ParticleSystem::mass)
      .def("charge", &ParticleSystem::charge)
      .def("set_position", &ParticleSystem::setPosition)
      .def("set_velocity", &ParticleSystem::setVelocity)
      .def("set_mass", &ParticleSystem::setMass)
      .def("set_charge", &ParticleSystem::setCharge)
      .def("set_lifetime", &ParticleSystem::setLifetime)
      .def_property("time", &ParticleSystem::time, &ParticleSystem::setTime);
}

void bindSprings(py::module_& m) {
  py::class_<Spring>(m, "Spring", "A damped spring between particles i and j (thesis 3.4.5).")
      .def_readonly("i", &Spring::i)
      .def_readonly("j", &Spring::j)
      .def_readonly("rest", &Spring::rest)
      .def_readonly("ks", &Spring::ks)
      .def_readonly("kd", &Spring::kd)
      .def("__repr__", [](const Spring& s) {
        return "Spring(" + std::to_string(s.i) + ", " + std::to_string(s.j) +
               ", rest=" + std::to_string(s.rest) + ", ks=" + std::to_string(s.ks) +
               ", kd=" + std::to_string(s.kd) + ")";
      });
  py::class_<SpringList>(m, "SpringList", "A flat list of springs.")
      .def(py::init<>())
      .def("add", &SpringList::add, py::arg("i"), py::arg("j"), py::arg("rest"), py::arg("ks"),
           py::arg("kd") = 0.0, "Appends a spring; returns its index.")
      .def("set", &SpringList::set, py::arg("s"), py::arg("rest"), py::arg("ks"), py::arg("kd"))
      .def("set_constants", &SpringList::setConstants, py::arg("rest"), py::arg("ks"),
           py::arg("kd"))
      .def("__len__", &SpringList::size)
      .def("__getitem__", [](const SpringList& list, int s) {
        if (s < 0) s += list.size();
        if (s < 0 || s >= list.size()) throw py::index_error("spring index out of range");
        return list[s];
      });
}

void bindForces(py::module_& m) {
  py::class_<Force, std::shared_ptr<Force>>(m, "Force", "A force on the whole system (thesis 3.4).")
      .def_property_readonly("name", &Force::name)
      .def(
          "potential_energy",
          [](const Force& f, const ParticleSystem& ps) {
            return f.potentialEnergy(ps, ps.positions());
          },
          "The potential energy at the system's positions, or None for a force without one.")
      .def("__repr__", [](const Force& f) { return "<opensim." + f.name() + ">"; });
  py::class_<ConstantAcceleration, Force, std::shared_ptr<ConstantAcceleration>> weight(
      m, "ConstantAcceleration", "f = m g on every particle (the weight).");
  weight.def(py::init<const Eigen::Vector3d&>(), py::arg("g"))
      .def_readwrite("g", &ConstantAcceleration::g);
  m.attr("Weight") = weight;
  py::class_<Viscosity, Force, std::shared_ptr<Viscosity>>(m, "Viscosity", "f = -k v (air drag).")
      .def(py::init<double>(), py::arg("k"))
      .def_readwrite("k", &Viscosity::k);
  py::class_<PairwiseGravitation, Force, std::shared_ptr<PairwiseGravitation>>(
      m, "PairwiseGravitation", "Newton's gravitation between every pair (thesis 3.4.3).")
      .def(py::init<double, double>(), py::arg("G") = 1.0, py::arg("softening") = 0.0)
      .def_readwrite("G", &PairwiseGravitation::G)
      .def_readwrite("softening", &PairwiseGravitation::softening);
  py::class_<PairwiseCoulomb, Force, std::shared_ptr<PairwiseCoulomb>>(
      m, "PairwiseCoulomb", "Coulomb's law between every pair; like charges repel.")
      .def(py::init<double, double>(), py::arg("C") = 200.0, py::arg("softening") = 0.0)
      .def_readwrite("C", &PairwiseCoulomb::C)
      .def_readwrite("softening", &PairwiseCoulomb::softening);
  py::class_<SpringForce, Force, std::shared_ptr<SpringForce>>(
      m, "SpringForce", "The damped springs of a SpringList.")
      .def(py::init<SpringList>(), py::arg("springs"))
      .def_readwrite("springs", &SpringForce::springs);

  py::class_<BehaviourFunction, std::shared_ptr<BehaviourFunction>>(
      m, "BehaviourFunction", "C(x_1..x_m), zero where the scene wants to be (SPEC 2.4).")
      .def_property_readonly("name", &BehaviourFunction::name)
      .def_property_readonly("dimension", &BehaviourFunction::dimension)
      .def_property_readonly("arity", &BehaviourFunction::arity);
  py::class_<ZeroLengthSpringBehaviour, BehaviourFunction,
             std::shared_ptr<ZeroLengthSpringBehaviour>>(m, "ZeroLengthSpring")
      .def(py::init<>());
  py::class_<DistanceConstraintBehaviour, BehaviourFunction,
             std::shared_ptr<DistanceConstraintBehaviour>>(m, "DistanceConstraint")
      .def(py::init<double>(), py::arg("rest_length"));
  py::class_<BehaviourForce, Force, std::shared_ptr<BehaviourForce>>(
      m, "BehaviourForce", "f = -(ks C + kd dC/dt) dC/dx over the listed particles.")
      .def(py::init<std::shared_ptr<const BehaviourFunction>, std::vector<int>, double, double>(),
           py::arg("function"), py::arg("particles"), py::arg("ks"), py::arg("kd"))
      .def_readwrite("ks", &BehaviourForce::ks)
      .def_readwrite("kd", &BehaviourForce::kd);
}

void bindSimulation(py::module_& m) {
  py::class_<Simulation, std::shared_ptr<Simulation>>(
      m, "Simulation",
      "Particles, forces, an integrator and colliders; step(dt) integrates, collides and "
      "advances time (sim/simulation.h).")
      .def(py::init([](const std::string& integrator, std::optional<ParticleSystem> particles) {
             auto s = std::make_shared<Simulation>(integratorArg(integrator));
             if (particles) s->particles() = *particles;  // copied in
             return s;
           }),
           py::arg("integrator") = "rk4", py::arg("particles") = py::none())
      .def_property_readonly("particles", py::overload_cast<>(&Simulation::particles),
                             py::return_value_policy::reference_internal)
      .def_property_readonly("positions",
                             [](py::object self) {
                               return particleView(self.cast<Simulation&>().particles().positions(),
                                                   self, true);
                             })
      .def_property_readonly("velocities",
                             [](py::object self) {
                               return particleView(
                                   self.cast<Simulation&>().particles().velocities(), self, true);
                             })
      .def(
          "add",
          [](Simulation& s, std::shared_ptr<Force> force) {
            s.forces().add(force);
            return force;
          },
          py::arg("force"), "Adds a force (evaluated in the order added); returns it.")
      .def_property_readonly(
          "forces",
          [](py::object self) {
            auto& forces = self.cast<Simulation&>().forces();
            py::list out;
            for (int i = 0; i < forces.size(); ++i)
              out.append(py::cast(&forces[i], py::return_value_policy::reference_internal, self));
            return out;
          })
      .def(
          "add_plane_collider",
          [](Simulation& s, const Eigen::Vector3d& normal, double offset, double alpha) {
            s.colliders().add<PlaneCollider>(Plane(normal, offset), alpha);
          },
          py::arg("normal"), py::arg("offset"), py::arg("alpha") = 1.0,
          "A one-sided plane n.x = offset; alpha is the restitution (1 elastic).")
      .def(
          "add_triangle_collider",
          [](Simulation& s, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
             const Eigen::Vector3d& c,
             double alpha) { s.colliders().add<TriangleCollider>(Triangle(a, b, c), alpha); },
          py::arg("p1"), py::arg("p2"), py::arg("p3"), py::arg("alpha") = 1.0)
      .def_property(
          "integrator", [](const Simulation& s) { return std::string(name(s.integrator())); },
          [](Simulation& s, const std::string& n) { s.setIntegrator(integratorArg(n)); })
      .def("step", &Simulation::step, py::arg("dt"))
      .def(
          "run",
          [](Simulation& s, int steps, double dt) {
            for (int i = 0; i < steps; ++i) {
              checkSignals();
              s.step(dt);
            }
          },
          py::arg("steps"), py::arg("dt"), "steps steps of dt (Ctrl-C stops between steps).")
      .def_property_readonly("time", &Simulation::time)
      .def_property_readonly("kinetic_energy", &Simulation::kineticEnergy)
      .def_property_readonly("potential_energy", &Simulation::potentialEnergy,
                             "Sum over the forces that have a potential")
      .def_property_readonly(
          "energy", [](const Simulation& s) { return s.kineticEnergy() + s.potentialEnergy(); })
      .def_property_readonly("potential_energies", &potentialEnergies,
                             "Each force's potential energy by name; None where it has none")
      .def_property_readonly("state_hash", &Simulation::stateHash)
      .def_property_readonly("last_collisions", &Simulation::lastCollisions)
      .def_property_readonly("force_evaluations",
                             [](const Simulation& s) { return s.solver().stats().evaluations; });
}

}  // namespace

py::dict potentialEnergies(const Simulation& simulation) {
  py::dict out;
  const auto& forces = simulation.forces();
  const auto& ps = simulation.particles();
  for (int i = 0; i < forces.size(); ++i) {
    std::string key = forces[i].name();
    for (int n = 2; out.contains(key); ++n) key = forces[i].name() + " " + std::to_string(n);
    const auto energy = forces[i].potentialEnergy(ps, ps.positions());
    out[py::str(key)] = energy ? py::object(py::float_(*energy)) : py::object(py::none());
  }
  return out;
}

void bindSim(py::module_& m) {
  m.def(
      "integrators",
      [] {
        std::vector<std::string> names;
        for (Integrator i : allIntegrators()) names.emplace_back(name(i));
        return names;
      },
      "Every integrator's name, for Simulation(integrator=...) and a scene's integrator=.");
  m.def("integrator_order", [](const std::string& n) { return order(integratorArg(n)); });
  bindParticleSystem(m);
  bindSprings(m);
  bindForces(m);
  bindSimulation(m);
}

}  // namespace opensim::python
