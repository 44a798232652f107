// Drawing on an image in memory, no GL: filled rectangles, anti-aliased lines and text in the
// project's font (render/font.h). The plots (the live strip under a video and the PNG plots)
// and the labels of a sweep's tiles are drawn with it on the composed frame.
#pragma once

#include <string_view>

#include "image/image.h"
#include "render/camera.h"

namespace opensim::demos {

class Canvas {
 public:
  explicit Canvas(image::Image& image) : image_(image) {}
  int width() const { return image_.width; }
  int height() const { return image_.height; }

  // Blends `colour` (alpha included) over the rectangle, clipped to the image.
  void fill(int x, int y, int w, int h, const render::Color& colour);
  // A segment `width` pixels wide with soft edges (coordinates in pixels, y down).
  void line(double x0, double y0, double x1, double y1, const render::Color& colour,
            double width = 1.5);
  // UTF-8 text with its top-left corner at (x, y); pixelHeight is the line height.
  void text(int x, int y, std::string_view utf8, float pixelHeight, const render::Color& colour);
  static int textWidth(std::string_view utf8, float pixelHeight);

 private:
  void blend(int x, int y, const render::Color& colour, float coverage);
  image::Image& image_;
};

}  // namespace opensim::demos
