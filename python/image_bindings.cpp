// Images (image/image.h) and their comparison (image/compare.h).
#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cstring>

#include "image/compare.h"
#include "python/bindings.h"

namespace opensim::python {

namespace py = pybind11;
using namespace image;

namespace {

// An Image from an Image, a path or an (h, w, 4) / (h, w, 3) uint8 array.
Image imageOf(const py::handle& x, const char* what) {
  if (py::isinstance<Image>(x)) return x.cast<Image>();
  if (py::isinstance<py::str>(x) || py::hasattr(x, "__fspath__"))
    return loadImage(x.cast<std::filesystem::path>());
  auto a = py::array_t<std::uint8_t, py::array::c_style>::ensure(x);
  if (!a || a.ndim() != 3 || (a.shape(2) != 3 && a.shape(2) != 4))
    throw py::value_error(std::string(what) +
                          ": expected an Image, a file name or an (h, w, 4) uint8 array");
  Image img(int(a.shape(1)), int(a.shape(0)));
  const auto channels = a.shape(2);
  const std::uint8_t* src = a.data();
  for (size_t p = 0; p < size_t(img.width) * size_t(img.height); ++p) {
    std::memcpy(&img.rgba[p * 4], src + p * size_t(channels), size_t(channels));
    if (channels == 3) img.rgba[p * 4 + 3] = 255;
  }
  return img;
}

}  // namespace

void bindImage(py::module_& m) {
  py::class_<Image>(m, "Image", "RGBA8 pixels, rows top to bottom.")
      .def(py::init([](const py::handle& x) { return imageOf(x, "Image"); }), py::arg("source"))
      .def_readonly("width", &Image::width)
      .def_readonly("height", &Image::height)
      .def_property_readonly(
          "pixels",
          [](py::object self) {
            auto& img = self.cast<Image&>();
            return py::array_t<std::uint8_t>(
                {py::ssize_t(img.height), py::ssize_t(img.width), py::ssize_t(4)}, img.rgba.data(),
                self);
          },
          "(h, w, 4) uint8 view (no copy)")
      .def(
          "save",
          [](const Image& img, const std::filesystem::path& path) { writePngAtomic(path, img); },
          py::arg("path"), "Writes a PNG (under a temporary name, then renamed).")
      .def("__repr__", [](const Image& img) {
        return "<opensim.Image " + std::to_string(img.width) + "x" + std::to_string(img.height) +
               ">";
      });
  m.def("load_image", &loadImage, py::arg("path"));

  py::class_<CompareResult>(m, "CompareResult", "The verdict of compare() and its figures.")
      .def_property_readonly("verdict", [](const CompareResult& r) { return toString(r.verdict); })
      .def_property_readonly("passed", &CompareResult::passed)
      .def("__bool__", &CompareResult::passed)
      .def_property_readonly("decided_by",
                             [](const CompareResult& r) { return toString(r.decidedBy); })
      .def_readonly("warned", &CompareResult::warned)
      .def_readonly("width", &CompareResult::width)
      .def_readonly("height", &CompareResult::height)
      .def_readonly("max_error", &CompareResult::maxError)
      .def_property_readonly(
          "max_at",
          [](const CompareResult& r) { return py::make_tuple(r.maxX, r.maxY, r.maxChannel); },
          "(x, y, channel) of the first largest difference")
      .def_readonly("mean_error", &CompareResult::meanError)
      .def_readonly("rms_error", &CompareResult::rmsError)
      .def_readonly("psnr", &CompareResult::psnr)
      .def_readonly("pixels_over_fail", &CompareResult::pixelsOverFail)
      .def_readonly("percent_over_fail", &CompareResult::percentOverFail)
      .def_property_readonly("metric", [](const CompareResult& r) { return toString(r.metric); })
      .def_readonly("perceptual", &CompareResult::perceptual)
      .def_readonly("perceptual_max", &CompareResult::perceptualMax)
      .def_readonly("pixels_over_perceptual", &CompareResult::pixelsOverPerceptual)
      .def_property_readonly("summary", &CompareResult::summary)
      .def("__repr__",
           [](const CompareResult& r) { return "<opensim.CompareResult " + r.summary() + ">"; });

  m.def(
      "compare",
      [](const py::handle& expected, const py::handle& actual, double fail, double failPercent,
         double hardFail, long allowFailures, const std::string& metric) {
        CompareOptions o;
        o.fail = fail;
        o.failPercent = failPercent;
        o.hardFail = hardFail;
        o.allowFailures = allowFailures;
        o.metric = parseMetric(metric);
        const Image a = imageOf(expected, "compare: expected"),
                    b = imageOf(actual, "compare: actual");
        py::gil_scoped_release unlocked;
        return compareImages(a, b, o);
      },
      py::arg("expected"), py::arg("actual"), py::kw_only(), py::arg("fail") = 1e-6,
      py::arg("fail_percent") = 0.0, py::arg("hard_fail") = std::numeric_limits<double>::infinity(),
      py::arg("allow_failures") = 0, py::arg("metric") = "pixel",
      R"(Compares two images (Image, file name or uint8 array) in tiers, as `opensim compare`:
identical bytes, then idiff's per-pixel rule (fail, fail_percent, hard_fail, allow_failures),
then optionally a perceptual look (metric "ssim" or "flip").)");
  m.def(
      "diff_image",
      [](const py::handle& expected, const py::handle& actual, double amplify) {
        return diffImage(imageOf(expected, "diff_image"), imageOf(actual, "diff_image"), amplify);
      },
      py::arg("expected"), py::arg("actual"), py::arg("amplify") = 10.0,
      "The difference, amplified, on the magma scale.");
}

}  // namespace opensim::python
