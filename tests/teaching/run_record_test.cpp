// A record of every run: run.json beside the video, the parameters inside the PNGs and the
// MP4, and output folders that never collide.
#include <gtest/gtest.h>
#include <zlib.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>

extern "C" {
#include <libavformat/avformat.h>
}

#include "app/run_record.h"
#include "image/png_text.h"
#include "tests/program/program_run.h"
#include "tests/support/temp_folder.h"

namespace fs = std::filesystem;
using opensim::testing::run;

namespace opensim {
namespace {

std::vector<std::uint8_t> readBytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

std::uint32_t bigEndian(const std::uint8_t* p) {
  return std::uint32_t(p[0]) << 24 | std::uint32_t(p[1]) << 16 | std::uint32_t(p[2]) << 8 | p[3];
}

TEST(PngText, ChunksRoundTripWithValidCrcsAndThePictureIntact) {
  const testing::TempFolder temp("png_text_test");
  const fs::path dir = temp.path();
  image::Image img(7, 5);
  for (size_t i = 0; i < img.rgba.size(); ++i) img.rgba[i] = std::uint8_t(i * 37);
  image::writePngWithText(dir / "a.png", img,
                          {{"Comment", "ks=200\nintegrator=rk4\n"}, {"Software", "OpenSIM"}});
  const auto bytes = readBytes(dir / "a.png");
  const auto chunks = image::readTextChunks(bytes);
  ASSERT_EQ(chunks.size(), 2u);
  EXPECT_EQ(chunks[0].keyword, "Comment");
  EXPECT_EQ(chunks[0].text, "ks=200\nintegrator=rk4\n");
  // Every chunk's CRC agrees with zlib's (a reader that checks CRCs accepts the file).
  for (size_t at = 8; at < bytes.size();) {
    const std::uint32_t length = bigEndian(&bytes[at]);
    const uLong crc = crc32(0, &bytes[at + 4], uInt(length + 4));
    EXPECT_EQ(bigEndian(&bytes[at + 8 + length]), crc)
        << std::string(bytes.begin() + long(at) + 4, bytes.begin() + long(at) + 8);
    at += 12 + length;
  }
  EXPECT_EQ(image::loadImage(dir / "a.png").rgba, img.rgba);
  EXPECT_THROW(image::withTextChunks(bytes, {{"", "x"}}), image::ImageError);
  EXPECT_THROW(image::withTextChunks(std::vector<std::uint8_t>{1, 2, 3}, {}), image::ImageError);
}

std::string mp4Comment(const fs::path& file) {
  AVFormatContext* format = nullptr;
  if (avformat_open_input(&format, file.c_str(), nullptr, nullptr) < 0) return "(unreadable)";
  const AVDictionaryEntry* e = av_dict_get(format->metadata, "comment", nullptr, 0);
  std::string comment = e ? e->value : "";
  avformat_close_input(&format);
  return comment;
}

std::vector<fs::path> runFolders(const fs::path& out) {
  std::vector<fs::path> found;
  for (const auto& e : fs::directory_iterator(out)) {
    const std::string name = e.path().filename().string();
    if (e.is_directory() && !e.is_symlink() && name.rfind("rope", 0) == 0)
      found.push_back(e.path());
  }
  std::sort(found.begin(), found.end());
  return found;
}

TEST(RunRecord, TwoRunsWithDifferentSettingsBothRemainEachWithItsRecord) {
  const testing::TempFolder temp("run_record_test");
  const fs::path out = temp.path();
  const std::string common =
      "render rope --width 160 --height 96 --seconds 0.2 --stills 0.1 --out " + out.string();
  ASSERT_EQ(run(common + " --set ks=200").exitCode, 0);
  ASSERT_EQ(run(common + " --set ks=300").exitCode, 0);
  const auto folders = runFolders(out);
  ASSERT_EQ(folders.size(), 2u) << "one folder per parameter set, nothing left half-written";
  std::set<std::string> ks;
  for (const auto& folder : folders) {
    const demos::RunRecord r = demos::readRunRecord(folder);
    EXPECT_EQ(folder.filename().string(), r.folderName());
    EXPECT_EQ(r.scene, "rope");
    EXPECT_EQ(r.frames, 6);
    EXPECT_EQ(r.width, 160);
    EXPECT_FALSE(r.integrator.empty());
    EXPECT_NE(r.stateHash, 0u);
    EXPECT_NE(demos::sourceCommit(), "");
    for (const auto& [k, v] : r.parameters) {
      if (k == "ks") ks.insert(v);
    }
    ASSERT_FALSE(r.outputs.empty());
    for (const auto& o : r.outputs) EXPECT_EQ(fs::file_size(folder / o.name), o.bytes) << o.name;
    EXPECT_EQ(mp4Comment(folder / "rope.mp4"), r.parameterText());
    const auto chunks = image::readTextChunks(readBytes(folder / "rope_00003.png"));
    ASSERT_FALSE(chunks.empty());
    EXPECT_EQ(chunks[0].text, r.parameterText());
  }
  EXPECT_EQ(ks, (std::set<std::string>{"200", "300"}));

  // The same parameters again: the folder is replaced, not duplicated; the stills are equal
  // (the run is deterministic), and <out>/rope points at the newest run.
  ASSERT_EQ(run(common + " --set ks=300").exitCode, 0);
  EXPECT_EQ(runFolders(out), folders);
  EXPECT_TRUE(fs::is_symlink(out / "rope"));
  EXPECT_TRUE(fs::exists(out / "rope" / "run.json"));
}

TEST(RunRecord, JsonRoundTrips) {
  demos::RunRecord r;
  r.scene = "rope";
  r.parameters = {{"ks", "200"}, {"integrator", "rk4"}};
  r.settings = {"ks=200"};
  r.width = 320;
  r.height = 180;
  r.fps = 30;
  r.frames = 9;
  r.seconds = 0.3;
  r.seed = 7;
  r.stateHash = 0xfedcba9876543210ull;
  r.outputs = {{"rope.mp4", 1234}};
  r.stills = {{3, 0.1}};
  const demos::RunRecord back = demos::RunRecord::fromJson(r.toJson());
  EXPECT_EQ(back.parameters, r.parameters);
  EXPECT_EQ(back.stateHash, r.stateHash);
  EXPECT_EQ(back.seed, r.seed);
  EXPECT_EQ(back.key(), r.key());
  EXPECT_EQ(back.outputs[0].bytes, 1234u);
  r.parameters[0].second = "201";
  EXPECT_NE(back.key(), r.key()) << "a changed parameter gives another folder";
}

}  // namespace
}  // namespace opensim
