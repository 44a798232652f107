// `opensim render SCENE --sweep KEY=V1,V2,...`: the axes of a sweep, the tiles they make
// (every combination) and where the tiles go in the frame. The render itself: tiled_render.h.
#pragma once

#include <string>
#include <vector>

#include "demos/demo.h"

namespace opensim::demos {

struct SweepAxis {
  std::string key;
  std::vector<std::string> values;    // as given, for the labels: "1/30"
  std::vector<std::string> settings;  // as --set takes them: "dt=0.033333333333333333"
  std::string text() const;           // "key=V1,V2"
};

struct SweepTile {
  std::string label;                  // "integrator = rk4, dt = 1/30"; empty: no sweep
  std::string values;                 // "rk4, 1/30": the legend's, under a title of the keys
  std::string tag;                    // for file names: "integrator-rk4_dt-1-30"
  std::vector<std::string> settings;  // the run's --set values, then the tile's own
};

// The most tiles a frame holds (each still gets a readable label at 720p).
inline constexpr int kMaxSweepTiles = 16;

// Parses every --sweep item: "KEY=V1,V2,..." with at least one value; a value a/b is the
// number a / b (dt=1/30). Throws ParamError naming the item and what was expected.
std::vector<SweepAxis> parseSweeps(const std::vector<std::string>& items);

// Every combination of the axes, the first axis slowest, each checked against the demo's
// parameters (`settings` are the run's own --set values). Throws ParamError, naming the
// --sweep item, for an unknown key, a bad value, a key given twice or also set with --set,
// or more than kMaxSweepTiles tiles. No axes: one tile of `settings`.
std::vector<SweepTile> sweepTiles(const DemoInfo& info, const std::vector<SweepAxis>& axes,
                                  const std::vector<std::string>& settings);

// Where the tiles go: a grid of equal tiles above a strip of plots (stripHeight 0: none),
// chosen so the largest picture of the frame's shape fits in each tile; a short last row is
// centred. Tile sizes are even.
struct TileGrid {
  int columns = 1, rows = 1, tileWidth = 0, tileHeight = 0, stripHeight = 0;
  int width = 0, height = 0;         // the frame's
  int x(int tile, int tiles) const;  // top-left corner of tile k of `tiles`
  int y(int tile) const;
};
TileGrid tileGrid(int tiles, int width, int height, bool strip);

}  // namespace opensim::demos
