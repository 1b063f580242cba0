#include "terranav/experiments/planning_run.hpp"

#include <cmath>
#include <iomanip>
#include <memory>
#include <ostream>
#include <sstream>

#include "terranav/core/checked.hpp"
#include "terranav/core/error.hpp"
#include "terranav/core/text_io.hpp"
#include "terranav/core/yaml_config.hpp"
#include "terranav/experiments/child_process.hpp"
#include "terranav/experiments/input.hpp"
#include "terranav/navigation/run_setup.hpp"
#include "terranav/planners/global/ompl/ompl_tools.hpp"
#include "terranav/viz/map_figure.hpp"
#include "terranav/viz/path_csv.hpp"

namespace terranav {
namespace {

// The result travels from the planning child to the parent as text: a header line, then the
// poses; doubles with 17 digits, so the parent prints and writes what the child computed.
std::string serialize(const PlanResult& r) {
  std::ostringstream out;
  out << std::setprecision(17) << static_cast<int>(r.status) << ' ' << r.time_s << ' '
      << r.metrics.valid << ' ' << static_cast<int>(r.metrics.first_fault) << ' '
      << r.metrics.length_m << ' ' << r.metrics.cost << ' ' << r.metrics.min_clearance_m << ' '
      << r.metrics.max_slope_rad << ' ' << r.start.x << ' ' << r.start.y << ' ' << r.start.yaw
      << ' ' << r.goal.x << ' ' << r.goal.y << ' ' << r.goal.yaw << ' ' << r.path.size() << '\n';
  for (const Pose2& p : r.path) out << p.x << ' ' << p.y << ' ' << p.yaw << '\n';
  return out.str();
}

PlanResult deserialize(const std::string& text, const std::string& planner) {
  std::istringstream in(text);
  // Reals may be infinite (the clearance on a map without untraversable cells) or NaN, which
  // operator>> does not read back.
  bool ok = true;
  const auto real = [&](double& value) {
    std::string token;
    ok = ok && (in >> token) && io::parseNumber(token, value, true, true);
  };
  PlanResult r;
  r.planner = planner;
  int status = 0, fault = 0;
  std::size_t poses = 0;
  in >> status;
  real(r.time_s);
  in >> r.metrics.valid >> fault;
  for (double* v :
       {&r.metrics.length_m, &r.metrics.cost, &r.metrics.min_clearance_m, &r.metrics.max_slope_rad,
        &r.start.x, &r.start.y, &r.start.yaw, &r.goal.x, &r.goal.y, &r.goal.yaw})
    real(*v);
  in >> poses;
  r.status = static_cast<PlanStatus>(status);
  r.metrics.first_fault = static_cast<PoseFault>(fault);
  for (std::size_t i = 0; ok && in && i < poses; ++i) {
    Pose2 p;
    real(p.x), real(p.y), real(p.yaw);
    r.path.push_back(p);
  }
  if (!ok || !in) throw RunFailure("plan: the planning process returned an unreadable result");
  return r;
}

// OMPL 1.5.2 planners can abort (AIT*'s assertions) or crash (ABIT*'s pruning bug); planning in
// a forked child turns that into one error line instead of a dead command.
}  // namespace

PlanResult planInChildProcess(const TerrainPlanningContext& context, const PlanRequest& request) {
  const ChildOutcome outcome = runInChildProcess([&]() -> std::string {
    try {
      abortIfRequestedFor(request.planner);
      return "R" + serialize(planPath(context, request));
    } catch (const InputError& e) {
      return "E" + oneLine(e.what());
    } catch (const std::exception& e) {
      return "F" + oneLine(e.what());
    }
  });
  if (outcome.failure.rfind("killed by signal", 0) == 0)
    throw RunFailure("plan: planner " + request.planner + " crashed inside OMPL (" +
                     outcome.failure + "); try another --seed or planner");
  const std::string& message = outcome.output;
  if (!outcome.failure.empty() || message.empty())
    throw RunFailure("plan: the planning process ended without a result (" + outcome.failure + ")");
  // An error in the child (a bad planner parameter, say) is the same error here.
  if (message[0] == 'E') throw InputError(message.substr(1));
  if (message[0] == 'F') throw RunFailure(message.substr(1));
  return deserialize(message.substr(1), request.planner);
}

namespace {

// The request of the options: the task's start and goal, or the given ones.
PlanRequest makeRequest(const PlanningRunOptions& o, const Scenario& scenario) {
  PlanRequest request;
  request.planner = o.planner;
  request.time_limit_s = o.time_limit_s;
  request.objective = o.objective;
  checkedDuration(o.time_limit_s, "plan", "--time-limit");
  if (o.task_id >= 0) {
    TERRANAV_REQUIRE(!o.line_given, "plan", "--task", "give either --task or --start/--goal",
                     toText(o.task_id));
    const NavTask& task = findTask(scenario, o.input, o.task_id);
    request.start = task.start;
    request.goal = task.goal;
  } else {
    TERRANAV_REQUIRE(o.line_given, "plan", "--start/--goal",
                     "both are required unless --task is given", " ");
    request.start = o.start;
    request.goal = o.goal;
    request.start_yaw_given = o.start_yaw_given;
    request.goal_yaw_given = o.goal_yaw_given;
  }
  return request;
}

// An unusable start or goal is bad input for the command (exit 2), not a planning outcome.
void requireUsableEnds(const PlanningRunOptions& o, const PlanRequest& request,
                       const PlanResult& r) {
  if (r.status != PlanStatus::kInvalidStart && r.status != PlanStatus::kInvalidGoal) return;
  const bool start = r.status == PlanStatus::kInvalidStart;
  const Pose2& pose = start ? request.start : request.goal;
  throwInputError(o.input, o.task_id >= 0 ? "--task" : (start ? "--start" : "--goal"),
                  std::string(start ? "start" : "goal") +
                      " is not a valid pose for the robot (footprint off the map, unknown, "
                      "untraversable or too steep)",
                  toText(pose.x) + "," + toText(pose.y));
}

void printResult(const std::string& name, const PlanResult& r, std::ostream& out) {
  std::ostringstream line;
  line << std::fixed << std::setprecision(4) << name << " " << r.planner << ": status "
       << toString(r.status);
  if (!r.path.empty())
    line << ", length " << r.metrics.length_m << " m, cost " << r.metrics.cost << ", time "
         << r.time_s << " s, min clearance " << r.metrics.min_clearance_m << " m, max slope "
         << r.metrics.max_slope_rad << " rad, re-check "
         << (r.metrics.valid ? "valid"
                             : std::string("INVALID (") + toString(r.metrics.first_fault) + ")");
  else
    line << ", time " << r.time_s << " s";
  out << line.str() << ", " << r.path.size() << " poses\n";
}

void writeFigure(const std::string& name, const Scenario& scenario,
                 const TerrainPlanningContext& context, const PlanResult& r,
                 const std::string& png) {
  viz::LayerFigureSpec spec;
  spec.title = name + ", " + r.planner + ": " + toString(r.status);
  spec.colour_bar_label = "elevation [m]";
  viz::Figure figure = viz::elevationFigure(scenario.map, spec);
  const viz::Rgba blocked{0.35, 0.0, 0.45, 0.45};
  figure.drawMask(context.searchGrid().free, 0, blocked);
  figure.addLegendEntry("not valid at every heading", blocked);
  if (!r.path.empty()) {
    viz::LineStyle line;
    line.colour = {0.85, 0.1, 0.1, 1.0};
    line.width_px = 2.0;
    figure.drawPath(r.path, line);
    figure.addLegendEntry(r.planner + " path", line);
  }
  NavTask task;
  task.start = r.start;
  task.goal = r.goal;
  viz::drawTasks(figure, {task});
  figure.writePng(png);
}

}  // namespace

void runPlanning(const PlanningRunOptions& o, std::ostream& out) {
  setOmplLogLevel(OmplLogLevel::kWarn);
  setOmplSeed(o.seed);
  if (!o.png.empty()) viz::requirePngPath(o.png, "plan", "--png");
  const Scenario scenario = loadInput(o.input, o.authors_data);
  PlanRequest request = makeRequest(o, scenario);
  std::unique_ptr<ConfigNode> all_params, params;
  if (!o.params_file.empty()) {
    all_params = std::make_unique<ConfigNode>(ConfigNode::loadFile(o.params_file));
    all_params->allowOnly(registeredPlannerNames());
    if (all_params->has(o.planner))
      params = std::make_unique<ConfigNode>(all_params->child(o.planner));
    request.planner_params = params.get();
  }
  const TerrainSetup setup = scenarioTerrainSetup(
      scenario,
      o.costs.empty() ? "" : controllerPresetPath(o.costs, o.source_dir, "plan", "--costs"));
  const TerrainPlanningContext context(scenario.map, setup);
  if (all_params) checkPlannerParams(context, *all_params);
  const PlanResult r = planInChildProcess(context, request);
  requireUsableEnds(o, request, r);
  const std::string name = displayName(scenario, o.input);
  printResult(name, r, out);
  out << "robot: " << setup.describeRobot() << "\n";
  if (!o.csv.empty() && !r.path.empty()) {
    viz::writePathCsv(r.path, o.csv);
    out << "wrote " << o.csv << "\n";
  }
  if (!o.png.empty()) {
    writeFigure(name, scenario, context, r, o.png);
    out << "wrote " << o.png << "\n";
  }
}

}  // namespace terranav
