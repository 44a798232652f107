// Shared by the fuzz targets: the APIs under test read files, so each input is written to a
// file in a private temporary folder (on /dev/shm when there is one) and read back there.
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <streambuf>
#include <string>
#include <string_view>

namespace opensim::fuzz {

// A folder made once per process and removed at exit.
inline const std::filesystem::path& scratchDir() {
  static const std::filesystem::path dir = [] {
    const std::filesystem::path base = std::filesystem::is_directory("/dev/shm")
                                           ? "/dev/shm"
                                           : std::filesystem::temp_directory_path();
    std::string name = (base / "opensim-fuzz-XXXXXX").string();
    if (!::mkdtemp(name.data())) throw std::runtime_error("cannot make " + name);
    std::atexit([] { std::filesystem::remove_all(scratchDir()); });
    return std::filesystem::path(name);
  }();
  return dir;
}

// Writes bytes to scratchDir()/name and returns that path.
inline std::filesystem::path writeInput(const std::string& name, std::string_view bytes) {
  const std::filesystem::path path = scratchDir() / name;
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return path;
}

inline std::string_view asText(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

// The project's messages for bad input are the point of an error path, not the fuzzer's
// output: silence std::cout and std::cerr (sanitizer reports write to fd 2 directly).
inline void silenceStreams() {
  struct Null : std::streambuf {
    int overflow(int c) override { return c; }
  };
  static Null null;
  std::cout.rdbuf(&null);
  std::cerr.rdbuf(&null);
}

}  // namespace opensim::fuzz
