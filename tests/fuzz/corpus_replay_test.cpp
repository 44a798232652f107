// Each fuzz target's committed corpus, run once through the target's code (fuzz/*.cpp) in the
// ordinary suite: a reproducer that crashes again (abort, sanitizer report, an exception the
// target does not allow) fails its test here, in the Release and the sanitizer pass alike.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" {
int fuzzPngReader(const std::uint8_t*, std::size_t);
int fuzzCompare(const std::uint8_t*, std::size_t);
int fuzzCompareInit(int*, char***);
int fuzzMeshAse(const std::uint8_t*, std::size_t);
int fuzzMeshObj(const std::uint8_t*, std::size_t);
int fuzzTomlScene(const std::uint8_t*, std::size_t);
int fuzzExpression(const std::uint8_t*, std::size_t);
}

namespace {

namespace fs = std::filesystem;

struct FuzzTarget {
  const char* name;  // its folder in fuzz/corpus/
  int (*run)(const std::uint8_t*, std::size_t);
  int (*init)(int*, char***);
};

class CorpusReplay : public testing::TestWithParam<FuzzTarget> {};

TEST_P(CorpusReplay, EveryInputIsHandled) {
  const FuzzTarget& target = GetParam();
  if (target.init) target.init(nullptr, nullptr);
  std::vector<fs::path> inputs;
  for (const auto& entry : fs::directory_iterator(fs::path(OPENSIM_FUZZ_CORPUS) / target.name)) {
    inputs.push_back(entry.path());
  }
  std::sort(inputs.begin(), inputs.end());
  ASSERT_GE(inputs.size(), 3u) << "a seed corpus of a few inputs at least";
  for (const fs::path& input : inputs) {
    std::ifstream in(input, std::ios::binary);
    const std::string bytes{std::istreambuf_iterator<char>(in), {}};
    std::fprintf(stderr, "replaying %s\n", input.c_str());  // names the input if it aborts
    EXPECT_EQ(target.run(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()), 0)
        << input;
  }
}

INSTANTIATE_TEST_SUITE_P(FuzzTargets, CorpusReplay,
                         testing::Values(FuzzTarget{"png_reader", fuzzPngReader, nullptr},
                                         FuzzTarget{"compare", fuzzCompare, fuzzCompareInit},
                                         FuzzTarget{"mesh_ase", fuzzMeshAse, nullptr},
                                         FuzzTarget{"mesh_obj", fuzzMeshObj, nullptr},
                                         FuzzTarget{"toml_scene", fuzzTomlScene, nullptr},
                                         FuzzTarget{"expression", fuzzExpression, nullptr}),
                         [](const testing::TestParamInfo<FuzzTarget>& test) {
                           return std::string(test.param.name);
                         });

}  // namespace
