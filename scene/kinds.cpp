// The one table per named section: what `kind = "..."` may say, its keys, and how it is built.
#include "scene/kinds.h"

#include <array>
#include <cmath>

#include "io/mesh_io.h"
#include "scene/expression_force.h"
#include "scene/merges.h"
#include "sim/boids.h"
#include "sim/curl_noise.h"
#include "sim/forces.h"
#include "sim/gas.h"
#include "sim/random.h"
#include "sim/spring_system.h"
#include "sim/voxel_grid.h"

namespace opensim::scene {

std::string regenerateAssetsHint() {
  return "regenerate the assets with: cmake --build build/release --target make_assets"
         " (or set OPENSIM_ASSETS to the folder that holds them)";
}

std::filesystem::path Build::file(const std::string& name) const {
  std::error_code ec;
  if (std::filesystem::exists(sceneFolder / name, ec)) return sceneFolder / name;
  if (std::filesystem::exists(assetsFolder / name, ec)) return assetsFolder / name;
  throw std::runtime_error("missing file " + (assetsFolder / name).string() +
                           " (nor beside the scene); " + regenerateAssetsHint());
}

const SetRange* Build::set(Reader& r, const std::string& key) const {
  const std::string name = r.text(key);
  if (auto it = sets.find(name); it != sets.end()) return &it->second;
  std::vector<std::string> names;
  for (const auto& [n, s] : sets) names.push_back(n);
  const std::string close = nearest(name, names);
  r.error(key, "no particle set '" + name + "' (sets are made before they are used)" +
                   (close.empty() ? "" : "; did you mean '" + close + "'?"));
  return nullptr;
}

namespace {

// Adds `positions` as particles with the set's common per-particle keys; returns the range.
void addSet(Reader& r, Build& b, const std::vector<Eigen::Vector3d>& positions,
            std::vector<double> masses = {}, std::vector<double> charges = {},
            std::vector<Eigen::Vector3d> velocities = {}) {
  auto& ps = b.sim.particles();
  const double mass = r.number("mass"), charge = r.number("charge");
  const Eigen::Vector3d velocity = r.vec3("velocity");
  const int first = ps.size(), n = int(positions.size());
  auto sized = [&](const char* key, size_t size) {
    if (size != 0 && size != positions.size())
      r.error(key, std::to_string(size) + " values for " + std::to_string(n) + " particles");
    return size == positions.size();
  };
  const bool ownMass = sized("masses", masses.size()), ownCharge = sized("charges", charges.size()),
             ownVelocity = sized("velocities", velocities.size());
  // One resize for the set (one add() a particle reallocates every array each time).
  Eigen::Matrix3Xd x(3, n);
  for (int i = 0; i < n; ++i) x.col(i) = positions[size_t(i)];
  ps.addMany(x, mass);
  for (int i = 0; i < n; ++i) {
    const int p = first + i;
    if (ownMass) ps.setMass(p, masses[size_t(i)]);
    if (ownCharge || charge != 0) ps.setCharge(p, ownCharge ? charges[size_t(i)] : charge);
    const Eigen::Vector3d& v = ownVelocity ? velocities[size_t(i)] : velocity;
    if (!v.isZero(0.0)) ps.setVelocity(p, v);
  }
  // A random start velocity each, uniform in a ball (the same seed, the same velocities).
  if (const double speed = r.number("velocity_random"); speed > 0) {
    sim::Random random(std::uint64_t(r.integer("velocity_seed")));
    for (int i = first; i < first + n; ++i) {
      const Eigen::Vector3d base = ps.velocity(i), kick = speed * random.inSphere();
      ps.setVelocity(i, base.isZero() ? kick : Eigen::Vector3d(base + kick));
    }
  }
  for (int i : r.integers("blocked")) {
    if (i < 0 || i >= n) {
      r.error("blocked", "particle " + std::to_string(i) + " is not in the set (0.." +
                             std::to_string(n - 1) + ")");
      continue;
    }
    ps.block(first + i);
  }
  b.sets[r.path().substr(r.path().find('.') + 1)] = {first, n, nullptr};
}

void listSet(Reader& r, Build& b) {
  addSet(r, b, r.points("positions"), r.numbers("masses"), r.numbers("charges"),
         r.points("velocities"));
}

// Particle i at start + i * step (the rope's "particle i at (0, 100, i*10)").
void lineSet(Reader& r, Build& b) {
  const int n = r.integer("count");
  const Eigen::Vector3d start = r.vec3("start"), step = r.vec3("step");
  std::vector<Eigen::Vector3d> x;
  for (int i = 0; i < n; ++i)
    x.emplace_back(start.x() + step.x() * i, start.y() + step.y() * i, start.z() + step.z() * i);
  addSet(r, b, x);
}

// nx x ny x nz points, x fastest.
void gridSet(Reader& r, Build& b) {
  const int nx = r.integer("nx"), ny = r.integer("ny"), nz = r.integer("nz");
  const Eigen::Vector3d origin = r.vec3("origin"), spacing = r.vec3("spacing");
  std::vector<Eigen::Vector3d> x;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        x.push_back(origin + spacing.cwiseProduct(Eigen::Vector3d(i, j, k)));
  addSet(r, b, x);
}

// Uniform points in a shape; the same seed gives the same points on every platform.
void randomSet(Reader& r, Build& b) {
  const int n = r.integer("count");
  const std::string shape = r.text("shape");
  const Eigen::Vector3d centre = r.vec3("centre"), half = r.vec3("size") / 2;
  const double radius = r.number("radius"), height = r.number("height");
  sim::Random random(std::uint64_t(r.integer("seed")));  // the same points on every platform
  const auto u = [&] { return random.uniform(); };
  std::vector<Eigen::Vector3d> x;
  while (int(x.size()) < n) {
    const Eigen::Vector3d c(2 * u() - 1, 2 * u() - 1, 2 * u() - 1);  // in the cube [-1, 1]^3
    if (shape == "box") {
      x.push_back(centre + half.cwiseProduct(c));
    } else if (shape == "sphere") {
      if (c.squaredNorm() <= 1) x.push_back(centre + radius * c);
    } else if (shape == "disc") {  // in the xz plane
      if (c.x() * c.x() + c.z() * c.z() <= 1)
        x.push_back(centre + radius * Eigen::Vector3d(c.x(), 0, c.z()));
    } else {  // cone, apex at the centre, opening upwards (+y) to `radius` at `height`
      const double y = (c.y() + 1) / 2;
      if (c.x() * c.x() + c.z() * c.z() <= y * y)
        x.push_back(centre + Eigen::Vector3d(radius * c.x(), height * y, radius * c.z()));
    }
  }
  // Random velocities (effects group): drawn after every position, so a scene without a
  // `speed` keeps its points.
  const double speed = r.number("speed"), spread = r.number("speed_spread");
  const Eigen::Vector3d direction = r.vec3("direction");
  const double angle = r.number("angle") * M_PI / 180;
  if (speed == 0) return addSet(r, b, x);
  if (direction.norm() == 0) return r.error("direction", "a zero direction");
  std::vector<Eigen::Vector3d> v;
  for (size_t i = 0; i < x.size(); ++i) {
    const double s = speed * (1 + spread * (2 * random.uniform() - 1));
    v.push_back(r.vec3("velocity") + s * random.inCone(direction.normalized(), angle));
  }
  addSet(r, b, x, {}, {}, v);
}

// The vertices on a mesh's border: the ends of edges that only one triangle has.
std::vector<int> borderVertices(const sim::Mesh& mesh) {
  std::map<std::array<int, 2>, int> uses;
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k)
      ++uses[{std::min(t[size_t(k)], t[size_t((k + 1) % 3)]),
              std::max(t[size_t(k)], t[size_t((k + 1) % 3)])}];
  std::vector<char> border(size_t(mesh.vertexCount()), 0);
  for (const auto& [edge, count] : uses)
    if (count == 1) border[size_t(edge[0])] = border[size_t(edge[1])] = 1;
  std::vector<int> out;
  for (int v = 0; v < mesh.vertexCount(); ++v)
    if (border[size_t(v)]) out.push_back(v);
  return out;
}

// A particle per vertex of a mesh file, in the file's vertex order.
void meshSet(Reader& r, Build& b) {
  const std::string name = r.text("file");
  const int expected = r.integer("vertices");
  try {
    auto mesh = std::make_shared<sim::Mesh>(io::loadMesh(b.file(name)));
    // Scaled only when asked: a scaling by 1 would still turn -0 coordinates into +0.
    if (const double scale = r.number("scale"); scale != 1)
      *mesh *= Eigen::Affine3d(Eigen::Scaling(scale));
    if (expected > 0 && mesh->vertexCount() != expected) {
      r.error("vertices", name + " has " + std::to_string(mesh->vertexCount()) +
                              " vertices, expected " + std::to_string(expected));
      return;
    }
    addSet(r, b, mesh->vertices);
    SetRange& set = b.sets[r.path().substr(r.path().find('.') + 1)];
    set.mesh = mesh;
    if (r.flag("pin_border"))
      for (int v : borderVertices(*mesh)) b.sim.particles().block(set.first + v);
  } catch (const std::exception& e) {
    r.error("file", e.what());
  }
}

void weight(Reader& r, Build& b) {
  const auto g = r.vec3Track("g");
  auto* f = &b.sim.forces().add<sim::Weight>(g.at(0));
  b.animate(g, [f](const Eigen::Vector3d& v) { f->g = v; });
}

void viscosity(Reader& r, Build& b) {
  const auto k = r.track("k");
  if (k.constant() && k.at(0) == 0) return;  // k = 0: no force (nothing to add)
  auto* f = &b.sim.forces().add<sim::Viscosity>(k.at(0));
  b.animate(k, [f](double v) { f->k = v; });
}

void gravitation(Reader& r, Build& b) {
  const auto G = r.track("G");
  auto* f = &b.sim.forces().add<sim::PairwiseGravitation>(G.at(0), r.number("softening"));
  b.animate(G, [f](double v) { f->G = v; });
}

void coulomb(Reader& r, Build& b) {
  const auto C = r.track("C");
  auto* f = &b.sim.forces().add<sim::PairwiseCoulomb>(C.at(0), r.number("softening"));
  b.animate(C, [f](double v) { f->C = v; });
}

// Damped springs of one set: a chain (i, i+1), explicit pairs, or the edges of its mesh.
void springs(Reader& r, Build& b) {
  const SetRange* set = b.set(r, "set");
  const std::string topology = r.text("topology");
  const auto ksTrack = r.track("ks"), kdTrack = r.track("kd");
  const double rest = r.number("rest"), ks = ksTrack.at(0), kd = kdTrack.at(0);
  const auto pairs = r.integers("pairs");
  if (!set) return;
  const auto& x = b.sim.particles().positions();
  sim::SpringList list;
  auto join = [&](int i, int j) {
    if (i < 0 || j < 0 || i >= set->count || j >= set->count || i == j) {
      r.error("pairs", "spring (" + std::to_string(i) + ", " + std::to_string(j) +
                           ") does not join two particles of the set");
      return;
    }
    const int a = set->first + i, c = set->first + j;
    list.add(a, c, rest >= 0 ? rest : (x.col(c) - x.col(a)).norm(), ks, kd);
  };
  if (topology == "chain") {
    for (int i = 0; i + 1 < set->count; ++i) join(i, i + 1);
  } else if (topology == "pairs") {
    if (pairs.size() % 2) r.error("pairs", "an odd count; expected i0, j0, i1, j1, ...");
    for (size_t k = 0; k + 1 < pairs.size(); k += 2) join(pairs[k], pairs[k + 1]);
  } else {
    if (!set->mesh) {
      r.error("topology", "'mesh-edges' needs a set of kind 'mesh'");
      return;
    }
    list = sim::springsFromMesh(
        *set->mesh, rest >= 0 ? sim::RestLength::fixed(rest) : sim::RestLength::edgeLength(), ks,
        kd, set->first);
  }
  auto* springs = &b.sim.forces().add<sim::SpringForce>(std::move(list)).springs;
  b.springs.push_back(springs);
  const auto setAll = [springs](const double* newKs, const double* newKd) {
    for (int s = 0; s < springs->size(); ++s) {
      const auto& old = (*springs)[s];
      springs->set(s, old.rest, newKs ? *newKs : old.ks, newKd ? *newKd : old.kd);
    }
  };
  b.animate(ksTrack, [setAll](double v) { setAll(&v, nullptr); });
  b.animate(kdTrack, [setAll](double v) { setAll(nullptr, &v); });
}

void voxelField(Reader& r, Build& b) {
  const Eigen::Vector3d origin = r.vec3("origin"), cell = r.vec3("cell");
  const int n = r.integer("cells");
  const double magnitude = r.number("magnitude");
  const std::string pattern = r.text("pattern");
  const double radius = r.number("radius");
  sim::VectorField grid(origin, cell, Eigen::Vector3i(n, n, n));
  if (pattern == "centre")
    grid = sim::centrePointingField(std::move(grid), magnitude);
  else if (pattern == "outward")
    grid = sim::outwardField(std::move(grid), magnitude);
  else {
    const Eigen::Vector3d centre = grid.centre();
    grid = sim::sphereSurfaceField(std::move(grid), centre, radius, magnitude);
  }
  const auto* field = &b.sim.forces().add<sim::VoxelFieldForce>(std::move(grid)).field;
  if (b.fields) b.fields->push_back(field);
}

void expression(Reader& r, Build& b) {
  std::vector<ExpressionForce::Component> parts;
  for (const char* key : {"fx", "fy", "fz"}) {
    const toml::node* n = r.table().get(key);
    parts.push_back({r.text(key), n ? placeOf(*n) : Place{}, r.path() + "." + key});
  }
  try {
    b.sim.forces().add<ExpressionForce>(parts, r.context().params);
  } catch (const ExpressionError& e) {
    r.context().diagnostics.error(e.place, e.key, e.what());
  }
}

// Effects group (gases, flock, smoke, sparks): Reynolds's boids, curl noise, hard spheres.
void boids(Reader& r, Build& b) {
  sim::BoidRules rules;
  rules.radius = r.number("radius");
  rules.separation = r.number("separation");
  rules.separate = r.number("separate");
  rules.align = r.number("align");
  rules.cohere = r.number("cohere");
  rules.cruise = r.number("cruise");
  rules.speedRate = r.number("speed_rate");
  rules.home = r.vec3("home");
  rules.reach = r.number("reach");
  rules.homeRate = r.number("home_rate");
  if (rules.separation > rules.radius) return r.error("separation", "larger than `radius`");
  b.sim.forces().add<sim::BoidsForce>(rules);
}

void curlNoise(Reader& r, Build& b) {
  sim::CurlNoiseParams p;
  p.scale = r.number("scale");
  p.speed = r.number("speed");
  p.evolve = r.number("evolve");
  p.seed = std::uint64_t(r.integer("seed"));
  b.sim.forces().add<sim::CurlNoiseForce>(p, r.number("k"));
}

void hardSpheres(Reader& r, Build& b) {
  auto spheres = std::make_shared<sim::HardSpheres>(r.number("radius"), r.number("restitution"));
  b.sim.addAfterStep([spheres](sim::ParticleSystem& ps, double) { spheres->resolve(ps); });
}

void planeCollider(Reader& r, Build& b) {
  const Eigen::Vector3d normal = r.vec3("normal"), point = r.vec3("point");
  const double e = r.number("restitution");
  if (normal.norm() == 0) return r.error("normal", "a zero normal");
  b.sim.colliders().add<sim::PlaneCollider>(sim::Plane::throughPoint(normal, point), e);
}

void addTriangle(Reader& r, Build& b, const Eigen::Vector3d& p, const Eigen::Vector3d& q,
                 const Eigen::Vector3d& s, double e, double tolerance, bool thesis) {
  try {
    b.sim.colliders().add<sim::TriangleCollider>(
        sim::Triangle(p, q, s), e, tolerance,
        thesis ? sim::TriangleCollider::InsideTest::ThesisArea
               : sim::TriangleCollider::InsideTest::EdgeFunctions);
  } catch (const std::invalid_argument& err) {
    r.error("a", err.what());
  }
}

void triangleCollider(Reader& r, Build& b) {
  const Eigen::Vector3d p = r.vec3("a"), q = r.vec3("b"), s = r.vec3("c");
  const double e = r.number("restitution"), tolerance = r.number("tolerance");
  const bool thesis = r.text("inside") == "area";
  addTriangle(r, b, p, q, s, e, tolerance, thesis);
  if (b.shapes) {  // for the views: the triangle as a one-triangle mesh, corners in order
    auto mesh = std::make_shared<sim::Mesh>();
    mesh->vertices = {p, q, s};
    mesh->triangles = {{0, 1, 2}};
    b.shapes->push_back({Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), mesh});
  }
}

