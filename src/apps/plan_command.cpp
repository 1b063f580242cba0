// terranav plan: one global planning query with any registered planner (grid A*/Theta* or an
// OMPL planner), printed (status, length, cost, time, min clearance, max slope) and rendered.

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include <ompl/util/Console.h>

#include "cli_common.hpp"
#include "commands.hpp"
#include "terranav/core/error.hpp"
#include "terranav/core/text_io.hpp"
#include "terranav/core/yaml_config.hpp"
#include "terranav/navigation/run_setup.hpp"
#include "terranav/planners/global/global_planner.hpp"
#include "terranav/planners/global/ompl_adapter.hpp"
#include "terranav/viz/map_figure.hpp"
#include "terranav/viz/path_csv.hpp"

namespace terranav::apps {

namespace {

struct PlanCommandOptions {
  std::string input;
  std::string authors_data;
  std::string planner = "thetastar";
  std::string start, goal;
  int task_id = -1;
  double time_limit_s = 1.0;
  std::string objective = "terrain";
  std::string params_file;
  std::string costs;
  std::string source_dir = sourceDirDefault();
  std::string csv;
  std::string png;
  std::uint32_t seed = 1;
};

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
  PlanResult r;
  r.planner = planner;
  int status = 0, fault = 0;
  std::size_t poses = 0;
  in >> status >> r.time_s >> r.metrics.valid >> fault >> r.metrics.length_m >> r.metrics.cost >>
      r.metrics.min_clearance_m >> r.metrics.max_slope_rad >> r.start.x >> r.start.y >>
      r.start.yaw >> r.goal.x >> r.goal.y >> r.goal.yaw >> poses;
  r.status = static_cast<PlanStatus>(status);
  r.metrics.first_fault = static_cast<PoseFault>(fault);
  for (std::size_t i = 0; i < poses; ++i) {
    Pose2 p;
    in >> p.x >> p.y >> p.yaw;
    r.path.push_back(p);
  }
  if (!in) throw RunFailure("plan: the planning process returned an unreadable result");
  return r;
}

// OMPL 1.5.2 planners can abort (AIT*'s assertions) or crash (ABIT*'s pruning bug); planning in
// a forked child turns that into one error line instead of a dead command.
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

void runPlan(const PlanCommandOptions& o) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  setOmplSeed(o.seed);
  const Scenario scenario = loadInput(o.input, o.authors_data);
  PlanRequest request;
  request.planner = o.planner;
  request.time_limit_s = o.time_limit_s;
  request.objective = o.objective;
  TERRANAV_REQUIRE(std::isfinite(o.time_limit_s) && o.time_limit_s > 0, "plan", "--time-limit",
                   "must be positive", toText(o.time_limit_s));
  if (o.task_id >= 0) {
    TERRANAV_REQUIRE(o.start.empty() && o.goal.empty(), "plan", "--task",
                     "give either --task or --start/--goal", toText(o.task_id));
    const NavTask& task = findTask(scenario, o.input, o.task_id);
    request.start = task.start;
    request.goal = task.goal;
    request.start_yaw_given = request.goal_yaw_given = false;
  } else {
    TERRANAV_REQUIRE(!o.start.empty() && !o.goal.empty(), "plan", "--start/--goal",
                     "both are required unless --task is given", o.start + " " + o.goal);
    request.start = parsePose(o.start, "plan", "--start", request.start_yaw_given);
    request.goal = parsePose(o.goal, "plan", "--goal", request.goal_yaw_given);
  }
  std::unique_ptr<ConfigNode> all_params, params;
  if (!o.params_file.empty()) {
    all_params = std::make_unique<ConfigNode>(ConfigNode::loadFile(o.params_file));
    all_params->allowOnly(plannerNames());
    if (all_params->has(o.planner))
      params = std::make_unique<ConfigNode>(all_params->child(o.planner));
    request.planner_params = params.get();
  }
  const TerrainSetup setup = scenarioTerrainSetup(
      scenario, o.costs.empty() ? "" : controllerPresetPath(o.costs, o.source_dir, "plan", "--costs"));
  const TerrainPlanningContext context(scenario.map, setup);
  if (all_params) {
    // Every section is checked, not only the chosen planner's: a typo elsewhere in the file
    // would otherwise surface only when that planner is run.
    const auto si = makeSpaceInformation(context);
    for (const std::string& name : plannerNames())
      if (all_params->has(name))
        applyPlannerParams(*makePlanner(name, si, context), all_params->child(name));
  }
  const PlanResult r = planInChildProcess(context, request);
  // An unusable start or goal is bad input for the command (exit 2), not a planning outcome.
  if (r.status == PlanStatus::kInvalidStart || r.status == PlanStatus::kInvalidGoal) {
    const bool start = r.status == PlanStatus::kInvalidStart;
    const Pose2& pose = start ? request.start : request.goal;
    throwInputError(o.input, o.task_id >= 0 ? "--task" : (start ? "--start" : "--goal"),
                    std::string(start ? "start" : "goal") +
                        " is off the map or not a valid pose for the robot (footprint unknown, "
                        "untraversable or too steep)",
                    toText(pose.x) + "," + toText(pose.y));
  }

