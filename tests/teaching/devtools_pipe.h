// Headless Chromium driven through its DevTools protocol over a pipe (--remote-debugging-pipe:
// the browser reads JSON commands on fd 3 and writes replies and events on fd 4, each
// message ending in a NUL byte). No port is opened.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace opensim::testing {

class HeadlessChromium {
 public:
  HeadlessChromium();  // throws std::runtime_error if chromium cannot start
  ~HeadlessChromium();
  HeadlessChromium(const HeadlessChromium&) = delete;
  HeadlessChromium& operator=(const HeadlessChromium&) = delete;

  // Sends a command (to the attached page when sessionId is set) and waits for its reply;
  // events that arrive meanwhile are kept in events(). Throws on a protocol error or timeout.
  nlohmann::json call(const std::string& method,
                      const nlohmann::json& params = nlohmann::json::object(), bool toPage = true);
  // Waits until an event of this name arrives (or the timeout passes: returns false).
  bool waitFor(const std::string& method, double seconds);
  // Opens a page and attaches to it; later calls go to it.
  void openPage();
  const std::vector<nlohmann::json>& events() const { return events_; }

 private:
  nlohmann::json readMessage(double seconds);
  int pid_ = -1, toBrowser_ = -1, fromBrowser_ = -1, nextId_ = 1;
  // Its own profile folder, removed when the browser has exited.
  std::filesystem::path profile_ =
      std::filesystem::temp_directory_path() / ("opensim_chromium_" + std::to_string(::getpid()));
  std::string buffer_, sessionId_;
  std::vector<nlohmann::json> events_;
};

}  // namespace opensim::testing
