// A test's own empty folder under the system's temporary directory, removed with its contents
// when it goes out of scope: <tmp>/opensim_<name>_<pid>_<n>. ctest runs each test in its own
// process, several at once, so the pid keeps concurrent tests apart and n the folders of one.
#pragma once

#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <string>

namespace opensim::testing {

class TempFolder {
 public:
  explicit TempFolder(const std::string& name = "test") {
    static std::atomic<int> counter{0};
    path_ =
        std::filesystem::temp_directory_path() /
        ("opensim_" + name + "_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempFolder() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempFolder(const TempFolder&) = delete;
  TempFolder& operator=(const TempFolder&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

}  // namespace opensim::testing
