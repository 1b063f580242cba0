#include "terranav/experiments/map_variants.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <ostream>
#include <sstream>
#include <thread>

#include "map_variants_report.hpp"
#include "table1_spec.hpp"
#include "terranav/core/atomic_file.hpp"
#include "terranav/core/error.hpp"
#include "terranav/core/random.hpp"
#include "terranav/core/text_hash.hpp"
#include "terranav/core/text_io.hpp"
#include "terranav/experiments/result_store.hpp"
#include "terranav/planners/global/global_planner.hpp"

namespace terranav {

namespace fs = std::filesystem;

namespace {

const std::vector<std::string> kFamilies = {"cone", "ramp", "pits"};

std::string n(double v) { return io::doubleText(v); }

// A parameter of a family's generator: the interval a fixed value must lie in.
struct ParameterLimits {
  const char* name;
  double lo, hi;
};

const std::map<std::string, std::vector<ParameterLimits>>& generatorParameters() {
  static const std::map<std::string, std::vector<ParameterLimits>> kParameters = {
      {"cone",
       {{"base_diameter_m", 4.0, 9.5},
        {"top_diameter_m", 0.1, 7.0},
        {"center_x_m", -3.0, 3.0},
        {"center_y_m", -3.0, 3.0},
        {"height_m", 0.05, 5.0}}},
      {"ramp",
       {{"height_m", 0.05, 2.0},
        {"edge_x_m", -3.0, 4.0},
        {"slope_rad", 0.01, 1.2},
        {"width_m", 0.3, 7.5},
        {"center_y_m", -3.85, 3.85}}},
      {"pits",
       {{"pit1_x_m", -5.0, 4.5},
        {"pit2_x_m", -5.0, 4.5},
        {"length_m", 0.1, 5.0},
        {"depth_m", 0.005, 1.0}}}};
  return kParameters;
}

// The draws of one generated map, in a fixed order from its seeded stream. A parameter the
// caller fixes is still drawn (its uniform is consumed), so fixing one leaves every other
// parameter's quantile as it was: the same world but for that parameter. A range that
// depends on other parameters is taken from their values as used.
class Draws {
 public:
  Draws(RandomEngine& rng, const std::string& family, const MapGeneratorSettings& fixed,
        const std::string& source)
      : rng_(rng), family_(family), fixed_(fixed), source_(source) {}

  // Uniform in [lo, hi), rounded to centimetres so the generated files read cleanly.
  double operator()(const char* name, double lo, double hi) {
    const double drawn = std::round(100.0 * (lo + (hi - lo) * rng_.uniform())) / 100.0;
    for (const auto& [key, value] : fixed_)
      if (key == name) return value;
    return drawn;
  }
  bool coin() { return rng_.uniform() < 0.5; }

  // Throws unless `ok`: the fixed values make an impossible world.
  void require(bool ok, const char* name, double value, const std::string& why) const {
    TERRANAV_REQUIRE(ok, source_, std::string("set.") + name, family_ + " generator: " + why,
                     toText(value));
  }

