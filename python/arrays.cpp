#include "python/arrays.h"

#include <string>

namespace opensim::python {

namespace {
// pybind11 marks an array built over foreign memory writable; clearing the flag is the way
// to hand out a read-only view.
py::array finish(py::array a, bool writable) {
  if (!writable)
    py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}
}  // namespace

py::array particleView(const Eigen::Matrix3Xd& m, py::handle owner, bool writable) {
  const auto d = static_cast<py::ssize_t>(sizeof(double));
  return finish(
      py::array(py::dtype::of<double>(), {static_cast<py::ssize_t>(m.cols()), py::ssize_t(3)},
                {3 * d, d}, m.data(), owner),
      writable);
}

py::array vectorView(const Eigen::VectorXd& v, py::handle owner, bool writable) {
  return finish(py::array(py::dtype::of<double>(), {static_cast<py::ssize_t>(v.size())},
                          {static_cast<py::ssize_t>(sizeof(double))}, v.data(), owner),
                writable);
}

Eigen::Matrix3Xd toMatrix3X(const py::handle& points, const char* what) {
  auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(points);
  if (!a) throw py::value_error(std::string(what) + ": expected an array of numbers");
  if (a.ndim() == 1 && a.shape(0) == 3) a = a.reshape({py::ssize_t(1), py::ssize_t(3)});
  if (a.ndim() != 2 || a.shape(1) != 3) {
    throw py::value_error(std::string(what) + ": expected shape (n, 3), got " +
                          std::string(py::str(py::getattr(a, "shape"))));
  }
  Eigen::Matrix3Xd m(3, a.shape(0));
  auto r = a.unchecked<2>();
  for (py::ssize_t i = 0; i < a.shape(0); ++i)
    for (int k = 0; k < 3; ++k) m(k, i) = r(i, k);
  return m;
}

}  // namespace opensim::python
