#include "demos/sweep.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace opensim::demos {
namespace {

std::string keyOf(const std::string& assignment) {
  return assignment.substr(0, assignment.find('='));
}

// "a/b" as a number, for --set (which takes plain numbers); anything else as it is.
std::string settingValue(const std::string& item, const std::string& value) {
  const auto slash = value.find('/');
  if (slash == std::string::npos) return value;
  double a = 0, b = 0;
  const char *begin = value.data(), *mid = begin + slash, *end = begin + value.size();
  const auto [pa, ea] = std::from_chars(begin, mid, a);
  const auto [pb, eb] = std::from_chars(mid + 1, end, b);
  if (ea != std::errc() || eb != std::errc() || pa != mid || pb != end || b == 0 ||
      !std::isfinite(a / b))
    throw ParamError("--sweep " + item + ": '" + value +
                     "' is not a number or a fraction a/b (e.g. 1/30)");
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", a / b);
  return buf;
}

std::string fileSafe(const std::string& text) {
  std::string out;
  for (char c : text) out += std::isalnum(static_cast<unsigned char>(c)) || c == '.' ? c : '-';
  return out;
}

}  // namespace

std::string SweepAxis::text() const {
  std::string t = key + "=";
  for (size_t i = 0; i < values.size(); ++i) t += (i ? "," : "") + values[i];
  return t;
}

std::vector<SweepAxis> parseSweeps(const std::vector<std::string>& items) {
  std::vector<SweepAxis> axes;
  for (const auto& item : items) {
    const auto eq = item.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == item.size())
      throw ParamError("--sweep " + item + ": expected KEY=V1,V2,... (e.g. integrator=euler,rk4)");
    SweepAxis axis{item.substr(0, eq), {}, {}};
    std::stringstream values(item.substr(eq + 1));
    for (std::string v; std::getline(values, v, ',');) {
      if (v.empty()) throw ParamError("--sweep " + item + ": an empty value");
      if (std::find(axis.values.begin(), axis.values.end(), v) != axis.values.end())
        throw ParamError("--sweep " + item + ": '" + v + "' is listed twice");
      axis.settings.push_back(axis.key + "=" + settingValue(item, v));
      axis.values.push_back(v);
    }
    if (item.back() == ',') throw ParamError("--sweep " + item + ": an empty value");
    for (const auto& other : axes)
      if (other.key == axis.key)
        throw ParamError("--sweep " + item + ": '" + axis.key + "' is swept twice");
    axes.push_back(std::move(axis));
  }
  return axes;
}

std::vector<SweepTile> sweepTiles(const DemoInfo& info, const std::vector<SweepAxis>& axes,
                                  const std::vector<std::string>& settings) {
  size_t count = 1;
  for (const auto& axis : axes) {
    for (const auto& s : settings)
      if (keyOf(s) == axis.key)
        throw ParamError("--sweep " + axis.text() + ": '" + axis.key + "' is also given as --set " +
                         s + "; give it in one place");
    count *= axis.values.size();
    if (count > size_t(kMaxSweepTiles))
      throw ParamError("--sweep: more than " + std::to_string(kMaxSweepTiles) +
                       " combinations; sweep fewer values");
  }
  std::vector<SweepTile> tiles(count);
  size_t stride = count;
  for (const auto& axis : axes) {
    stride /= axis.values.size();
    for (size_t t = 0; t < count; ++t) {
      const size_t v = (t / stride) % axis.values.size();
      SweepTile& tile = tiles[t];
      tile.label += (tile.label.empty() ? "" : ", ") + axis.key + " = " + axis.values[v];
      tile.values += (tile.values.empty() ? "" : ", ") + axis.values[v];
      tile.tag += (tile.tag.empty() ? "" : "_") + fileSafe(axis.key + "-" + axis.values[v]);
      tile.settings.push_back(axis.settings[v]);
    }
  }
  for (auto& tile : tiles) {
    tile.settings.insert(tile.settings.begin(), settings.begin(), settings.end());
    try {
      Params::resolve(info.name, info.params, tile.settings);
    } catch (const ParamError& e) {
      for (const auto& axis : axes)
        if (std::string(e.what()).find("'" + axis.key + "'") != std::string::npos)
          throw ParamError("--sweep " + axis.text() + ": " + e.what());
      throw;
    }
  }
  return tiles;
}

TileGrid tileGrid(int tiles, int width, int height, bool strip) {
  TileGrid best;
  best.width = width;
  best.height = height;
  best.stripHeight = strip ? int(std::lround(height * 0.22)) & ~1 : 0;
  const int area = height - best.stripHeight;
  double bestScale = -1;
  for (int c = 1; c <= tiles; ++c) {
    const int r = (tiles + c - 1) / c;
    const int w = (width / c) & ~1, h = (area / r) & ~1;
    // The largest picture of the frame's shape inside the tile: what the camera frames.
    const double scale = std::min(double(w) / width, double(h) / height);
    if (scale > bestScale + 1e-9) {
      bestScale = scale;
      best.columns = c;
      best.rows = r;
      best.tileWidth = w;
      best.tileHeight = h;
    }
  }
  return best;
}

int TileGrid::x(int tile, int tiles) const {
  const int row = tile / columns;
  const int inRow = std::min(columns, tiles - row * columns);
  return (width - inRow * tileWidth) / 2 + (tile % columns) * tileWidth;
}

int TileGrid::y(int tile) const {
  return (height - stripHeight - rows * tileHeight) / 2 + (tile / columns) * tileHeight;
}

}  // namespace opensim::demos