 private:
  RandomEngine& rng_;
  const std::string& family_;
  const MapGeneratorSettings& fixed_;
  const std::string& source_;
};

// The paper's map 1: a truncated cone off centre, tasks from x = 4.5 to x = -4.5.
std::string coneTerrain(Draws& d) {
  const double base = d("base_diameter_m", 5.0, 7.0);
  const double top = d("top_diameter_m", 1.5, base - 2.5);
  d.require(top < base, "top_diameter_m", top, "the top must be narrower than the base");
  const double cx = d("center_x_m", -1.5, 1.5), cy = d("center_y_m", -1.5, 1.5);
  std::ostringstream y;
  y << "  size: [10.0, 10.0]\n  resolution: 0.05\n  primitives:\n"
    << "    - {type: cone, center: [" << n(cx) << ", " << n(cy) << "], base_diameter: " << n(base)
    << ", top_diameter: " << n(top) << ", height: " << n(d("height_m", 1.5, 2.5)) << "}\n";
  y << "tasks:\n  generate:\n    start_region: [4.5, 4.5, -2.0, 2.0]\n"
       "    goal_region: [-4.5, -4.5, -4.5, 4.5]\n";
  return y.str();
}

// The paper's map 2: an upper surface from x = edge, a ramp of random width and slope onto it,
// its centre line anywhere across the map (not lined up with the starts at |y| <= 1.75).
std::string rampTerrain(Draws& d) {
  const double height = d("height_m", 0.4, 0.6), edge = d("edge_x_m", 0.5, 2.0);
  const double min_slope = std::max(0.08, std::atan(height / (edge + 5.0)));
  const double slope = d("slope_rad", min_slope + 0.005, 0.12);
  const double length = height / std::tan(slope);
  d.require(edge - length >= -5.9, "slope_rad", slope,
            "the ramp must start on the map (x >= -5.9): atan(height / (edge + 5.9)) or steeper");
  const double width = d("width_m", 3.0, 4.5), half = 0.5 * width;
  const double centre = d("center_y_m", -4.0 + half, 4.0 - half);
  d.require(std::abs(centre) + half <= 4.0, "center_y_m", centre,
            "the ramp must lie on the map (|center_y| + width / 2 <= 4)");
  std::ostringstream y;
  y << "  size: [12.0, 8.0]\n  resolution: 0.05\n  primitives:\n"
    << "    - {type: plateau, min: [" << n(edge)
    << ", -4.0], max: [6.0, 4.0], height: " << n(height) << "}\n"
    << "    - {type: ramp, from: [" << io::doubleText(edge - length) << ", " << n(centre)
    << "], to: [" << n(edge) << ", " << n(centre) << "], width: " << n(width)
    << ", base: 0.0, rise: " << n(height) << "}\n";
  y << "tasks:\n  generate:\n    start_region: [-5.5, -5.5, -1.75, 1.75]\n"
       "    goal_region: [5.5, 5.5, -3.5, 3.5]\n";
  return y.str();
}

// The paper's map 3: two pits of random length and depth reaching in from opposite edges.
std::string pitsTerrain(Draws& d) {
  const double x1 = d("pit1_x_m", -3.5, -0.5), x2 = d("pit2_x_m", x1 + 1.5, 3.5);
  d.require(x2 >= x1 + 0.5, "pit2_x_m", x2, "the pits must not overlap (pit2_x >= pit1_x + 0.5)");
  const bool first_from_top = d.coin();
  std::ostringstream y;
  y << "  size: [12.0, 5.0]\n  resolution: 0.05\n  primitives:\n";
  for (const auto& [x, top] : {std::pair{x1, first_from_top}, {x2, !first_from_top}}) {
    const double length = d("length_m", 2.0, 3.0);
    y << "    - {type: pit, min: [" << n(x) << ", " << n(top ? 2.5 - length : -2.5) << "], max: ["
      << n(x + 0.5) << ", " << n(top ? 2.5 : -2.5 + length)
      << "], depth: " << n(d("depth_m", 0.04, 0.06)) << "}\n";
  }
  y << "tasks:\n  generate:\n    start_region: [-5.5, -5.5, -2.0, 2.0]\n"
       "    goal_region: [5.5, 5.5, -2.0, 2.0]\n";
  return y.str();
}

}  // namespace

std::vector<std::string> mapGeneratorParameters(const std::string& family) {
  std::vector<std::string> out;
  const auto it = generatorParameters().find(family);
  if (it != generatorParameters().end())
    for (const ParameterLimits& p : it->second) out.emplace_back(p.name);
  return out;
}

void checkMapGeneratorSetting(const std::string& family, const std::string& name, double value,
                              const std::string& source) {
  const auto it = generatorParameters().find(family);
  TERRANAV_REQUIRE(it != generatorParameters().end(), source, "generate",
                   "unknown family (valid: cone, ramp, pits)", family);
  for (const ParameterLimits& p : it->second)
    if (name == p.name) {
      TERRANAV_REQUIRE(
          std::isfinite(value) && value >= p.lo && value <= p.hi, source, "set." + name,
          family + " generator: must lie in [" + toText(p.lo) + ", " + toText(p.hi) + "]",
          toText(value));
      return;
    }
  std::string valid;
  for (const ParameterLimits& p : it->second)
    valid += (valid.empty() ? "" : ", ") + std::string(p.name);
  throwInputError(source, "set." + name,
                  "unknown parameter of the " + family + " generator (valid: " + valid + ")", name);
}

std::string mapVariantYaml(const std::string& family, int index, int tasks, std::uint64_t seed,
                           const MapGeneratorSettings& fixed, const std::string& source) {
  for (const auto& [name, value] : fixed) checkMapGeneratorSetting(family, name, value, source);
  const std::uint64_t stream = deriveSeed(
      seed, static_cast<std::uint64_t>(
                1000 * (std::find(kFamilies.begin(), kFamilies.end(), family) - kFamilies.begin()) +
                index));
  RandomEngine rng(stream);
  Draws draws(rng, family, fixed, source);
  std::ostringstream y;
  y << "# A randomised variant of the paper's " << family << " map, made by terranav bench "
    << "variants (seed " << seed << ", variant " << index;
  for (const auto& [name, value] : fixed) y << ", " << name << " " << n(value);
  y << ").\n"
    << "name: " << family << "_" << index << "\nseed: " << (stream % 1000000)
    << "\nrobot: mppi_disk\nterrain:\n";
  if (family == "cone")
    y << coneTerrain(draws);
  else if (family == "ramp")
    y << rampTerrain(draws);
  else
    y << pitsTerrain(draws);
  // Tasks only on level ground, away from the features.
  y << "    count: " << tasks
    << "\n    heading: toward_goal\n    clearance_radius: 0.4\n    max_height_spread: 0.02\n";
  return y.str();
}

void MapVariantsOptions::validate() const {
  for (const std::string& f : families)
    TERRANAV_REQUIRE(std::find(kFamilies.begin(), kFamilies.end(), f) != kFamilies.end(),
                     "bench variants", "--families", "unknown family (valid: cone, ramp, pits)", f);
  for (const std::string& m : methods) table1::findMethod(m);
  TERRANAV_REQUIRE(variants >= 1 && variants <= 1000, "bench variants", "--variants",
                   "must be between 1 and 1000", toText(variants));
  TERRANAV_REQUIRE(tasks >= 1 && tasks <= 1000, "bench variants", "--tasks",
                   "must be between 1 and 1000", toText(tasks));
  TERRANAV_REQUIRE(threads >= 0 && threads <= 1024, "bench variants", "--threads",
                   "must be between 0 (all cores) and 1024", toText(threads));
  TERRANAV_REQUIRE(!output_dir.empty(), "bench variants", "--output", "must not be empty", "");
}

namespace variants {
namespace {

// One generated map with one method: the shared models its tasks read.
struct Pair {
  std::string family, map, method, preset_file;
  const Scenario* scenario = nullptr;
  ControllerSetup setup;
  std::unique_ptr<TerrainModel> terrain, safety;
  std::unique_ptr<TrajectoryCost> cost;
  std::unique_ptr<TerrainPlanningContext> planning;
};

struct Job {
  const Pair* pair;
  const NavTask* task;
  std::string reference;
  std::string key;
  Fingerprint fingerprint;
};

table1::TaskRecord runJob(const Job& job, std::uint64_t seed) {
  const Pair& p = *job.pair;
  MppiParams params = p.setup.mppi;
  params.seed = deriveSeed(seed, hashText(job.key));  // the project hash: fixed by its definition
  MppiController controller(*p.cost, params);
  const auto plant =
      makePlant(PlantKind::kKinematic, {}, params.limits, job.task->start, FollowOptions{}.dt);
  Path path;
  if (job.reference == "global") {
    PlanRequest request;
    request.start = job.task->start;
    request.start_yaw_given = true;
    request.goal = job.task->goal;
    const PlanResult plan = planPath(*p.planning, request);
    if (isSolved(plan.status)) path = plan.path;
  }
  const FollowResult f = followTask(controller, p.safety->validity(), *job.task, *plant,
                                    FollowOptions{}, path.size() >= 2 ? &path : nullptr);
  return table1::makeRecord(p.map, p.method + "/" + job.reference, job.task->id, f);
}

// Runs the pending jobs on `threads` threads, storing each; records land by job index.
void runPool(const std::vector<Job>& jobs, const std::vector<std::size_t>& pending,
             std::vector<std::optional<table1::TaskRecord>>& records, const ResultStore& store,
             std::uint64_t seed, int threads, std::ostream& progress) {
  std::atomic<std::size_t> next{0};
  std::mutex mutex;
  std::string first_error;
  std::size_t done = 0;
  const auto work = [&] {
    for (std::size_t k; (k = next.fetch_add(1)) < pending.size();) {
      try {
        table1::TaskRecord r = runJob(jobs[pending[k]], seed);
        store.save(jobs[pending[k]].key, jobs[pending[k]].fingerprint, table1::serialize(r));
        std::lock_guard<std::mutex> lock(mutex);
        records[pending[k]] = std::move(r);
        if (++done % std::max<std::size_t>(1, pending.size() / 20) == 0 || done == pending.size())
          progress << "variants: " << done << "/" << pending.size() << " runs done\n" << std::flush;
      } catch (const std::exception& e) {
        std::lock_guard<std::mutex> lock(mutex);
        if (first_error.empty()) first_error = e.what();
      }
    }
  };
  std::vector<std::thread> pool;
  for (int i = 1; i < threads; ++i) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  if (!first_error.empty()) throw InputError(first_error);
}

}  // namespace
}  // namespace variants

MapVariantsSummary runMapVariants(const MapVariantsOptions& o, std::ostream& progress) {
  using namespace variants;
  o.validate();
  const std::vector<std::string> families = o.families.empty() ? kFamilies : o.families;
  const std::vector<std::string> methods =
      o.methods.empty() ? std::vector<std::string>{"SR+", "ST+"} : o.methods;
  const std::string dir = o.output_dir + "/scenarios";
  fs::create_directories(dir);
  // The robot preset the variants name lives beside them.
  fs::create_directories(dir + "/robots");
  fs::copy_file(o.source_dir + "/scenarios/robots/mppi_disk.yaml", dir + "/robots/mppi_disk.yaml",
                fs::copy_options::overwrite_existing);
  std::vector<std::unique_ptr<Scenario>> scenarios;
  std::vector<std::string> families_of;
  for (const std::string& f : families)
    for (int k = 0; k < o.variants; ++k) {
      const std::string file = dir + "/" + f + "_" + std::to_string(k) + ".yaml";
      writeFileAtomically(file, mapVariantYaml(f, k, o.tasks, o.seed));
      scenarios.push_back(std::make_unique<Scenario>(loadScenario(file, {})));
      families_of.push_back(f);
    }
  std::vector<std::unique_ptr<Pair>> pairs;
  for (std::size_t s = 0; s < scenarios.size(); ++s)
    for (const std::string& m : methods) {
      auto p = std::make_unique<Pair>();
      p->family = families_of[s];
      p->map = scenarios[s]->name;
      p->method = m;
      p->scenario = scenarios[s].get();
      p->preset_file = o.source_dir + "/scenarios/controllers/" + table1::findMethod(m).preset;
      p->setup = resolveController(loadControllerPreset(p->preset_file), scenarios[s]->robot);
      p->terrain = std::make_unique<TerrainModel>(scenarios[s]->map, p->setup.terrain);
      p->cost = std::make_unique<TrajectoryCost>(p->terrain->costModel());
      TerrainSetup safety;
      safety.robot = scenarios[s]->robot;
      p->safety = std::make_unique<TerrainModel>(scenarios[s]->map, safety);
      p->planning = std::make_unique<TerrainPlanningContext>(scenarios[s]->map, p->setup.terrain);
      pairs.push_back(std::move(p));
    }
  std::vector<Job> jobs;
  for (const auto& p : pairs)
    for (const std::string ref : {"line", "global"})
      for (const NavTask& t : p->scenario->tasks) {
        Fingerprint fp;
        fp.addFile("scenario", p->scenario->source_file)
            .addFile("robot", p->scenario->robot_file)
            .addFile("preset", p->preset_file)
            .add("seed", std::to_string(o.seed));
        const std::string key = p->map + "_" +
                                (p->method == "SR+"   ? "srplus"
                                 : p->method == "ST+" ? "stplus"
                                                      : p->method) +
                                "_" + ref + "_" + std::to_string(t.id);
        jobs.push_back({p.get(), &t, ref, key, fp});
      }
  const ResultStore store(o.output_dir + "/.runs", ".txt");
  fs::create_directories(store.dir());
  std::vector<std::optional<table1::TaskRecord>> records(jobs.size());
  std::vector<std::size_t> pending;
  MapVariantsSummary summary;
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    if (o.resume)
      if (const auto text = store.load(jobs[i].key, jobs[i].fingerprint))
        records[i] = table1::deserialize(*text, store.path(jobs[i].key, jobs[i].fingerprint));
    if (records[i])
      ++summary.resumed;
    else
      pending.push_back(i);
  }
  progress << "variants: " << scenarios.size() << " maps, " << jobs.size() << " runs, "
           << summary.resumed << " read back\n";
  const int threads = o.threads > 0
                          ? o.threads
                          : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  runPool(jobs, pending, records, store, o.seed, threads, progress);
  summary.computed = static_cast<int>(pending.size());
  summary.runs = static_cast<int>(jobs.size());
  std::vector<VariantRun> runs;
  for (std::size_t i = 0; i < jobs.size(); ++i)
    runs.push_back({jobs[i].pair->family, jobs[i].pair->method, jobs[i].reference, *records[i]});
  std::vector<const Scenario*> firsts;
  for (std::size_t s = 0; s < scenarios.size(); ++s)
    if (s % o.variants == 0) firsts.push_back(scenarios[s].get());
  summary.markdown = writeVariantsReport(o, runs, firsts, summary.resumed);
  progress << "wrote " << o.output_dir << "/variants.md, tasks.csv, <family>.png, README.md\n";
  return summary;
}

}  // namespace terranav
