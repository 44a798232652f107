// LDR-FLIP, the perceptual difference evaluator of Andersson, Nilsson, Akenine-Moeller,
// Oskarsson, Astrom and Fairchild, "FLIP: A Difference Evaluator for Alternating Images"
// (HPG 2020), implemented from the paper with the constants of NVIDIA's reference code.
//
// Per pixel, FLIP answers "how visible is the difference when a viewer flips between the
// two images", from 0 (none) to 1 (as different as green and blue):
//   colour: both images, in the opponent space YCxCz, are blurred by the eye's contrast
//     sensitivity at the viewing distance, then compared in Hunt-adjusted L*a*b* with the
//     HyAB distance, raised to 0.7 and remapped so 40% of the largest distance -> 0.95;
//   features: edges and points (1st and 2nd derivatives of a Gaussian on luminance) that
//     appear or vanish raise the colour error towards 1: error = colour^(1 - feature).
#pragma once

#include <numbers>
#include <vector>

#include "image/image.h"

namespace opensim::image {

// The paper's default viewer: 0.7 m from a 0.7 m wide, 3840-pixel monitor (about 67 ppd).
inline constexpr double kFlipDefaultPixelsPerDegree = 0.7 * (3840.0 / 0.7) * std::numbers::pi / 180;

// Per-pixel LDR-FLIP error in [0, 1], row-major (width * height values). Both images are
// taken as sRGB composited over black (premultiplied alpha), as the pixel tier sees them.
// Throws std::invalid_argument when the sizes differ or pixelsPerDegree is not in
// (0, flipMaxPixelsPerDegree()].
std::vector<float> flipErrorMap(const Image& reference, const Image& test,
                                double pixelsPerDegree = kFlipDefaultPixelsPerDegree);

// The largest viewing condition whose filters fit the 511-tap pass (about 1900 ppd, a
// viewer 28x closer than the paper's default).
double flipMaxPixelsPerDegree();

// FLIP's colour term for a Hunt-adjusted HyAB distance: the error of two large uniform
// patches that far apart (features are zero there). Used to put thresholds on a scale
// of colour differences, e.g. flipColorErrorForHyAB(2.3) for one just-noticeable step.
double flipColorErrorForHyAB(double hyab);

// The largest HyAB distance FLIP expects (Hunt-adjusted green to blue), before the 0.7 power.
double flipMaxHyAB();

}  // namespace opensim::image
