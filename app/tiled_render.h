// Renders with tiles and plots: `opensim render SCENE --sweep KEY=V1,V2 [--plot energy]`
// draws every combination of the sweep side by side in one MP4 (one renderer at the tile
// size, each tile read back into the composed frame, one encoder), each tile labelled with
// its values in its colour, and the live strip of the plots under the tiles (every tile's
// curve in one panel, one colour per tile). `--plot` alone is a sweep of one tile. The tiles
// are stepped in parallel (one thread each, while the others are drawn): each tile's demo is
// stepped by one thread at a time in the same order as alone, so its states are the same.
#pragma once

#include <vector>

#include "app/render_job.h"

namespace opensim::demos {

// Whether `options` asks for tiles or plots (otherwise renderDemos does the run).
bool wantsTiles(const RenderOptions& options);

// Like renderDemos, for wantsTiles: one run (folder, run.json, catalogue row) per demo, with
// stills of the composed frame (<scene>_<frame>.png) and of each tile
// (<scene>_<tag>_<frame>.png), and per plot <scene>_<plot>.csv and .png. A sweep takes one
// demo. Every tile of every demo is built and its first frame drawn before any file is
// written: a bad --sweep or --plot throws ParamError first.
std::vector<DemoResult> renderTiledDemos(const std::vector<const DemoInfo*>& demos,
                                         const RenderOptions& options);

}  // namespace opensim::demos
