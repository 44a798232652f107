// --plot energy: the per-frame energy as CSV beside the video and in the catalogue's series.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/catalogue.h"
#include "tests/program/program_run.h"
#include "tests/support/temp_folder.h"

namespace fs = std::filesystem;
using opensim::testing::run;

namespace opensim {
namespace {

TEST(Plots, EnergyIsWrittenPerFrameAndCatalogued) {
  const testing::TempFolder temp("plots_test");
  const fs::path out = temp.path();
  const auto r =
      run("render rope --width 96 --height 64 --seconds 0.2 --stills 0 --plot energy --out " +
          out.string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  std::ifstream csv(out / "rope" / "rope_energy.csv");
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "t,energy_kinetic,energy_potential,energy_total");
  int rows = 0;
  while (std::getline(csv, line)) {
    std::stringstream cells(line);
    std::string t, k, u, e;
    std::getline(cells, t, ',');
    std::getline(cells, k, ',');
    std::getline(cells, u, ',');
    std::getline(cells, e, ',');
    EXPECT_NEAR(std::stod(k) + std::stod(u), std::stod(e), 1e-9 * (1 + std::abs(std::stod(e))));
    if (rows == 0) {
      EXPECT_EQ(std::stod(t), 0.0);
      EXPECT_EQ(std::stod(k), 0.0) << "the rope starts at rest";
    } else {
      EXPECT_GT(std::stod(k), 0.0) << "and falls";
    }
    ++rows;
  }
  EXPECT_EQ(rows, 6);
  const demos::Catalogue catalogue(out);
  EXPECT_EQ(catalogue.query("SELECT * FROM series WHERE name = 'energy_total'").rows.size(), 6u);
  const auto bad = run("render rope --plot nonsense --out " + out.string() + "/bad");
  EXPECT_EQ(bad.exitCode, 2);
  EXPECT_NE(bad.output.find("nonsense"), std::string::npos) << bad.output;
  EXPECT_FALSE(fs::exists(out / "bad"));
}

}  // namespace
}  // namespace opensim
