#include "image/compare_folders.h"

#include <algorithm>
#include <cctype>
#include <map>
#include <set>
#include <system_error>

namespace opensim::image {

namespace {

namespace fs = std::filesystem;

bool isImageFile(const fs::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".bmp" || ext == ".tga";
}

std::set<std::string> imagesUnder(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw ImageError(dir.string() + ": not a folder");
  std::set<std::string> names;
  for (fs::recursive_directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    if (it->is_regular_file(ec) && isImageFile(it->path())) {
      names.insert(fs::relative(it->path(), dir, ec).generic_string());
    }
  }
  if (ec) throw ImageError(dir.string() + ": cannot list the folder: " + ec.message());
  return names;
}

// "a/b.3.png" -> "a/b.png" when the stem ends in ".<digits>", else "".
std::string primaryOf(const std::string& name) {
  const fs::path p(name);
  const std::string stem = p.stem().string();
  const size_t dot = stem.rfind('.');
  if (dot == std::string::npos || dot + 1 == stem.size()) return {};
  if (!std::all_of(stem.begin() + static_cast<long>(dot) + 1, stem.end(),
                   [](unsigned char c) { return std::isdigit(c); })) {
    return {};
  }
  return (p.parent_path() / (stem.substr(0, dot) + p.extension().string())).generic_string();
}

}  // namespace

std::string FolderComparison::summary() const {
  return std::to_string(entries.size()) + " files: " + std::to_string(matched) + " match, " +
         std::to_string(differing) + " differ, " + std::to_string(missing) +
         " missing from actual, " + std::to_string(extra) + " extra in actual, " +
         std::to_string(errors) + " errors";
}

FolderComparison compareFolders(const fs::path& expectedDir, const fs::path& actualDir,
                                const CompareOptions& options) {
  validate(options);
  const std::set<std::string> expectedNames = imagesUnder(expectedDir);
  const std::set<std::string> actualNames = imagesUnder(actualDir);
  std::set<std::string> primaries;
  for (const auto& n : expectedNames) {
    const std::string primary = primaryOf(n);
    if (primary.empty() || !expectedNames.count(primary)) primaries.insert(n);
  }

  FolderComparison out;
  std::map<std::string, FolderEntry> byName;
  for (const auto& name : primaries) {
    FolderEntry e;
    e.name = name;
    e.expected = expectedDir / name;
    e.actual = actualDir / name;
    if (!actualNames.count(name)) {
      e.status = FolderEntry::Status::MissingInActual;
      ++out.missing;
    } else {
      try {
        const AlternateComparison c =
            compareWithAlternates(loadImage(e.actual), e.expected, options);
        e.alternates = static_cast<int>(c.candidates.size());
        if (const CompareResult* best = c.best()) {
          e.alternate = c.closest;
          e.expected = c.candidates[static_cast<size_t>(c.closest)].path;
          e.result = *best;
          ++(e.result->passed() ? out.matched : out.differing);
        } else {
          e.status = FolderEntry::Status::Error;
          e.error = c.summary();
          ++out.errors;
        }
      } catch (const ImageError& err) {
        e.status = FolderEntry::Status::Error;
        e.error = err.what();
        ++out.errors;
      }
    }
    byName[name] = std::move(e);
  }
  for (const auto& name : actualNames) {
    if (primaries.count(name)) continue;
    FolderEntry e;
    e.name = name;
    e.actual = actualDir / name;
    e.status = FolderEntry::Status::ExtraInActual;
    ++out.extra;
    byName[name] = std::move(e);
  }
  for (auto& [name, e] : byName) out.entries.push_back(std::move(e));
  return out;
}

}  // namespace opensim::image
