#include "scene/reader.h"

#include <muParser.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace opensim::scene {
namespace {

const char* tomlTypeName(const toml::node& n) {
  if (n.is_string()) return "a string";
  if (n.is_integer()) return "a whole number";
  if (n.is_floating_point()) return "a number";
  if (n.is_boolean()) return "true/false";
  if (n.is_array()) return "an array";
  if (n.is_table()) return "a table";
  return "a date/time";
}

// Whole parts, beside muParser's own functions: integer draws halve counts (rand() % n - n/2).
double floorOf(double v) {
  return std::floor(v);
}

}  // namespace

Place placeOf(const toml::node& node) {
  const auto& s = node.source();
  if (!s.path) return {};
  return {*s.path, int(s.begin.line), int(s.begin.column)};
}

Reader::Reader(ReadContext& context, const toml::table& table, std::string path, Keys keys)
    : context_(context), table_(table), path_(std::move(path)), keys_(std::move(keys)) {}

const KeySpec& Reader::spec(const std::string& key) const {
  for (const auto& k : keys_)
    if (k.key == key) return k;
  throw std::logic_error("scene reader: key '" + key + "' of " + path_ +
                         " is read but not in the schema");
}

void Reader::error(const std::string& key, const std::string& message) {
  const toml::node* n = table_.get(key);
  context_.diagnostics.error(placeOf(n ? *n : static_cast<const toml::node&>(table_)),
                             path_.empty() ? key : path_ + "." + key, message);
}

const toml::node* Reader::node(const std::string& key) {
  if (const toml::node* n = table_.get(key)) return n;
  const KeySpec& s = spec(key);
  if (s.required()) {
    error(key, "missing; expected " + std::string(typeName(s.type)) +
                   (s.rangeText().empty() ? "" : " " + s.rangeText()));
    return nullptr;
  }
  const bool textual = s.type == Type::String || s.type == Type::Choice;
  defaults_.push_back(textual ? toml::table{{"v", s.defaultText}}
                              : toml::parse("v = " + s.defaultText));
  return defaults_.back().get("v");
}

void Reader::record(const std::string& key, std::string value) {
  context_.read.push_back({path_.empty() ? key : path_ + "." + key, spec(key), std::move(value)});
}

bool Reader::inRange(const std::string& key, double value) {
  const KeySpec& s = spec(key);
  if (std::isfinite(value) && value >= s.min && value <= s.max) return true;
  error(key, formatNumber(value) + " is out of range; expected " + s.rangeText());
  return false;
}

// A number, or a string expression of the [params].
bool Reader::toNumber(const std::string& key, const toml::node& n, double& out) {
  if (auto v = n.value<double>(); v && (n.is_integer() || n.is_floating_point())) {
    out = *v;
    return true;
  }
  if (const auto* text = n.as_string()) {
    try {
      mu::Parser parser;
      for (auto& [name, value] : context_.params) parser.DefineVar(name, &value);
      parser.DefineFun("floor", floorOf);
      parser.SetExpr(text->get());
      out = parser.Eval();
      return true;
    } catch (const mu::Parser::exception_type& e) {
      Place p = placeOf(n);
      if (!p.file.empty()) p.column += 1 + int(e.GetPos());  // past the opening quote
      context_.diagnostics.error(p, path_.empty() ? key : path_ + "." + key,
                                 "expression '" + text->get() + "': " + e.GetMsg());
      return false;
    }
  }
  error(key,
        "expected a number or an expression of the [params], got " + std::string(tomlTypeName(n)));
  return false;
}

double Reader::number(const std::string& key) {
  const toml::node* n = node(key);
  double v = 0;
  if (!n || !toNumber(key, *n, v) || !inRange(key, v))
    return std::clamp(0.0, spec(key).min, spec(key).max);
  record(key, formatNumber(v));
  return v;
}

