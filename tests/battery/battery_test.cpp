// The bad-input battery (issue 13): the program run on hostile and careless input. Every
// case asserts the exit code, that each message on stderr starts with "opensim:", no crash
// (no signal), no hang (a time limit), and that no file in the case's folder changed unless
// the case is meant to write one (no good file lost, no half-written file under any name).
#include <gtest/gtest.h>
#include <sys/mount.h>
// ChildOptions{.field = ...} names only the fields a case changes.
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#include <sys/stat.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <map>
#include <sstream>
#include <thread>

#include "image/image.h"
#include "tests/battery/child_process.h"
#include "tests/render/video_decode.h"

namespace fs = std::filesystem;
using opensim::battery::ChildOptions;
using opensim::battery::ChildResult;
using opensim::battery::runProgram;
namespace img = opensim::image;

namespace {

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}
void writeText(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

// Every entry under dir (links and special files by kind) with its bytes.
std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> files;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::end(it);
       it.increment(ec)) {
    const auto status = it->symlink_status();
    const std::string name = it->path().lexically_relative(dir).string();  // links kept
    if (fs::is_symlink(status))
      files[name] = "link:" + fs::read_symlink(it->path()).string();
    else if (fs::is_regular_file(status))
      files[name] = read(it->path());
    else if (fs::is_directory(status))
      files[name] = "dir";
    else
      files[name] = "special";
  }
  return files;
}

// Each stderr line is an "opensim:" message (progress lines too).
void expectPrefixed(const std::string& err, const std::string& label) {
  std::istringstream lines(err);
  for (std::string line; std::getline(lines, line);) {
    if (line.empty()) continue;
    EXPECT_EQ(line.rfind("opensim:", 0), 0u) << label << ": stderr line '" << line << "'";
  }
}

img::Image picture(int w, int h, int shift) {
  img::Image im(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      auto* p = im.pixel(x, y);
      p[0] = static_cast<std::uint8_t>((x * 7 + shift) & 255),
      p[1] = static_cast<std::uint8_t>(y * 9);
      p[2] = static_cast<std::uint8_t>((x + y) * 3), p[3] = 255;
    }
  return im;
}

// A PNG header claiming 16000 x 16000 pixels: tiny on disk, 1 GB decoded.
std::string hugePngHeader() {
  std::string s("\x89PNG\r\n\x1a\n", 8);
  const auto be32 = [&](unsigned v) {
    for (int i = 3; i >= 0; --i) s += static_cast<char>((v >> (8 * i)) & 255);
  };
  be32(13);
  s += "IHDR";
  be32(16000), be32(16000);
  s += std::string("\x08\x06\x00\x00\x00", 5);
  be32(0);  // CRC (stb_image does not check it)
  return s + std::string(64, '\0');
}

struct Battery : ::testing::Test {
  static fs::path root;
  static void SetUpTestSuite() {
    char name[] = "/tmp/opensim_battery_XXXXXX";
    root = ::mkdtemp(name);
    img::writePngAtomic(root / "a.png", picture(32, 24, 0));
    img::writePngAtomic(root / "b.png", picture(32, 24, 40));
    img::writePngAtomic(root / "c.png", picture(16, 24, 0));
    img::writePngAtomic(root / "sentinel.png", picture(8, 8, 1));
    writeText(root / "text.txt", "not an image\n");
    writeText(root / "huge.png", hugePngHeader());
    fs::create_directories(root / "empty1");
    fs::create_directories(root / "empty2");
    fs::create_directories(root / "expected");
    fs::create_directories(root / "actual");
    img::writePngAtomic(root / "expected" / "x.png", picture(32, 24, 0));
    img::writePngAtomic(root / "actual" / "x.png", picture(32, 24, 0));
    ::mkfifo((root / "fifo").c_str(), 0644);
    fs::create_symlink(root / "sentinel.png", root / "link.png");
  }
  static void TearDownTestSuite() { fs::remove_all(root); }
};
fs::path Battery::root;

