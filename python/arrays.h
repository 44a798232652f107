// NumPy views on the simulation's own storage: no copy, the Python owner kept alive as the
// array's base. A view is valid while the particle count stays the same (adding particles
// reallocates the storage; take a new view after).
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <Eigen/Core>
#include <vector>

namespace opensim::python {

namespace py = pybind11;

// A 3 x n column-major matrix seen as an (n, 3) array (row i = particle i).
py::array particleView(const Eigen::Matrix3Xd& m, py::handle owner, bool writable);
// A vector seen as an (n,) array.
py::array vectorView(const Eigen::VectorXd& v, py::handle owner, bool writable);
// Copies an (n, 3) array-like into a 3 x n matrix; throws ValueError naming `what`.
Eigen::Matrix3Xd toMatrix3X(const py::handle& points, const char* what);

}  // namespace opensim::python
