#include "terranav/experiments/table2.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <limits>
#include <memory>
#include <ostream>
#include <sstream>

#include "table2_records.hpp"
#include "terranav/core/error.hpp"
#include "terranav/core/random.hpp"
#include "terranav/core/text_io.hpp"
#include "terranav/experiments/result_store.hpp"
#include "terranav/navigation/navigation_loop.hpp"
#include "terranav/navigation/run_setup.hpp"

namespace terranav {

namespace fs = std::filesystem;

std::vector<std::string> table2MethodIds() { return {"mppi_sr", "mppi_st", "dwa"}; }

double table2CommandDelay(const Table2Options& o, const std::string& method) {
  if (o.command_delay == "none") return 0.0;
  if (o.command_delay == "paper") {  // the paper's Table 2 step times
    if (method == "mppi_sr") return 0.021;
    if (method == "mppi_st") return 0.090;
    return 0.0;
  }
  double s = NAN;
  TERRANAV_REQUIRE(
      io::parseNumber(o.command_delay, s) && s >= 0.0 && s < NavigationOptions{}.control_dt_s,
      "bench table2", "--command-delay", "must be none, paper or seconds in [0, 0.1)",
      o.command_delay);
  return s;
}

void Table2Options::validate() const {
  const std::vector<std::string> ids = table2MethodIds();
  for (const std::string& m : methods)
    TERRANAV_REQUIRE(std::find(ids.begin(), ids.end(), m) != ids.end(), "bench table2", "--methods",
                     "unknown method (valid: " + io::joined(ids, ", ") + ")", m);
  for (const std::string& r : references)
    TERRANAV_REQUIRE(r == "route" || r == "global", "bench table2", "--references",
                     "unknown reference (valid: route, global)", r);
  TERRANAV_REQUIRE(seeds >= 1 && seeds <= 1000, "bench table2", "--seeds",
                   "must be between 1 and 1000", toText(seeds));
  TERRANAV_REQUIRE(plant == "kinematic" || plant == "bullet", "bench table2", "--plant",
                   "must be kinematic or bullet", plant);
  TERRANAV_REQUIRE(std::isfinite(time_limit_s) && time_limit_s > 0 && time_limit_s <= 1e5,
                   "bench table2", "--time-limit", "must be in (0, 1e5] s", toText(time_limit_s));
  TERRANAV_REQUIRE(!output_dir.empty(), "bench table2", "--output", "must not be empty", "");
  table2CommandDelay(*this, "dwa");
}

namespace table2 {
namespace {

// The preset each method runs with.
std::string presetName(const std::string& method) {
  if (method == "mppi_sr") return "table2_sr";
  if (method == "mppi_st") return "table2_st";
  return "authors_st";  // DWA: binarised by Slope-Traversability
}

struct Job {
  std::string method, reference;
  int seed_index = 0;
  std::string key;
  Fingerprint fingerprint;
};

std::unique_ptr<LocalController> makeController(const std::string& method,
                                                const ControllerSetup& setup, std::uint64_t seed) {
  if (method != "dwa") return makeMppiLocalController(method, setup, seed);
  return makeDwaLocalController(method, setup.terrain, dwaParamsFor(setup.terrain.robot));
}

RunRecord runOne(const Job& job, const Scenario& scenario, const WorldFeatures& features,
                 const Table2Options& o) {
  const std::string preset_file =
      controllerPresetPath(presetName(job.method), o.source_dir, "bench table2", "--methods");
  const ControllerSetup setup =
      resolveController(loadControllerPreset(preset_file), scenario.robot);
  const std::uint64_t seed = deriveSeed(o.seed, static_cast<std::uint64_t>(job.seed_index));
  const NavigationWorld world =
      scenarioNavigationWorld(scenario, setup, parsePlantKind(o.plant, "bench table2", "--plant"));
  NavigationOptions options;
  options.planner = job.reference == "route" ? "route" : "thetastar";
  options.seed = seed;
  options.time_limit_s = o.time_limit_s;
  options.command_delay_s = table2CommandDelay(o, job.method);
  const auto controller = makeController(job.method, setup, seed);
  const Path waypoints(scenario.route.begin() + 1, scenario.route.end());
  const NavigationResult n =
      navigate(world, scenario.route.front(), waypoints, *controller, options);
  RunRecord r;
  r.method = job.method;
  r.reference = job.reference;
  r.seed_index = job.seed_index;
  r.status = toString(n.status);
  r.waypoints_reached = n.waypoints_reached;
  r.waypoints = static_cast<int>(waypoints.size());
  r.path_length_m = n.path_length_m;
  r.travel_time_s = n.sim_time_s;
  double sum = 0.0;
  for (double t : n.control_time_s) sum += t;
  r.step_time_ms = n.control_time_s.empty() ? 0.0 : 1e3 * sum / n.control_time_s.size();
  r.wall_time_s = n.wall_time_s;
  r.tipped = n.status == NavigationStatus::kTipped;
  for (const SimEvent& e : n.events) r.tipped = r.tipped || e.kind == SimEventKind::kTipped;
  r.trajectory = n.trajectory;
  detectEvents(features, r);
  return r;
}

std::vector<Job> makeJobs(const Table2Options& o, const Scenario& scenario) {
  const std::vector<std::string> methods = o.methods.empty() ? table2MethodIds() : o.methods;
  const std::vector<std::string> references =
      o.references.empty() ? std::vector<std::string>{"route", "global"} : o.references;
  std::vector<Job> jobs;
  for (const std::string& m : methods) {
    Fingerprint base;
    base.addFile("scenario", scenario.source_file)
        .addFile("robot", scenario.robot_file)
        .addFile("preset",
                 controllerPresetPath(presetName(m), o.source_dir, "bench table2", "--methods"))
        .add("plant", o.plant)
        .add("time_limit_s", io::doubleText(o.time_limit_s))
        .add("seed", std::to_string(o.seed))
        .add("command_delay_s", io::doubleText(table2CommandDelay(o, m)));
    for (const std::string& ref : references)
      for (int k = 0; k < o.seeds; ++k) {
        Job j{m, ref, k, m + "_" + ref + "_" + o.plant + "_seed" + std::to_string(k), base};
        j.fingerprint.add("reference", ref).add("seed_index", std::to_string(k));
        jobs.push_back(std::move(j));
      }
  }
  return jobs;
}

std::string progressLine(const RunRecord& r, std::size_t done, std::size_t total, bool resumed) {
  std::ostringstream s;
  s << "[" << done << "/" << total << "] " << label(r.method, r.reference) << ", seed "
    << r.seed_index << ": " << r.status << ", waypoints " << r.waypoints_reached << "/"
    << r.waypoints << std::fixed << std::setprecision(1) << ", " << r.path_length_m << " m, "
    << r.travel_time_s << " s";
  if (resumed)
    s << " (resumed)";
  else
    s << ", " << r.wall_time_s << " s wall";
  return s.str();
}

}  // namespace
}  // namespace table2

Table2Summary runTable2(const Table2Options& options, std::ostream& progress) {
  using namespace table2;
  options.validate();
  ScenarioContext context;
  const Scenario scenario = loadScenario(options.source_dir + "/scenarios/sim_world.yaml", context);
  TERRANAV_REQUIRE(scenario.route.size() >= 2, scenario.source_file, "route",
                   "needs a route of at least two waypoints", "");
  const WorldFeatures features = sim_worldFeatures(scenario);
  const std::vector<Job> jobs = makeJobs(options, scenario);
  const ResultStore store(options.output_dir + "/.runs", ".txt");
  fs::create_directories(store.dir());
  Table2Summary summary;
  std::vector<RunRecord> runs;
  for (const Job& job : jobs) {
    RunRecord r;
    const std::optional<std::string> text =
        options.resume ? store.load(job.key, job.fingerprint) : std::nullopt;
    const bool resumed = text && RunRecord::parse(*text, r);
    if (!resumed) {
      r = runOne(job, scenario, features, options);
      store.save(job.key, job.fingerprint, r.serialise());
      ++summary.computed;
    } else {
      ++summary.resumed;
    }
    runs.push_back(r);
    progress << progressLine(r, runs.size(), jobs.size(), resumed) << std::endl;
  }
  summary.runs = static_cast<int>(runs.size());
  summary.markdown = writeReport(options, scenario, runs, summary.resumed);
  progress << "wrote " << options.output_dir
           << "/table2.md, runs.csv, table2_<reference>.png, README.md\n";
  return summary;
}

}  // namespace terranav