// Six inward-facing planes: particles inside stay inside.
void boxCollider(Reader& r, Build& b) {
  const Eigen::Vector3d lo = r.vec3("min"), hi = r.vec3("max");
  const double e = r.number("restitution");
  for (int a = 0; a < 3; ++a) {
    Eigen::Vector3d n = Eigen::Vector3d::Zero();
    n[a] = 1;
    b.sim.colliders().add<sim::PlaneCollider>(sim::Plane::throughPoint(n, lo), e);
    b.sim.colliders().add<sim::PlaneCollider>(sim::Plane::throughPoint(-n, hi), e);
  }
  if (b.shapes) b.shapes->push_back({lo, hi, nullptr});
}

void meshCollider(Reader& r, Build& b) {
  const std::string name = r.text("file");
  const double e = r.number("restitution"), tolerance = r.number("tolerance");
  try {
    auto mesh = std::make_shared<sim::Mesh>(io::loadMesh(b.file(name)));
    if (tolerance == 0) {  // one collider behind a bounding box: paths far away cost one test
      b.sim.colliders().add<sim::MeshCollider>(*mesh, e);
    } else {
      for (const auto& t : mesh->triangles)
        addTriangle(r, b, mesh->vertices[size_t(t[0])], mesh->vertices[size_t(t[1])],
                    mesh->vertices[size_t(t[2])], e, tolerance, false);
    }
    if (b.shapes) b.shapes->push_back({Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), mesh});
  } catch (const std::exception& err) {
    r.error("file", err.what());
  }
}

}  // namespace