struct Case {
  std::string name;
  std::vector<std::string> args;  // "{D}" is the battery folder
  int exit;
  std::string says;  // expected in stderr (or stdout for exit 0 and 1)
};

std::vector<std::string> expand(const std::vector<std::string>& args, const fs::path& root) {
  std::vector<std::string> out;
  for (std::string a : args) {
    for (size_t at; (at = a.find("{D}")) != std::string::npos;) a.replace(at, 3, root.string());
    out.push_back(a);
  }
  return out;
}

std::vector<Case> optionCases() {
  const std::vector<std::string> r{"render", "charges",  "--out", "{D}/out",   "--width",
                                   "64",     "--height", "48",    "--seconds", "0.1"};
  const auto render = [&](std::vector<std::string> extra) {
    std::vector<std::string> a = r;
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  };
  const auto rope = [](std::vector<std::string> extra) {
    std::vector<std::string> a{"render", "rope", "--out", "{D}/out", "--seconds", "0.1"};
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  };
  const auto cmp = [](std::vector<std::string> extra) {
    std::vector<std::string> a{"compare", "{D}/a.png", "{D}/b.png"};
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  };
  return {
      {"NoCommand", {}, 2, "opensim:"},
      {"UnknownCommand", {"rendr"}, 2, "unknown command 'rendr'"},
      {"UnknownOption", {"render", "charges", "--colour"}, 2, "--colour"},
      {"RenderWithoutDemo", {"render"}, 2, "demos"},
      {"UnknownDemo", {"render", "nosuchdemo", "--out", "{D}/out"}, 2, "nosuchdemo"},
      {"WidthNotANumber", render({"--width", "abc"}), 2, "'abc' is not a number"},
      {"WidthTooSmall", render({"--width", "15"}), 2, "out of range"},
      {"WidthTooLarge", render({"--width", "8193"}), 2, "out of range"},
      {"WidthOdd", {"render", "charges", "--out", "{D}/out", "--width", "101"}, 2, "even"},
      {"HeightOdd", {"render", "charges", "--out", "{D}/out", "--height", "51"}, 2, "even"},
      {"HeightZero", render({"--height", "0"}), 2, "out of range"},
      {"WidthFraction", render({"--width", "64.5"}), 2, "whole number"},
      {"FpsZero", render({"--fps", "0"}), 2, "out of range"},
      {"FpsFraction", render({"--fps", "1.5"}), 2, "whole number"},
      {"SecondsNaN", render({"--seconds", "nan"}), 2, "not a number"},
      {"SecondsInf", render({"--seconds", "inf"}), 2, "not a number"},
      {"SecondsNegative", render({"--seconds", "-1"}), 2, "out of range"},
      {"SecondsHuge", render({"--seconds", "1e400"}), 2, "out of range"},
      {"SecondsTooLong", render({"--seconds", "3601"}), 2, "out of range"},
      {"SamplesTooMany", render({"--samples", "17"}), 2, "out of range"},
      {"StillsNaN", render({"--stills", "nan"}), 2, "--stills"},
      {"StillsInf", render({"--stills", "0,inf"}), 2, "--stills"},
      {"StillsPastTheEnd", render({"--stills", "1e300"}), 2, "after the end"},
      {"StillsNegative", render({"--stills", "-1"}), 2, "--stills"},
      {"StillsText", render({"--stills", "0,abc"}), 2, "--stills"},
      {"ShowUnknown", render({"--show", "sparkles"}), 2, "sparkles"},
      {"SetNotANumber", rope({"--set", "ks=abc"}), 2, "not a number"},
      {"SetNaN", rope({"--set", "ks=nan"}), 2, "not a number"},
      {"SetInf", rope({"--set", "ks=inf"}), 2, "not a number"},
      {"SetOutOfRange", rope({"--set", "ks=1e9"}), 2, "out of range"},
      {"SetUnknownKey", rope({"--set", "colour=1"}), 2, "colour"},
      {"SetNoEquals", rope({"--set", "ks"}), 2, "key=value"},
      {"SetBadIntegrator", rope({"--set", "integrator=magic"}), 2, "magic"},
      {"SetDtZero", rope({"--set", "dt=0"}), 2, "out of range"},
      {"ToleranceZero", rope({"--tolerance", "0"}), 2, "--tolerance"},
      {"ToleranceNaN", rope({"--tolerance", "nan"}), 2, "--tolerance"},
      {"ToleranceOtherDemo", rope({"--tolerance", "cloth=1e-3"}), 2, "not being rendered"},
      {"WaterBorderParticle",
       {"render", "water", "--out", "{D}/out", "--seconds", "0.1", "--set", "particle=31"},
       2,
       "border"},
      {"ShadersMissing", render({"--shaders", "{D}/no_shaders"}), 2, "opensim:"},
      {"OutIsAFile",
       {"render", "charges", "--out", "{D}/text.txt", "--seconds", "0.1", "--width", "64",
        "--height", "48"},
       2,
       "opensim:"},
      {"ListUnknownDemo", {"list", "--params", "nosuch"}, 2, "nosuch"},
      {"CompareMissingExpected", {"compare", "{D}/none.png", "{D}/b.png"}, 2, "none.png"},
      {"CompareMissingActual", {"compare", "{D}/a.png", "{D}/none.png"}, 2, "none.png"},
      {"CompareSizesDiffer", {"compare", "{D}/a.png", "{D}/c.png"}, 2, "sizes differ"},
      {"CompareNotAnImage", {"compare", "{D}/a.png", "{D}/text.txt"}, 2, "not a readable image"},
      {"CompareFolderAndFile", {"compare", "{D}/expected", "{D}/a.png"}, 2, "folder"},
      {"CompareEmptyFolders", {"compare", "{D}/empty1", "{D}/empty2"}, 2, "no images"},
      {"CompareHugeImage", {"compare", "{D}/huge.png", "{D}/huge.png"}, 2, "over the limit"},
      {"CompareSame", {"compare", "{D}/a.png", "{D}/a.png"}, 0, "PASS"},
      {"CompareDiffer", cmp({}), 1, "FAIL"},
      {"CompareFoldersMatch", {"compare", "{D}/expected", "{D}/actual"}, 0, "1 match"},
      {"CompareJson", cmp({"--json"}), 1, "\"verdict\""},
      {"PpdHuge", cmp({"--metric", "flip", "--ppd", "1e11"}), 2, "--ppd"},
      {"PpdHuger", cmp({"--metric", "flip", "--ppd", "1e300"}), 2, "--ppd"},
      {"PpdSlow", cmp({"--metric", "flip", "--ppd", "1e9"}), 2, "--ppd"},
      {"PpdNaN", cmp({"--metric", "flip", "--ppd", "nan"}), 2, "--ppd"},
      {"PpdZero", cmp({"--metric", "flip", "--ppd", "0"}), 2, "--ppd"},
      {"PpdNegative", cmp({"--metric", "flip", "--ppd", "-1"}), 2, "--ppd"},
      {"ThresholdNaN", cmp({"--metric", "flip", "--threshold", "nan"}), 2, "--threshold"},
      {"AmplifyNaN", cmp({"--amplify", "nan"}), 2, "--amplify"},
      {"AmplifyInf", cmp({"--amplify", "inf"}), 2, "--amplify"},
      {"FailNegative", cmp({"--fail", "-1"}), 2, "--fail"},
      {"FailPercentOver", cmp({"--failpercent", "101"}), 2, "--failpercent"},
      {"AllowFailuresFraction", cmp({"--allowfailures", "1.5"}), 2, "--allowfailures"},
      {"MetricUnknown", cmp({"--metric", "psnr"}), 2, "--metric"},
      {"DiffOntoDevNull", cmp({"--diff", "/dev/null"}), 2, "a device"},
      {"DiffOntoFifo", cmp({"--diff", "{D}/fifo"}), 2, "a fifo"},
      {"DiffOntoLink", cmp({"--diff", "{D}/link.png"}), 2, "a symbolic link"},
      {"DiffOntoFolder", cmp({"--diff", "{D}/empty1"}), 2, "a folder"},
      {"DiffIntoMissingFolder", cmp({"--diff", "{D}/nowhere/d.png"}), 2, "nowhere"},
      {"ReportOntoFile", cmp({"--report", "{D}/text.txt"}), 2, "text.txt"},
  };
}