int Reader::integer(const std::string& key) {
  const toml::node* n = node(key);
  double v = 0;
  if (!n || !toNumber(key, *n, v)) return int(std::max(0.0, spec(key).min));
  if (v != std::floor(v)) {
    error(key, formatNumber(v) + " is not a whole number");
    return int(std::max(0.0, spec(key).min));
  }
  if (!inRange(key, v)) return int(std::max(0.0, spec(key).min));
  record(key, formatNumber(v));
  return int(v);
}

bool Reader::flag(const std::string& key) {
  const toml::node* n = node(key);
  if (!n) return false;
  if (auto b = n->value<bool>(); b && n->is_boolean()) {
    record(key, *b ? "true" : "false");
    return *b;
  }
  error(key, "expected true or false, got " + std::string(tomlTypeName(*n)));
  return false;
}

std::string Reader::text(const std::string& key) {
  const toml::node* n = node(key);
  const KeySpec& s = spec(key);
  if (!n) return s.choices.empty() ? "" : s.choices.front();
  const auto* str = n->as_string();
  if (!str) {
    error(key, "expected " + std::string(s.type == Type::Choice ? s.rangeText() : "a string") +
                   ", got " + tomlTypeName(*n));
    return s.choices.empty() ? "" : s.choices.front();
  }
  std::string value = str->get();
  const auto listed = [&] {
    return std::find(s.choices.begin(), s.choices.end(), value) != s.choices.end();
  };
  if (const auto word = context_.words.find(value);
      s.type == Type::Choice && !listed() && word != context_.words.end())
    value = word->second;
  if (s.type == Type::Choice && !listed()) {
    const std::string close = nearest(value, s.choices);
    error(key, "'" + value + "' is not valid; expected " + s.rangeText() +
                   (close.empty() ? "" : " (did you mean '" + close + "'?)"));
    return s.choices.front();
  }
  record(key, value);
  return value;
}

std::vector<std::string> Reader::strings(const std::string& key) {
  const toml::node* n = node(key);
  std::vector<std::string> out;
  if (!n) return out;
  const auto* array = n->as_array();
  std::string text;
  for (size_t k = 0; array && k < array->size(); ++k) {
    const auto* item = array->get(k)->as_string();
    if (!item) {
      array = nullptr;
      break;
    }
    out.push_back(item->get());
    text += (text.empty() ? "" : ", ") + item->get();
  }
  if (!array) {
    error(key, "expected an array of strings [\"a\", \"b\", ...]");
    return {};
  }
  record(key, "[" + text + "]");
  return out;
}

std::vector<double> Reader::numbers(const std::string& key) {
  const toml::node* n = node(key);
  std::vector<double> out;
  if (!n) return out;
  const auto* array = n->as_array();
  if (!array) {
    error(key, "expected an array of numbers, got " + std::string(tomlTypeName(*n)));
    return out;
  }
  std::string text;
  for (const auto& item : *array) {
    double v = 0;
    if (!toNumber(key, item, v)) return {};
    if (!inRange(key, v)) return {};
    out.push_back(v);
    text += (text.empty() ? "" : ", ") + formatNumber(v);
  }
  record(key, "[" + text + "]");
  return out;
}

std::vector<int> Reader::integers(const std::string& key) {
  std::vector<int> out;
  for (double v : numbers(key)) {
    if (v != std::floor(v)) {
      error(key, formatNumber(v) + " is not a whole number");
      return {};
    }
    if (std::abs(v) > 2147483647.0) {  // int(v) would be undefined
      error(key, formatNumber(v) +
                     " is out of range; expected whole numbers in [-2147483647, "
                     "2147483647]");
      return {};
    }
    out.push_back(int(v));
  }
  return out;
}

Eigen::Vector3d Reader::vec3(const std::string& key) {
  const auto v = numbers(key);
  if (v.size() == 3) return {v[0], v[1], v[2]};
  if (!v.empty() || !has(key) || table_.get(key)->is_array())
    if (table_.get(key)) error(key, "expected [x, y, z] (three numbers)");
  return Eigen::Vector3d::Zero();
}

