// SSIM, the structural similarity index of Wang, Bovik, Sheikh and Simoncelli, "Image
// Quality Assessment: From Error Visibility to Structural Similarity" (IEEE TIP 2004).
//
// Per pixel and channel, from Gaussian-weighted local means, variances and covariance:
//   SSIM = (2 mu_a mu_b + C1)(2 cov_ab + C2) / ((mu_a^2 + mu_b^2 + C1)(var_a + var_b + C2)),
// with the paper's window (sigma 1.5 pixels, 11 x 11) and C1 = (0.01)^2, C2 = (0.03)^2 for
// values in [0, 1]. Borders are clamped so the map covers every pixel.
#pragma once

#include <vector>

#include "image/image.h"

namespace opensim::image {

inline constexpr double kSsimSigma = 1.5;
inline constexpr double kSsimC1 = 0.01 * 0.01;
inline constexpr double kSsimC2 = 0.03 * 0.03;

// Per-pixel SSIM in [-1, 1] (1 = identical), row-major, the lowest of the R, G and B
// channels of the images composited over black (premultiplied alpha), so a change in
// any one colour channel shows. Throws std::invalid_argument when the sizes differ.
std::vector<float> ssimMap(const Image& a, const Image& b);

}  // namespace opensim::image