  std::cout << std::fixed << std::setprecision(4) << displayName(scenario, o.input) << " "
            << r.planner << ": status " << toString(r.status);
  if (!r.path.empty())
    std::cout << ", length " << r.metrics.length_m << " m, cost " << r.metrics.cost << ", time "
              << r.time_s << " s, min clearance " << r.metrics.min_clearance_m << " m, max slope "
              << r.metrics.max_slope_rad << " rad, re-check "
              << (r.metrics.valid
                      ? "valid"
                      : std::string("INVALID (") + toString(r.metrics.first_fault) + ")");
  else
    std::cout << ", time " << r.time_s << " s";
  std::cout << ", " << r.path.size() << " poses\n"
            << "robot: " << context.setup().describeRobot() << "\n";

  if (!o.csv.empty() && !r.path.empty()) {
    viz::writePathCsv(r.path, o.csv);
    std::cout << "wrote " << o.csv << "\n";
  }
  if (!o.png.empty()) {
    viz::LayerFigureSpec spec;
    spec.title = displayName(scenario, o.input) + ", " + r.planner + ": " + toString(r.status);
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
    figure.writePng(o.png);
    std::cout << "wrote " << o.png << "\n";
  }
}

}  // namespace

void addPlanCommand(CLI::App& app) {
  auto o = std::make_shared<PlanCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "plan", "Plan one global path (grid A*/Theta* or an OMPL planner) and render it");
  addInputArgument(*cmd, o->input);
  addAuthorsDataOption(*cmd, o->authors_data);
  cmd->add_option("--planner", o->planner, "One of: " + io::joined(plannerNames()))
      ->capture_default_str();
  cmd->add_option("--start", o->start, "Start x,y[,yaw] in metres / radians");
  cmd->add_option("--goal", o->goal, "Goal x,y[,yaw]");
  cmd->add_option("--task", o->task_id, "Use this task of the scenario instead of --start/--goal");
  cmd->add_option("--time-limit", o->time_limit_s, "Planner time limit, s")->capture_default_str();
  cmd->add_option("--objective", o->objective, "terrain or length")->capture_default_str();
  cmd->add_option("--planner-params", o->params_file,
                  "YAML file {planner: {parameter: value}} of OMPL planner parameters");
  cmd->add_option("--seed", o->seed, "OMPL seed (set once per process)")->capture_default_str();
  cmd->add_option("--costs", o->costs,
                  "Controller preset (file or name in scenarios/controllers) whose costs, Sock "
                  "parameters and robot overrides the planner uses (default: the built-in costs)");
  cmd->add_option("--source-dir", o->source_dir,
                  "Repository root holding scenarios/ (default: $TERRANAV_SOURCE_DIR or .)");
  cmd->add_option("--output,-o", o->csv, "Write the path as CSV (x,y,yaw)");
  cmd->add_option("--png", o->png, "Render the path on the map into this PNG");
  cmd->callback([o] { runPlan(*o); });
}

}  // namespace terranav::apps
