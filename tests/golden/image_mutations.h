// Small changes to a rendered frame, for the test that proves the golden thresholds catch
// real changes and tolerate rasterisation noise. Each returns how many pixels it changed.
// The "scene" is the frame below the title overlay (rows from height / 4 down), so a change
// there is a change of what the demo draws, not of the title text.
#pragma once

#include "image/image.h"

namespace opensim::golden {

int sceneTop(const image::Image& img);

// (a) A few pixels: `count` scene pixels spread over the frame, each channel set to the far
// end of its range (0 for a bright channel, 255 for a dark one).
int changeFewPixels(image::Image& img, int count);
// (b) A shifted object: the scene moved `pixels` to the right (left columns repeated).
int shiftScene(image::Image& img, int pixels);
// (c) A colour change: every coloured scene pixel (channels spanning >= 32 levels) gets its
// channels rotated, R G B -> G B R (gold becomes green-blue, red becomes green, ...).
int rotateColours(image::Image& img);

// Tolerated: every colour channel moved by up to `levels` (a different rounding).
int addRoundingNoise(image::Image& img, int levels, unsigned seed);
// Tolerated: `count` edge pixels (largest horizontal contrast) moved a quarter of the way to
// their right neighbour, as when one of 4 MSAA samples lands on the other side of an edge.
int flipEdgeSamples(image::Image& img, int count);

}  // namespace opensim::golden
