// The scene format's one description: every table, every key with its type, unit, default,
// range and meaning. The reader validates against it, `opensim scene --schema` prints it as
// JSON Schema, and docs/scenes.md is generated from it (a test keeps the doc in step).
//
// Tables whose entries are named ([sets.NAME], [forces.NAME], ...) choose what they are with
// `kind`; each kind is one entry of its table's list (kinds.cpp), pbrt-v4 style: its name,
// its keys and a factory that builds it from a parameter dictionary. Adding a force is adding
// one entry there.
#pragma once

#include <limits>
#include <string>
#include <vector>

namespace opensim::scene {

enum class Type {
  Number,   // a float, or a string expression of the [params] (muParser), e.g. "2*ks"
  Integer,  // a whole number (expressions allowed, must evaluate to a whole number)
  Bool,
  String,    // free text, a file name or an expression of particle variables
  Choice,    // one of `choices`
  Vec3,      // [x, y, z] (each a Number)
  Color,     // [r, g, b] or [r, g, b, a], each in [0, 1]
  Integers,  // [i, j, ...]
  Points,    // [[x, y, z], ...]
  Numbers,   // [a, b, ...]
  Colors,    // [[r, g, b, a], ...]
  Strings,   // ["a", "b", ...]
};
const char* typeName(Type type);

constexpr double kInf = std::numeric_limits<double>::infinity();
inline const std::string kRequired = "(required)";  // a KeySpec default: no default

struct KeySpec {
  std::string key;
  Type type = Type::Number;
  std::string defaultText;  // as written in a scene, or kRequired
  double min = -kInf, max = kInf;
  std::string unit;  // "" = none
  std::string help;
  std::vector<std::string> choices;  // Choice
  // Number or Vec3 that may be keyframed: [[t, value...], ...] (linear), or
  // { keys = [[t, value...], ...], interpolation = "step" }.
  bool animated = false;
  bool required() const { return defaultText == kRequired; }
  std::string rangeText() const;  // "[0, 1]", "one of a, b", "" when unbounded
};
using Keys = std::vector<KeySpec>;

KeySpec number(std::string key, std::string defaultText, double min, double max, std::string unit,
               std::string help);
KeySpec integer(std::string key, std::string defaultText, double min, double max, std::string help);
KeySpec keyOf(std::string key, Type type, std::string defaultText, std::string help);
KeySpec choiceOf(std::string key, std::vector<std::string> choices, std::string help);
KeySpec animated(KeySpec spec);  // the same key, keyframes allowed

// One thing a named table may be: `kind = name` adds `keys` to the table's common keys.
struct Kind {
  std::string name, help;
  Keys keys;
};

struct TableSpec {
  std::string name;  // "solver", or "forces" for [forces.NAME]
  std::string help;
  bool named = false;       // entries [name.ENTRY], each a table
  Keys keys;                // common keys (with kinds: besides `kind`)
  std::vector<Kind> kinds;  // empty: no `kind` key
  // The keys valid for an entry of `kind` (common ones first); kind "" = the common ones.
  Keys keysFor(const std::string& kind) const;
  std::vector<std::string> kindNames() const;
};

// The top-level keys, then every table, in the order the docs list them.
const Keys& topLevelKeys();
const std::vector<TableSpec>& tables();
const TableSpec* findTable(const std::string& name);

std::string jsonSchema();         // `opensim scene --schema`
std::string markdownReference();  // the reference part of docs/scenes.md

// A number as the schema's texts and the reader's messages write it (shortest ostream form).
std::string formatNumber(double v);

}  // namespace opensim::scene