Keys styleKeys(const std::string& defaultStyle) {
  std::vector<std::string> styles{"spheres", "sprites", "lines", "trails", "surface", "none"};
  std::erase(styles, defaultStyle);
  styles.insert(styles.begin(), defaultStyle);
  return {
      choiceOf("style", styles,
               "how the generic view draws it: lines join particle i to i+1; trails draw each "
               "particle's last `style_trail` frames; surface draws a mesh set's triangles"),
      number("style_radius", "1", 0, kInf, "length", "spheres: radius"),
      number("style_size", "1", 0, kInf, "length", "sprites: side of each camera-facing square"),
      keyOf("style_color", Type::Color, "[0.9, 0.9, 0.9, 1]", "colour"),
      keyOf("style_texture", Type::String, "",
            "sprites, surface: image file beside the scene or in the assets folder (sprites "
            "without one: a soft spot)"),
      choiceOf("style_blend", {"additive", "alpha"},
               "sprites: additive (glows, order-free) or alpha (covers)"),
      integer("style_trail", "10", 1, 1000, "trails: frames of each particle's path drawn"),
  };
}

const Keys& setKeys() {
  static const Keys keys = [] {
    Keys k{
        number("mass", "1", 1e-12, kInf, "", "mass of every particle"),
        number("charge", "0", -kInf, kInf, "", "charge of every particle (Coulomb)"),
        keyOf("velocity", Type::Vec3, "[0, 0, 0]", "start velocity of every particle"),
        number("velocity_random", "0", 0, kInf, "length/s",
               "adds to each a random velocity uniform in a ball of this radius"),
        integer("velocity_seed", "1", 0, 2147483647, "seed of the random velocities"),
        keyOf("blocked", Type::Integers, "[]", "particles (indices in the set) that never move"),
    };
    for (auto& s : styleKeys("spheres")) k.push_back(s);
    return k;
  }();
  return keys;
}

