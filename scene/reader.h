// A parameter dictionary over one TOML table of a scene: every value is read through its
// KeySpec (schema.h), so a missing key takes its documented default and a wrong type or an
// out-of-range value is an error at the value's file:line:column. Keys the spec does not
// list are reported by finish(), with the nearest valid one. Numbers may be written as
// expressions of the scene's [params] ("2*ks"), evaluated once at load.
#pragma once

#include <toml++/toml.h>

#include <Eigen/Core>
#include <deque>
#include <map>
#include <string>
#include <vector>

#include "scene/diagnostics.h"
#include "scene/schema.h"
#include "sim/keyframes.h"

namespace opensim::scene {

// A key as read, for `list --params` and --set: its dotted name, spec and value.
struct ReadKey {
  std::string dotted;
  KeySpec spec;
  std::string value;  // as text
};

// What every reader of one scene shares: the errors, the [params] values, what was read.
struct ReadContext {
  Diagnostics diagnostics;
  std::map<std::string, double> params;
  std::map<std::string, std::string> words;  // the [params] with `choices`: their words
  std::vector<ReadKey> read;
  std::vector<std::string> files;  // in the order read (an included file first)
};

Place placeOf(const toml::node& node);

class Reader {
 public:
  Reader(ReadContext& context, const toml::table& table, std::string path, Keys keys);

  double number(const std::string& key);
  int integer(const std::string& key);
  bool flag(const std::string& key);
  // String or Choice; a Choice written as the name of a word parameter takes its word.
  std::string text(const std::string& key);
  Eigen::Vector3d vec3(const std::string& key);
  Eigen::Vector4d color(const std::string& key);
  std::vector<int> integers(const std::string& key);
  std::vector<double> numbers(const std::string& key);
  std::vector<Eigen::Vector3d> points(const std::string& key);
  std::vector<Eigen::Vector4d> colors(const std::string& key);
  std::vector<std::string> strings(const std::string& key);
  // A key the schema marks `animated`: a constant as number()/vec3() read it, or keyframes.
  sim::Keyframes<double> track(const std::string& key);
  sim::Keyframes<Eigen::Vector3d> vec3Track(const std::string& key);
  bool has(const std::string& key) const { return table_.contains(key); }

  // Reports an error at the key's value (or at the table when the key is absent).
  void error(const std::string& key, const std::string& message);
  // Reports every key present in the table that the spec does not list.
  void finish();

  const std::string& path() const { return path_; }
  const toml::table& table() const { return table_; }
  ReadContext& context() { return context_; }

 private:
  const KeySpec& spec(const std::string& key) const;  // a key the code reads must be listed
  // The key's node, or the node parsed from its default; null (after an error) when absent
  // and required.
  const toml::node* node(const std::string& key);
  bool toNumber(const std::string& key, const toml::node& n, double& out);
  bool inRange(const std::string& key, double value);
  void record(const std::string& key, std::string value);
  // The keyframes of an animated key, `width` values after each time; false when the key
  // holds a plain value (nothing reported) or after an error (`failed`, reported).
  bool keyframes(const std::string& key, size_t width,
                 std::vector<std::pair<double, std::vector<double>>>& keys,
                 sim::Keyframes<double>::Interpolation& how, bool& failed);

  ReadContext& context_;
  const toml::table& table_;
  std::string path_;
  Keys keys_;
  std::deque<toml::table> defaults_;  // parsed defaults, kept alive for node()
};

// A table's entries in the order they were written (toml++ keeps keys sorted; the order of
// sets and forces decides particle indices and the summation order of forces).
std::vector<std::pair<std::string, const toml::node*>> inFileOrder(const ReadContext& context,
                                                                   const toml::table& table);

}  // namespace opensim::scene
