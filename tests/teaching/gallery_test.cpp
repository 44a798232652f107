// The gallery page in a real browser: headless Chromium opens index.html from the output root
// (by file://, so relative links are what is tested), every video becomes playable
// (readyState >= 2), nothing is logged as an error, KaTeX typeset the equations of the notes,
// and the screenshot is not blank.
#include "app/gallery.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <thread>

#include "image/image.h"
#include "tests/program/program_run.h"
#include "tests/support/temp_folder.h"
#include "tests/teaching/devtools_pipe.h"

namespace fs = std::filesystem;
using opensim::testing::run;

namespace opensim {
namespace {

std::vector<std::uint8_t> base64Decode(const std::string& text) {
  std::vector<std::uint8_t> out;
  int bits = 0, value = 0;
  for (char c : text) {
    const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    const char* at = std::strchr(table, c);
    if (!at || c == '\0') continue;
    value = value << 6 | int(at - table);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(std::uint8_t((value >> bits) & 0xFF));
    }
  }
  return out;
}

TEST(GalleryNotes, EquationsBecomeMathAndCommandsStayCode) {
  const std::string html = demos::notesToHtml(
      "Text with $a_i^2$ inline.\n\n    f = m a_x\n\nRun it:\n\n    opensim render rope --set "
      "ks=2\n");
  EXPECT_NE(html.find("<span class=\"math\">a_i^2</span>"), std::string::npos) << html;
  EXPECT_NE(html.find("<div class=\"math display\">\\begin{gathered}f = m a_x"), std::string::npos)
      << html;
  EXPECT_NE(html.find("<pre><code>opensim render rope"), std::string::npos) << html;
}

TEST(Gallery, OpensInHeadlessChromiumWithPlayingVideosTypesetNotesAndNoErrors) {
  const testing::TempFolder temp("gallery test");  // a space, too
  const fs::path out = temp.path();
  const std::string common =
      "render rope --width 160 --height 96 --seconds 0.5 --stills 0,0.3 --out '" + out.string() +
      "'";
  ASSERT_EQ(run(common + " --set ks=200").exitCode, 0);
  ASSERT_EQ(run(common + " --set ks=400").exitCode, 0);
  ASSERT_EQ(run("render charges --width 160 --height 96 --seconds 0.5 --out '" + out.string() + "'")
                .exitCode,
            0);
  const fs::path page = out / "index.html";
  ASSERT_TRUE(fs::exists(page));
  std::ifstream in(page);
  const std::string html((std::istreambuf_iterator<char>(in)), {});
  EXPECT_EQ(std::count(html.begin(), html.end(), '\0'), 0);
  size_t videos = 0;
  for (size_t at = 0; (at = html.find("<video", at)) != std::string::npos; ++at) ++videos;
  EXPECT_EQ(videos, 3u) << "both rope runs and the charges run";

  testing::HeadlessChromium browser;
  browser.openPage();
  browser.call("Runtime.enable");
  browser.call("Log.enable");
  browser.call("Page.enable");
  browser.call("Emulation.setDeviceMetricsOverride",
               {{"width", 1280}, {"height", 900}, {"deviceScaleFactor", 1}, {"mobile", false}});
  browser.call("Page.navigate", {{"url", "file://" + page.string()}});
  ASSERT_TRUE(browser.waitFor("Page.loadEventFired", 60)) << "the page did not load";

  auto evaluate = [&](const std::string& js) {
    return browser.call("Runtime.evaluate",
                        {{"expression", js}, {"returnByValue", true}})["result"]["value"];
  };
  nlohmann::json states;
  for (int tries = 0; tries < 100; ++tries) {
    states = evaluate("Array.from(document.querySelectorAll('video')).map(v => v.readyState)");
    if (std::all_of(states.begin(), states.end(),
                    [](auto& s) { return s.template get<int>() >= 2; }))
      break;
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  ASSERT_EQ(states.size(), 3u) << states;
  for (const auto& s : states) EXPECT_GE(s.get<int>(), 2) << "video readyStates " << states;
  const auto errors =
      evaluate("Array.from(document.querySelectorAll('video')).filter(v => v.error).length");
  EXPECT_EQ(errors.get<int>(), 0);
  EXPECT_GT(evaluate("document.querySelectorAll('.katex').length").get<int>(), 2)
      << "the notes' equations typeset";
  EXPECT_EQ(evaluate("document.querySelectorAll('.katex-error').length").get<int>(), 0);
  EXPECT_EQ(
      evaluate("Array.from(document.images).filter(i => !i.complete || i.naturalWidth == 0).length")
          .get<int>(),
      0)
      << "every still loads";

  const auto shot = browser.call("Page.captureScreenshot", {{"format", "png"}});
  const auto png = base64Decode(shot["data"].get<std::string>());
  const fs::path shotFile = out / "screenshot.png";
  std::ofstream(shotFile, std::ios::binary)
      .write(reinterpret_cast<const char*>(png.data()), std::streamsize(png.size()));
  const image::Image img = image::loadImage(shotFile);
  ASSERT_EQ(img.width, 1280);
  std::set<std::uint32_t> colours;
  for (int y = 0; y < img.height; y += 7) {
    for (int x = 0; x < img.width; x += 7) {
      const std::uint8_t* p = img.pixel(x, y);
      colours.insert(std::uint32_t(p[0]) << 16 | std::uint32_t(p[1]) << 8 | p[2]);
    }
  }
  EXPECT_GT(colours.size(), 50u) << "the screenshot is not blank (" << shotFile << ")";

  for (const auto& e : browser.events()) {
    const std::string method = e["method"];
    if (method == "Runtime.exceptionThrown") ADD_FAILURE() << "page exception: " << e.dump();
    if (method == "Runtime.consoleAPICalled" && e["params"]["type"] == "error")
      ADD_FAILURE() << "console error: " << e.dump();
    if (method == "Log.entryAdded" && e["params"]["entry"]["level"] == "error")
      ADD_FAILURE() << "logged error: " << e.dump();
  }
}

}  // namespace
}  // namespace opensim
