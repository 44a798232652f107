// --sweep and --plot: every combination side by side in one labelled video with the live
// plot strip under it, each tile the same run as alone, and the series right by physics.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "demos/plot_strip.h"
#include "demos/sweep.h"
#include "image/image.h"
#include "tests/program/program_run.h"
#include "tests/render/video_decode.h"
#include "tests/support/temp_folder.h"

namespace fs = std::filesystem;
using opensim::testing::run;

namespace opensim {
namespace {

nlohmann::json readJson(const fs::path& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in);
}

// Rows of a CSV as numbers, and its header.
struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
};
Csv readCsv(const fs::path& file) {
  Csv csv;
  std::ifstream in(file);
  std::string line, cell;
  std::getline(in, line);
  for (std::stringstream cells(line); std::getline(cells, cell, ',');) csv.header.push_back(cell);
  while (std::getline(in, line)) {
    csv.rows.emplace_back();
    for (std::stringstream cells(line); std::getline(cells, cell, ',');)
      csv.rows.back().push_back(std::stod(cell));
  }
  return csv;
}

// Mean absolute difference of the RGB of two equal rectangles of an image.
double regionDifference(const image::Image& img, int ax, int ay, int bx, int by, int w, int h) {
  double sum = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 3; ++c)
        sum += std::abs(int(img.pixel(ax + x, ay + y)[c]) - int(img.pixel(bx + x, by + y)[c]));
  return sum / (3.0 * w * h);
}

// Pixels of the rectangle within `tolerance` (per channel, 0..255) of `colour`.
int pixelsOfColour(const image::Image& img, int x0, int y0, int w, int h,
                   const render::Color& colour, int tolerance) {
  int count = 0;
  for (int y = y0; y < y0 + h; ++y)
    for (int x = x0; x < x0 + w; ++x) {
      bool near = true;
      for (int c = 0; c < 3; ++c)
        near = near &&
               std::abs(int(img.pixel(x, y)[c]) - int(std::lround(colour[c] * 255))) <= tolerance;
      count += near;
    }
  return count;
}

TEST(RenderSweep, TheGridFitsTheFrameAndFractionsAreNumbers) {
  // Three 16:9 pictures fit larger two by two (640x360) than three in a row (426x240).
  const demos::TileGrid three = demos::tileGrid(3, 1280, 720, false);
  EXPECT_EQ(three.columns, 2);
  EXPECT_EQ(three.rows, 2);
  EXPECT_EQ(three.tileWidth, 640);
  EXPECT_EQ(three.tileHeight, 360);
  EXPECT_EQ(three.x(2, 3), 320) << "the short last row is centred";
  EXPECT_EQ(three.y(2), 360);
  const demos::TileGrid withStrip = demos::tileGrid(2, 1280, 720, true);
  EXPECT_EQ(withStrip.columns, 2);
  EXPECT_EQ(withStrip.rows * withStrip.tileHeight + withStrip.stripHeight <= 720, true);
  const auto axes = demos::parseSweeps({"dt=1/30,1/120", "integrator=rk4,euler"});
  ASSERT_EQ(axes.size(), 2u);
  EXPECT_EQ(axes[0].settings[0], "dt=0.033333333333333333");
  EXPECT_EQ(axes[0].values[1], "1/120");
  EXPECT_EQ(axes[1].text(), "integrator=rk4,euler");
}