const std::vector<KindEntry>& setKinds() {
  static const std::vector<KindEntry> kinds{
      {{"list",
        "explicit particles",
        {keyOf("positions", Type::Points, kRequired, "one [x, y, z] per particle"),
         keyOf("velocities", Type::Points, "[]", "per-particle start velocities (or none)"),
         keyOf("masses", Type::Numbers, "[]", "per-particle masses (or none: `mass`)"),
         keyOf("charges", Type::Numbers, "[]", "per-particle charges (or none: `charge`)")}},
       listSet},
      {{"line",
        "particle i at start + i * step",
        {integer("count", kRequired, 1, 1e7, "number of particles"),
         keyOf("start", Type::Vec3, "[0, 0, 0]", "the first particle"),
         keyOf("step", Type::Vec3, "[1, 0, 0]", "from one particle to the next")}},
       lineSet},
      {{"grid",
        "a lattice, x fastest",
        {integer("nx", "1", 1, 1e4, "points along x"), integer("ny", "1", 1, 1e4, "points along y"),
         integer("nz", "1", 1, 1e4, "points along z"),
         keyOf("origin", Type::Vec3, "[0, 0, 0]", "the first point"),
         keyOf("spacing", Type::Vec3, "[1, 1, 1]", "distance between neighbours per axis")}},
       gridSet},
      {{"random",
        "uniform points in a shape",
        {integer("count", kRequired, 1, 1e7, "number of particles"),
         choiceOf("shape", {"box", "sphere", "disc", "cone"},
                  "the shape (disc: xz plane; cone: apex at centre, opening up)"),
         keyOf("centre", Type::Vec3, "[0, 0, 0]", "centre of the shape"),
         keyOf("size", Type::Vec3, "[1, 1, 1]", "box side lengths"),
         number("radius", "1", 0, kInf, "", "sphere/disc radius, cone radius at its height"),
         number("height", "1", 0, kInf, "", "cone height"),
         integer("seed", "1", 0, 2147483647, "random seed (same seed, same points)"),
         number("speed", "0", 0, kInf, "length/s",
                "each particle also gets this speed in a random direction (added to `velocity`)"),
         number("speed_spread", "0", 0, 1, "",
                "speeds uniform in speed * [1 - spread, 1 + spread]"),
         keyOf("direction", Type::Vec3, "[0, 1, 0]", "the axis of the random directions"),
         number("angle", "180", 0, 180, "degrees",
                "directions uniform within this angle of `direction` (180: any direction)")}},
       randomSet},
      {{"mesh",
        "a particle per vertex of a mesh file (assimp: ASE, OBJ, ...)",
        {keyOf("file", Type::String, kRequired,
               "mesh file, beside the scene or in the assets folder"),
         integer("vertices", "0", 0, 1e8, "expected vertex count (0: any)"),
         keyOf("pin_border", Type::Bool, "false",
               "block every vertex on the mesh's border (edges of one triangle only): a "
               "membrane held by its rim"),
         number("scale", "1", 1e-9, kInf, "",
                "the mesh scaled by this about its origin first (the thesis's mesh *= matrix)")}},
       meshSet},
  };
  return kinds;
}

