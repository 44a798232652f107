// The error measures demos state for choosing their solver (demo.h's ErrorMeasure). Most
// demos are deterministic scenes whose error is how far their particles stray from a far
// finer run of the same scene; a few have a measure of their own (the planets' energy, the
// fountain's exact ballistic paths, the reconstruction's radius), written in their files.
#pragma once

#include "demos/demo.h"

namespace opensim::sim {
class Simulation;
}

namespace opensim::demos {

// The largest side of the bounding box of the points x (a scene's size).
double largestSide(const Eigen::Matrix3Xd& x);

// The size of the scene a demo frames (so an error of 1e-3 of it is under a pixel at 720p).
using SceneSize = std::function<double(const Demo&)>;

// max over the particles of |x_run - x_reference| / size(run); `sizeName` says what the size
// is, e.g. "the rope's length".
ErrorMeasure deviationFromReference(const std::string& sizeName, SceneSize size,
                                    double tolerance = 1e-3);
// The same measure for a scene whose size is fixed.
ErrorMeasure deviationFromReference(const std::string& sizeName, double size,
                                    double tolerance = 1e-3);

// |RMS distance of the particles from the origin - the reference's| / the reference's: the
// size of a cloud whose particles' own paths are chaotic (the fireball, thesis 5.2.2).
ErrorMeasure rmsRadiusFromReference(double tolerance = 1e-2);

// The RMS distance of the points x from their centroid (a flock's or a cloud's extent).
double rmsExtent(const Eigen::Matrix3Xd& x);

// For chaotic scenes, whose particles part from any reference run however fine the solver:
// |extent(run) - extent(reference)| / extent(reference), a statistic of the whole set that a
// good solver keeps although the trajectories differ.
ErrorMeasure extentAgainstReference(double tolerance);

// max(energy drift |E - E0| / |E0|, max body distance from the reference / size): an orbit's
// size and period (its energy) and its phase along the orbit (the distance, which also shows a
// fall that comes early or late). `drift(run)` is the energy drift, 0 once energy was taken away
// on purpose (the planets' merge, thesis 5.1.2).
ErrorMeasure energyAndDeviation(const std::string& sizeName,
                                std::function<double(const Demo&)> drift, SceneSize size,
                                double tolerance = 1e-3);

// |mean distance of the particles from the origin - the reference's| / size(run): how far a
// swelling shape has got (the reconstruction's sphere, thesis 5.3).
ErrorMeasure meanRadiusFromReference(const std::string& sizeName, SceneSize size,
                                     double tolerance = 1e-3);

// The simulation behind a demo (every demo is a ParticleDemo); throws std::logic_error naming
// what needed it otherwise.
const sim::Simulation& simulationOf(const Demo& demo, const char* who);

}  // namespace opensim::demos
