// `opensim bench demos --json`: one JSON object on stdout (no tables), each demo's sweep and
// its pick, which meets the demo's tolerance, and the page it wrote.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "tests/program/program_run.h"

namespace fs = std::filesystem;
using opensim::testing::ProgramRun;
using opensim::testing::run;

namespace {

TEST(BenchJson, BenchDemosPrintsTheSweepAndThePickAsJson) {
  const fs::path out = fs::temp_directory_path() / "opensim_bench_json";
  fs::remove_all(out);
  const ProgramRun r = run("bench demos charges --json --out " + out.string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const nlohmann::json j = nlohmann::json::parse(r.output);  // throws on anything but JSON
  EXPECT_EQ(j.at("exit_code"), 0);
  EXPECT_EQ(j.at("report"), (out / "demos.md").string());
  EXPECT_TRUE(fs::is_regular_file(out / "demos.md"));
  ASSERT_EQ(j.at("demos").size(), 1u);
  const auto& d = j.at("demos")[0];
  EXPECT_EQ(d.at("demo"), "charges");
  const double tolerance = d.at("tolerance");
  const auto& chosen = d.at("chosen");
  ASSERT_FALSE(chosen.is_null()) << d.dump(2);
  EXPECT_LE(double(chosen.at("error")), tolerance);
  EXPECT_TRUE(chosen.at("stable"));
  bool listed = false;
  for (const auto& t : d.at("trials")) {
    EXPECT_TRUE(t.contains("integrator") && t.contains("substeps") && t.contains("cost"));
    listed = listed || t == chosen;
    // No trial that meets the tolerance is cheaper than the pick.
    if (t.at("stable") && t.at("error").is_number() && double(t.at("error")) <= tolerance)
      EXPECT_GE(long(t.at("cost")), long(chosen.at("cost"))) << t.dump();
  }
  EXPECT_TRUE(listed) << "the pick is one of the trials";
}

TEST(BenchJson, ABadDemoNameIsExitTwoOnStderr) {
  const ProgramRun r = run("bench demos no-such-demo --json --out " +
                           (fs::temp_directory_path() / "opensim_bench_json_bad").string());
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_NE(r.output.find("unknown demo 'no-such-demo'"), std::string::npos) << r.output;
}

}  // namespace