class OptionCase : public Battery, public ::testing::WithParamInterface<Case> {};

TEST_P(OptionCase, FailsCleanlyAndChangesNothing) {
  const Case& c = GetParam();
  const auto before = snapshot(root);
  const ChildResult r = runProgram(expand(c.args, root), {.timeoutSeconds = 60});
  EXPECT_FALSE(r.timedOut) << c.name << " hung";
  EXPECT_EQ(r.signal, 0) << c.name << " crashed with signal " << r.signal << "\n" << r.err;
  EXPECT_EQ(r.exitCode, c.exit) << c.name << "\nstdout: " << r.out << "\nstderr: " << r.err;
  if (c.exit == 2) {
    EXPECT_FALSE(r.err.empty()) << c.name;
  }
  EXPECT_NE((c.exit == 2 ? r.err : r.out + r.err).find(c.says), std::string::npos)
      << c.name << ": expected '" << c.says << "'\nstdout: " << r.out << "\nstderr: " << r.err;
  expectPrefixed(r.err, c.name);
  EXPECT_EQ(snapshot(root), before) << c.name << " changed the folder";
  EXPECT_LT(r.seconds, 30) << c.name << " took " << r.seconds << " s";
}

INSTANTIATE_TEST_SUITE_P(Battery, OptionCase, ::testing::ValuesIn(optionCases()),
                         [](const auto& test) { return test.param.name; });

