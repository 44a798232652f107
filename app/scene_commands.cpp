#include "app/scene_commands.h"

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "demos/demo.h"
#include "demos/scene_demo.h"
#include "scene/scene.h"
#include "scene/schema.h"

namespace opensim::demos {
namespace fs = std::filesystem;

namespace {

// A first effect: balls dropped from a random cloud onto the ground, under a wind written as
// an expression. Every key is documented in docs/scenes.md.
constexpr const char* kTemplate =
    R"TOML(# %s: a scene of OpenSIM (reference: docs/scenes.md, tutorial: docs/scene-tutorial.md).
# Check it:   opensim check %s.toml
# Render it:  opensim render %s.toml --width 640 --height 360
title = "%s"
description = "balls fall from a cloud, blown by a gusty wind, and bounce on the ground"
length = 6
stills = [0, 2, 5]

# Named numbers: use them in any number as an expression ("2 * wind"), change them with
# --set wind=20.
[params]
wind = { default = 6, min = 0, max = 100, help = "strength of the gusts along x" }

# 200 particles at random in a sphere 15 above the ground (the same seed, the same cloud).
[sets.balls]
kind = "random"
count = 200
shape = "sphere"
centre = [0, 15, 0]
radius = 5
seed = 7
mass = 1
style = "spheres"
style_radius = 0.4
style_color = [0.95, 0.55, 0.2, 1]

# Forces are summed in the order written.
[forces.gravity]
kind = "weight"
g = [0, -9.8, 0]

[forces.wind]
kind = "expression"         # muParser: x y z vx vy vz m q i t and the [params]
fx = "wind * (1 + sin(2 * t + 0.3 * z))"

[forces.air]
kind = "viscosity"
k = 0.2

[colliders.ground]
kind = "plane"
point = [0, 0, 0]
normal = [0, 1, 0]
restitution = 0.6

[solver]
integrator = "rk4"
dt = 0.01

[look]
view = "orbit"
size = 20
target = [0, 6, 0]
distance = 2.2
azimuth = 30
elevation = 15
spin = 10
)TOML";

std::string readText(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void writeAtomic(const fs::path& file, const std::string& text) {
  const fs::path tmp = file.string() + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(tmp);
    out << text;
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
  }
  fs::rename(tmp, file);
}

}  // namespace

int checkScenes(const std::vector<std::string>& files, std::FILE* out, std::FILE* err) {
  int bad = 0;
  const fs::path assets = Assets::locate().root();
  for (const auto& f : files) {
    const auto errors = scene::check(f, assets);
    if (errors.empty()) {
      std::fprintf(out, "%s: ok\n", f.c_str());
      continue;
    }
    ++bad;
    std::fprintf(err, "%s\n", scene::SceneError(errors).what());
  }
  return bad ? 2 : 0;
}

std::string newSceneText(const std::string& name, const std::string& from) {
  if (from.empty()) {
    std::string text(kTemplate);
    std::string out;
    // Every %s: the name.
    for (size_t k = 0; k < text.size(); ++k) {
      if (text.compare(k, 2, "%s") == 0) {
        out += name;
        ++k;
      } else {
        out += text[k];
      }
    }
    return out;
  }
  const DemoInfo& source = findDemo(from);
  if (source.file.empty())
    throw ParamError("--from " + from + ": '" + source.name +
                     "' is still a C++ demo, not a scene file; scenes: opensim list");
  return "# " + name + ": made with `opensim new " + name + " --from " + from + "` from " +
         source.file.filename().string() + "\n" + readText(source.file);
}

void addSceneCommands(CLI::App& app, std::function<void(int)> setExit) {
  auto* check = app.add_subcommand("check", "Validate scene files (exit 0, or 2 with every error)");
  static std::vector<std::string> files;
  check->add_option("files", files, "Scene files (.toml)")->required();
  check->callback([setExit] { setExit(checkScenes(files, stdout, stderr)); });

  auto* make = app.add_subcommand("new", "Write NAME.toml, a commented scene to start from");
  static std::string name, from;
  make->add_option("name", name, "Name of the new scene (the file is NAME.toml)")->required();
  make->add_option("--from", from, "Start from this scene (a name from opensim list, or a file)");
  make->callback([setExit] {
    const fs::path file = name.ends_with(".toml") ? fs::path(name) : fs::path(name + ".toml");
    std::error_code ec;
    if (fs::exists(file, ec))
      throw ParamError("new: " + file.string() + " exists; not overwritten");
    writeAtomic(file, newSceneText(file.stem().string(), from));
    std::printf("wrote %s\ncheck it:  opensim check %s\nrender it: opensim render %s\n",
                file.c_str(), file.c_str(), file.c_str());
    setExit(0);
  });

  auto* schema = app.add_subcommand("scene", "The scene format: its JSON Schema or its reference");
  static bool json = false, markdown = false;
  schema->add_flag("--schema", json, "Print the JSON Schema of scene files (for editors)");
  schema->add_flag("--markdown", markdown, "Print the key reference of docs/scenes.md");
  schema->callback([setExit] {
    if (json == markdown) throw ParamError("scene: give --schema or --markdown");
    std::fputs(json ? scene::jsonSchema().c_str() : scene::markdownReference().c_str(), stdout);
    setExit(0);
  });

  // --scenes DIR on list and render: the scene files of DIR join the registry.
  for (const char* command : {"list", "render"}) {
    if (auto* sub = app.get_subcommand(command)) {
      sub->add_option("--scenes",
                      "Also the scene files (*.toml) in this folder (or $OPENSIM_SCENES)")
          ->each([](const std::string& dir) { addSceneFolder(dir); });
    }
  }
}

}  // namespace opensim::demos
