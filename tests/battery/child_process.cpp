#include "tests/battery/child_process.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>

namespace opensim::battery {

ChildResult runProgram(const std::vector<std::string>& args, const ChildOptions& options) {
  int outPipe[2], errPipe[2];
  if (::pipe(outPipe) != 0 || ::pipe(errPipe) != 0) return {};
  const auto started = std::chrono::steady_clock::now();
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::dup2(outPipe[1], 1);
    ::dup2(errPipe[1], 2);
    ::close(outPipe[0]), ::close(errPipe[0]), ::close(outPipe[1]), ::close(errPipe[1]);
    for (const auto& e : options.environment) ::putenv(const_cast<char*>(e.c_str()));
    ::unsetenv("OPENSIM_SHADERS");
    if (options.fileSizeLimit >= 0) {
      std::signal(SIGXFSZ, SIG_IGN);  // writes past the limit then fail with EFBIG
      rlimit lim{static_cast<rlim_t>(options.fileSizeLimit),
                 static_cast<rlim_t>(options.fileSizeLimit)};
      ::setrlimit(RLIMIT_FSIZE, &lim);
    }
    std::vector<char*> argv;
    static std::string program = OPENSIM_PROGRAM;
    argv.push_back(program.data());
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(program.c_str(), argv.data());
    _exit(127);
  }
  ::close(outPipe[1]), ::close(errPipe[1]);
  ChildResult r;
  bool signalled = false, outOpen = true, errOpen = true;
  while (outOpen || errOpen) {
    pollfd fds[2] = {{outPipe[0], POLLIN, 0}, {errPipe[0], POLLIN, 0}};
    ::poll(fds, 2, 100);
    char buffer[4096];
    for (int i = 0; i < 2; ++i) {
      if (!(i == 0 ? outOpen : errOpen)) continue;
      if (fds[i].revents & (POLLIN | POLLHUP)) {
        const ssize_t n = ::read(fds[i].fd, buffer, sizeof buffer);
        if (n <= 0) {
          (i == 0 ? outOpen : errOpen) = false;
        } else {
          (i == 0 ? r.out : r.err).append(buffer, static_cast<size_t>(n));
        }
      }
    }
    if (options.sendSignal && !signalled && r.err.find(options.signalWhen) != std::string::npos) {
      ::kill(pid, options.sendSignal);
      signalled = true;
    }
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    if (elapsed > options.timeoutSeconds) {
      r.timedOut = true;
      ::kill(pid, SIGKILL);
      break;
    }
  }
  ::close(outPipe[0]), ::close(errPipe[0]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  if (WIFEXITED(status)) r.exitCode = WEXITSTATUS(status);
  if (WIFSIGNALED(status) && !r.timedOut) r.signal = WTERMSIG(status);
  return r;
}

}  // namespace opensim::battery
