#include "scene/schema.h"

#include <sstream>

#include "scene/emitters.h"
#include "scene/events.h"
#include "scene/kinds.h"
#include "sim/integrator.h"

namespace opensim::scene {
namespace {

std::vector<std::string> integratorNames() {
  std::vector<std::string> names;
  for (auto m : sim::allIntegrators()) names.emplace_back(sim::name(m));
  // The default first: the thesis's RK4.
  std::erase(names, "rk4");
  names.insert(names.begin(), "rk4");
  return names;
}

Kind kindOf(const KindEntry& e) {
  return e.kind;
}

std::vector<Kind> kindsOf(const std::vector<KindEntry>& entries) {
  std::vector<Kind> out;
  for (const auto& e : entries) out.push_back(kindOf(e));
  return out;
}

}  // namespace

const char* typeName(Type type) {
  switch (type) {
    case Type::Number:
      return "number";
    case Type::Integer:
      return "integer";
    case Type::Bool:
      return "bool";
    case Type::String:
      return "string";
    case Type::Choice:
      return "choice";
    case Type::Vec3:
      return "[x, y, z]";
    case Type::Color:
      return "[r, g, b, a]";
    case Type::Integers:
      return "[integers]";
    case Type::Points:
      return "[[x, y, z], ...]";
    case Type::Numbers:
      return "[numbers]";
    case Type::Colors:
      return "[[r, g, b, a], ...]";
    case Type::Strings:
      return "[strings]";
  }
  return "?";
}

std::string KeySpec::rangeText() const {
  if (type == Type::Choice) {
    std::string out;
    for (const auto& c : choices) out += (out.empty() ? "" : ", ") + c;
    return "one of " + out;
  }
  if (type != Type::Number && type != Type::Integer && type != Type::Numbers &&
      type != Type::Integers)
    return "";
  if (min == -kInf && max == kInf) return "";
  if (max == kInf) return ">= " + formatNumber(min);
  if (min == -kInf) return "<= " + formatNumber(max);
  return "[" + formatNumber(min) + ", " + formatNumber(max) + "]";
}

KeySpec number(std::string key, std::string defaultText, double min, double max, std::string unit,
               std::string help) {
  return {std::move(key),
          Type::Number,
          std::move(defaultText),
          min,
          max,
          std::move(unit),
          std::move(help),
          {}};
}
KeySpec integer(std::string key, std::string defaultText, double min, double max,
                std::string help) {
  return {std::move(key), Type::Integer, std::move(defaultText), min, max, "", std::move(help), {}};
}
KeySpec keyOf(std::string key, Type type, std::string defaultText, std::string help) {
  return {std::move(key), type, std::move(defaultText), -kInf, kInf, "", std::move(help), {}};
}
KeySpec choiceOf(std::string key, std::vector<std::string> choices, std::string help) {
  KeySpec k{std::move(key), Type::Choice, choices.front(), -kInf, kInf, "", std::move(help), {}};
  k.choices = std::move(choices);
  return k;
}

KeySpec animated(KeySpec spec) {
  spec.animated = true;
  return spec;
}

Keys TableSpec::keysFor(const std::string& kind) const {
  Keys out;
  if (!kinds.empty()) out.push_back(choiceOf("kind", kindNames(), "what this entry is"));
  out.insert(out.end(), keys.begin(), keys.end());
  for (const auto& k : kinds)
    if (k.name == kind) out.insert(out.end(), k.keys.begin(), k.keys.end());
  return out;
}

std::vector<std::string> TableSpec::kindNames() const {
  std::vector<std::string> names;
  for (const auto& k : kinds) names.push_back(k.name);
  return names;
}

const Keys& topLevelKeys() {
  static const Keys keys{
      keyOf("title", Type::String, "", "title drawn on every frame"),
      keyOf("description", Type::String, "", "one line for `opensim list`"),
      keyOf("section", Type::String, "", "the thesis section it follows (none: a new effect)"),
      number("length", "10", 0.001, 3600, "s", "default video length"),
      keyOf("stills", Type::Numbers, "[0]", "times (s) written as PNG stills by default"),
      keyOf("overlays", Type::String, "", "default --show list, e.g. \"velocities,forces\""),
      keyOf("include", Type::String, "",
            "a scene file this one starts from (relative to this file); see [overrides]"),
  };
  return keys;
}

const std::vector<TableSpec>& tables() {
  static const std::vector<TableSpec> specs{
      {"params",
       "named numbers the rest of the scene may use in expressions, and `--set NAME=X` changes",
       true,
       {number("default", kRequired, -kInf, kInf, "", "the value (with `choices`: one of them)"),
        number("min", "-1e300", -kInf, kInf, "", "smallest value --set accepts"),
        number("max", "1e300", -kInf, kInf, "", "largest value --set accepts"),
        keyOf("integer", Type::Bool, "false", "a whole number"),
        keyOf("help", Type::String, "", "what it means"),
        keyOf("choices", Type::Strings, "[]",
              "a word parameter: the words --set accepts; a choice key written as the "
              "parameter's name takes its word")},
       {}},
      {"sets",
       "particle sets, made in the order written (their particles are numbered in that order)",
       true, setKeys(), kindsOf(setKinds())},
      {"emitters",
       "emitters: particles born at a rate with a lifetime, numbered after the sets (each is "
       "also a set of its name); `--set emitter.NAME.rate=2000`",
       true,
       emitterKeys(),
       {}},
      {"forces", "forces, summed in the order written", true, forceKeys(), kindsOf(forceKinds())},
      {"colliders", "colliders, applied in the order written after every step", true,
       colliderKeys(), kindsOf(colliderKinds())},
      {"events",
       "what happens once at a time, after the solver step that reaches it (in time order; "
       "at one time in the order written)",
       true, eventKeys(), kindsOf(eventKinds())},
      {"solver",
       "how the scene is stepped",
       false,
       {choiceOf("integrator", integratorNames(), "numerical integrator (thesis 3.3)"),
        number("dt", "0.0333333333333333", 1e-6, 1, "s",
               "largest solver step; frames are split into equal steps no larger"),
        integer("substeps", "0", 0, 100000,
                "solver steps a frame, whatever the frame rate (0: from dt)"),
        keyOf("reason", Type::String, "",
              "why this solver, when it was not chosen by `opensim bench demos`'s sweep (empty: "
              "it was, the cheapest that meets [accuracy], and a test checks it)"),
        number("timelapse", "1", 1e-6, 1e6, "",
               "simulated seconds per video second (a slow process shown faster)"),
        number("tolerance", "0", 0, 1, "",
               "an error to keep: `opensim render` picks the cheapest integrator and sub-steps "
               "that keep it by measurement, as `--tolerance X` does ([accuracy] says how the "
               "error is measured); `integrator`, `dt` and `substeps` stay what `check`, "
               "`bench` and the golden stills use, and a `--set` of the solver wins. 0: none")},
       {}},
      {"look",
       "how the scene is drawn",
       false,
       {choiceOf("view",
                 {"orbit", "rope-swing", "charges-axis", "cloth-rail", "water-pool",
                  "explosion-cloud", "volcano", "two-body-orbit", "bounce", "turntable"},
                 "the view: 'orbit' draws every set by its style under an orbiting camera; others "
                 "are named components"),
        number("size", "100", 1e-9, kInf, "length",
               "the scene's size: framing, arrow lengths, the error measure"),
        choiceOf("camera", {"orbit", "fixed", "follow"},
                 "orbit: around `target`; fixed: from `eye` at `target`; follow: orbit around a "
                 "particle (follow_set, follow_particle) offset by `target`"),
        animated(keyOf("target", Type::Vec3, "[0, 0, 0]", "the point looked at")),
        animated(keyOf("eye", Type::Vec3, "[0, 0, 100]", "fixed: where the camera is")),
        animated(number("distance", "2", 0, kInf, "sizes",
                        "orbit, follow: camera distance, in units of `size`")),
        animated(number("azimuth", "30", -kInf, kInf, "degrees", "orbit, follow: angle about y")),
        animated(number("elevation", "20", -89, 89, "degrees",
                        "orbit, follow: angle above the xz plane")),
        number("spin", "0", -kInf, kInf, "degrees/s", "orbit, follow: azimuth added per second"),
        keyOf("follow_set", Type::String, "", "follow: the particle's set"),
        integer("follow_particle", "0", 0, 1e8, "follow: its index in the set"),
        keyOf("ground", Type::Bool, "true", "orbit: draw the ground plane"),
        number("overlay_scale", "0", 0, kInf, "length",
               "orbit: the length of the velocity and force arrows (0: 0.12 size)"),
        number("field_arrow", "0", 0, kInf, "length",
               "orbit: the longest arrow of `--show field` (0: 0.45 of a cell)"),
        number("ground_y", "0", -kInf, kInf, "length", "orbit: the ground's height"),
        keyOf("background", Type::Color, "[0.08, 0.09, 0.12, 1]",
              "orbit: background colour (the top, when background_bottom is given)"),
        keyOf("background_bottom", Type::Color, "[0.08, 0.09, 0.12, 1]",
              "orbit: the bottom of a vertical gradient (default: `background`)"),
        choiceOf("sprites", {"auto", "gl", "splat"},
                 "orbit: how additive sprites are drawn: auto splats many small ones on the "
                 "CPU and draws the rest with GL (the rule: docs/performance.md), gl and "
                 "splat force one way")},
       {}},
      {"accuracy",
       "how the scene measures its error (`--tolerance`, `opensim bench demos`)",
       false,
       {choiceOf("measure",
                 {"deviation", "rms-radius", "extent", "ballistic", "energy-and-deviation",
                  "mean-radius"},
                 "deviation: max particle distance from a fine RK4 run, divided by look.size; "
                 "rms-radius: the RMS distance from the origin against the fine run's, "
                 "relatively (a chaotic cloud's size); extent (chaotic scenes): the relative "
                 "difference of the RMS distance of the particles from their centroid, run "
                 "against that fine run; ballistic (no reference run): the largest distance of "
                 "an emitter's living particle from its exact parabola since its birth under "
                 "the scene's weight forces, divided by look.size; energy-and-deviation: the "
                 "larger of the relative energy drift (0 once a merge took energy away) and "
                 "deviation; mean-radius: the difference of the mean distance from the origin "
                 "from the fine run's, over look.size"),
        keyOf("size_name", Type::String, "the scene's size", "what look.size is, for reports"),
        number("tolerance", "0.001", 1e-12, 1, "", "the error the default solver keeps"),
        integer("reference_substeps", "256", 1, 100000,
                "sub-steps a frame of the RK4 reference run (fewer for a slow scene)")},
       {}},
  };
  return specs;
}

const TableSpec* findTable(const std::string& name) {
  for (const auto& t : tables())
    if (t.name == name) return &t;
  return nullptr;
}

namespace {

std::string jsonString(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string jsonType(const KeySpec& k) {
  const std::string number = R"({"type": ["number", "string"]})";
  switch (k.type) {
    case Type::Number:
      return R"("type": ["number", "string"])";
    case Type::Integer:
      return R"("type": ["integer", "string"])";
    case Type::Bool:
      return R"("type": "boolean")";
    case Type::String:
      return R"("type": "string")";
    case Type::Choice: {
      std::string e;
      for (const auto& c : k.choices) e += (e.empty() ? "" : ", ") + jsonString(c);
      return R"("enum": [)" + e + "]";
    }
    case Type::Vec3:
      return R"("type": "array", "minItems": 3, "maxItems": 3, "items": )" + number;
    case Type::Color:
      return R"("type": "array", "minItems": 3, "maxItems": 4, "items": {"type": "number", "minimum": 0, "maximum": 1})";
    case Type::Integers:
      return R"("type": "array", "items": {"type": "integer"})";
    case Type::Numbers:
      return R"("type": "array", "items": )" + number;
    case Type::Points:
      return R"("type": "array", "items": {"type": "array", "minItems": 3, "maxItems": 3, "items": )" +
             number + "}";
    case Type::Colors:
      return R"("type": "array", "items": {"type": "array", "minItems": 3, "maxItems": 4, "items": {"type": "number", "minimum": 0, "maximum": 1}})";
    case Type::Strings:
      return R"("type": "array", "items": {"type": "string"})";
  }
  return "";
}

// A keyframed key: its plain type, or [[t, value...], ...], or {keys, interpolation}.
std::string jsonAnimated(const KeySpec& k) {
  const std::string keys =
      R"({"type": "array", "items": {"type": "array", "minItems": 2, "items": {"type": ["number", "string"]}}})";
  return R"("anyOf": [{)" + jsonType(k) + "}, " + keys +
         R"(, {"type": "object", "additionalProperties": false, "required": ["keys"], "properties": {"keys": )" +
         keys + R"(, "interpolation": {"enum": ["linear", "step"]}}}])";
}

std::string jsonProperties(const Keys& keys, const std::string& indent) {
  std::string out;
  for (const auto& k : keys) {
    std::string desc = k.help + (k.unit.empty() ? "" : " (" + k.unit + ")") +
                       (k.required() ? "" : "; default " + k.defaultText);
    std::string extra;
    if (k.type == Type::Number || k.type == Type::Integer) {
      // Expressions are strings; bounds apply to numbers.
      if (k.min != -kInf) extra += ", \"minimum\": " + formatNumber(k.min);
      if (k.max != kInf) extra += ", \"maximum\": " + formatNumber(k.max);
    }
    if (k.animated) extra.clear();  // bounds apply inside the keys
    out += (out.empty() ? "" : ",\n") + indent + jsonString(k.key) + ": {" +
           (k.animated ? jsonAnimated(k) : jsonType(k)) + extra +
           ", \"description\": " + jsonString(desc) + "}";
  }
  return out;
}

std::string jsonRequired(const Keys& keys) {
  std::string out;
  for (const auto& k : keys)
    if (k.required()) out += (out.empty() ? "" : ", ") + jsonString(k.key);
  return "[" + out + "]";
}

std::string jsonObject(const Keys& keys, const std::string& indent) {
  return "{\"type\": \"object\", \"additionalProperties\": false, \"required\": " +
         jsonRequired(keys) + ",\n" + indent + "\"properties\": {\n" +
         jsonProperties(keys, indent + "  ") + "}}";
}

std::string jsonTable(const TableSpec& t, const std::string& indent) {
  std::string entry;
  if (t.kinds.empty()) {
    entry = jsonObject(t.keys, indent + "  ");
  } else {
    std::string variants;
    for (const auto& kind : t.kinds) {
      Keys keys = t.keysFor(kind.name);
      keys.front().choices = {kind.name};  // `kind` is this one
      variants +=
          (variants.empty() ? "" : ",\n") + indent + "  " + jsonObject(keys, indent + "    ");
    }
    entry = "{\"oneOf\": [\n" + variants + "]}";
  }
  if (!t.named) return "{\"description\": " + jsonString(t.help) + ", " + entry.substr(1);
  return "{\"type\": \"object\", \"description\": " + jsonString(t.help) +
         ", \"additionalProperties\": " + entry + "}";
}

}  // namespace

std::string jsonSchema() {
  std::string props = jsonProperties(topLevelKeys(), "    ");
  for (const auto& t : tables())
    props += ",\n    " + jsonString(t.name) + ": " + jsonTable(t, "    ");
  props +=
      ",\n    \"overrides\": {\"type\": \"object\", \"description\": "
      "\"values replacing those of the included scene, by the same paths\"}";
  return "{\n  \"$schema\": \"https://json-schema.org/draft/2020-12/schema\",\n"
         "  \"title\": \"OpenSIM scene\",\n  \"type\": \"object\",\n"
         "  \"additionalProperties\": false,\n  \"properties\": {\n" +
         props + "\n  }\n}\n";
}

namespace {
std::string markdownKeys(const Keys& keys) {
  std::string out =
      "| key | type | unit | default | range | meaning |\n|---|---|---|---|---|---|\n";
  for (const auto& k : keys) {
    std::string def = k.required()            ? "required"
                      : k.defaultText.empty() ? "`\"\"`"
                                              : "`" + k.defaultText + "`";
    out += "| `" + k.key + "` | " + typeName(k.type) + (k.animated ? ", keyframed" : "") + " | " +
           k.unit + " | " + def + " | " + k.rangeText() + " | " + k.help + " |\n";
  }
  return out;
}
}  // namespace

std::string markdownReference() {
  std::string out = "### Top level\n\n" + markdownKeys(topLevelKeys());
  for (const auto& t : tables()) {
    out += "\n### [" + t.name + (t.named ? ".NAME" : "") + "]\n\n" + t.help + ".\n\n";
    if (!t.keys.empty() || t.kinds.empty()) out += markdownKeys(t.keys);
    for (const auto& k : t.kinds) {
      out += "\n#### kind = \"" + k.name + "\"\n\n" + k.help + ".\n\n";
      if (!k.keys.empty()) out += markdownKeys(k.keys);
    }
  }
  return out;
}

std::string formatNumber(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace opensim::scene