const Keys& forceKeys() {
  static const Keys keys{};
  return keys;
}

const std::vector<KindEntry>& forceKinds() {
  static const std::vector<KindEntry> kinds{
      {{"weight",
        "f = m g on every particle (thesis 3.4.1)",
        {animated(keyOf("g", Type::Vec3, "[0, -9, 0]", "acceleration of gravity"))}},
       weight},
      {{"viscosity",
        "air drag f = -k v (thesis 3.4.2); k = 0 adds nothing",
        {animated(number("k", kRequired, 0, kInf, "", "drag coefficient"))}},
       viscosity},
      {{"gravitation",
        "pairwise f = G m1 m2 / r^2 (thesis 3.4.3)",
        {animated(number("G", "1", 0, kInf, "", "gravitational constant")),
         number("softening", "0", 0, kInf, "length", "eps in r^2 + eps^2")}},
       gravitation},
      {{"coulomb",
        "pairwise f = C q1 q2 / r^2, like charges repel (thesis 3.4.4)",
        {animated(number("C", "200", -kInf, kInf, "", "Coulomb constant")),
         number("softening", "0", 0, kInf, "length", "eps in r^2 + eps^2")}},
       coulomb},
      {{"springs",
        "damped springs (thesis 3.4.5): a chain, pairs, or a mesh's edges (createFromMesh)",
        {keyOf("set", Type::String, kRequired, "the particle set they join"),
         choiceOf("topology", {"chain", "pairs", "mesh-edges"}, "which particles are joined"),
         number("rest", "-1", -1, kInf, "length",
                "rest length; -1: the start distance (mesh: edge length)"),
         animated(number("ks", kRequired, 0, kInf, "", "stiffness")),
         animated(number("kd", "0", 0, kInf, "", "damping along the spring")),
         keyOf("pairs", Type::Integers, "[]",
               "topology 'pairs': i0, j0, i1, j1, ... (set indices)")}},
       springs},
      {{"voxel-field",
        "a force stored per cell of a cubic voxel grid (thesis 3.4.6)",
        {keyOf("origin", Type::Vec3, "[-100, -100, -100]", "the grid's corner"),
         keyOf("cell", Type::Vec3, "[20, 20, 20]", "cell size"),
         integer("cells", "10", 1, 512, "cells per axis"),
         choiceOf("pattern", {"centre", "outward", "sphere-surface"}, "the field's shape"),
         number("magnitude", "10", 0, kInf, "force", "length of every cell's vector"),
         number("radius", "50", 0, kInf, "length", "sphere-surface: the sphere's radius")}},
       voxelField},
      {{"expression",
        "a user force: fx, fy, fz expressions (muParser) of x, y, z, vx, vy, vz, t, m, q, i and "
        "the [params]",
        {keyOf("fx", Type::String, "0", "x component of the force"),
         keyOf("fy", Type::String, "0", "y component of the force"),
         keyOf("fz", Type::String, "0", "z component of the force")}},
       expression},
      // Effects group (gases, flock, smoke, sparks).
      {{"boids",
        "Reynolds's flocking rules (separation, alignment, cohesion) and a cruise speed, "
        "neighbours found with a uniform grid: O(n) a step",
        {number("radius", "2", 1e-9, kInf, "length", "the neighbourhood a boid sees"),
         number("separation", "0.7", 0, kInf, "length", "nearer than this, push apart"),
         number("separate", "1.5", 0, kInf, "length/s^2",
                "separation weight: a = w sum (x_i - x_j) separation / d^2"),
         number("align", "1", 0, kInf, "1/s", "alignment rate: a = w (mean v_j - v_i)"),
         number("cohere", "0.4", 0, kInf, "1/s^2", "cohesion rate: a = w (centre_j - x_i)"),
         number("cruise", "1", 0, kInf, "length/s", "preferred speed"),
         number("speed_rate", "0.5", 0, kInf, "1/s", "rate of the pull to the cruise speed"),
         keyOf("home", Type::Vec3, "[0, 0, 0]", "the centre of the bounds"),
         number("reach", "0", 0, kInf, "length", "beyond this distance from `home`, turn back"),
         number("home_rate", "0", 0, kInf, "1/s^2",
                "how hard: a = -w (x - home)(1 - reach / |x - home|) (0: no bounds)")}},
       boids},
      {{"curl-noise",
        "drag towards a divergence-free curl-noise flow (Bridson 2007): f = m k (u(x, t) - v)",
        {number("scale", "1", 1e-9, kInf, "length", "size of the swirls"),
         number("speed", "1", -kInf, kInf, "length/s", "the flow's speed scale"),
         number("evolve", "0.2", -kInf, kInf, "1/s", "how fast the pattern changes"),
         integer("seed", "1", 0, 2147483647, "noise seed"),
         number("k", "5", 0, kInf, "1/s", "how fast particles take the flow's velocity")}},
       curlNoise},
  };
  return kinds;
}