// --- Cases with a file system, assets, signals or two runs --------------------------------

std::vector<std::string> smallRender(const std::string& demo, const fs::path& out,
                                     const std::string& seconds = "0.2") {
  return {"render",   demo, "--out",     out.string(), "--width",  "64",
          "--height", "48", "--seconds", seconds,      "--stills", "0"};
}

TEST_F(Battery, ListJsonAndVersion) {
  ChildResult r = runProgram({"list", "--json"});
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.out.rfind("[", 0), 0u) << r.out;
  EXPECT_NE(r.out.find("\"name\": \"charges\""), std::string::npos);
  r = runProgram({"--version"});
  EXPECT_EQ(r.exitCode, 0);
  EXPECT_NE(r.out.find("opensim "), std::string::npos);
}

TEST_F(Battery, NoEscapesWithoutATerminal) {
  // Progress goes to a pipe here: plain "opensim:" lines, no cursor or colour escapes, and
  // the same with TERM=dumb and NO_COLOR.
  for (const std::vector<std::string>& env :
       {std::vector<std::string>{}, {"TERM=dumb"}, {"NO_COLOR=1"}}) {
    const fs::path out = root / "escapes";
    const ChildResult r = runProgram(smallRender("charges", out), {.environment = env});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.err.find('\033'), std::string::npos) << r.err;
    EXPECT_EQ((r.out + r.err).find('\r'), std::string::npos);
    expectPrefixed(r.err, "progress");
    fs::remove_all(out);
  }
}

TEST_F(Battery, QuietPrintsNothingOnSuccess) {
  const fs::path out = root / "quiet";
  const ChildResult r = runProgram({"-q", "render", "charges", "--out", out.string(), "--width",
                                    "64", "--height", "48", "--seconds", "0.1"});
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.out + r.err, "");
  fs::remove_all(out);
}

