// The catalogue of runs: every render adds its row, also when several run at once into one
// root, and `opensim runs` lists and queries them.
#include "app/catalogue.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <future>
#include <nlohmann/json.hpp>

#include "tests/program/program_run.h"
#include "tests/support/temp_folder.h"

namespace fs = std::filesystem;
using opensim::testing::run;

namespace opensim {
namespace {

TEST(Catalogue, FourRendersAtOnceIntoOneRootLoseNoRow) {
  const testing::TempFolder temp("catalogue_test");
  const fs::path out = temp.path();
  std::vector<std::future<testing::ProgramRun>> renders;
  for (int ks : {100, 200, 300, 400}) {
    renders.push_back(std::async(std::launch::async, [&out, ks] {
      return run("render rope --width 96 --height 64 --seconds 0.2 --stills 0.1 --set ks=" +
                 std::to_string(ks) + " --out " + out.string());
    }));
  }
  for (auto& r : renders) {
    const auto done = r.get();
    EXPECT_EQ(done.exitCode, 0) << done.output;
  }
  const demos::Catalogue catalogue(out);
  const auto runs = catalogue.query("SELECT scene, folder FROM runs WHERE replaced = 0");
  EXPECT_EQ(runs.rows.size(), 4u);
  const auto ks =
      catalogue.query("SELECT value FROM parameters WHERE key = 'ks' ORDER BY CAST(value AS REAL)");
  ASSERT_EQ(ks.rows.size(), 4u);
  EXPECT_EQ(ks.rows[0][0], "100");
  EXPECT_EQ(ks.rows[3][0], "400");
  for (const auto& row : runs.rows) EXPECT_TRUE(fs::exists(out / row[1] / "run.json")) << row[1];

  // opensim runs: all four as JSON, a --where picks one, --sql runs any query.
  const auto listed = run("runs --json --out " + out.string());
  ASSERT_EQ(listed.exitCode, 0) << listed.output;
  EXPECT_EQ(nlohmann::json::parse(listed.output).size(), 4u) << listed.output;
  const auto one = run("runs --json --out " + out.string() +
                       " --where \"id IN (SELECT run_id FROM parameters WHERE key = 'ks' AND "
                       "value = '300')\"");
  ASSERT_EQ(one.exitCode, 0) << one.output;
  EXPECT_EQ(nlohmann::json::parse(one.output).size(), 1u) << one.output;
  const auto count = run("runs --out " + out.string() + " --sql 'SELECT count(*) AS n FROM runs'");
  EXPECT_NE(count.output.find("4"), std::string::npos) << count.output;
  const auto bad = run("runs --out " + out.string() + " --where 'no_such_column = 1'");
  EXPECT_EQ(bad.exitCode, 2);
  EXPECT_NE(bad.output.find("no_such_column"), std::string::npos) << bad.output;
}

}  // namespace
}  // namespace opensim
