#include "base/output_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <random>

namespace opensim::base {
namespace fs = std::filesystem;

OutputError::OutputError(const fs::path& path, const std::string& what, int errorNumber)
    : std::runtime_error(path.string() + ": " + what +
                         (errorNumber ? " (" + std::string(std::strerror(errorNumber)) + ")" : "")),
      path_(path),
      errorNumber_(errorNumber) {}

void checkReplaceable(const fs::path& target) {
  struct stat st {};
  if (::lstat(target.c_str(), &st) != 0) {
    if (errno == ENOENT) return;
    throw OutputError(target, "cannot look at the file to replace", errno);
  }
  if (!S_ISREG(st.st_mode)) {
    const char* kind = S_ISDIR(st.st_mode)                          ? "a folder"
                       : S_ISLNK(st.st_mode)                        ? "a symbolic link"
                       : S_ISCHR(st.st_mode) || S_ISBLK(st.st_mode) ? "a device"
                       : S_ISFIFO(st.st_mode)                       ? "a fifo"
                                                                    : "not a regular file";
    throw OutputError(target, std::string("is ") + kind + "; only a regular file is replaced", 0);
  }
}

namespace {

std::string randomSuffix() {
  static thread_local std::mt19937_64 engine{std::random_device{}() ^
                                             (static_cast<unsigned long long>(::getpid()) << 32)};
  static const char* digits = "abcdefghijklmnopqrstuvwxyz0123456789";
  std::string s;
  for (int i = 0; i < 10; ++i) s += digits[engine() % 36];
  return s;
}

}  // namespace

OutputFile::OutputFile(fs::path target) : target_(std::move(target)) {
  checkReplaceable(target_);
  const fs::path folder = target_.has_parent_path() ? target_.parent_path() : fs::path(".");
  for (int attempt = 0; attempt < 100 && fd_ < 0; ++attempt) {
    temporary_ = folder / ("." + target_.filename().string() + ".partial-" + randomSuffix());
    fd_ = ::open(temporary_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
    if (fd_ < 0 && errno != EEXIST)
      throw OutputError(target_, "cannot create a file in " + folder.string(), errno);
  }
  if (fd_ < 0) throw OutputError(target_, "no free temporary name", EEXIST);
  struct stat st {};
  if (::fstat(fd_, &st) != 0) {
    const int e = errno;
    discard();
    throw OutputError(target_, "cannot stat the temporary", e);
  }
  device_ = st.st_dev;
  inode_ = st.st_ino;
}

OutputFile::~OutputFile() {
  if (!done_) discard();
}

void OutputFile::write(const void* data, std::size_t size) {
  if (done_) throw OutputError(target_, "write after commit", 0);
  const char* p = static_cast<const char*>(data);
  while (size > 0) {
    const ssize_t n = ::write(fd_, p, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int e = n < 0 ? errno : EIO;
      discard();
      throw OutputError(target_, "cannot write", e);
    }
    p += n;
    size -= static_cast<std::size_t>(n);
  }
}

void OutputFile::commit() {
  if (done_) throw OutputError(target_, "commit after commit or discard", 0);
  const auto failWith = [&](const std::string& what, int e) {
    discard();
    throw OutputError(target_, what, e);
  };
  if (::fsync(fd_) != 0) failWith("cannot flush to disk", errno);
  struct stat st {};
  if (::lstat(temporary_.c_str(), &st) != 0 || st.st_dev != device_ || st.st_ino != inode_)
    failWith("the temporary " + temporary_.string() + " was replaced while writing", EEXIST);
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) failWith("cannot close", errno);
  try {
    checkReplaceable(target_);
  } catch (...) {
    discard();
    throw;
  }
  if (::rename(temporary_.c_str(), target_.c_str()) != 0)
    failWith("cannot move " + temporary_.string() + " into place", errno);
  done_ = true;
  const fs::path folder = target_.has_parent_path() ? target_.parent_path() : fs::path(".");
  const int dir = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir >= 0) {  // the rename itself on disk; best effort (some file systems refuse)
    ::fsync(dir);
    ::close(dir);
  }
}

void OutputFile::discard() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  if (!done_ && !temporary_.empty()) {
    struct stat st {};
    if (::lstat(temporary_.c_str(), &st) == 0 && st.st_dev == device_ && st.st_ino == inode_)
      ::unlink(temporary_.c_str());
  }
  done_ = true;
}

void writeFileAtomic(const fs::path& target, std::string_view bytes) {
  OutputFile out(target);
  out.write(bytes);
  out.commit();
}

}  // namespace opensim::base
