#include "scene/scene.h"

#include <algorithm>
#include <fstream>
#include <sstream>

#include "scene/emitters.h"
#include "scene/events.h"
#include "scene/toml_text.h"
#include "sim/integrator.h"

namespace opensim::scene {
namespace fs = std::filesystem;

namespace {

SceneError errorAt(Place place, std::string key, std::string message) {
  return SceneError({{std::move(place), std::move(key), std::move(message)}});
}

// `over` onto `base`: tables merge key by key, anything else replaces. Values are moved, not
// copied: a toml++ copy drops the source region (the file:line:column of errors, and the
// order sets and forces were written in).
void merge(toml::table& base, toml::table&& over) {
  for (auto&& [key, value] : over) {
    auto* mine = base.get(key);
    if (mine && mine->is_table() && value.is_table()) {
      merge(*mine->as_table(), std::move(*value.as_table()));
    } else {
      base.insert_or_assign(key, std::move(value));
    }
  }
}

// [overrides] must name keys the included scene has (that is what makes it an override).
void checkOverrides(const toml::table& base, const toml::table& over, const std::string& path,
                    Diagnostics& d) {
  for (const auto& [key, value] : over) {
    const std::string name(key.str()), dotted = path.empty() ? name : path + "." + name;
    const auto* mine = base.get(key);
    if (!mine) {
      std::vector<std::string> keys;
      for (const auto& [k, v] : base) keys.emplace_back(k.str());
      const std::string close = nearest(name, keys);
      d.error(placeOf(value), "overrides." + dotted,
              "the included scene has no '" + dotted + "'" +
                  (close.empty() ? "" : "; did you mean '" + close + "'?"));
    } else if (mine->is_table() && value.is_table()) {
      checkOverrides(*mine->as_table(), *value.as_table(), dotted, d);
    }
  }
}

// `text` with line `line` (1-based) emptied, the others kept where they are.
void blankLine(std::string& text, int line) {
  size_t start = 0;
  for (int k = 1; k < line && start != std::string::npos; ++k) {
    start = text.find('\n', start);
    if (start != std::string::npos) ++start;
  }
  if (start == std::string::npos) return;
  const size_t end = text.find('\n', start);
  text.erase(start, end == std::string::npos ? std::string::npos : end - start);
}

// toml++ stops at a file's first syntax error. So that one run names them all, as it does
// every other error, the text is parsed again with each failing line emptied, while the next
// error comes on a later line (at most 10; an error inside a multi-line value may be followed
// by others that only it caused, as a compiler's are).
toml::table parseText(std::string text, const fs::path& file) {
  Diagnostics d;
  int last = 0;
  for (int k = 0; k < 10; ++k) {
    Place at;
    std::string message;
    if (const auto problem = findTomlTextProblem(text)) {  // before toml++ (toml_text.h)
      at = {file.string(), problem->line, problem->column};
      message = problem->message;
    } else {
      try {
        toml::table tree = toml::parse(text, file.string());
        if (d.empty()) return tree;
        break;
      } catch (const toml::parse_error& e) {
        const auto& s = e.source();
        at = {file.string(), int(s.begin.line), int(s.begin.column)};
        message = "TOML syntax: " + std::string(e.description());
      }
    }
    if (at.line <= last) break;
    d.error(at, "", message);
    last = at.line;
    blankLine(text, at.line);
  }
  d.throwIfAny();
  throw errorAt({file.string(), 1, 1}, "", "TOML syntax error");  // one toml++ placed at line 0
}

toml::table parseFile(const fs::path& file, std::vector<std::string>& files, int depth) {
  if (depth > 8)
    throw errorAt({file.string(), 1, 1}, "include", "includes nest deeper than 8 (a cycle?)");
  std::ifstream in(file, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  if (!in) throw errorAt({file.string(), 1, 1}, "", "cannot read the file");
  toml::table tree = parseText(bytes.str(), file);
  const auto* include = tree.get("include");
  if (include && include->is_string() && !include->as_string()->get().empty()) {
    const fs::path base = file.parent_path() / include->as_string()->get();
    std::error_code ec;
    if (!fs::is_regular_file(base, ec))
      throw errorAt(placeOf(*include), "include", "no scene file " + base.string());
    toml::table merged = parseFile(base, files, depth + 1);
    merged.erase("include");
    toml::table overrides;
    if (auto* o = tree.get("overrides"); o && o->is_table()) overrides = std::move(*o->as_table());
    tree.erase("overrides");
    Diagnostics d;
    checkOverrides(merged, overrides, "", d);
    d.throwIfAny();
    merge(merged, std::move(tree));
    merge(merged, std::move(overrides));
    tree = std::move(merged);
  } else if (const auto* o = tree.get("overrides")) {
    throw errorAt(placeOf(*o), "overrides", "[overrides] needs `include = \"other.toml\"`");
  }
  files.push_back(file.string());
  return tree;
}

// The keys valid at the top: its own, and the tables.
Keys topKeys() {
  Keys keys = topLevelKeys();
  for (const auto& t : tables()) keys.push_back(keyOf(t.name, Type::String, "", t.help));
  keys.push_back(keyOf("overrides", Type::String, "", "see include"));
  return keys;
}

const toml::table& tableAt(ReadContext& c, const toml::table& parent, const std::string& key,
                           const std::string& path) {
  static const toml::table empty;
  const auto* n = parent.get(key);
  if (!n) return empty;
  if (const auto* t = n->as_table()) return *t;
  c.diagnostics.error(placeOf(*n), path, "expected a table");
  return empty;
}

void readParams(ReadContext& c, const toml::table& tree, Scene& scene) {
  const TableSpec& spec = *findTable("params");
  for (const auto& [name, node] : inFileOrder(c, tableAt(c, tree, "params", "params"))) {
    const std::string path = "params." + name;
    if (!node->is_table()) {
      c.diagnostics.error(placeOf(*node), path,
                          "expected a table, e.g. { default = 1, min = 0, max = 10 }");
      continue;
    }
    Reader r(c, *node->as_table(), path, spec.keys);
    if (r.has("choices")) {  // a word parameter
      SceneParam p{name, r.text("help"), 0, 0, 0, false, r.strings("choices"), r.text("default")};
      if (std::find(p.choices.begin(), p.choices.end(), p.word) == p.choices.end())
        r.error("default", "'" + p.word + "' is not one of its own `choices`");
      r.finish();
      c.words[name] = p.word;
      scene.params.push_back(p);
      continue;
    }
    SceneParam p{name,
                 r.text("help"),
                 r.number("default"),
                 r.number("min"),
                 r.number("max"),
                 r.flag("integer"),
                 {},
                 ""};
    if (p.value < p.min || p.value > p.max) r.error("default", "outside its own [min, max]");
    if (p.integer && p.value != double(long(p.value))) r.error("default", "not a whole number");
    r.finish();
    c.params[name] = p.value;
    scene.params.push_back(p);
  }
}

// Each entry of a named table with kinds: its kind chosen, then its factory.
void readEntries(ReadContext& c, const toml::table& tree, const TableSpec& spec,
                 const std::vector<KindEntry>& kinds, Build& b) {
  for (const auto& [name, node] : inFileOrder(c, tableAt(c, tree, spec.name, spec.name))) {
    const std::string path = spec.name + "." + name;
    if (!node->is_table()) {
      c.diagnostics.error(placeOf(*node), path, "expected a table with `kind = ...`");
      continue;
    }
    const auto& table = *node->as_table();
    const auto* kindNode = table.get("kind");
    const auto names = spec.kindNames();
    std::string kind = kindNode && kindNode->is_string() ? kindNode->as_string()->get() : "";
    auto entry =
        std::find_if(kinds.begin(), kinds.end(), [&](auto& k) { return k.kind.name == kind; });
    if (entry == kinds.end()) {
      Reader r(c, table, path, spec.keysFor(""));
      if (!kindNode) r.error("kind", "missing; expected one of the kinds below");
      r.text("kind");  // reports the bad value with the nearest valid one
      continue;
    }
    Reader r(c, table, path, spec.keysFor(kind));
    r.text("kind");
    const size_t errorsBefore = c.diagnostics.list().size();
    try {
      entry->make(r, b);
    } catch (const std::exception& e) {
      if (c.diagnostics.list().size() == errorsBefore) r.error("kind", e.what());
    }
    r.finish();
  }
}

// The style keys of a set or an emitter.
SetLook readStyle(Reader& r, const std::string& name, const SetRange& range, const Build& b) {
  SetLook look;
  look.name = name;
  look.style = r.text("style");
  look.first = range.first;
  look.count = range.count;
  look.radius = r.number("style_radius");
  look.size = r.number("style_size");
  look.color = r.color("style_color");
  if (const std::string texture = r.text("style_texture"); !texture.empty()) {
    try {
      look.texture = b.file(texture);
    } catch (const std::exception& e) {
      r.error("style_texture", e.what());
    }
  }
  look.additive = r.text("style_blend") == "additive";
  look.trail = r.integer("style_trail");
  look.mesh = range.mesh;
  if (look.style == "surface" && !look.mesh)
    r.error("style", "'surface' draws a mesh: a set of kind 'mesh'");
  return look;
}

void readEmitters(ReadContext& c, const toml::table& tree, Scene& scene, Build& b) {
  const TableSpec& spec = *findTable("emitters");
  std::uint64_t stream = 0;
  for (const auto& [name, node] : inFileOrder(c, tableAt(c, tree, "emitters", "emitters"))) {
    const std::string path = "emitters." + name;
    if (!node->is_table()) {
      c.diagnostics.error(placeOf(*node), path, "expected a table");
      continue;
    }
    Reader r(c, *node->as_table(), path, spec.keys);
    if (scene.ranges.count(name))
      c.diagnostics.error(placeOf(*node), path, "a set of that name is made already");
    const sim::EmitterSpec emitter = readEmitter(r, stream++);
    SetLook look = readStyle(r, name, {}, b);
    look.colors = r.colors("colors");
    look.sizes = r.numbers("sizes");
    r.finish();
    auto e = std::make_shared<sim::Emitter>(b.sim.particles(), emitter);
    scene.ranges[name] = {e->first(), e->capacity(), nullptr};
    look.first = e->first();
    look.count = e->capacity();
    look.emitter = e.get();
    scene.emitters.push_back(std::move(e));
    scene.sets.push_back(std::move(look));
  }
}

}  // namespace

std::string canonicalAssignment(const std::string& assignment) {
  const auto dot = assignment.find('.'), eq = assignment.find('=');
  if (dot == std::string::npos || dot > eq) return assignment;
  const std::string head = assignment.substr(0, dot);
  const TableSpec* plural = findTable(head + "s");
  if (findTable(head) || !plural || !plural->named) return assignment;
  return head + "s" + assignment.substr(dot);
}

SceneSource SceneSource::read(const fs::path& file) {
  SceneSource s;
  s.file_ = file;
  std::error_code ec;
  if (!fs::is_regular_file(file, ec))
    throw errorAt({file.string(), 1, 1}, "", "no such scene file");
  s.tree_ = parseFile(file, s.files_, 0);
  return s;
}

void SceneSource::set(const std::vector<std::string>& assignments) {
  Diagnostics d;
  for (const auto& a : assignments) {
    const auto eq = a.find('=');
    if (eq == std::string::npos || eq == 0) {
      d.error({}, a, "expected key=value");
      continue;
    }
    std::string key = canonicalAssignment(a).substr(0, canonicalAssignment(a).find('='));
    const std::string text = a.substr(eq + 1);
    const auto* params = tree_.get("params");
    if (key.find('.') == std::string::npos) {
      if (params && params->is_table() && params->as_table()->contains(key))
        key = "params." + key + ".default";
      else if (key == "integrator" || key == "dt")
        key = "solver." + key;
    }
    toml::table parsed;
    const std::string assignment = "v = " + text;
    bool isToml = !findTomlTextProblem(assignment);  // toml_text.h: before toml++
    if (isToml) {
      try {
        parsed = toml::parse(assignment);
      } catch (const toml::parse_error&) {
        isToml = false;
      }
    }
    if (!isToml) parsed.insert("v", text);  // a bare word: a string (rk4, a file name)
    toml::table* at = &tree_;
    std::stringstream parts(key);
    std::string part, last;
    std::vector<std::string> path;
    while (std::getline(parts, part, '.')) path.push_back(part);
    for (size_t k = 0; k + 1 < path.size(); ++k) {
      auto* next = at->get(path[k]);
      if (!next) next = &at->insert(path[k], toml::table{}).first->second;
      if (!next->is_table()) {
        d.error({}, key, "'" + path[k] + "' is not a table");
        at = nullptr;
        break;
      }
      at = next->as_table();
    }
    if (at) at->insert_or_assign(path.back(), *parsed.get("v"));
  }
  d.throwIfAny();
}

Scene SceneSource::build(sim::Simulation& sim, const fs::path& assets) const {
  ReadContext c;
  c.files = files_;
  Scene scene;
  scene.name = name();
  Reader top(c, tree_, "", topKeys());
  scene.title = top.text("title");
  if (scene.title.empty()) scene.title = scene.name;
  scene.description = top.text("description");
  scene.section = top.text("section");
  scene.length = top.number("length");
  scene.stills = top.numbers("stills");
  scene.overlays = top.text("overlays");
  top.text("include");
  top.finish();

  readParams(c, tree_, scene);

  Reader solver(c, tableAt(c, tree_, "solver", "solver"), "solver", findTable("solver")->keys);
  scene.integrator = solver.text("integrator");
  scene.dt = solver.number("dt");
  scene.substeps = solver.integer("substeps");
  scene.solverReason = solver.text("reason");
  scene.solverTolerance = solver.number("tolerance");
  scene.timelapse = solver.number("timelapse");
  solver.finish();
  sim.setIntegrator(sim::parseIntegrator(scene.integrator));

  Build b{sim,
          scene.ranges,
          scene.springs,
          file_.parent_path(),
          assets,
          &scene.animations,
          &scene.events,
          &scene.fields,
          &scene.colliderShapes};
  b.merges = &scene.merges;
  readEntries(c, tree_, *findTable("sets"), setKinds(), b);
  // The generic view's per-set look, in the order the sets were made.
  for (const auto& [name, node] : inFileOrder(c, tableAt(c, tree_, "sets", "sets"))) {
    auto range = scene.ranges.find(name);
    if (range == scene.ranges.end() || !node->is_table()) continue;
    Reader r(c, *node->as_table(), "sets." + name, setKeys());
    scene.sets.push_back(readStyle(r, name, range->second, b));
  }
  c.read.erase(std::remove_if(c.read.begin(), c.read.end(),
                              [&, seen = std::map<std::string, int>()](const ReadKey& k) mutable {
                                return seen[k.dotted]++ > 0;
                              }),
               c.read.end());
  readEmitters(c, tree_, scene, b);
  readEntries(c, tree_, *findTable("forces"), forceKinds(), b);
  readEntries(c, tree_, *findTable("colliders"), colliderKinds(), b);
  readEntries(c, tree_, *findTable("events"), eventKinds(), b);
  std::stable_sort(scene.events.begin(), scene.events.end(),
                   [](const TimedEvent& a, const TimedEvent& e) { return a.time < e.time; });

  Reader look(c, tableAt(c, tree_, "look", "look"), "look", findTable("look")->keys);
  Look& l = scene.look;
  l.view = look.text("view");
  l.size = look.number("size");
  l.camera = look.text("camera");
  l.target = look.vec3Track("target");
  l.eye = look.vec3Track("eye");
  l.distance = look.track("distance");
  l.azimuth = look.track("azimuth");
  l.elevation = look.track("elevation");
  l.spin = look.number("spin");
  if (l.camera == "follow" && !look.has("follow_set")) {
    look.error("camera", "'follow' needs `follow_set`, the set it follows");
  } else if (l.camera == "follow") {
    const int k = look.integer("follow_particle");
    if (const SetRange* followed = b.set(look, "follow_set"); followed && k >= followed->count)
      look.error("follow_particle",
                 "the set has " + std::to_string(followed->count) + " particles");
    else if (followed)
      l.follow = followed->first + k;
  }
  l.ground = look.flag("ground");
  l.groundY = look.number("ground_y");
  l.overlayScale = look.number("overlay_scale");
  l.fieldArrow = look.number("field_arrow");
  l.sprites = look.text("sprites");
  l.background = look.color("background");
  l.backgroundBottom =
      look.has("background_bottom") ? look.color("background_bottom") : l.background;
  look.finish();

  Reader acc(c, tableAt(c, tree_, "accuracy", "accuracy"), "accuracy", findTable("accuracy")->keys);
  scene.accuracy = {acc.text("measure"), acc.text("size_name"), acc.number("tolerance"),
                    acc.integer("reference_substeps")};
  acc.finish();

  c.diagnostics.throwIfAny();
  scene.keys = std::move(c.read);
  return scene;
}

std::vector<Diagnostic> check(const fs::path& file, const fs::path& assets) {
  try {
    sim::Simulation sim;
    SceneSource::read(file).build(sim, assets);
    return {};
  } catch (const SceneError& e) {
    return e.errors();
  }
}

}  // namespace opensim::scene
