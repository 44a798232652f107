// Errors in a scene file, each at its place: "FILE:LINE:COL: key: expected ...". A scene is
// read to the end and every error collected, so a user fixes them all in one go.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace opensim::scene {

struct Place {
  std::string file;  // empty for a value that came from the command line (--set)
  int line = 0, column = 0;
  std::string text() const;  // "FILE:LINE:COL", or "--set"
};

struct Diagnostic {
  Place place;
  std::string key;  // dotted, e.g. "forces.rope.ks"
  std::string message;
  std::string text() const;  // "FILE:LINE:COL: key: message"
};

class Diagnostics {
 public:
  void error(Place place, std::string key, std::string message);
  bool empty() const { return list_.empty(); }
  const std::vector<Diagnostic>& list() const { return list_; }
  std::string text() const;  // one line per error, in file order
  // Throws SceneError with every error when there is any.
  void throwIfAny() const;

 private:
  std::vector<Diagnostic> list_;
};

class SceneError : public std::invalid_argument {
 public:
  explicit SceneError(std::vector<Diagnostic> errors);
  const std::vector<Diagnostic>& errors() const { return errors_; }

 private:
  std::vector<Diagnostic> errors_;
};

// The valid name nearest to `name` (edit distance), or "" when none is close enough to be a
// plausible typo.
std::string nearest(const std::string& name, const std::vector<std::string>& valid);

}  // namespace opensim::scene
