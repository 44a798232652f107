// Runs the opensim program as a child process, as a user would, capturing what it prints.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

namespace opensim::testing {

struct ProgramRun {
  int exitCode;
  std::string output;  // stdout and stderr
};

inline ProgramRun run(const std::string& arguments, const std::string& environment = "") {
  const std::string command = environment + " " OPENSIM_PROGRAM " " + arguments + " 2>&1";
  FILE* pipe = ::popen(command.c_str(), "r");
  EXPECT_NE(pipe, nullptr) << command;
  std::string output;
  std::array<char, 4096> buffer{};
  while (pipe && std::fgets(buffer.data(), int(buffer.size()), pipe)) output += buffer.data();
  const int status = pipe ? ::pclose(pipe) : -1;
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
}

}  // namespace opensim::testing