Eigen::Vector4d Reader::color(const std::string& key) {
  const auto v = numbers(key);
  if (v.size() == 3 || v.size() == 4) return {v[0], v[1], v[2], v.size() == 4 ? v[3] : 1.0};
  if (table_.get(key)) error(key, "expected a colour [r, g, b] or [r, g, b, a], each in [0, 1]");
  return {1, 1, 1, 1};
}

std::vector<Eigen::Vector3d> Reader::points(const std::string& key) {
  const toml::node* n = node(key);
  std::vector<Eigen::Vector3d> out;
  if (!n) return out;
  const auto* array = n->as_array();
  if (!array) {
    error(key, "expected an array of [x, y, z] points, got " + std::string(tomlTypeName(*n)));
    return out;
  }
  for (const auto& item : *array) {
    const auto* point = item.as_array();
    double c[3];
    bool ok = point && point->size() == 3;
    for (size_t k = 0; ok && k < 3; ++k) ok = toNumber(key, *point->get(k), c[k]);
    if (!ok) {
      context_.diagnostics.error(placeOf(item), path_ + "." + key, "expected a point [x, y, z]");
      return {};
    }
    out.emplace_back(c[0], c[1], c[2]);
  }
  record(key, std::to_string(out.size()) + " points");
  return out;
}

std::vector<Eigen::Vector4d> Reader::colors(const std::string& key) {
  const toml::node* n = node(key);
  std::vector<Eigen::Vector4d> out;
  if (!n) return out;
  const auto* array = n->as_array();
  if (!array) {
    error(key,
          "expected an array of colours [[r, g, b, a], ...], got " + std::string(tomlTypeName(*n)));
    return out;
  }
  for (const auto& item : *array) {
    const auto* c = item.as_array();
    double v[4] = {0, 0, 0, 1};
    bool ok = c && (c->size() == 3 || c->size() == 4);
    for (size_t k = 0; ok && k < c->size(); ++k)
      ok = toNumber(key, *c->get(k), v[k]) && v[k] >= 0 && v[k] <= 1;
    if (!ok) {
      context_.diagnostics.error(placeOf(item), path_ + "." + key,
                                 "expected a colour [r, g, b] or [r, g, b, a], each in [0, 1]");
      return {};
    }
    out.emplace_back(v[0], v[1], v[2], v[3]);
  }
  record(key, std::to_string(out.size()) + " colours");
  return out;
}

bool Reader::keyframes(const std::string& key, size_t width,
                       std::vector<std::pair<double, std::vector<double>>>& keys,
                       sim::Keyframes<double>::Interpolation& how, bool& failed) {
  failed = false;
  how = sim::Keyframes<double>::Interpolation::Linear;
  const toml::node* n = table_.get(key);
  if (!n) return false;
  const toml::node* list = n;
  const std::string expected = "keyframes [[t, " + std::string(width == 1 ? "value" : "x, y, z") +
                               "], ...] with increasing t";
  if (const auto* t = n->as_table()) {
    Reader inner(context_, *t, (path_.empty() ? "" : path_ + ".") + key,
                 {keyOf("keys", Type::Points, kRequired, "the keys"),
                  choiceOf("interpolation", {"linear", "step"}, "between keys")});
    if (inner.text("interpolation") == "step") how = sim::Keyframes<double>::Interpolation::Step;
    inner.finish();
    list = t->get("keys");
    if (!list) {
      inner.error("keys", "missing; expected " + expected);
      failed = true;
      return false;
    }
  }
  const auto* array = list->as_array();
  // A plain value: a number, or [x, y, z] for a vector.
  if (!array || array->empty() || !array->get(0)->is_array()) {
    if (list == n) return false;
    context_.diagnostics.error(placeOf(*list), path_ + "." + key, "expected " + expected);
    failed = true;
    return false;
  }
  for (const auto& item : *array) {
    const auto* k = item.as_array();
    std::vector<double> v(width + 1);
    bool ok = k && k->size() == width + 1;
    for (size_t j = 0; ok && j <= width; ++j) ok = toNumber(key, *k->get(j), v[j]);
    for (size_t j = 1; ok && j <= width; ++j) ok = v[j] >= spec(key).min && v[j] <= spec(key).max;
    if (ok && !keys.empty() && !(v[0] > keys.back().first)) ok = false;
    if (!ok) {
      context_.diagnostics.error(
          placeOf(item), path_ + "." + key,
          "expected " + expected +
              (spec(key).rangeText().empty() ? "" : ", values " + spec(key).rangeText()));
      failed = true;
      return false;
    }
    keys.emplace_back(v[0], std::vector<double>(v.begin() + 1, v.end()));
  }
  // In `list --params` with its value at the first key: --set replaces the keys with a constant.
  record(key, width == 1 ? formatNumber(keys.front().second[0]) : "keyframes");
  return true;
}

