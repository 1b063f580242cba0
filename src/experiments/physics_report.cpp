#include "physics_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "terranav/core/atomic_file.hpp"
#include "terranav/viz/line_chart.hpp"

namespace terranav::physics {
namespace {

constexpr double kDeg = 180.0 / M_PI;
constexpr double kTarget = 0.03;  // rad: the agreement target

std::string num(double v, int digits = 3) {
  if (!std::isfinite(v)) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string angle(double rad) {
  return std::isfinite(rad) ? num(rad) + " (" + num(rad * kDeg, 1) + " deg)" : "-";
}

// The limit analysis predicts first for a sweep: tipping or sliding, and its angle.
struct Predicted {
  const char* what;
  double rad;
};

// Tipping with the run's acceleration in every direction (speeding up tips backwards, braking
// forwards). Friction: braking facing downhill, the robot slides once the braking overruns the
// stop by the slid rule's distance (braking_slide_rad); uphill and across, too little traction
// only slows the start, so the run fails where the robot cannot hold the slope at all, atan(mu).
Predicted predicted(const AnalyticLimits& a) {
  const double friction = std::isfinite(a.braking_slide_rad) ? a.braking_slide_rad : a.friction_rad;
  return a.with_acceleration_rad <= friction ? Predicted{"tip", a.with_acceleration_rad}
                                             : Predicted{"slide", friction};
}

std::string claimsTable(const std::vector<ClaimResult>& claims) {
  std::ostringstream md;
  md << "| claim (paper) | experiment | outcome | verdict |\n|---|---|---|---|\n";
  for (const ClaimResult& c : claims)
    md << "| " << c.claim << " | " << c.experiment << " | " << c.outcome << " | "
       << (c.reproduced ? "reproduced" : "**not reproduced**") << " |\n";
  return md.str();
}

std::string sweepTable(const PhysicsResults& r) {
  std::ostringstream md;
  md << "| sweep | mu | Bullet: last stand .. first failure, rad | first failure | "
        "analytic tip-over: static / with the run's acceleration | friction: atan(mu) / with "
        "acceleration | analysis predicts | Bullet - prediction, rad | within 0.03 rad |\n"
     << "|---|---|---|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < r.specs.size(); ++i) {
    const SweepSpec& s = r.specs[i];
    const CriticalAngle& c = r.sweeps[i];
    const AnalyticLimits a =
        analyticLimits(r.robot, s, s.speed_mps > 0 ? r.robot.max_v_acc_mps2 : 0.0);
    const Predicted p = predicted(a);
    const bool found = std::isfinite(c.fail_rad);
    const double diff = found ? c.estimate() - p.rad : NAN;
    md << "| " << s.name << " | " << num(s.bullet.friction * s.bullet.friction, 2) << " | "
       << num(c.pass_rad) << " .. " << (found ? num(c.fail_rad) : "none up to 1.4") << " ("
       << num(found ? c.estimate() * kDeg : NAN, 1) << " deg) | " << (found ? c.failure : "-")
       << " | " << num(a.geometric_rad) << " / " << num(a.with_acceleration_rad) << " | "
       << num(a.friction_rad) << " / " << num(a.friction_with_acceleration_rad) << " | " << p.what
       << " at " << angle(p.rad) << " | " << num(diff) << " | "
       << (found ? (std::abs(diff) <= kTarget ? "yes" : "no") : "-") << " |\n";
  }
  return md.str();
}

// The control the tilt tables give, in numbers: the same robot standing on a heightfield and on
// a box, against the analytic limit.
std::string reading(const PhysicsResults& r) {
  std::ostringstream md;
  for (const Facing f : {Facing::kDownhill, Facing::kAcross}) {
    double hf = NAN, box = NAN, limit = NAN;
    for (std::size_t i = 0; i < r.specs.size(); ++i) {
      const SweepSpec& s = r.specs[i];
      if (s.facing != f || !std::isfinite(r.sweeps[i].fail_rad)) continue;
      if (s.ground == Ground::kTiltHeightfield) hf = r.sweeps[i].estimate();
      if (s.ground == Ground::kTiltBox) box = r.sweeps[i].estimate();
      limit = analyticLimits(r.robot, s, 0.0).geometric_rad;
    }
    if (!std::isfinite(hf) || !std::isfinite(box)) continue;
    md << "Tilt table, " << toString(f) << ": on a static box the robot stands to " << num(box)
       << " rad (analytic " << num(limit) << ", " << num(box - limit) << "), on the heightfield "
       << "to " << num(hf) << " (" << num(hf - limit) << "). ";
  }
  if (!md.str().empty())
    md << "The robot and solver are the same in both; only the ground's contacts differ (on "
          "the heightfield, the wheels' rim-edge contacts of `wheel_ground_contact.hpp`; on the "
          "box, Bullet's cylinder-box contacts).\n";
  return md.str();
}

std::string sweepsCsv(const PhysicsResults& r) {
  std::ostringstream csv;
  csv << "sweep,facing,speed_mps,friction,ground,slope_rad,failed,failure,failure_time_s,"
         "max_tilt_rad,min_force_angle_rad\n";
  for (std::size_t i = 0; i < r.specs.size(); ++i)
    for (const RampRun& run : r.sweeps[i].runs)
      csv << '"' << r.specs[i].name << "\"," << toString(r.specs[i].facing) << ','
          << r.specs[i].speed_mps << ',' << r.specs[i].bullet.friction << ",\""
          << toString(r.specs[i].ground) << "\"," << num(run.slope_rad, 5) << ','
          << (run.failed ? 1 : 0) << ',' << (run.failure.empty() ? "-" : run.failure) << ','
          << num(run.failure_time_s, 2) << ',' << num(run.max_tilt_rad, 4) << ','
          << num(run.min_force_angle_rad, 4) << '\n';
  return csv.str();
}

viz::Rgba sweepColour(const SweepSpec& s) {
  if (s.ground == Ground::kTiltHeightfield) return {0.45, 0.45, 0.45, 1.0};
  if (s.ground == Ground::kTiltBox) return {0.55, 0.15, 0.65, 1.0};
  if (s.speed_mps == 0.0) return {0.12, 0.30, 0.70, 1.0};
  if (s.speed_mps < 0.4) return {0.90, 0.50, 0.05, 1.0};
  return {0.15, 0.60, 0.20, 1.0};
}

// One panel per facing: the largest tilt from the terrain against the slope, per sweep.
std::string sweepPanel(const PhysicsResults& r, Facing facing) {
  viz::LineChartSpec chart;
  chart.title = std::string("robot facing ") +
                (facing == Facing::kAcross ? "across the slope" : toString(facing));
  chart.x_label = "slope [deg]";
  chart.y_label = "max tilt from terrain [deg]";
  chart.x_min = 0.0;
  chart.x_max = 85.0;
  chart.y_min = 0.0;
  chart.y_max = 95.0;
  chart.height_px = 300;
  for (std::size_t i = 0; i < r.specs.size(); ++i) {
    const SweepSpec& s = r.specs[i];
    if (s.facing != facing) continue;
    std::vector<RampRun> runs = r.sweeps[i].runs;
    std::sort(runs.begin(), runs.end(),
              [](const RampRun& a, const RampRun& b) { return a.slope_rad < b.slope_rad; });
    viz::LineSeries line, failed;
    line.label = s.name.substr(s.name.find(", ") + 2);
    line.colour = failed.colour = sweepColour(s);
    line.dashed = s.bullet.friction < 1.0;
    line.markers = failed.markers = true;
    line.marker_radius_px = failed.marker_radius_px = 3.0;
    failed.line = false;
    failed.marker = viz::MarkerShape::kCross;
    failed.marker_radius_px = 5.0;
    for (const RampRun& run : runs) {
      line.x.push_back(run.slope_rad * kDeg);
      line.y.push_back(std::min(90.0, run.max_tilt_rad * kDeg));
      if (!run.failed) continue;
      failed.x.push_back(run.slope_rad * kDeg);
      failed.y.push_back(std::min(90.0, run.max_tilt_rad * kDeg));
    }
    chart.series.push_back(line);
    if (!failed.x.empty()) chart.series.push_back(failed);
  }
  SweepSpec probe;
  probe.facing = facing;
  const AnalyticLimits a = analyticLimits(r.robot, probe, 0.0);
  BulletRobotParams slippery;
  slippery.friction = 0.5;
  chart.references = {{a.geometric_rad * kDeg, "tip-over, static", {0.80, 0.20, 0.10, 1.0}},
                      {a.friction_rad * kDeg, "atan(4)", {0.45, 0.45, 0.45, 1.0}},
                      {std::atan(0.25) * kDeg, "atan(0.25)", {0.45, 0.45, 0.45, 1.0}}};
  return viz::encodeLineChartPng(chart);
}

std::string readme(const PhysicsResults& r, const PhysicsBenchOptions& o) {
  std::ostringstream md;
  md << "# Physics: the paper's robot in Bullet\n\n"
     << o.run_info.markdown() << "- wall time: " << static_cast<int>(r.wall_s) << " s, "
     << r.runCount() << " Bullet runs in the sweeps and the step search\n\n"
     << "Made by `terranav bench physics` (`src/experiments/physics_bench.cpp`, the command in "
        "`src/apps/bench_physics_command.cpp`); to reproduce, from the repository root after "
        "`cmake --preset release && cmake --build --preset release`:\n\n"
     << "```\nbuild/release/src/apps/terranav bench physics --output results/physics\n```\n\n"
     << "Files: `physics.md` (the paper's claims, reproduced or not, and the critical slope "
        "angles beside the analytic limits), `sweeps.csv` (every Bullet run of the sweeps: "
        "slope, failure, largest tilt from the terrain, smallest force angle), `sweeps.png` "
        "(the sweeps: largest tilt against slope, crosses = failed runs, dashed = the "
        "slippery robot; vertical lines = analytic limits).\n";
  return md.str();
}

}  // namespace

int PhysicsResults::runCount() const {
  int n = static_cast<int>(step.runs.size() + step_slippery_chassis.runs.size());
  for (const CriticalAngle& c : sweeps) n += static_cast<int>(c.runs.size());
  return n;
}

std::string fmtSpeed(double v) { return num(v, 2) + " m/s"; }

std::string writePhysicsReport(const PhysicsResults& r, const PhysicsBenchOptions& o) {
  const BulletRobotParams b;
  std::ostringstream md;
  md << "# Physics: the paper's robot claims and critical slope angles in Bullet\n\n"
     << o.run_info.markdown() << "\nRobot `" << r.robot.name << "` (wheel base "
     << r.robot.wheel_base_m << " m, track " << r.robot.track_width_m << " m, COM "
     << r.robot.com_height_m << " m in its file); Bullet model: chassis " << b.chassis_mass_kg
     << " kg, four wheels of " << b.wheel_mass_kg << " kg and radius " << b.wheel_radius_m
     << " m; the chassis' own centre of mass sits " << num(chassisComHeight(r.robot, b))
     << " m above the ground so that the robot's is at the file's " << r.robot.com_height_m
     << " m, and sideways it rests on the outer rims of its " << b.wheel_width_m
     << " m wide wheels, " << num(bulletSupportRobot(r.robot, b).track_width_m, 2)
     << " m apart (the analytic limits below use both); motors " << b.max_wheel_torque_nm
     << " N m per wheel, friction " << b.friction << " on wheels and ground (Bullet multiplies: "
     << "mu " << b.friction * b.friction << "), step " << num(b.time_step_s, 5) << " s, "
     << b.solver_iterations << " solver iterations.\n\n## The paper's claims\n\n"
     << claimsTable(r.claims)
     << "\n## Critical slope angles\n\nA plane of slope s; the robot faces uphill, downhill or "
        "across it (left side uphill), standing with its brakes on for 3 s, or driving 1.2 m "
        "along the slope direction at the speed shown (pure-pursuit tracker, commands within "
        "the robot's "
     << r.robot.max_v_acc_mps2
     << " m/s^2) and braking at the end; tilt "
        "tables: flat ground with gravity turned by the slope, the ground Bullet's heightfield "
        "or a static box. Failure = a tipped (chassis 0.3 rad off the terrain for 0.25 s, so a "
        "robot caught on its nose or tail by its chassis counts), slid, stuck or left-map event; "
        "a run that tips counts as tipped even when a slide was seen first (a robot that starts "
        "to tip moves its chassis downhill). Bullet's critical angle: coarse scan in 0.1 rad "
        "steps, then bisection to "
     << (o.quick ? "0.02" : "0.002")
     << " rad. Analytic tip-over: the force angle "
        "(`terranav/robot/stability.hpp`) reaches 0 at rest and with the run's acceleration "
        "and braking; friction: the slope where the tangential force needs more than mu (braking "
        "facing downhill, where the braking distance beyond the stop, v^2/2 (1/a_f - 1/a) with "
        "a_f = g (mu cos s - sin s), reaches the slid rule's 3 cm).\n\n"
     << sweepTable(r) << "\n"
     << reading(r) << "\n## Step height\n\nThe highest step the robot drives up at 0.3 m/s "
     << "from flat ground (a static box, bisection): " << num(r.step.pass_rad, 4) << " m passed, "
     << num(r.step.fail_rad, 4) << " m stopped it (" << r.step.failure << "); its clearance is "
     << r.robot.clearance_m << " m, with the wheels' friction on the chassis (mu "
     << num(BulletRobotParams{}.chassis_friction * BulletRobotParams{}.friction, 1)
     << "). The chassis nose, ahead of the front wheels, meets the wall first. With a slippery "
     << "chassis (mu " << num(kSlipperyChassisFriction * BulletRobotParams{}.friction, 1)
     << "): " << num(r.step_slippery_chassis.pass_rad, 4) << " m passed, "
     << num(r.step_slippery_chassis.fail_rad, 4) << " m stopped it ("
     << r.step_slippery_chassis.failure << ").\n";
  writeFileAtomically(o.output_dir + "/physics.md", md.str());
  writeFileAtomically(o.output_dir + "/sweeps.csv", sweepsCsv(r));
  writeFileAtomically(
      o.output_dir + "/sweeps.png",
      viz::stackPngs({sweepPanel(r, Facing::kUphill), sweepPanel(r, Facing::kDownhill),
                      sweepPanel(r, Facing::kAcross)}));
  writeFileAtomically(o.output_dir + "/README.md", readme(r, o));
  return md.str();
}

}  // namespace terranav::physics