// A folder the test fills up: a small tmpfs when mount works (root), else a file size limit.
struct FullDisk {
  fs::path dir;
  bool mounted = false;
  explicit FullDisk(const fs::path& at) : dir(at) {
    fs::create_directories(dir);
    mounted = ::mount("tmpfs", dir.c_str(), "tmpfs", 0, "size=1m") == 0;
  }
  ~FullDisk() {
    if (mounted) ::umount2(dir.c_str(), MNT_DETACH);
    fs::remove_all(dir);
  }
  // Fills what is left (tmpfs) or returns the limit to run the child under.
  long fill() {
    if (!mounted) return 4096;
    std::ofstream f(dir / "filler", std::ios::binary);
    const std::string block(4096, 'x');
    while (f.write(block.data(), block.size())) {
    }
    return -1;
  }
};

TEST_F(Battery, FullDiskKeepsTheGoodRenderAndSaysSo) {
  FullDisk disk(root / "full_render");
  const fs::path out = disk.dir / "renders";
  ChildResult r = runProgram(smallRender("charges", out, "0.1"));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto good = snapshot(out);
  // The run's folder is charges-<hash of its parameters>; `charges` links to it.
  ASSERT_TRUE(good.count("charges") && good.at("charges").rfind("link:charges-", 0) == 0)
      << (good.count("charges") ? good.at("charges") : "no charges entry");
  const std::string run = good.at("charges").substr(5);
  ASSERT_TRUE(good.count(run + "/charges.mp4") && good.count(run + "/charges_00000.png") &&
              good.count("index.html"));
  const long limit = disk.fill();
  r = runProgram(smallRender("charges", out, "0.1"), {.fileSizeLimit = limit});
  EXPECT_NE(r.exitCode, 0) << "a full disk reported success\n" << r.out << r.err;
  EXPECT_EQ(r.signal, 0);
  EXPECT_TRUE(r.err.find("No space left") != std::string::npos ||
              r.err.find("File too large") != std::string::npos)
      << r.err;
  expectPrefixed(r.err, "full disk");
  // The catalogue (runs.sqlite and its WAL) is a database SQLite keeps consistent itself;
  // every other file must be as it was.
  auto after = snapshot(out), before = good;
  for (auto* files : {&after, &before})
    std::erase_if(*files, [](const auto& f) { return f.first.rfind("runs.sqlite", 0) == 0; });
  EXPECT_EQ(after, before) << "a good file was lost or a partial one left";
}

TEST_F(Battery, FullDiskCompareDiffKeepsTheOldDiff) {
  FullDisk disk(root / "full_diff");
  img::writePngAtomic(disk.dir / "diff.png", picture(8, 8, 3));
  const std::string old = read(disk.dir / "diff.png");
  const long limit = disk.fill();
  const ChildResult r = runProgram({"compare", (root / "a.png").string(), (root / "b.png").string(),
                                    "--diff", (disk.dir / "diff.png").string()},
                                   {.fileSizeLimit = limit});
  EXPECT_EQ(r.exitCode, 2) << r.out << r.err;
  expectPrefixed(r.err, "full diff");
  EXPECT_EQ(read(disk.dir / "diff.png"), old);
  size_t entries = 0;
  for ([[maybe_unused]] auto& e : fs::directory_iterator(disk.dir)) ++entries;
  EXPECT_EQ(entries, disk.mounted ? 2u : 1u);  // diff.png (and the filler): no temporary
}

TEST_F(Battery, FullDiskReportKeepsTheOldPage) {
  FullDisk disk(root / "full_report");
  fs::create_directories(disk.dir / "report");
  writeText(disk.dir / "report" / "index.html", "<p>old report</p>");
  const long limit = disk.fill();
  const ChildResult r = runProgram({"compare", (root / "a.png").string(), (root / "b.png").string(),
                                    "--report", (disk.dir / "report").string()},
                                   {.fileSizeLimit = limit});
  EXPECT_EQ(r.exitCode, 2) << r.out << r.err;
  EXPECT_EQ(read(disk.dir / "report" / "index.html"), "<p>old report</p>");
}

