// Comparing two folders of images, paired by their path relative to each folder.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "image/compare.h"

namespace opensim::image {

struct FolderEntry {
  enum class Status {
    Compared,         // both present and readable: see result
    MissingInActual,  // in the expected folder only
    ExtraInActual,    // in the actual folder only
    Error,            // unreadable, not an image, or of another size: see error
  };
  std::string name;  // relative path, '/'-separated, e.g. "fountain/t2.png"
  Status status = Status::Compared;
  std::filesystem::path expected, actual;  // expected: the alternate used (or tried first)
  std::optional<CompareResult> result;
  std::string error;
  int alternate = 0;   // 0 for name.png, k for name.k.png
  int alternates = 1;  // how many expected files existed for this name

  bool matched() const { return status == Status::Compared && result && result->passed(); }
};

struct FolderComparison {
  std::vector<FolderEntry> entries;  // sorted by name
  int matched = 0, differing = 0, missing = 0, extra = 0, errors = 0;

  bool allMatch() const { return differing + missing + extra + errors == 0; }
  // 0 when everything matches, 2 when any file could not be compared, 1 otherwise
  // (differences, and files present on one side only, are differences, not errors).
  // Two folders without a single image are an error (2), not a match: nothing was checked.
  int exitCode() const { return errors > 0 || entries.empty() ? 2 : allMatch() ? 0 : 1; }
  std::string summary() const;
};

// Image files are .png, .jpg, .jpeg, .bmp and .tga, searched recursively. In the expected
// folder, name.1.png, name.2.png, ... beside name.png are its alternates (see
// compareWithAlternates), not entries of their own. Throws ImageError naming the folder
// when either path is not a folder.
FolderComparison compareFolders(const std::filesystem::path& expectedDir,
                                const std::filesystem::path& actualDir,
                                const CompareOptions& options = {});

}  // namespace opensim::image