TEST(RenderSweep, IntegratorsSideBySideWithTheEnergyStripInOneVideo) {
  testing::TempFolder out("sweep_integrators");
  const auto r =
      run("render rope --sweep integrator=euler,velocity-verlet,rk4 --plot energy --width 320 "
          "--height 180 --seconds 1 --stills 0.5 --out " +
          out.path().string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const fs::path dir = fs::canonical(out.path() / "rope");
  int videos = 0;
  for (const auto& e : fs::directory_iterator(dir)) videos += e.path().extension() == ".mp4";
  EXPECT_EQ(videos, 1);

  const auto video = render::testing::decodeVideo(dir / "rope.mp4");
  ASSERT_EQ(video.frames.size(), 30u);
  EXPECT_EQ(video.width, 320);
  EXPECT_EQ(video.height, 180);
  const demos::TileGrid grid = demos::tileGrid(3, 320, 180, true);
  ASSERT_GT(grid.stripHeight, 0);
  const image::Image& last = video.frames.back();
  for (int a = 0; a < 3; ++a)
    for (int b = a + 1; b < 3; ++b)
      EXPECT_GT(regionDifference(last, grid.x(a, 3), grid.y(a), grid.x(b, 3), grid.y(b),
                                 grid.tileWidth, grid.tileHeight),
                0.5)
          << "tiles " << a << " and " << b << " look the same";

  // The lossless still of the same frame layout: each tile's label bar in its colour, and
  // the strip's three curves (one per tile) in the same colours.
  const image::Image still = image::loadImage(dir / "rope_00015.png");
  for (int k = 0; k < 3; ++k) {
    const auto colour = demos::curveColour(size_t(k));
    EXPECT_GT(pixelsOfColour(still, grid.x(k, 3), grid.y(k) + grid.tileHeight - 3, grid.tileWidth,
                             3, colour, 2),
              grid.tileWidth / 2)
        << "tile " << k << "'s label bar";
    EXPECT_GT(pixelsOfColour(still, 0, 180 - grid.stripHeight, 320, grid.stripHeight, colour, 40),
              10)
        << "tile " << k << "'s energy curve";
  }
  for (const char* tag : {"integrator-euler", "integrator-velocity-verlet", "integrator-rk4"}) {
    const auto tile = image::loadImage(dir / ("rope_" + std::string(tag) + "_00015.png"));
    EXPECT_EQ(tile.width, grid.tileWidth);
    EXPECT_EQ(tile.height, grid.tileHeight);
  }

  const Csv csv = readCsv(dir / "rope_energy.csv");
  ASSERT_EQ(csv.header.size(), 10u);
  EXPECT_EQ(csv.header[1], "integrator-euler/energy_kinetic");
  EXPECT_EQ(csv.header[9], "integrator-rk4/energy_total");
  EXPECT_EQ(csv.rows.size(), 30u);
  const image::Image plot = image::loadImage(dir / "rope_energy.png");
  EXPECT_EQ(plot.width, 1200);

  const auto record = readJson(dir / "run.json");
  EXPECT_EQ(record["sweep"]["axes"][0], "integrator=euler,velocity-verlet,rk4");
  ASSERT_EQ(record["sweep"]["tiles"].size(), 3u);
  EXPECT_EQ(record["plots"], "energy");
  EXPECT_NE(record["command"].get<std::string>().find("--sweep integrator="), std::string::npos);

  const auto listed = run("runs --json --out " + out.path().string());
  ASSERT_EQ(listed.exitCode, 0) << listed.output;
  EXPECT_NE(listed.output.find(dir.filename().string()), std::string::npos) << listed.output;

  // Each tile is the run it would be alone: the same final state.
  const auto alone =
      run("render rope --set integrator=rk4 --no-video --width 64 --height 64 "
          "--seconds 1 --stills 0 --out " +
          (out.path() / "alone").string());
  ASSERT_EQ(alone.exitCode, 0) << alone.output;
  EXPECT_EQ(readJson(out.path() / "alone" / "rope" / "run.json")["state_hash"],
            record["sweep"]["tiles"][2]["state_hash"]);
}

TEST(RenderSweep, StepsAndStiffnessesSweepToo) {
  testing::TempFolder out("sweep_dt_ks");
  const auto dt =
      run("render rope --sweep dt=1/30,1/120 --width 160 --height 96 --seconds 0.2 "
          "--stills 0 --out " +
          out.path().string());
  ASSERT_EQ(dt.exitCode, 0) << dt.output;
  const auto dtRecord = readJson(out.path() / "rope" / "run.json");
  ASSERT_EQ(dtRecord["sweep"]["tiles"].size(), 2u);
  EXPECT_EQ(dtRecord["sweep"]["tiles"][0]["label"], "dt = 1/30");
  EXPECT_EQ(dtRecord["sweep"]["tiles"][1]["settings"].back(), "dt=0.0083333333333333332");
  const auto ks =
      run("render rope --sweep ks=20,200,2000 --width 160 --height 96 --seconds 0.2 "
          "--stills 0 --out " +
          out.path().string());
  ASSERT_EQ(ks.exitCode, 0) << ks.output;
  const auto ksRecord = readJson(out.path() / "rope" / "run.json");
  ASSERT_EQ(ksRecord["sweep"]["tiles"].size(), 3u);
  EXPECT_NE(ksRecord["sweep"]["tiles"][0]["state_hash"],
            ksRecord["sweep"]["tiles"][2]["state_hash"]);
}

TEST(RenderSweep, BadSweepsExitTwoBeforeAnythingIsWritten) {
  testing::TempFolder out("sweep_bad");
  const struct {
    const char* arguments;
    const char* says;
  } cases[] = {
      {"--sweep nonsense=1,2", "unknown parameter 'nonsense'"},
      {"--sweep ks=abc,20", "'abc' is not a number"},
      {"--sweep ks=20,1e9", "out of range"},
      {"--sweep dt=1/0,1/30", "not a number or a fraction"},
      {"--sweep ks=", "expected KEY=V1,V2"},
      {"--sweep ks=20,20", "listed twice"},
      {"--sweep ks=20,200 --set ks=5", "give it in one place"},
      {"--sweep integrator=euler,leapfrog", "'leapfrog' is not valid"},
  };
  for (const auto& c : cases) {
    const fs::path target = out.path() / "never";
    const auto r = run(std::string("render rope ") + c.arguments + " --out " + target.string());
    EXPECT_EQ(r.exitCode, 2) << c.arguments << "\n" << r.output;
    EXPECT_NE(r.output.find("opensim: "), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("--sweep"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(c.says), std::string::npos) << c.arguments << "\n" << r.output;
    EXPECT_FALSE(fs::exists(target)) << c.arguments;
  }
  const auto strain = run("render charges --plot strain --out " + (out.path() / "never").string());
  EXPECT_EQ(strain.exitCode, 2) << strain.output;
  EXPECT_NE(strain.output.find("strain: it has no springs"), std::string::npos) << strain.output;
  EXPECT_FALSE(fs::exists(out.path() / "never"));
}

// Three free particles on two undamped springs, no gravity, no pins: energy is conserved to
// RK4's order and momentum (pairwise forces) to rounding.
const char* const kFreeSprings = R"(title = "Free springs"
length = 1
[sets.p]
kind = "list"
positions = [[-1.1, 0, 0], [1.1, 0, 0], [0, 1.5, 0]]
velocities = [[0, 0.5, 0], [0, -0.2, 0.3], [0.4, 0, 0]]
masses = [1, 2, 1.5]
[forces.springs]
kind = "springs"
set = "p"
topology = "chain"
rest = 2
ks = 20
kd = 0
[solver]
integrator = "rk4"
dt = "1/300"
[look]
size = 5
)";

TEST(Plots, EnergyMomentumAndStrainOfFreeSpringsAreRight) {
  testing::TempFolder out("plots_physics");
  const fs::path scene = out.path() / "free.toml";
  std::ofstream(scene) << kFreeSprings;
  const auto r = run("render " + scene.string() +
                     " --plot energy,momentum,strain,error --width 192 --height 128 --seconds 1 "
                     "--stills 0 --out " +
                     (out.path() / "runs").string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const fs::path dir = out.path() / "runs" / "free";
  const Csv energy = readCsv(dir / "free_energy.csv");
  ASSERT_EQ(energy.rows.size(), 30u);
  // RK4's energy error over T: about (omega h)^4 omega T, omega = sqrt(ks (1/m1 + 1/m2)).
  const double omega = std::sqrt(20 * (1 / 1.0 + 1 / 1.5)), h = 1.0 / 300;
  const double e0 = energy.rows.front()[3], bound = std::pow(omega * h, 4) * omega * 1.0;
  EXPECT_GT(energy.rows.front()[2], 0) << "the springs start stretched";
  for (const auto& row : energy.rows) EXPECT_NEAR(row[3], e0, bound * e0) << "t = " << row[0];
  const Csv momentum = readCsv(dir / "free_momentum.csv");
  const double px = 0.4 * 1.5, py = 0.5 - 0.4, pz = 0.6;  // sum m v at t = 0
  for (const auto& row : momentum.rows) {
    EXPECT_NEAR(row[1], px, 1e-12);
    EXPECT_NEAR(row[2], py, 1e-12);
    EXPECT_NEAR(row[3], pz, 1e-12);
  }
  const Csv strain = readCsv(dir / "free_strain.csv");
  EXPECT_NEAR(strain.rows.front()[1], 0.1, 1e-12) << "|2.2 - 2| / 2, the first spring at t = 0";
  const Csv error = readCsv(dir / "free_error.csv");
  EXPECT_EQ(error.rows.front()[1], 0.0) << "run and reference start from the same state";
  for (const char* plot : {"energy", "momentum", "strain", "error"})
    EXPECT_TRUE(fs::exists(dir / ("free_" + std::string(plot) + ".png"))) << plot;
}

}  // namespace
}  // namespace opensim
