#include "tests/teaching/devtools_pipe.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <stdexcept>

namespace opensim::testing {

HeadlessChromium::HeadlessChromium() {
  int in[2], out[2];  // in: test -> browser (its fd 3); out: browser (its fd 4) -> test
  if (::pipe(in) != 0 || ::pipe(out) != 0) throw std::runtime_error("pipe failed");
  pid_ = ::fork();
  if (pid_ < 0) throw std::runtime_error("fork failed");
  if (pid_ == 0) {
    ::dup2(in[0], 3);
    ::dup2(out[1], 4);
    for (int fd : {in[0], in[1], out[0], out[1]}) {
      if (fd > 4) ::close(fd);
    }
    const int devnull = ::open("/dev/null", O_WRONLY);
    ::dup2(devnull, 1);
    ::dup2(devnull, 2);
    const std::string profile = "--user-data-dir=" + profile_.string();
    ::execlp("chromium", "chromium", "--headless", "--no-sandbox", "--disable-gpu",
             "--remote-debugging-pipe", "--autoplay-policy=no-user-gesture-required",
             "--allow-file-access-from-files", "--no-first-run", "--mute-audio", profile.c_str(),
             "about:blank", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ::close(in[0]);
  ::close(out[1]);
  toBrowser_ = in[1];
  fromBrowser_ = out[0];
}

HeadlessChromium::~HeadlessChromium() {
  if (toBrowser_ >= 0) ::close(toBrowser_);
  if (fromBrowser_ >= 0) ::close(fromBrowser_);
  if (pid_ > 0) {
    ::kill(pid_, SIGTERM);
    ::waitpid(pid_, nullptr, 0);
  }
  std::error_code ec;
  std::filesystem::remove_all(profile_, ec);  // the browser's profile, once it has exited
}

nlohmann::json HeadlessChromium::readMessage(double seconds) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  for (;;) {
    if (const size_t nul = buffer_.find('\0'); nul != std::string::npos) {
      auto message = nlohmann::json::parse(buffer_.substr(0, nul));
      buffer_.erase(0, nul + 1);
      return message;
    }
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) return nullptr;
    pollfd p{fromBrowser_, POLLIN, 0};
    if (::poll(&p, 1, int(left.count())) <= 0) continue;
    char chunk[65536];
    const ssize_t n = ::read(fromBrowser_, chunk, sizeof chunk);
    if (n <= 0) throw std::runtime_error("chromium closed the DevTools pipe");
    buffer_.append(chunk, size_t(n));
  }
}

nlohmann::json HeadlessChromium::call(const std::string& method, const nlohmann::json& params,
                                      bool toPage) {
  const int id = nextId_++;
  nlohmann::json message = {{"id", id}, {"method", method}, {"params", params}};
  if (toPage && !sessionId_.empty()) message["sessionId"] = sessionId_;
  const std::string text = message.dump() + std::string(1, '\0');
  if (::write(toBrowser_, text.data(), text.size()) != ssize_t(text.size()))
    throw std::runtime_error("cannot write to chromium");
  for (;;) {
    auto reply = readMessage(60);
    if (reply.is_null()) throw std::runtime_error(method + ": no reply from chromium in 60 s");
    if (reply.contains("id") && reply["id"] == id) {
      if (reply.contains("error")) throw std::runtime_error(method + ": " + reply["error"].dump());
      return reply["result"];
    }
    if (reply.contains("method")) events_.push_back(reply);
  }
}

bool HeadlessChromium::waitFor(const std::string& method, double seconds) {
  for (const auto& e : events_) {
    if (e["method"] == method) return true;
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < deadline) {
    auto m = readMessage(
        std::chrono::duration<double>(deadline - std::chrono::steady_clock::now()).count());
    if (m.is_null()) return false;
    if (m.contains("method")) {
      events_.push_back(m);
      if (m["method"] == method) return true;
    }
  }
  return false;
}

void HeadlessChromium::openPage() {
  const auto target = call("Target.createTarget", {{"url", "about:blank"}}, false);
  const auto attached =
      call("Target.attachToTarget", {{"targetId", target["targetId"]}, {"flatten", true}}, false);
  sessionId_ = attached["sessionId"];
}

}  // namespace opensim::testing
