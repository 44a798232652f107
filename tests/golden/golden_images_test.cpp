// The golden-image regression test: every demo in the registry, its stills at 320x180
// against the committed PNGs in tests/golden/<demo>/ (see README.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "tests/golden/golden_check.h"
#include "tests/golden/golden_demo_names.h"
#include "tests/golden/golden_env.h"

namespace opensim::golden {
namespace {
namespace fs = std::filesystem;

class GoldenImages : public ::testing::TestWithParam<std::string> {};

TEST_P(GoldenImages, StillsMatchCommittedGoldens) {
  const demos::DemoInfo& info = demos::findDemo(GetParam());
  const GoldenSettings& settings = thresholds().settingsFor(info.name);
  const fs::path dir = demoGoldenDir(info.name);
  const auto plan = planStills(info, settings);
  const bool update = updateMode();

  std::vector<StillCheck> checks;
  for (auto& still : renderStills(info, plan)) {
    checks.push_back(checkStill(std::move(still), dir, settings.compare, update));
  }
  bool allOk = true;
  for (const StillCheck& c : checks) {
    allOk = allOk && c.ok();
    if (update && c.status != StillStatus::Matched) {
      logUpdate(info.name + "/" + c.message);
    } else {
      std::printf("  %s: %s\n", toString(c.status), c.message.c_str());
    }
  }
  if (!allOk) {
    const fs::path report = writeFailureReport(info.name, checks, settings.compare);
    ADD_FAILURE() << info.name << ": stills do not match their goldens; actual, expected, "
                  << "difference images and figures are in " << report.string()
                  << " (open index.html there). If the change is intended, accept it with "
                  << "scripts/update-goldens.sh";
  }
  for (const StillCheck& c : checks) EXPECT_TRUE(c.ok()) << c.message;

  for (const fs::path& file : staleFiles(dir, plan)) {
    if (update) {
      fs::remove(file);
      logUpdate(info.name + "/" + file.filename().string() + ": removed (no still renders it)");
    } else {
      ADD_FAILURE() << file.string() << ": stale golden, no still of " << info.name
                    << " renders it (scripts/update-goldens.sh removes it)";
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Demos, GoldenImages, ::testing::ValuesIn(registryDemoNames()), testNameOf);

// Folders and data-file lines for demos that are no longer (or not yet) in the registry.
TEST(GoldenFiles, EveryFolderAndEntryNamesARegisteredDemo) {
  const auto names = registryDemoNames();
  auto known = [&](const std::string& n) {
    return std::find(names.begin(), names.end(), n) != names.end();
  };
  for (const auto& entry : fs::directory_iterator(goldenDir())) {
    if (!entry.is_directory() || known(entry.path().filename().string())) continue;
    if (updateMode()) {
      fs::remove_all(entry.path());
      logUpdate(entry.path().filename().string() + "/: removed (no such demo)");
    } else {
      ADD_FAILURE() << entry.path().string() << ": golden folder of no registered demo "
                    << "(scripts/update-goldens.sh removes it)";
    }
  }
  for (const auto& [name, line] : thresholds().lineOf) {
    EXPECT_TRUE(name == "default" || known(name)) << thresholds().path.string() << ":" << line
                                                  << ": '" << name << "' is not a registered demo";
  }
}

}  // namespace
}  // namespace opensim::golden
