#include "terranav/planners/global/ompl/benchmark_runner.hpp"

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <memory>

#include <ompl/base/goals/GoalState.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/tools/benchmark/Benchmark.h>

#include "terranav/core/error.hpp"
#include "terranav/planners/global/ompl_adapter.hpp"

namespace terranav {

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

/// State shared by the benchmark's run callbacks.
struct RunState {
  double first_time = NAN;
  std::chrono::steady_clock::time_point start;
  std::map<std::string, int> run_index;
};

// The shared evaluator's figures for a solved run, and its path on run 0.
void measure(const TerrainPlanningContext& ctx, const ob::ProblemDefinitionPtr& pdef,
             BenchmarkRun& r, BenchmarkOutcome& out) {
  const auto& p = static_cast<const og::PathGeometric&>(*pdef->getSolutionPath());
  Path path;
  for (std::size_t i = 0; i < p.getStateCount(); ++i) path.push_back(toPose(p.getState(i)));
  const PathMetrics m = ctx.evaluate(path);
  r.valid = m.valid;
  r.length_m = m.length_m;
  r.cost = m.cost;
  r.clearance_m = m.min_clearance_m;
  r.slope_rad = m.max_slope_rad;
  if (r.run == 0) out.first[r.planner] = std::move(path);
}

// Our figures as extra properties of the run in OMPL's log.
void addProperties(const BenchmarkRun& r, ompl::tools::Benchmark::RunProperties& run) {
  run["path cost REAL"] = r.solved ? toText(r.cost) : "";
  run["min clearance REAL"] = r.solved ? toText(r.clearance_m) : "";
  run["max slope REAL"] = r.solved ? toText(r.slope_rad) : "";
  run["time to first solution REAL"] = std::isnan(r.first_time_s) ? "" : toText(r.first_time_s);
  run["path valid BOOLEAN"] = r.valid ? "1" : "0";
}

void setEvents(ompl::tools::Benchmark& bench, og::SimpleSetup& ss,
               const TerrainPlanningContext& ctx, const BenchmarkRequest& req,
               BenchmarkOutcome& out) {
  auto state = std::make_shared<RunState>();
  ss.getProblemDefinition()->setIntermediateSolutionCallback(
      [state](const ob::Planner*, const std::vector<const ob::State*>&, const ob::Cost&) {
        if (std::isnan(state->first_time))
          state->first_time =
              std::chrono::duration<double>(std::chrono::steady_clock::now() - state->start)
                  .count();
      });
  bench.setPreRunEvent([&req, state](const ob::PlannerPtr& planner) {
    if (req.before_run) req.before_run(planner->getName(), state->run_index[planner->getName()]);
    state->first_time = NAN;
    state->start = std::chrono::steady_clock::now();
  });
  bench.setPostRunEvent([&ctx, &req, &out, state](const ob::PlannerPtr& planner,
                                                  ompl::tools::Benchmark::RunProperties& run) {
    BenchmarkRun r;
    r.map = req.map_name;
    r.query = req.query;
    r.planner = planner->getName();
    r.run = state->run_index[r.planner]++;
    const auto pdef = planner->getProblemDefinition();
    r.solved = pdef->hasExactSolution();
    const auto t = run.find("time REAL");
    r.time_s = t != run.end() ? std::atof(t->second.c_str()) : 0.0;
    r.first_time_s =
        std::isnan(state->first_time) ? (r.solved ? r.time_s : NAN) : state->first_time;
    if (r.solved) measure(ctx, pdef, r, out);
    addProperties(r, run);
    out.runs.push_back(r);
  });
}

}  // namespace

BenchmarkOutcome runOmplBenchmark(const TerrainPlanningContext& ctx, const BenchmarkRequest& req) {
  const ObjectiveKind objective = parseObjective(req.objective, "bench ompl");
  auto si = makeSpaceInformation(ctx);
  og::SimpleSetup ss(si);
  ob::ScopedState<> start(si->getStateSpace()), goal(si->getStateSpace());
  fromPose(req.task.start, start.get());
  fromPose(req.task.goal, goal.get());
  ss.setStartAndGoalStates(start, goal, 0.5 * ctx.map().resolution());
  ss.setOptimizationObjective(makeObjective(si, ctx, objective));
  ompl::tools::Benchmark bench(ss, req.name);
  for (const auto& name : req.planners) bench.addPlanner(makePlanner(name, si, ctx, objective));
  bench.addExperimentParameter("map", "VARCHAR", req.map_name);
  bench.addExperimentParameter("query", "INTEGER", std::to_string(req.query));
  bench.addExperimentParameter("task_id", "INTEGER", std::to_string(req.task.id));
  bench.addExperimentParameter("objective", "VARCHAR", req.objective);
  BenchmarkOutcome out;
  setEvents(bench, ss, ctx, req, out);
  ompl::tools::Benchmark::Request request(req.time_limit_s, 4096.0, static_cast<unsigned>(req.runs),
                                          0.05,
                                          /*displayProgress=*/false, /*saveConsoleOutput=*/false,
                                          /*simplify=*/false);
  bench.benchmark(request);
  out.log_text = benchmarkLogText(bench);
  return out;
}

}  // namespace terranav