sim::Keyframes<double> Reader::track(const std::string& key) {
  std::vector<std::pair<double, std::vector<double>>> keys;
  sim::Keyframes<double>::Interpolation how;
  bool failed = false;
  if (!keyframes(key, 1, keys, how, failed)) return failed ? 0.0 : number(key);
  std::vector<std::pair<double, double>> out;
  for (auto& [t, v] : keys) out.emplace_back(t, v[0]);
  return {out, how};
}

sim::Keyframes<Eigen::Vector3d> Reader::vec3Track(const std::string& key) {
  std::vector<std::pair<double, std::vector<double>>> keys;
  sim::Keyframes<double>::Interpolation how;
  bool failed = false;
  if (!keyframes(key, 3, keys, how, failed))
    return failed ? Eigen::Vector3d::Zero() : Eigen::Vector3d(vec3(key));
  std::vector<std::pair<double, Eigen::Vector3d>> out;
  for (auto& [t, v] : keys) out.emplace_back(t, Eigen::Vector3d(v[0], v[1], v[2]));
  return {out, how == sim::Keyframes<double>::Interpolation::Step
                   ? sim::Keyframes<Eigen::Vector3d>::Interpolation::Step
                   : sim::Keyframes<Eigen::Vector3d>::Interpolation::Linear};
}

void Reader::finish() {
  std::vector<std::string> valid;
  for (const auto& k : keys_) valid.push_back(k.key);
  for (const auto& [key, value] : table_) {
    const std::string name(key.str());
    if (std::find(valid.begin(), valid.end(), name) != valid.end()) continue;
    const std::string close = nearest(name, valid);
    std::string list;
    for (const auto& v : valid) list += (list.empty() ? "" : ", ") + v;
    context_.diagnostics.error(placeOf(value), path_.empty() ? name : path_ + "." + name,
                               "unknown key" + (close.empty() ? "; valid keys: " + list
                                                              : "; did you mean '" + close + "'?"));
  }
}

std::vector<std::pair<std::string, const toml::node*>> inFileOrder(const ReadContext& context,
                                                                   const toml::table& table) {
  std::vector<std::pair<std::string, const toml::node*>> out;
  for (const auto& [key, value] : table) out.emplace_back(std::string(key.str()), &value);
  auto rank = [&](const toml::node* n) {
    const auto& s = n->source();
    const auto file = s.path ? std::find(context.files.begin(), context.files.end(), *s.path) -
                                   context.files.begin()
                             : std::ptrdiff_t(context.files.size());
    return std::tuple(file, s.begin.line, s.begin.column);
  };
  std::stable_sort(out.begin(), out.end(),
                   [&](auto& a, auto& b) { return rank(a.second) < rank(b.second); });
  return out;
}

}  // namespace opensim::scene