// An interrupted re-render keeps the previous complete video and index entry.
void interruptedRerender(int signalNumber, int expectedExit) {
  const fs::path out = Battery::root / ("interrupt_" + std::to_string(signalNumber));
  ChildResult r = runProgram(smallRender("rope", out, "0.5"));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const std::string video = read(out / "rope" / "rope.mp4");
  const std::string index = read(out / "index.html");
  ASSERT_NE(index.find("rope.mp4"), std::string::npos);
  // Long enough to be interrupted mid-run; the signal comes with the first progress line.
  std::vector<std::string> args = smallRender("rope", out, "60");
  r = runProgram(
      args, {.timeoutSeconds = 60, .sendSignal = signalNumber, .signalWhen = "opensim: rope: "});
  EXPECT_EQ(r.exitCode, expectedExit) << r.err;
  EXPECT_FALSE(r.timedOut);
  expectPrefixed(r.err, "interrupt");
  EXPECT_EQ(read(out / "rope" / "rope.mp4"), video) << "the previous video was replaced";
  EXPECT_NE(read(out / "index.html").find("rope.mp4"), std::string::npos)
      << "the index dropped the video";
  for (auto& e : fs::directory_iterator(out / "rope"))
    EXPECT_EQ(e.path().filename().string().find("partial"), std::string::npos) << e.path();
  fs::remove_all(out);
}

TEST_F(Battery, SigintKeepsThePreviousVideoAndExits130) {
  interruptedRerender(SIGINT, 130);
}
TEST_F(Battery, SigtermKeepsThePreviousVideoAndExits143) {
  interruptedRerender(SIGTERM, 143);
}

TEST_F(Battery, SigintWithinOneLongFrameIsHonouredBetweenSubSteps) {
  // reconstruction at dt = 1e-6 and timelapse 100: millions of sub-steps in the first frame.
  const fs::path out = root / "substeps";
  const auto started = std::chrono::steady_clock::now();
  std::thread([] {}).join();
  const ChildResult r = runProgram(
      {"render", "reconstruction", "--out", out.string(), "--width", "64", "--height", "48",
       "--seconds", "1", "--set", "dt=1e-6", "--set", "timelapse=100"},
      {.timeoutSeconds = 60, .sendSignal = SIGINT, .signalWhen = "opensim: reconstruction: 0/"});
  EXPECT_EQ(r.exitCode, 130) << r.err;
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count(), 40);
  EXPECT_FALSE(fs::exists(out / "reconstruction" / "reconstruction.mp4"));
  fs::remove_all(out);
}

TEST_F(Battery, TwoRendersIntoOneFolderBothLeaveAPlayableVideo) {
  const fs::path out = root / "concurrent";
  ChildResult a, b;
  std::thread ta([&] { a = runProgram(smallRender("charges", out, "0.3")); });
  std::thread tb([&] { b = runProgram(smallRender("charges", out, "0.3")); });
  ta.join(), tb.join();
  EXPECT_EQ(a.exitCode, 0) << a.err;
  EXPECT_EQ(b.exitCode, 0) << b.err;
  const auto video = opensim::render::testing::decodeVideo(out / "charges" / "charges.mp4");
  EXPECT_EQ(video.frames.size(), 9u);
  for (auto& e : fs::directory_iterator(out / "charges"))
    EXPECT_EQ(e.path().filename().string().find("partial"), std::string::npos) << e.path();
  fs::remove_all(out);
}

TEST_F(Battery, ASymlinkPlantedAtAnOutputIsNeverFollowed) {
  const fs::path out = root / "planted";
  // A first render makes the run folder (charges-<hash>); a link is then planted in it.
  ASSERT_EQ(runProgram(smallRender("charges", out, "0.1")).exitCode, 0);
  writeText(root / "victim.txt", "precious");
  const fs::path run = out / fs::read_symlink(out / "charges");
  fs::remove(run / "charges.mp4");
  fs::create_symlink(root / "victim.txt", run / "charges.mp4");
  // The re-render writes into a fresh folder and swaps it in: the link is never written
  // through, and the run's video is a regular file again.
  const ChildResult r = runProgram(smallRender("charges", out, "0.1"));
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(read(root / "victim.txt"), "precious");
  EXPECT_TRUE(fs::is_regular_file(fs::symlink_status(run / "charges.mp4")));
  fs::remove_all(out);
  fs::remove(root / "victim.txt");
}

