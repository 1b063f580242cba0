#include "terranav/experiments/physics_bench.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <functional>
#include <mutex>
#include <ostream>
#include <thread>

#include "physics_report.hpp"
#include "terranav/core/error.hpp"

namespace terranav {

namespace fs = std::filesystem;

void PhysicsBenchOptions::validate() const {
  TERRANAV_REQUIRE(threads >= 0, "bench physics", "--threads",
                   "must be zero (all cores) or positive", toText(threads));
  TERRANAV_REQUIRE(!output_dir.empty(), "bench physics", "--output", "must not be empty", "");
}

namespace physics {
namespace {

// The sweeps: the robot with its own friction (mu 4) facing each way, standing and driving;
// slippery (friction 0.5 on 0.5, mu 0.25), where sliding comes first; and tilt tables.
std::vector<SweepSpec> sweepSpecs(bool quick) {
  std::vector<SweepSpec> specs;
  BulletRobotParams slippery;
  slippery.friction = 0.5;
  for (const Facing f : {Facing::kUphill, Facing::kDownhill, Facing::kAcross}) {
    for (double v : {0.0, 0.25, 0.5}) {
      if (quick && v == 0.5) continue;
      SweepSpec s;
      s.facing = f;
      s.speed_mps = v;
      s.name = std::string(toString(f)) + ", " + (v > 0 ? fmtSpeed(v) : "standing");
      specs.push_back(s);
    }
    for (double v : {0.0, 0.25}) {
      if (quick && v > 0) continue;
      SweepSpec s;
      s.facing = f;
      s.speed_mps = v;
      s.bullet = slippery;
      s.name = std::string(toString(f)) + ", " + (v > 0 ? fmtSpeed(v) : "standing") + ", slippery";
      specs.push_back(s);
    }
  }
  // Control: the same robot standing on flat ground with gravity turned (a tilt table), the
  // ground the heightfield or a static box, to tell Bullet's heightfield contacts apart.
  for (const Facing f : {Facing::kDownhill, Facing::kAcross})
    for (const Ground g : {Ground::kTiltHeightfield, Ground::kTiltBox}) {
      if (quick && f == Facing::kAcross) continue;
      SweepSpec s;
      s.facing = f;
      s.ground = g;
      s.name = std::string(toString(f)) + ", standing, " + toString(g);
      specs.push_back(s);
    }
  return specs;
}

// Runs the jobs on `threads` threads, printing one progress line per finished job.
void runJobs(const std::vector<std::pair<std::string, std::function<void()>>>& jobs, int threads,
             std::ostream& progress) {
  std::atomic<std::size_t> next{0};
  std::mutex mutex;
  std::size_t done = 0;
  std::string error;
  const auto start = std::chrono::steady_clock::now();
  const auto work = [&] {
    for (std::size_t i; (i = next.fetch_add(1)) < jobs.size();) {
      try {
        jobs[i].second();
      } catch (const std::exception& e) {
        std::lock_guard<std::mutex> lock(mutex);
        if (error.empty()) error = e.what();
        continue;
      }
      std::lock_guard<std::mutex> lock(mutex);
      const double s =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      progress << "physics: " << ++done << "/" << jobs.size() << " " << jobs[i].first << " ("
               << static_cast<int>(s) << " s)\n"
               << std::flush;
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  if (!error.empty()) throw InputError(error);
}

}  // namespace
}  // namespace physics

PhysicsBenchSummary runPhysicsBench(const PhysicsBenchOptions& options, std::ostream& progress) {
  using namespace physics;
  options.validate();
  const auto start = std::chrono::steady_clock::now();
  const std::string scenario_file = options.source_dir + "/scenarios/sim_world.yaml";
  const Scenario world = loadScenario(scenario_file, {});
  fs::create_directories(options.output_dir);

  PhysicsResults results;
  results.robot = world.robot;
  results.specs = sweepSpecs(options.quick);
  results.sweeps.resize(results.specs.size());
  const double tolerance = options.quick ? 0.02 : 0.002;
  std::vector<std::pair<std::string, std::function<void()>>> jobs;
  jobs.emplace_back("claims on sim_world",
                    [&] { results.claims = runClaims(world, options.quick); });
  const double step_tolerance = options.quick ? 0.004 : 0.001;
  jobs.emplace_back("step height",
                    [&] { results.step = findStepLimit(world.robot, {}, step_tolerance); });
  jobs.emplace_back("step height, slippery chassis", [&] {
    BulletRobotParams slippery;
    slippery.chassis_friction = kSlipperyChassisFriction;
    results.step_slippery_chassis = findStepLimit(world.robot, slippery, step_tolerance);
  });
  for (std::size_t i = 0; i < results.specs.size(); ++i)
    jobs.emplace_back("sweep " + results.specs[i].name, [&, i] {
      const SweepSpec& spec = results.specs[i];
      results.sweeps[i] = findCriticalAngle(
          [&](double s) { return runRamp(results.robot, spec, s); }, 0.1, 1.4, 0.1, tolerance);
    });
  const int hardware = static_cast<int>(std::thread::hardware_concurrency());
  const int threads = std::max(1, options.threads > 0 ? options.threads : hardware);
  progress << "physics: " << jobs.size() << " experiments on " << threads << " thread(s)\n";
  runJobs(jobs, threads, progress);

  PhysicsBenchSummary summary;
  for (const ClaimResult& c : results.claims) {
    progress << "claim: " << c.claim << " [" << c.experiment
             << "]: " << (c.reproduced ? "reproduced" : "not reproduced") << " (" << c.outcome
             << ")\n";
    ++summary.claims;
    summary.reproduced += c.reproduced ? 1 : 0;
  }
  summary.runs = results.runCount();
  summary.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  results.wall_s = summary.wall_s;
  summary.markdown = writePhysicsReport(results, options);
  progress << "physics: " << summary.reproduced << " of " << summary.claims
           << " claims reproduced, " << summary.runs << " Bullet runs, "
           << static_cast<int>(summary.wall_s) << " s; wrote " << options.output_dir << "/\n";
  return summary;
}

}  // namespace terranav
