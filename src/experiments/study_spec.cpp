#include "study_spec.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <set>
#include <sstream>

#include "terranav/core/atomic_file.hpp"
#include "terranav/core/checked.hpp"
#include "terranav/core/error.hpp"
#include "terranav/core/random.hpp"
#include "terranav/core/text_hash.hpp"
#include "terranav/core/text_io.hpp"
#include "terranav/core/yaml_config.hpp"
#include "terranav/experiments/map_variants.hpp"
#include "terranav/experiments/result_store.hpp"

namespace terranav::study {

namespace fs = std::filesystem;

namespace {

constexpr int kMaxSeeds = 1000;
constexpr std::size_t kMaxTrials = 1'000'000;

const std::set<std::string> kFamilies = {"cone", "ramp", "pits"};
const std::set<std::string> kPresetSections = {"mppi", "costs", "terrain", "robot_overrides"};

// The keys of a mapping node in document order.
std::vector<std::string> keysOf(const ConfigNode& node) {
  if (!node.isMap()) node.fail("expected a mapping");
  std::vector<std::string> keys;
  for (const auto& entry : node.yaml()) keys.push_back(entry.first.as<std::string>());
  return keys;
}

std::vector<std::string> scalarList(const ConfigNode& node) {
  std::vector<std::string> out;
  if (!node.isSequence()) return {node.as<std::string>()};
  for (const ConfigNode& e : node.elements()) out.push_back(e.as<std::string>());
  return out;
}

void checkSettingKey(const ConfigNode& node, const std::string& key) {
  if (isProtocolKey(key)) return;
  const std::string section = key.substr(0, key.find('.'));
  if (key.find('.') == std::string::npos || !kPresetSections.count(section))
    throwInputError(node.source(), node.keyPath(key),
                    "unknown factor (valid: reference, planner, plant, robot, or a preset key "
                    "under mppi., costs., terrain., robot_overrides.)",
                    key);
}

void checkProtocolLevel(const ConfigNode& node, const std::string& key, const std::string& v) {
  static const std::vector<std::pair<std::string, std::set<std::string>>> kValid = {
      {"reference", {"line", "global"}},
      {"planner", {"thetastar", "lazythetastar", "astar"}},
      {"plant", {"kinematic", "bullet"}}};
  for (const auto& [k, valid] : kValid)
    if (k == key && !valid.count(v)) {
      std::string list;
      for (const std::string& s : valid) list += (list.empty() ? "" : ", ") + s;
      throwInputError(node.source(), node.keyPath(key), "unknown level (valid: " + list + ")", v);
    }
}

// An integer seed >= 0 (exact in a double), or the fallback when the node has no `seed`.
std::uint64_t seedValue(const ConfigNode& n) {
  const double s = n.as<double>();
  if (!(s >= 0 && s <= 9.0e15 && s == std::floor(s))) n.fail("a seed is an integer >= 0");
  return static_cast<std::uint64_t>(s);
}

std::uint64_t readSeed(const ConfigNode& n, std::uint64_t fallback) {
  return n.has("seed") ? seedValue(n.child("seed")) : fallback;
}

std::vector<std::uint64_t> readSeeds(const ConfigNode& root) {
  std::vector<std::uint64_t> seeds;
  if (!root.has("seeds")) return {1};
  const ConfigNode n = root.child("seeds");
  if (n.isSequence()) {
    for (const ConfigNode& e : n.elements()) seeds.push_back(seedValue(e));
  } else {
    const int count = n.as<int>();
    if (count < 1 || count > kMaxSeeds) n.fail("seed count must be between 1 and 1000");
    for (int s = 1; s <= count; ++s) seeds.push_back(static_cast<std::uint64_t>(s));
  }
  if (seeds.empty() || static_cast<int>(seeds.size()) > kMaxSeeds)
    n.fail("between 1 and 1000 seeds");
  if (std::set<std::uint64_t>(seeds.begin(), seeds.end()).size() != seeds.size())
    n.fail("seeds must be distinct");
  return seeds;
}

ScenarioSource readScenarioSource(const ConfigNode& e) {
  ScenarioSource s;
  if (!e.isMap()) {
    s.file = e.as<std::string>();
    return s;
  }
  e.allowOnly({"generate", "variants", "tasks", "seed", "set"});
  s.family = e.require<std::string>("generate");
  e.check(kFamilies.count(s.family) > 0, "generate", "unknown family (valid: cone, ramp, pits)");
  if (e.has("set")) {
    const ConfigNode set = e.child("set");
    for (const std::string& key : keysOf(set)) {
      const double value = set.require<double>(key);
      checkMapGeneratorSetting(s.family, key, value, e.source());
      s.set.emplace_back(key, value);
    }
  }
  s.variants = e.require<int>("variants");
  e.check(s.variants >= 1 && s.variants <= 1000, "variants", "must be between 1 and 1000");
  e.read("tasks", s.tasks);
  e.check(s.tasks >= 1 && s.tasks <= 1000, "tasks", "must be between 1 and 1000");
  s.seed = readSeed(e, 1);
  return s;
}

// A factor level that must be a number.
double levelNumber(const ConfigNode& factors, const std::string& key, const std::string& level) {
  double v = 0.0;
  if (!io::parseNumber(level, v))
    throwInputError(factors.source(), factors.keyPath(key), "a level must be a number", level);
  return v;
}

// A `world.<parameter>` factor: numeric levels within the parameter's limits, for a parameter of
// at least one generated source that does not fix it already.
Factor readWorldFactor(const ConfigNode& factors, const std::string& key,
                       const std::vector<ScenarioSource>& sources) {
  const std::string name = worldParameter(key);
  Factor f{key, scalarList(factors.child(key))};
  factors.check(!f.levels.empty(), key, "at least one level");
  factors.check(std::set<std::string>(f.levels.begin(), f.levels.end()).size() == f.levels.size(),
                key, "levels must be distinct");
  bool used = false;
  for (const ScenarioSource& src : sources) {
    const std::vector<std::string> names = mapGeneratorParameters(src.family);
    if (std::find(names.begin(), names.end(), name) == names.end()) continue;
    used = true;
    for (const auto& fixed : src.set)
      factors.check(fixed.first != name, key,
                    "the " + src.family + " source fixes it already with set:");
    for (const std::string& level : f.levels)
      checkMapGeneratorSetting(src.family, name, levelNumber(factors, key, level),
                               factors.source());
  }
  factors.check(used, key,
                "no generated scenario has this parameter (cone: " +
                    io::joined(mapGeneratorParameters("cone"), ", ") +
                    "; ramp: " + io::joined(mapGeneratorParameters("ramp"), ", ") +
                    "; pits: " + io::joined(mapGeneratorParameters("pits"), ", ") + ")");
  return f;
}

Method readMethod(const ConfigNode& methods, const std::string& name) {
  const ConfigNode m = methods.child(name);
  methods.check(!name.empty() && name.find_first_of(" ,;=|/\"'") == std::string::npos, name,
                "a method name has no spaces or , ; = | / quotes");
  Method method;
  method.name = name;
  if (!m.isMap()) {
    method.preset = m.as<std::string>();
    return method;
  }
  m.allowOnly({"preset", "set"});
  method.preset = m.require<std::string>("preset");
  if (m.has("set")) {
    const ConfigNode set = m.child("set");
    for (const std::string& key : keysOf(set)) {
      checkSettingKey(set, key);
      method.set.emplace_back(key, set.child(key).as<std::string>());
      checkProtocolLevel(set, key, method.set.back().second);
    }
  }
  return method;
}

Sampling readSampling(const ConfigNode& n) {
  n.allowOnly({"method", "count", "seed", "ranges"});
  Sampling s;
  s.method = n.require<std::string>("method");
  n.check(s.method == "random" || s.method == "latin_hypercube", "method",
          "unknown sampling (valid: random, latin_hypercube)");
  s.count = n.require<int>("count");
  n.check(s.count >= 1 && s.count <= 100000, "count", "must be between 1 and 100000");
  s.seed = readSeed(n, 1);
  const ConfigNode ranges = n.child("ranges");
  for (const std::string& key : keysOf(ranges)) {
    checkSettingKey(ranges, key);
    ranges.check(!isProtocolKey(key), key, "only numeric preset keys can be sampled");
    const std::vector<ConfigNode> lh = ranges.sequence(key);
    ranges.check(lh.size() == 2, key, "a range is [low, high]");
    const double lo = lh[0].as<double>(), hi = lh[1].as<double>();
    ranges.check(lo <= hi, key, "low must not exceed high");
    s.ranges.push_back({key, {lo, hi}});
  }
  n.check(!s.ranges.empty(), "ranges", "at least one key to sample");
  return s;
}

std::string readText(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

bool isProtocolKey(const std::string& key) {
  return key == "reference" || key == "planner" || key == "plant" || key == "robot";
}

bool isWorldKey(const std::string& key) { return key.rfind(kWorldPrefix, 0) == 0; }

bool isPresetKey(const std::string& key) {
  return !isProtocolKey(key) && !isWorldKey(key) && key != "sample";
}

std::string worldParameter(const std::string& key) { return key.substr(kWorldPrefix.size()); }

std::string Trial::level(const std::string& key, const std::string& fallback) const {
  for (const Setting& s : levels)
    if (s.first == key) return s.second;
  return fallback;
}

Spec loadSpec(const std::string& file) {
  const ConfigNode root = ConfigNode::loadFile(file);
  root.allowOnly({"name", "description", "seeds", "tasks", "scenarios", "methods", "factors",
                  "sample", "record_trajectories"});
  Spec spec;
  spec.file = file;
  spec.text_hash = contentHash(readText(file));
  spec.name = root.require<std::string>("name");
  root.check(!spec.name.empty() && spec.name.find_first_of("/\\ ") == std::string::npos, "name",
             "a study name has no spaces or slashes");
  root.read("description", spec.description);
  spec.seeds = readSeeds(root);
  root.read("tasks", spec.tasks);
  root.check(spec.tasks >= 0 && spec.tasks <= 1'000'000, "tasks", "must be between 0 and 1e6");
  for (const ConfigNode& e : root.sequence("scenarios"))
    spec.scenarios.push_back(readScenarioSource(e));
  root.check(!spec.scenarios.empty(), "scenarios", "at least one scenario");
  const ConfigNode methods = root.child("methods");
  for (const std::string& name : keysOf(methods)) spec.methods.push_back(readMethod(methods, name));
  root.check(!spec.methods.empty(), "methods", "at least one method");
  if (root.has("factors")) {
    const ConfigNode factors = root.child("factors");
    for (const std::string& key : keysOf(factors)) {
      if (isWorldKey(key)) {
        spec.world_factors.push_back(readWorldFactor(factors, key, spec.scenarios));
        continue;
      }
      checkSettingKey(factors, key);
      Factor f{key, scalarList(factors.child(key))};
      factors.check(!f.levels.empty(), key, "at least one level");
      factors.check(
          std::set<std::string>(f.levels.begin(), f.levels.end()).size() == f.levels.size(), key,
          "levels must be distinct");
      for (const std::string& v : f.levels) checkProtocolLevel(factors, key, v);
      spec.factors.push_back(std::move(f));
    }
  }
  if (root.has("sample")) spec.sampling = readSampling(root.child("sample"));
  root.read("record_trajectories", spec.record_trajectories);
  return spec;
}

namespace {

// Every combination of `combos` with a level of `f` (f's level varies fastest).
void crossWith(std::vector<std::vector<Setting>>& combos, const Factor& f) {
  std::vector<std::vector<Setting>> next;
  for (const auto& partial : combos)
    for (const std::string& level : f.levels) {
      next.push_back(partial);
      next.back().emplace_back(f.key, level);
    }
  combos = std::move(next);
}

}  // namespace

std::vector<std::vector<Setting>> levelCombinations(const Spec& spec) {
  std::vector<std::vector<Setting>> grid{{}};
  for (const Factor& f : spec.factors) crossWith(grid, f);
  const Sampling& s = spec.sampling;
  if (s.count == 0) return grid;
  // One column of draws per key: Latin hypercube = a seeded permutation of the strata, one
  // uniform draw inside each; random = independent uniforms.
  RandomEngine rng(s.seed);
  std::vector<std::vector<double>> draws;
  for (const auto& [key, range] : s.ranges) {
    std::vector<int> strata(static_cast<std::size_t>(s.count));
    std::iota(strata.begin(), strata.end(), 0);
    for (int i = s.count - 1; i > 0; --i)
      std::swap(strata[i], strata[static_cast<std::size_t>(rng.uniform() * (i + 1))]);
    std::vector<double> column;
    for (int k = 0; k < s.count; ++k) {
      const double u =
          s.method == "latin_hypercube" ? (strata[k] + rng.uniform()) / s.count : rng.uniform();
      column.push_back(range.first + u * (range.second - range.first));
    }
    draws.push_back(std::move(column));
  }
  std::vector<std::vector<Setting>> out;
  for (const auto& g : grid)
    for (int k = 0; k < s.count; ++k) {
      out.push_back(g);
      out.back().emplace_back("sample", std::to_string(k));
      for (std::size_t j = 0; j < s.ranges.size(); ++j) {
        char text[32];
        std::snprintf(text, sizeof text, "%.4g", draws[j][static_cast<std::size_t>(k)]);
        out.back().emplace_back(s.ranges[j].first, text);
      }
    }
  return out;
}

namespace {

// The world levels of a generated source: its `set:` values, then every combination of the
// `world.*` factors whose parameter its family has (one empty combination when none).
std::vector<std::vector<Setting>> worldCombinations(const Spec& spec, const ScenarioSource& src) {
  std::vector<Setting> fixed;
  for (const auto& [name, value] : src.set)
    fixed.emplace_back(kWorldPrefix + name, io::doubleText(value));
  std::vector<std::vector<Setting>> combos{fixed};
  const std::vector<std::string> names = mapGeneratorParameters(src.family);
  for (const Factor& f : spec.world_factors)
    if (std::find(names.begin(), names.end(), worldParameter(f.key)) != names.end())
      crossWith(combos, f);
  return combos;
}

}  // namespace

std::vector<StudyScenario> loadScenarios(const Spec& spec, const std::string& source_dir,
                                         const std::string& authors_data_dir,
                                         const std::string& generated_dir) {
  ScenarioContext context;
  context.authors_data_dir = authors_data_dir;
  std::vector<StudyScenario> out;
  for (const ScenarioSource& src : spec.scenarios) {
    if (!src.file.empty()) {
      const std::string path =
          fs::path(src.file).is_absolute() ? src.file : source_dir + "/" + src.file;
      TERRANAV_REQUIRE(fs::is_regular_file(path), spec.file, "scenarios", "no such scenario file",
                       path);
      Scenario s = loadScenario(path, context);
      out.push_back({s.name, s.name, std::move(s), "", {}});
      continue;
    }
    // Generated worlds are written beside the results with the robot preset they name.
    fs::create_directories(generated_dir + "/robots");
    fs::copy_file(source_dir + "/scenarios/robots/mppi_disk.yaml",
                  generated_dir + "/robots/mppi_disk.yaml", fs::copy_options::overwrite_existing);
    for (const std::vector<Setting>& world : worldCombinations(spec, src))
      for (int k = 0; k < src.variants; ++k) {
        std::string label = src.family + "_" + std::to_string(src.seed) + "_" + std::to_string(k);
        MapGeneratorSettings fixed;
        for (const Setting& w : world) {
          fixed.emplace_back(worldParameter(w.first), std::stod(w.second));
          label += "_" + worldParameter(w.first) + "=" + w.second;
        }
        const std::string path = generated_dir + "/" + label + ".yaml";
        writeFileAtomically(path,
                            mapVariantYaml(src.family, k, src.tasks, src.seed, fixed, spec.file));
        out.push_back({label, src.family, loadScenario(path, context), "", world});
      }
  }
  std::set<std::string> labels;
  for (StudyScenario& s : out) {
    TERRANAV_REQUIRE(labels.insert(s.label).second, spec.file, "scenarios",
                     "two scenarios have the same name", s.label);
    if (spec.tasks > 0 && static_cast<int>(s.scenario.tasks.size()) > spec.tasks)
      s.scenario.tasks.resize(static_cast<std::size_t>(spec.tasks));
    TERRANAV_REQUIRE(!s.scenario.tasks.empty(), spec.file, "scenarios", "a scenario without tasks",
                     s.scenario.source_file);
    const Eigen::MatrixXf& z = s.scenario.map.elevation();
    std::ostringstream h;
    h.precision(17);
    h << contentHash(std::string(reinterpret_cast<const char*>(z.data()),
                                 static_cast<std::size_t>(z.size()) * sizeof(float)))
      << ' ' << s.scenario.map.geometry().resolution << ' ' << s.scenario.map.geometry().origin.x()
      << ' ' << s.scenario.map.geometry().origin.y() << ' ' << s.scenario.solids.size();
    for (const NavTask& t : s.scenario.tasks)
      h << ' ' << t.start.x << ' ' << t.start.y << ' ' << t.start.yaw << ' ' << t.goal.x << ' '
        << t.goal.y << ' ' << t.goal.yaw;
    h << ' ' << (s.scenario.robot_file.empty() ? "default" : readText(s.scenario.robot_file));
    s.content_hash = contentHash(h.str());
  }
  return out;
}

std::vector<Trial> expandTrials(const Spec& spec, const std::vector<StudyScenario>& scenarios) {
  // Counted before anything is built, so a huge study is refused without allocating it.
  double total = static_cast<double>(spec.methods.size() * spec.seeds.size()) *
                 std::max(1, spec.sampling.count);
  for (const Factor& f : spec.factors) total *= static_cast<double>(f.levels.size());
  double tasks = 0;
  for (const StudyScenario& s : scenarios) tasks += static_cast<double>(s.scenario.tasks.size());
  total *= tasks;
  TERRANAV_REQUIRE(total <= static_cast<double>(kMaxTrials), spec.file, "trials",
                   "more than 1e6 trials (split the study)", io::doubleText(total));
  const std::vector<std::vector<Setting>> combos = levelCombinations(spec);
  std::vector<Trial> trials;
  trials.reserve(static_cast<std::size_t>(total));
  for (std::size_t si = 0; si < scenarios.size(); ++si)
    for (std::size_t ti = 0; ti < scenarios[si].scenario.tasks.size(); ++ti)
      for (const std::uint64_t seed : spec.seeds)
        for (std::size_t mi = 0; mi < spec.methods.size(); ++mi)
          for (const auto& combo : combos) {
            Trial t;
            t.index = trials.size();
            t.scenario = static_cast<int>(si);
            t.method = static_cast<int>(mi);
            t.task_index = ti;
            t.task = scenarios[si].scenario.tasks[ti].id;
            t.seed = seed;
            t.levels = scenarios[si].levels;
            t.levels.insert(t.levels.end(), combo.begin(), combo.end());
            std::string key = "scenario=" + scenarios[si].label +
                              ";task=" + std::to_string(t.task) + ";seed=" + std::to_string(seed) +
                              ";method=" + spec.methods[mi].name;
            for (const Setting& s : t.levels) key += ";" + s.first + "=" + s.second;
            char id[17];
            std::snprintf(id, sizeof id, "%016llx", static_cast<unsigned long long>(hashText(key)));
            t.id = id;
            trials.push_back(std::move(t));
          }
  return trials;
}

}  // namespace terranav::study
