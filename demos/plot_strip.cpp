#include "demos/plot_strip.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace opensim::demos {
namespace {

std::string tick(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

// The value range of the curves, widened a little so flat curves and extremes stay visible.
std::pair<double, double> valueRange(const PlotPanel& panel) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& c : panel.curves)
    for (const auto& [t, v] : *c.values)
      if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  if (!(lo <= hi)) return {0, 1};
  const double pad = hi > lo ? (hi - lo) * 0.06 : std::max(1e-12, std::abs(hi) * 0.05 + 1e-12);
  return {lo >= 0 ? std::max(0.0, lo - pad) : lo - pad, hi + pad};  // no negative strain axis
}

}  // namespace

render::Color curveColour(size_t k) {
  static const render::Color colours[] = {{0.35f, 0.72f, 1.0f, 1}, {1.0f, 0.58f, 0.2f, 1},
                                          {0.45f, 0.9f, 0.45f, 1}, {0.95f, 0.4f, 0.65f, 1},
                                          {0.9f, 0.85f, 0.3f, 1},  {0.7f, 0.55f, 1.0f, 1},
                                          {0.3f, 0.9f, 0.85f, 1},  {0.85f, 0.85f, 0.85f, 1}};
  return colours[k % std::size(colours)];
}

void drawPanel(Canvas& canvas, int x, int y, int w, int h, const PlotPanel& panel) {
  const render::Color background(0.06f, 0.07f, 0.09f, 1), frame(0.5f, 0.53f, 0.58f, 1),
      text(0.88f, 0.9f, 0.93f, 1);
  canvas.fill(x, y, w, h, background);
  const float size = std::clamp(float(h) / 7.5f, 9.0f, 28.0f);
  const int pad = std::max(2, int(size / 3));
  const auto [lo, hi] = valueRange(panel);
  const std::string top = tick(hi), bottom = tick(lo);
  // The legend goes right of the title, or on a line of its own when they would meet.
  const auto entry = [](const Curve& c) { return "■ " + c.label; };
  int legendWidth = 0;
  for (const auto& c : panel.curves)
    if (!c.label.empty()) legendWidth += Canvas::textWidth(entry(c), size) + pad * 2;
  const bool ownLine = Canvas::textWidth(panel.title, size) + legendWidth + 2 * pad > w;
  const int legendY = y + pad + (ownLine ? int(size * 1.1f) : 0);
  // The plot area: room for the title (and legend) above, value labels left, time below.
  const int left =
      x + pad + std::max(Canvas::textWidth(top, size), Canvas::textWidth(bottom, size)) + pad;
  const int areaTop = legendY + int(size * 1.4f), areaBottom = y + h - pad - int(size * 1.1f);
  const int right = x + w - pad;
  if (right - left < 8 || areaBottom - areaTop < 8) return;  // too small to say anything
  canvas.text(x + pad, y + pad, panel.title, size, text);
  int lx = right;
  for (auto c = panel.curves.rbegin(); c != panel.curves.rend(); ++c) {
    if (c->label.empty()) continue;
    lx -= Canvas::textWidth(entry(*c), size) + pad * 2;
    canvas.text(lx, legendY, entry(*c), size, c->colour);
  }
  canvas.line(left, areaTop, left, areaBottom, frame, 1);
  canvas.line(left, areaBottom, right, areaBottom, frame, 1);
  canvas.text(x + pad, areaTop, top, size, text);  // inside the area's height: below the title
  canvas.text(x + pad, areaBottom - int(size), bottom, size, text);
  canvas.text(left, areaBottom + 1, "0", size, text);
  const std::string end = "t = " + tick(panel.seconds) + " s";
  canvas.text(right - Canvas::textWidth(end, size), areaBottom + 1, end, size, text);
  const double sx = (right - left) / std::max(panel.seconds, 1e-12),
               sy = (areaBottom - areaTop) / (hi - lo);
  // Earlier curves drawn wider, so one that a later one covers (equal values) still shows.
  const double thin = std::max(1.5, h / 90.0);
  for (size_t k = 0; k < panel.curves.size(); ++k) {
    const Curve& c = panel.curves[k];
    const double width = thin * (1 + 1.2 * double(panel.curves.size() - 1 - k) /
                                         double(std::max<size_t>(1, panel.curves.size() - 1)));
    const auto& v = *c.values;
    for (size_t i = 1; i < v.size(); ++i) {
      if (!std::isfinite(v[i - 1].second) || !std::isfinite(v[i].second)) continue;
      canvas.line(left + v[i - 1].first * sx, areaBottom - (v[i - 1].second - lo) * sy,
                  left + v[i].first * sx, areaBottom - (v[i].second - lo) * sy, c.colour, width);
    }
  }
}

void drawStrip(Canvas& canvas, int x, int y, int w, int h, const std::vector<PlotPanel>& panels) {
  if (panels.empty()) return;
  const int n = int(panels.size());
  for (int k = 0; k < n; ++k) {
    const int x0 = x + w * k / n, x1 = x + w * (k + 1) / n;
    drawPanel(canvas, x0, y, x1 - x0 - (k + 1 < n ? 2 : 0), h, panels[size_t(k)]);
  }
}

image::Image plotImage(const PlotPanel& panel, int width, int height) {
  image::Image picture(width, height);
  Canvas canvas(picture);
  canvas.fill(0, 0, width, height, {0, 0, 0, 1});
  drawPanel(canvas, 0, 0, width, height, panel);
  return picture;
}

}  // namespace opensim::demos
