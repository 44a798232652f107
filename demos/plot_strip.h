// Plots drawn by the project itself (demos/canvas.h, its font): a panel of curves against
// time with its title, value range and legend. The live strip under a video is one panel per
// plot, side by side, redrawn each frame with the values so far; the PNG plot of a run is
// the same panel over the whole run.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "demos/canvas.h"

namespace opensim::demos {

struct Curve {
  std::string label;
  render::Color colour;
  const std::vector<std::pair<double, double>>* values;  // (time, value)
};

struct PlotPanel {
  std::string title;
  double seconds = 1;  // the time axis runs from 0 to here (the run's length)
  std::vector<Curve> curves;
};

// The colour of curve (or sweep tile) k: distinct on the dark background, repeating after 8.
render::Color curveColour(size_t k);

// Draws `panel` into the rectangle (x, y, w, h) of the canvas.
void drawPanel(Canvas& canvas, int x, int y, int w, int h, const PlotPanel& panel);
// The panels side by side across the rectangle.
void drawStrip(Canvas& canvas, int x, int y, int w, int h, const std::vector<PlotPanel>& panels);
// A `width` x `height` picture of the panel (the PNG plot of a run).
image::Image plotImage(const PlotPanel& panel, int width, int height);

}  // namespace opensim::demos
