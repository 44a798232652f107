// The one way OpenSIM writes a final file (PNG, MP4, HTML, JSON, CSV, reports): bytes go to a
// unique temporary beside the target, every write and the close are checked, the data is
// fsync'ed, and only then renamed over the target. A failure removes the temporary and
// throws OutputError naming the path and errno; the previous file under the target name is
// never touched. Standard library and POSIX only.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

namespace opensim::base {

// A write that failed; what() is "<path>: <what> (<strerror>)".
class OutputError : public std::runtime_error {
 public:
  OutputError(const std::filesystem::path& path, const std::string& what, int errorNumber);
  const std::filesystem::path& path() const { return path_; }
  int errorNumber() const { return errorNumber_; }

 private:
  std::filesystem::path path_;
  int errorNumber_;
};

// Throws OutputError when `target` exists and is not a regular file (a device, a folder, a
// fifo, a symbolic link): those are never replaced.
void checkReplaceable(const std::filesystem::path& target);

class OutputFile {
 public:
  // Creates ".<name>.partial-<random>" in the target's folder (O_EXCL | O_NOFOLLOW, so two
  // writers never share one and a planted link is never followed). Throws OutputError.
  explicit OutputFile(std::filesystem::path target);
  // Without commit(): the temporary is removed and the target left as it was.
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  void write(const void* data, std::size_t size);  // all of it, or OutputError
  void write(std::string_view bytes) { write(bytes.data(), bytes.size()); }
  // fsync, close, rename over the target (if still replaceable), fsync the folder.
  void commit();
  void discard();  // remove the temporary now

  const std::filesystem::path& target() const { return target_; }
  // For libraries that must open the file by name themselves (FFmpeg's MP4 muxer reopens it
  // to move the index to the front): the file exists and is ours; commit() checks it is
  // still the one created here.
  const std::filesystem::path& temporaryPath() const { return temporary_; }

 private:
  std::filesystem::path target_, temporary_;
  int fd_ = -1;
  unsigned long long device_ = 0, inode_ = 0;
  bool done_ = false;
};

// OutputFile in one call.
void writeFileAtomic(const std::filesystem::path& target, std::string_view bytes);

}  // namespace opensim::base
