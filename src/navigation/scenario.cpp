// Scenario files: strict YAML (every mapping checked with allowOnly), terrain from a map file or
// seeded primitives, tasks from a list, the authors' task file, a route or a seeded generator.
// The format is documented in scenarios/README.md.

#include "terranav/navigation/scenario.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>

#include "terranav/core/checked.hpp"
#include "terranav/core/error.hpp"
#include "terranav/core/random.hpp"
#include "terranav/core/text_io.hpp"
#include "terranav/core/yaml_config.hpp"
#include "terranav/terrain/terrain_builder.hpp"

namespace terranav {
namespace {

namespace fs = std::filesystem;

constexpr const char* kAuthorsPrefix = "authors:";
// Walls lower than this stay in the heightfield alone (half a wheel's contact patch).
constexpr double kMinSolidFaceM = 0.005;

// Sub-stream of the scenario seed used by the task generator (primitives use their index).
constexpr std::uint64_t kTaskSeedStream = 1000;
// Draws per requested task before the generator gives up.
constexpr int kAttemptsPerTask = 1000;

Eigen::Vector2d readVec2(const ConfigNode& node, const std::string& key) {
  const auto items = node.sequence(key);
  node.check(items.size() == 2, key, "expected [x, y]");
  return {items[0].as<double>(), items[1].as<double>()};
}

// [xmin, xmax, ymin, ymax]; xmin == xmax (or ymin == ymax) pins that coordinate.
Box2 readRegion(const ConfigNode& node, const std::string& key) {
  const auto items = node.sequence(key);
  node.check(items.size() == 4, key, "expected [xmin, xmax, ymin, ymax]");
  Box2 box{{items[0].as<double>(), items[2].as<double>()},
           {items[1].as<double>(), items[3].as<double>()}};
  node.check(box.min.x() <= box.max.x() && box.min.y() <= box.max.y(), key,
             "expected xmin <= xmax and ymin <= ymax");
  return box;
}

// A whole number of at least lo under the budget `limit` (named `what` in the error).
int budgetedCount(const ConfigNode& node, const std::string& key, long long lo, long long limit,
                  const char* what) {
  const double value = node.require<double>(key);
  if (std::isfinite(value) && value > static_cast<double>(limit))
    SizeBudget::require(value, limit, what, node.source(), node.keyPath(key));
  return checkedInt(value, node.source(), node.keyPath(key), lo, limit);
}

double readPositive(const ConfigNode& node, const std::string& key) {
  const double value = node.require<double>(key);
  node.check(value > 0.0, key, "must be positive");
  return value;
}

HeightCombine readCombine(const ConfigNode& node, HeightCombine fallback) {
  if (!node.has("combine")) return fallback;
  const std::string text = node.require<std::string>("combine");
  if (text == "add") return HeightCombine::kAdd;
  if (text == "max") return HeightCombine::kMax;
  if (text == "min") return HeightCombine::kMin;
  if (text == "set") return HeightCombine::kSet;
  node.child("combine").fail("expected add, max, min or set");
}

// Seed of a random primitive: its own `seed` key, else a sub-stream of the scenario seed.
RandomEngine primitiveEngine(const ConfigNode& node, std::uint64_t scenario_seed, std::size_t i) {
  std::uint64_t seed = deriveSeed(scenario_seed, i);
  node.read("seed", seed);
  return RandomEngine(seed);
}

// A box-shaped primitive whose walls become a solid once every primitive is drawn.
struct PendingSolid {
  Box2 box;
  std::pair<double, double> ground;  // heights under it before it was drawn
};

// Seeded Gaussian bumps; their count and total work are bounded by the size budget.
void applyBumps(ElevationMap& map, const ConfigNode& node, std::uint64_t seed, std::size_t i,
                const Box2& whole) {
  node.allowOnly({"type", "combine", "count", "amplitude", "radius", "region", "seed"});
  const int count = budgetedCount(node, "count", 0, sizeBudget().bumps, "bumps");
  const auto amplitude = node.sequence("amplitude");
  node.check(amplitude.size() == 2, "amplitude", "expected [min, max]");
  const auto radius = node.sequence("radius");
  node.check(radius.size() == 2, "radius", "expected [min, max] (Gaussian sigma, m)");
  const double r0 = radius[0].as<double>(), r1 = radius[1].as<double>();
  node.check(r0 > 0.0 && r1 >= r0, "radius", "expected 0 < min <= max");
  // Each bump visits the cells of its 8-sigma square (at most the map): bound the total work.
  const double side = std::min(8.0 * r1 / map.resolution() + 1.0,
                               static_cast<double>(std::max(map.sizeX(), map.sizeY())));
  SizeBudget::require(count * side * side, 20 * sizeBudget().cells,
                      "cells (count x cells per bump)", node.source(), node.keyPath("count"));
  const double a0 = amplitude[0].as<double>(), a1 = amplitude[1].as<double>();
  node.check(a1 >= a0, "amplitude", "expected min <= max");
  const Box2 region = node.has("region") ? readRegion(node, "region") : whole;
  RandomEngine rng = primitiveEngine(node, seed, i);
  drawBumps(map, count, a0, a1, r0, r1, region, rng, readCombine(node, HeightCombine::kAdd));
}

// One primitive. Default combine per type: plane, cone, pit, plateau, bumps, noise add; ramp and
// box take the maximum (a ramp or block rises out of the ground and never digs into a higher one).
void applyPrimitive(ElevationMap& map, const ConfigNode& node, std::uint64_t seed, std::size_t i,
                    std::vector<PendingSolid>& solids) {
  const std::string type = node.require<std::string>("type");
  const Box2 whole{map.geometry().origin, map.geometry().maxCorner()};
  if (type == "plane") {
    node.allowOnly({"type", "combine", "slope", "height"});
    Eigen::Vector2d slope = Eigen::Vector2d::Zero();
    if (node.has("slope")) slope = readVec2(node, "slope");
    double height = 0.0;
    node.read("height", height);
    drawPlane(map, slope.x(), slope.y(), height, readCombine(node, HeightCombine::kAdd));
  } else if (type == "cone") {
    node.allowOnly({"type", "combine", "center", "base_diameter", "top_diameter", "height"});
    Eigen::Vector2d center = Eigen::Vector2d::Zero();
    if (node.has("center")) center = readVec2(node, "center");
    const double base = readPositive(node, "base_diameter");
    double top = 0.0;
    node.read("top_diameter", top);
    node.check(top >= 0.0 && top < base, "top_diameter", "expected 0 <= top < base_diameter");
    drawCone(map, center, base, top, node.require<double>("height"),
             readCombine(node, HeightCombine::kAdd));
  } else if (type == "ramp") {
    node.allowOnly({"type", "combine", "from", "to", "width", "base", "rise"});
    const Eigen::Vector2d from = readVec2(node, "from");
    const Eigen::Vector2d to = readVec2(node, "to");
    node.check((to - from).norm() > 0.0, "to", "must differ from `from`");
    double base = 0.0;
    node.read("base", base);
    drawRamp(map, from, to, readPositive(node, "width"), base, node.require<double>("rise"),
             readCombine(node, HeightCombine::kMax));
  } else if (type == "box" || type == "pit" || type == "plateau") {
    const char* value_key = type == "box" ? "top" : (type == "pit" ? "depth" : "height");
    node.allowOnly({"type", "combine", "min", "max", value_key});
    const Box2 box{readVec2(node, "min"), readVec2(node, "max")};
    node.check(box.min.x() < box.max.x() && box.min.y() < box.max.y(), "max",
               "expected max > min in x and y");
    const double value = node.require<double>(value_key);
    if (type == "pit") node.check(value > 0.0, value_key, "must be positive");
    // box: f = top (absolute height); pit: f = -depth; plateau: f = +height.
    const double f = type == "pit" ? -value : value;
    const HeightCombine combine =
        readCombine(node, type == "box" ? HeightCombine::kMax : HeightCombine::kAdd);
    const auto ground = heightRangeIn(map, box);
    drawBox(map, box, f, combine);
    // Raised boxes have vertical walls; a pit's walls face down and the heightfield keeps them.
    const bool raises = type == "box" ? combine != HeightCombine::kMin : type == "plateau";
    if (raises && ground) solids.push_back({box, *ground});
  } else if (type == "bumps") {
    applyBumps(map, node, seed, i, whole);
  } else if (type == "noise") {
    node.allowOnly({"type", "combine", "amplitude", "cell", "region", "seed"});
    const double amplitude = node.require<double>("amplitude");
    node.check(amplitude >= 0.0, "amplitude", "must not be negative");
    double cell = 0.0;  // white noise unless a lattice spacing is given
    node.read("cell", cell);
    node.check(cell >= 0.0, "cell", "must not be negative");
    const Box2 region = node.has("region") ? readRegion(node, "region") : whole;
    RandomEngine rng = primitiveEngine(node, seed, i);
    drawNoise(map, amplitude, cell, region, rng, readCombine(node, HeightCombine::kAdd));
  } else {
    node.child("type").fail(
        "unknown primitive type; valid types are: plane, cone, ramp, box, pit, plateau, "
        "bumps, noise");
  }
}

GridGeometry readGridGeometry(const ConfigNode& terrain) {
  const Eigen::Vector2d size = readVec2(terrain, "size");
  terrain.check(size.x() > 0.0 && size.y() > 0.0, "size", "expected positive [x_m, y_m]");
  GridGeometry g;
  g.resolution = readPositive(terrain, "resolution");
  terrain.check(
      g.resolution >= kMinResolutionM && g.resolution <= kMaxResolutionM, "resolution",
      "must be from " + toText(kMinResolutionM) + " to " + toText(kMaxResolutionM) + " m");
  const double nx = size.x() / g.resolution, ny = size.y() / g.resolution;
  // Checked in double before the casts below and before any cell is allocated.
  GridGeometry::checkSize(std::max(1.0, std::round(nx)), std::max(1.0, std::round(ny)),
                          terrain.source(), terrain.keyPath("size"));
  g.size_x = static_cast<int>(std::lround(nx));
  g.size_y = static_cast<int>(std::lround(ny));
  terrain.check(g.size_x >= 1 && g.size_y >= 1 && std::abs(nx - g.size_x) < 1e-6 * nx &&
                    std::abs(ny - g.size_y) < 1e-6 * ny,
                "size", "must be a whole multiple of the resolution");
  g.origin = terrain.has("origin") ? readVec2(terrain, "origin") : Eigen::Vector2d(-0.5 * size);
  g.validate(terrain.source() + ": " + terrain.path());
  return g;
}

ElevationMap buildTerrain(const ConfigNode& terrain, const std::string& base_dir,
                          const ScenarioContext& context, std::uint64_t seed,
                          std::vector<SolidBox>& solids) {
  terrain.allowOnly({"map", "size", "resolution", "origin", "base_height", "primitives"});
  ElevationMap map;
  if (terrain.has("map")) {
    for (const char* key : {"size", "resolution", "origin", "base_height"})
      terrain.check(!terrain.has(key), key,
                    "not allowed together with `map` (the map file sets it)");
    const std::string file = resolveScenarioPath(terrain.require<std::string>("map"), base_dir,
                                                 context, terrain.source(), terrain.keyPath("map"));
    map = loadElevationMap(file);
  } else {
    double base_height = 0.0;
    terrain.read("base_height", base_height);
    map = makeFlatMap(readGridGeometry(terrain), base_height);
  }
  if (terrain.has("primitives")) {
    const auto primitives = terrain.sequence("primitives");
    std::vector<PendingSolid> pending;
    for (std::size_t i = 0; i < primitives.size(); ++i) {
      applyPrimitive(map, primitives[i], seed, i, pending);
      // Huge slopes or amplitudes overflow float heights: refuse them at the primitive.
      const float* z = map.elevation().data();
      const bool ok = std::all_of(z, z + map.elevation().size(), [](float v) {
        return std::isnan(v) || std::abs(v) <= kMaxExtentM;
      });
      primitives[i].check(ok, "type",
                          "makes heights beyond " + toText(kMaxExtentM) +
                              " m (or infinite); use smaller slopes, heights or amplitudes");
    }
    for (const PendingSolid& p : pending)
      if (auto solid = solidOfBox(map, p.box, p.ground, kMinSolidFaceM)) solids.push_back(*solid);
  }
  return map;
}

Pose2 readPose(const ConfigNode& node, const std::string& key, bool& has_yaw) {
  const auto items = node.sequence(key);
  node.check(items.size() == 2 || items.size() == 3, key, "expected [x, y] or [x, y, yaw]");
  Pose2 pose{items[0].as<double>(), items[1].as<double>(), 0.0};
  has_yaw = items.size() == 3;
  if (has_yaw) pose.yaw = wrapAngle(items[2].as<double>());
  return pose;
}

double headingOf(const Eigen::Vector2d& from, const Eigen::Vector2d& to) {
  const Eigen::Vector2d d = to - from;
  return d.squaredNorm() > 0.0 ? std::atan2(d.y(), d.x()) : 0.0;
}

std::vector<NavTask> readTaskList(const ConfigNode& list) {
  std::vector<NavTask> tasks;
  for (const ConfigNode& item : list.elements()) {
    item.allowOnly({"start", "goal"});
    bool start_yaw = false, goal_yaw = false;
    NavTask t;
    t.id = static_cast<int>(tasks.size());
    t.start = readPose(item, "start", start_yaw);
    t.goal = readPose(item, "goal", goal_yaw);
    // A missing yaw faces the goal, as in the authors' tasks.
    const double heading = headingOf(t.start.position(), t.goal.position());
    if (!start_yaw) t.start.yaw = heading;
    if (!goal_yaw) t.goal.yaw = heading;
    tasks.push_back(t);
  }
  return tasks;
}

std::vector<NavTask> readRoute(const ConfigNode& route_node, Path& route) {
  route_node.allowOnly({"waypoints"});
  const auto points = route_node.sequence("waypoints");
  route_node.check(points.size() >= 2, "waypoints", "a route needs at least two waypoints");
  route.clear();
  for (const ConfigNode& p : points) {
    const auto xy = p.elements();
    if (xy.size() != 2) p.fail("expected [x, y]");
    route.push_back({xy[0].as<double>(), xy[1].as<double>(), 0.0});
  }
  // Each waypoint faces along the segment that leaves it; the last keeps the final heading.
  std::vector<NavTask> tasks;
  for (std::size_t i = 0; i + 1 < route.size(); ++i) {
    route[i].yaw = headingOf(route[i].position(), route[i + 1].position());
    if (i + 2 == route.size()) route[i + 1].yaw = route[i].yaw;
  }
  for (std::size_t i = 0; i + 1 < route.size(); ++i)
    tasks.push_back({static_cast<int>(i), route[i], route[i + 1]});
  return tasks;
}

// True if every cell centre within radius of p is known and the heights there span at most
// max_spread (radius 0: the cell containing p must be known).
bool acceptablePlacement(const ElevationMap& map, const Eigen::Vector2d& p, double radius,
                         double max_spread) {
  const auto cell = map.geometry().cellAt(p);
  if (!cell || !map.isKnown(cell->ix, cell->iy)) return false;
  if (radius <= 0.0) return true;
  // The disk's cell range, clamped to the map in double before the casts.
  const GridGeometry& g = map.geometry();
  const double reach = std::ceil(radius / g.resolution) + 1.0;
  const int x0 = clampedIndex(cell->ix - reach, 0, g.size_x - 1);
  const int x1 = clampedIndex(cell->ix + reach, 0, g.size_x - 1);
  const int y0 = clampedIndex(cell->iy - reach, 0, g.size_y - 1);
  const int y1 = clampedIndex(cell->iy + reach, 0, g.size_y - 1);
  float lo = map.at(cell->ix, cell->iy), hi = lo;
  for (int iy = y0; iy <= y1; ++iy)
    for (int ix = x0; ix <= x1; ++ix) {
      if ((map.geometry().cellCenter({ix, iy}) - p).norm() > radius) continue;
      if (!map.isKnown(ix, iy)) return false;
      lo = std::min(lo, map.at(ix, iy));
      hi = std::max(hi, map.at(ix, iy));
    }
  return hi - lo <= max_spread;
}

std::vector<NavTask> generateTasks(const ConfigNode& gen, const ElevationMap& map,
                                   std::uint64_t scenario_seed) {
  gen.allowOnly({"count", "seed", "start_region", "goal_region", "min_distance", "heading",
                 "clearance_radius", "max_height_spread"});
  const int count = budgetedCount(gen, "count", 1, sizeBudget().tasks, "tasks");
  std::uint64_t seed = deriveSeed(scenario_seed, kTaskSeedStream);
  gen.read("seed", seed);
  const Box2 start_region = readRegion(gen, "start_region");
  const Box2 goal_region = readRegion(gen, "goal_region");
  const Box2 extent{map.geometry().origin, map.geometry().maxCorner()};
  for (const auto& [key, region] :
       {std::pair{"start_region", start_region}, std::pair{"goal_region", goal_region}})
    gen.check(region.min.x() >= extent.min.x() && region.max.x() < extent.max.x() &&
                  region.min.y() >= extent.min.y() && region.max.y() < extent.max.y(),
              key,
              "region leaves the map [" + toText(extent.min.x()) + ", " + toText(extent.max.x()) +
                  ") x [" + toText(extent.min.y()) + ", " + toText(extent.max.y()) + ")");
  double min_distance = 0.0;
  gen.read("min_distance", min_distance);
  gen.check(min_distance >= 0.0, "min_distance", "must not be negative");
  std::string heading = "toward_goal";
  gen.read("heading", heading);
  gen.check(heading == "toward_goal" || heading == "random", "heading",
            "expected toward_goal or random");
  double radius = 0.0, max_spread = 0.0;
  gen.read("clearance_radius", radius);
  gen.read("max_height_spread", max_spread);
  const double diagonal = (map.geometry().maxCorner() - map.geometry().origin).norm();
  gen.check(radius >= 0.0 && radius <= diagonal, "clearance_radius",
            "expected 0 to the map's diagonal (" + toText(diagonal) + " m)");
  // Every draw checks up to the disk's cells: bound the generator's worst-case work.
  const double disk = std::min(M_PI * std::pow(radius / map.resolution() + 2.0, 2),
                               static_cast<double>(map.geometry().cellCount()));
  SizeBudget::require(2.0 * count * disk, 20 * sizeBudget().cells,
                      "cells (count x cells in the clearance disk)", gen.source(),
                      gen.keyPath("clearance_radius"));
  gen.check(max_spread >= 0.0, "max_height_spread", "must not be negative");
  if (radius == 0.0) max_spread = std::numeric_limits<double>::infinity();
  gen.check(!gen.has("max_height_spread") || radius > 0.0, "max_height_spread",
            "needs clearance_radius > 0");

  RandomEngine rng(seed);
  const auto draw = [&rng](const Box2& r) {
    return Eigen::Vector2d(r.min.x() + (r.max.x() - r.min.x()) * rng.uniform(),
                           r.min.y() + (r.max.y() - r.min.y()) * rng.uniform());
  };
  std::vector<NavTask> tasks;
  long attempts = 0;
  const long max_attempts = static_cast<long>(count) * kAttemptsPerTask;
  while (static_cast<int>(tasks.size()) < count) {
    gen.check(++attempts <= max_attempts, "count",
              "could not place the tasks: too many draws rejected (regions on unknown or rough "
              "terrain, or min_distance too large)");
    // Fixed draw order per attempt: start x, y, goal x, y, then the two yaws if random.
    const Eigen::Vector2d s = draw(start_region);
    const Eigen::Vector2d g = draw(goal_region);
    double start_yaw = headingOf(s, g), goal_yaw = start_yaw;
    if (heading == "random") {
      start_yaw = wrapAngle(2.0 * M_PI * rng.uniform());
      goal_yaw = wrapAngle(2.0 * M_PI * rng.uniform());
    }
    if ((g - s).norm() < min_distance) continue;
    if (!acceptablePlacement(map, s, radius, max_spread)) continue;
    if (!acceptablePlacement(map, g, radius, max_spread)) continue;
    NavTask t;
    t.id = static_cast<int>(tasks.size());
    t.start = {s.x(), s.y(), start_yaw};
    t.goal = {g.x(), g.y(), goal_yaw};
    tasks.push_back(t);
  }
  return tasks;
}

std::vector<NavTask> readTasks(const ConfigNode& node, const ElevationMap& map,
                               const std::string& base_dir, const ScenarioContext& context,
                               std::uint64_t seed, Path& route) {
  node.allowOnly({"file", "list", "generate", "route"});
  int forms = 0;
  for (const char* key : {"file", "list", "generate", "route"}) forms += node.has(key) ? 1 : 0;
  if (forms != 1) node.fail("expected exactly one of file, list, generate, route");
  std::vector<NavTask> tasks;
  if (node.has("file")) {
    const std::string file = resolveScenarioPath(node.require<std::string>("file"), base_dir,
                                                 context, node.source(), node.keyPath("file"));
    tasks = loadAuthorsTasks(file);
  } else if (node.has("list")) {
    tasks = readTaskList(node.child("list"));
  } else if (node.has("route")) {
    tasks = readRoute(node.child("route"), route);
  } else {
    tasks = generateTasks(node.child("generate"), map, seed);
  }
  SizeBudget::require(static_cast<double>(tasks.size()), sizeBudget().tasks, "tasks", node.source(),
                      node.path());
  std::vector<int> ids;
  for (const NavTask& t : tasks) ids.push_back(t.id);
  std::sort(ids.begin(), ids.end());
  const auto twice = std::adjacent_find(ids.begin(), ids.end());
  TERRANAV_REQUIRE(twice == ids.end(), node.source(), node.path(), "task id given twice",
                   twice == ids.end() ? "" : std::to_string(*twice));
  for (const NavTask& t : tasks)
    for (const Pose2* p : {&t.start, &t.goal})
      TERRANAV_REQUIRE(map.geometry().contains(p->position()), node.source(),
                       node.path() + " task " + std::to_string(t.id),
                       p == &t.start ? "start lies off the map" : "goal lies off the map",
                       toText(p->x) + ", " + toText(p->y));
  return tasks;
}

// <scenario folder>/<kind>/<name>.yaml, or a path (relative to the scenario) when the name has a
// '/' or ends in .yaml.
std::string resolvePreset(const ConfigNode& root, const std::string& key, const std::string& kind,
                          const std::string& name, const std::string& base_dir) {
  if (name.empty()) return {};
  const bool is_path = name.find('/') != std::string::npos ||
                       (name.size() > 5 && name.compare(name.size() - 5, 5, ".yaml") == 0);
  const fs::path file =
      is_path ? fs::path(base_dir) / name : fs::path(base_dir) / kind / (name + ".yaml");
  const std::string resolved =
      fs::path(name).is_absolute() ? name : file.lexically_normal().string();
  root.check(fs::exists(resolved), key, "no " + kind + " preset file " + resolved);
  return resolved;
}

}  // namespace

std::string defaultAuthorsDataDir() {
  const char* env = std::getenv("TERRANAV_AUTHORS_DATA");
  if (env && *env) return env;
  std::error_code ec;
  const fs::path fallback = fs::path("..") / "shared" / "reference" / "authors-experiments";
  if (fs::is_directory(fallback, ec)) return fs::absolute(fallback, ec).lexically_normal().string();
  return {};
}

std::string resolveScenarioPath(const std::string& reference, const std::string& base_dir,
                                const ScenarioContext& context, const std::string& source,
                                const std::string& key) {
  fs::path resolved;
  if (reference.rfind(kAuthorsPrefix, 0) == 0) {
    const std::string rest = reference.substr(std::string(kAuthorsPrefix).size());
    TERRANAV_REQUIRE(!context.authors_data_dir.empty(), source, key,
                     "needs the authors' data folder: set TERRANAV_AUTHORS_DATA (or the "
                     "command's authors-data option)",
                     reference);
    TERRANAV_REQUIRE(fs::is_directory(context.authors_data_dir), source, key,
                     "the authors' data folder does not exist: " + context.authors_data_dir,
                     reference);
    resolved = fs::path(context.authors_data_dir) / rest;
  } else {
    const fs::path p(reference);
    resolved = p.is_absolute() ? p : fs::path(base_dir) / p;
  }
  const std::string text = resolved.lexically_normal().string();
  TERRANAV_REQUIRE(fs::exists(text), source, key, "file not found: " + text, reference);
  return text;
}

Scenario loadScenario(const std::string& path, const ScenarioContext& context) {
  const ConfigNode root = ConfigNode::loadFile(path);
  root.allowOnly({"name", "description", "seed", "terrain", "tasks", "robot", "controller"});
  const std::string base_dir = fs::path(path).parent_path().string();
  Scenario s;
  s.source_file = path;
  s.name = fs::path(path).stem().string();
  root.read("name", s.name);
  root.read("description", s.description);
  root.read("seed", s.seed);
  s.map = buildTerrain(root.child("terrain"), base_dir, context, s.seed, s.solids);
  if (root.has("tasks"))
    s.tasks = readTasks(root.child("tasks"), s.map, base_dir, context, s.seed, s.route);
  root.read("robot", s.robot_name);
  root.read("controller", s.controller);
  s.robot_file = resolvePreset(root, "robot", "robots", s.robot_name, base_dir);
  if (!s.robot_file.empty()) s.robot = loadRobotParams(s.robot_file);
  s.controller_file = resolvePreset(root, "controller", "controllers", s.controller, base_dir);
  return s;
}

Scenario loadMapOrScenario(const std::string& path, const ScenarioContext& context) {
  const std::string ext = io::lowerCase(fs::path(path).extension().string());
  if (ext == ".yaml" || ext == ".yml") return loadScenario(path, context);
  Scenario s;
  s.map = loadElevationMap(path);  // rejects unknown extensions
  s.name = fs::path(path).stem().string();
  s.source_file = path;
  return s;
}

}  // namespace terranav