// Assets with one file replaced, through $OPENSIM_ASSETS.
fs::path assetsWith(const std::string& relative, const std::string& content) {
  const fs::path dir =
      Battery::root / ("assets_" + std::to_string(std::hash<std::string>{}(relative + content)));
  fs::remove_all(dir);
  fs::copy(OPENSIM_ASSETS_DIR, dir, fs::copy_options::recursive);
  writeText(dir / relative, content);
  return dir;
}

std::string editedAse(const std::string& from, const std::string& to) {
  std::string text = read(fs::path(OPENSIM_ASSETS_DIR) / "meshes" / "cloth_grid.ase");
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

void expectAssetError(const fs::path& assets, const std::string& demo, const std::string& says) {
  const fs::path out = Battery::root / "asset_out";
  fs::remove_all(out);
  const ChildResult r =
      runProgram(smallRender(demo, out, "0.1"),
                 {.timeoutSeconds = 30, .environment = {"OPENSIM_ASSETS=" + assets.string()}});
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_EQ(r.signal, 0);
  EXPECT_NE(r.err.find(says), std::string::npos) << r.err;
  expectPrefixed(r.err, demo);
  EXPECT_FALSE(fs::exists(out)) << "wrote files before failing";
  EXPECT_LT(r.seconds, 20);
  fs::remove_all(assets);
}

TEST_F(Battery, AseVertexIndexFarPastItsCountIsAnErrorNamingTheLine) {
  expectAssetError(assetsWith("meshes/cloth_grid.ase",
                              editedAse("*MESH_VERTEX 1\t", "*MESH_VERTEX 2000000000000\t")),
                   "cloth", "line");
}

TEST_F(Battery, AseNaNCoordinateIsAnError) {
  const std::string text = read(fs::path(OPENSIM_ASSETS_DIR) / "meshes" / "cloth_grid.ase");
  const size_t line = text.find("*MESH_VERTEX");
  const size_t end = text.find('\n', line);
  std::string edited = text;
  edited.replace(line, end - line, "*MESH_VERTEX 0 nan 0 0");
  expectAssetError(assetsWith("meshes/cloth_grid.ase", edited), "cloth", "cloth_grid.ase");
}

TEST_F(Battery, AnOversizedTextureIsAnErrorNamingTheFile) {
  expectAssetError(assetsWith("textures/fire_sprite.png", hugePngHeader()), "explosion",
                   "fire_sprite.png");
}

TEST_F(Battery, AnUnreadableTextureIsAnErrorBeforeAnythingIsWritten) {
  expectAssetError(assetsWith("textures/water.png", "not a png"), "water", "water.png");
}

// An in-range setting the chosen explicit method cannot hold (Euler grows on a stiff spring
// at any step) stops at the step with a message naming the particle, the time and the
// parameters, before drawing the diverged state; it once exited 0 with exploded frames.
TEST_F(Battery, DivergenceStopsAtTheStepNamingParticleTimeAndParameters) {
  const fs::path out = root / "diverge";
  const ChildResult r =
      runProgram({"render", "rope", "--out", out.string(), "--width", "64", "--height", "48",
                  "--seconds", "8", "--set", "ks=500", "--set", "integrator=euler"});
  EXPECT_NE(r.exitCode, 0) << "exploded frames reported as success\n" << r.err;
  EXPECT_NE(r.err.find("particle"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("parameters: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("ks=500"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("draw"), std::string::npos) << "a drawing error: " << r.err;
  expectPrefixed(r.err, "diverge");
  fs::remove_all(out);
}

}  // namespace
