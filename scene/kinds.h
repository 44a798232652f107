// The kinds of particle sets, forces and colliders a scene may name with `kind = "..."`:
// each is one entry (name, keys, factory) in its table in kinds.cpp. A factory reads its keys
// from the entry's Reader and adds what it builds to the scene under construction.
#pragma once

#include <filesystem>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <vector>

#include "scene/reader.h"
#include "sim/mesh.h"
#include "sim/random.h"
#include "sim/simulation.h"
#include "sim/spring.h"
#include "sim/voxel_grid.h"

namespace opensim::scene {

// A named range of particles, [first, first + count).
struct SetRange {
  int first = 0, count = 0;
  std::shared_ptr<sim::Mesh> mesh;  // the mesh a `mesh` set was built from (for surfaces)
};

// Something that happens at `time` (an [events.NAME] entry), once or again every `every` s.
struct TimedEvent {
  double time = 0;  // the next time it happens
  std::function<void(sim::ParticleSystem&)> fire;
  double every = 0;  // 0: once
  std::string kind;
  std::shared_ptr<sim::Random> random;  // the stream it draws from, if any (checkpoints)
  Eigen::Vector3d velocityMax = Eigen::Vector3d::Zero();   // scatter: the largest velocity given
  double last = std::numeric_limits<double>::quiet_NaN();  // when it last happened (NaN: not yet)
  bool done = false;                                       // a single event that has happened
};

// A collider as the generic view draws it: a box's edges, or a mesh's surface.
struct ColliderShape {
  Eigen::Vector3d lo = Eigen::Vector3d::Zero(), hi = Eigen::Vector3d::Zero();  // box
  std::shared_ptr<sim::Mesh> mesh;                                             // mesh
};

struct Merge;  // scene/merges.h

// The scene being built.
// How to get the committed assets back (cited by every missing-file error).
std::string regenerateAssetsHint();

struct Build {
  sim::Simulation& sim;
  std::map<std::string, SetRange>& sets;
  std::vector<const sim::SpringList*>& springs;  // every spring force's list (overlays)
  std::filesystem::path sceneFolder, assetsFolder;
  // What changes during the run: keyframed values, set at the start of every solver step
  // from the time then, and the events.
  std::vector<std::function<void(double)>>* animations = nullptr;
  std::vector<TimedEvent>* events = nullptr;
  std::vector<const sim::VectorField*>* fields = nullptr;  // voxel fields (the field overlay)
  std::vector<ColliderShape>* shapes = nullptr;            // the colliders the generic view draws
  std::vector<std::shared_ptr<Merge>>* merges = nullptr;   // merge colliders (views, checkpoints)
  // Keeps `apply(track.at(t))` running when `track` changes with time.
  template <class T, class Apply>
  void animate(const sim::Keyframes<T>& track, Apply apply) const {
    if (!track.constant() && animations)
      animations->push_back([track, apply](double t) { apply(track.at(t)); });
  }
  // A file named by a scene: beside the scene file, else in the assets folder; neither: throws,
  // naming both and how to regenerate the assets.
  std::filesystem::path file(const std::string& name) const;
  // The set named by key `key` of r (reported there when unknown); null then.
  const SetRange* set(Reader& r, const std::string& key) const;
};

struct KindEntry {
  Kind kind;
  std::function<void(Reader&, Build&)> make;
};

const std::vector<KindEntry>& setKinds();
const std::vector<KindEntry>& forceKinds();
const std::vector<KindEntry>& colliderKinds();
// The common keys of each of these tables (besides `kind`).
const Keys& setKeys();
const Keys& forceKeys();
const Keys& colliderKeys();
// The look keys of a set or an emitter (style, style_radius, ...), `defaultStyle` first.
Keys styleKeys(const std::string& defaultStyle);

}  // namespace opensim::scene
