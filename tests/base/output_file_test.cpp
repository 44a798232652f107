#include "base/output_file.h"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <thread>
#include <vector>

namespace {
namespace fs = std::filesystem;
using opensim::base::OutputError;
using opensim::base::OutputFile;
using opensim::base::writeFileAtomic;

struct Folder {
  fs::path path;
  Folder() {
    char name[] = "/tmp/opensim_base_XXXXXX";
    path = ::mkdtemp(name);
  }
  ~Folder() { fs::remove_all(path); }
};

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

size_t entries(const fs::path& dir) {
  return static_cast<size_t>(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

// Writes past `limit` bytes fail (EFBIG) while this lives: a full disk without a mount.
struct FileSizeLimit {
  rlimit old{};
  explicit FileSizeLimit(rlim_t limit) {
    std::signal(SIGXFSZ, SIG_IGN);
    getrlimit(RLIMIT_FSIZE, &old);
    rlimit lim = old;
    lim.rlim_cur = limit;
    setrlimit(RLIMIT_FSIZE, &lim);
  }
  ~FileSizeLimit() { setrlimit(RLIMIT_FSIZE, &old); }
};

TEST(OutputFile, WritesAndReplacesLeavingNoTemporary) {
  Folder dir;
  writeFileAtomic(dir.path / "a.txt", "first");
  writeFileAtomic(dir.path / "a.txt", "second");
  EXPECT_EQ(read(dir.path / "a.txt"), "second");
  EXPECT_EQ(entries(dir.path), 1u);
}

TEST(OutputFile, AFailedWriteKeepsTheOldFileAndNamesPathAndErrno) {
  Folder dir;
  writeFileAtomic(dir.path / "good.png", "complete");
  const std::string big(1 << 20, 'x');
  try {
    FileSizeLimit limit(4096);
    writeFileAtomic(dir.path / "good.png", big);
    FAIL() << "a write past the limit succeeded";
  } catch (const OutputError& e) {
    EXPECT_EQ(e.errorNumber(), EFBIG);
    EXPECT_NE(std::string(e.what()).find((dir.path / "good.png").string()), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("File too large"), std::string::npos) << e.what();
  }
  EXPECT_EQ(read(dir.path / "good.png"), "complete");
  EXPECT_EQ(entries(dir.path), 1u);  // no temporary left
}

TEST(OutputFile, WithoutCommitTheTargetIsUntouchedAndTheTemporaryGone) {
  Folder dir;
  writeFileAtomic(dir.path / "v.mp4", "old video");
  {
    OutputFile out(dir.path / "v.mp4");
    out.write("half a vid");
    EXPECT_TRUE(fs::exists(out.temporaryPath()));
    EXPECT_NE(out.temporaryPath().filename().string().find("partial"), std::string::npos);
  }
  EXPECT_EQ(read(dir.path / "v.mp4"), "old video");
  EXPECT_EQ(entries(dir.path), 1u);
}

TEST(OutputFile, TwoWritersOfOneTargetGetDistinctTemporaries) {
  Folder dir;
  OutputFile a(dir.path / "x.mp4"), b(dir.path / "x.mp4");
  EXPECT_NE(a.temporaryPath(), b.temporaryPath());
  a.write(std::string(1000, 'a'));
  b.write(std::string(10, 'b'));
  a.commit();
  b.commit();
  EXPECT_EQ(read(dir.path / "x.mp4"), std::string(10, 'b'));  // whole, never interleaved
}

TEST(OutputFile, ConcurrentWritersEachLeaveAWholeFile) {
  Folder dir;
  std::vector<std::thread> threads;
  for (int i = 0; i < 8; ++i)
    threads.emplace_back([&, i] {
      for (int k = 0; k < 20; ++k)
        writeFileAtomic(dir.path / "same.txt", std::string(5000, char('a' + i)));
    });
  for (auto& t : threads) t.join();
  const std::string text = read(dir.path / "same.txt");
  ASSERT_EQ(text.size(), 5000u);
  EXPECT_EQ(text, std::string(5000, text[0]));
  EXPECT_EQ(entries(dir.path), 1u);
}

TEST(OutputFile, RefusesToReplaceSpecialFilesAndLinks) {
  Folder dir;
  ASSERT_EQ(::mkfifo((dir.path / "fifo").c_str(), 0644), 0);
  EXPECT_THROW(writeFileAtomic(dir.path / "fifo", "x"), OutputError);
  EXPECT_TRUE(fs::is_fifo(dir.path / "fifo"));
  fs::create_directory(dir.path / "folder");
  EXPECT_THROW(writeFileAtomic(dir.path / "folder", "x"), OutputError);
  writeFileAtomic(dir.path / "target", "kept");
  fs::create_symlink(dir.path / "target", dir.path / "link");
  EXPECT_THROW(writeFileAtomic(dir.path / "link", "x"), OutputError);
  EXPECT_EQ(read(dir.path / "target"), "kept");
  EXPECT_TRUE(fs::is_symlink(dir.path / "link"));
  try {
    writeFileAtomic("/dev/null", "x");
    FAIL() << "replaced /dev/null";
  } catch (const OutputError& e) {
    EXPECT_NE(std::string(e.what()).find("a device"), std::string::npos) << e.what();
  }
  struct stat st {};
  ASSERT_EQ(::stat("/dev/null", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
}

TEST(OutputFile, AMissingFolderIsAnErrorNamingIt) {
  Folder dir;
  try {
    writeFileAtomic(dir.path / "none" / "a.txt", "x");
    FAIL();
  } catch (const OutputError& e) {
    EXPECT_EQ(e.errorNumber(), ENOENT);
    EXPECT_NE(std::string(e.what()).find("none"), std::string::npos);
  }
}

}  // namespace