const Keys& colliderKeys() {
  static const Keys keys{
      number("restitution", "1", 0, 1, "", "share of the normal speed kept in a bounce"),
  };
  return keys;
}

const std::vector<KindEntry>& colliderKinds() {
  static const std::vector<KindEntry> kinds{
      {{"plane",
        "one-sided plane (thesis 3.6)",
        {keyOf("point", Type::Vec3, "[0, 0, 0]", "a point on the plane"),
         keyOf("normal", Type::Vec3, "[0, 1, 0]", "the side particles bounce off")}},
       planeCollider},
      {{"triangle",
        "two-sided triangle (thesis 3.6)",
        {keyOf("a", Type::Vec3, kRequired, "corner"), keyOf("b", Type::Vec3, kRequired, "corner"),
         keyOf("c", Type::Vec3, kRequired, "corner"),
         number("tolerance", "0", 0, kInf, "",
                "inside-test tolerance (a distance, or an area for 'area')"),
         choiceOf("inside", {"edges", "area"},
                  "inside test: robust edge functions, or the thesis's sum of areas")}},
       triangleCollider},
      {{"box",
        "particles inside stay inside (six planes facing in)",
        {keyOf("min", Type::Vec3, kRequired, "lowest corner"),
         keyOf("max", Type::Vec3, kRequired, "highest corner")}},
       boxCollider},
      {{"mesh",
        "every triangle of a mesh file",
        {keyOf("file", Type::String, kRequired,
               "mesh file, beside the scene or in the assets folder"),
         number("tolerance", "0", 0, kInf, "length", "inside-test tolerance")}},
       meshCollider},
      // Effects group (gases, flock, smoke, sparks).
      {{"hard-spheres",
        "every particle a sphere of `radius`: touching pairs that approach bounce off each "
        "other (after the other colliders, each step)",
        {number("radius", kRequired, 1e-9, kInf, "length", "sphere radius")}},
       hardSpheres},
      {{"merge",
        "a particle of `set` that comes within `distance` of a particle of `into` sticks to "
        "it: both stop (blocked), as a planet falling into its sun (thesis 5.1.2)",
        {keyOf("set", Type::String, kRequired, "the set whose particles merge"),
         keyOf("into", Type::String, kRequired, "the set they merge into"),
         number("distance", kRequired, 0, kInf, "length", "the distance at which they merge")}},
       mergeCollider},
  };
  return kinds;
}

}  // namespace opensim::scene
