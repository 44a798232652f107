// The demos' procedural textures. Each function returns the same pixels on every run.
#pragma once

#include "image/image.h"

namespace opensim::assets {

// 512x512, tiles seamlessly: blue-green water with a caustic net of bright ripples.
image::Image makeWaterTexture();
// 512x512, tiles seamlessly: a tartan in a 2/2 twill weave, with rounded threads and fibre noise.
image::Image makeClothTexture();
// 256x256, tiles seamlessly: an 8x8 checker in two close greys, for the ground and the sphere.
image::Image makeCheckerTexture();

// 128x128 RGBA: a soft fire puff, white-yellow core to orange-red rim, alpha falling to 0 before
// the border. Colour darkens with alpha (a premultiplied look), so GL_SRC_ALPHA, GL_ONE and
// GL_ONE, GL_ONE both add a glow with no square edge.
image::Image makeFireSprite();
// 64x64 RGBA: a near-white soft star (core, halo and four rays) for sparks; tint it per particle.
image::Image makeSparkSprite();

// 256x128 equirectangular maps (u = longitude, v = latitude), seamless in longitude:
// a banded blue ice giant, and a mottled, granulated sun.
image::Image makePlanetTexture();
image::Image makeSunTexture();

}  // namespace opensim::assets
