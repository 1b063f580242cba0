#include "terranav/planners/local/dwa.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "terranav/core/checked.hpp"
#include "terranav/core/error.hpp"
#include "terranav/core/param_table.hpp"
#include "terranav/costs/term_kernels.hpp"

namespace terranav {

namespace {

/// Highest costmap cost that is not a collision (Nav2: 253 is inscribed, 254 lethal).
constexpr double kMaxFreeCost = 252.0;

/// Rollout steps covering sim_time_s (the tolerance keeps 1.7 / 0.1 at 17, not 18).
double stepCount(const DwaParams& p) {
  return std::max(1.0, std::ceil(p.sim_time_s / p.sim_dt_s - 1e-9));
}

const ParamTable<DwaParams>& dwaTable() {
  static const ParamTable<DwaParams> table =
      ParamTable<DwaParams>()
          .number("sim_time_s", &DwaParams::sim_time_s, ParamRange::kPositive)
          .number("sim_dt_s", &DwaParams::sim_dt_s, ParamRange::kPositive)
          .number("control_dt_s", &DwaParams::control_dt_s, ParamRange::kPositive)
          .integer("v_samples", &DwaParams::v_samples, 1)
          .integer("w_samples", &DwaParams::w_samples, 1)
          .number("robot_radius_m", &DwaParams::robot_radius_m, ParamRange::kNonNegative)
          .number("inflation_radius_m", &DwaParams::inflation_radius_m, ParamRange::kNonNegative)
          .number("path_align_scale", &DwaParams::path_align_scale, ParamRange::kNonNegative)
          .number("goal_align_scale", &DwaParams::goal_align_scale, ParamRange::kNonNegative)
          .number("path_dist_scale", &DwaParams::path_dist_scale, ParamRange::kNonNegative)
          .number("goal_dist_scale", &DwaParams::goal_dist_scale, ParamRange::kNonNegative)
          .number("obstacle_scale", &DwaParams::obstacle_scale, ParamRange::kNonNegative)
          .number("twirling_scale", &DwaParams::twirling_scale, ParamRange::kNonNegative)
          .number("forward_point_distance_m", &DwaParams::forward_point_distance_m,
                  ParamRange::kNonNegative)
          .number("forward_prune_distance_m", &DwaParams::forward_prune_distance_m,
                  ParamRange::kPositive)
          .check([](const DwaParams& p, const std::string& source) {
            TERRANAV_REQUIRE(p.sim_dt_s <= p.sim_time_s, source, "sim_dt_s",
                             "must be at most sim_time_s (" + toText(p.sim_time_s) + ")",
                             toText(p.sim_dt_s));
            // The rollout arrays are samples x steps per field: bounded before allocating.
            SizeBudget::require(static_cast<double>(p.v_samples) * p.w_samples * stepCount(p),
                                sizeBudget().samples, "samples (v_samples x w_samples x steps)",
                                source, "v_samples");
          });
  return table;
}

/// Sample i of n spread evenly over [lo, hi]; a single sample keeps the current value.
double windowSample(double lo, double hi, double current, int i, int n) {
  return n == 1 ? std::clamp(current, lo, hi) : lo + (hi - lo) * i / (n - 1);
}

}  // namespace

void DwaParams::validate(const std::string& source) const {
  dwaTable().validate(*this, source);
  limits.validate(source);
}

DwaParams readDwaParams(const ConfigNode& node, const DwaParams& defaults) {
  DwaParams p = defaults;
  dwaTable().readStrict(node, p);
  p.validate(node.source() + (node.path().empty() ? "" : ": " + node.path()));
  return p;
}

void writeDwaParams(const DwaParams& params, std::ostream& out, const std::string& indent) {
  dwaTable().write(params, out, indent);
}

const char* toString(DwaStatus status) {
  return status == DwaStatus::kOk ? "ok" : "no_valid_trajectory";
}

DwaController::DwaController(const DwaParams& params)
    : params_(params), model_((params.validate(), params.limits)) {
  const int samples = params_.v_samples * params_.w_samples;
  batch_.resize(samples, static_cast<int>(stepCount(params_)));
}

void DwaController::setMap(const GridGeometry& geometry, const MaskLayer& free_mask) {
  geometry.validate("dwa map");
  TERRANAV_REQUIRE(free_mask.rows() == geometry.size_x && free_mask.cols() == geometry.size_y,
                   "dwa map", "free_mask", "must be size_x x size_y cells",
                   toText(free_mask.rows()) + " x " + toText(free_mask.cols()));
  geometry_ = geometry;
  // A ring of blocked cells makes the outside count as blocked: the nearest outside cell of any
  // cell lies in that ring.
  padded_free_.setZero(geometry.size_x + 2, geometry.size_y + 2);
  padded_free_.block(1, 1, geometry.size_x, geometry.size_y) = free_mask;
  distanceToBlocked(padded_free_, geometry.resolution, padded_dist_);
}

float DwaController::clearance(float x, float y) const {
  const double res = geometry_.resolution;
  const double qx = (x - geometry_.origin.x()) / res, qy = (y - geometry_.origin.y()) / res;
  if (!(qx >= 0.0 && qy >= 0.0 && qx < geometry_.size_x && qy < geometry_.size_y))
    return -std::numeric_limits<float>::infinity();
  const int ix = static_cast<int>(qx), iy = static_cast<int>(qy);
  const double ex = qx - (ix + 0.5), ey = qy - (iy + 0.5);
  // The transform holds centre-to-centre distances. Triangle inequality: the state lies |e|
  // from its cell's centre, and a blocked cell's square reaches res / sqrt(2) from its centre.
  return static_cast<float>(padded_dist_(ix + 1, iy + 1) -
                            res * (std::sqrt(ex * ex + ey * ey) + M_SQRT1_2));
}

void DwaController::fillSamples(const Twist& current) {
  // The window's corners are the commands reachable within one control period;
  // DiffDriveModel::limit also copes with a current velocity outside the limits.
  constexpr double kFar = 1e9;
  window_lo_ = model_.limit(Twist{-kFar, -kFar}, current, params_.control_dt_s);
  window_hi_ = model_.limit(Twist{kFar, kFar}, current, params_.control_dt_s);
  for (int k = 0; k < batch_.samples(); ++k) {
    const Twist sample = sampleTwist(k, current);
    batch_.v.row(k).setConstant(static_cast<float>(sample.v));
    batch_.w.row(k).setConstant(static_cast<float>(sample.w));
  }
}

Twist DwaController::sampleTwist(int k, const Twist& current) const {
  const int nv = params_.v_samples, nw = params_.w_samples;
  return Twist{windowSample(window_lo_.v, window_hi_.v, current.v, k / nw, nv),
               windowSample(window_lo_.w, window_hi_.w, current.w, k % nw, nw)};
}

void DwaController::preparePath(const Pose2& pose, const Path& global_path, const Pose2& goal) {
  PathWindow& p = path_;
  for (std::vector<float>* v : {&p.ax, &p.ay, &p.dx, &p.dy, &p.inv_len2, &p.length_m}) v->clear();
  const auto addSegment = [&](const Pose2& from, const Pose2& to) {
    const double dx = to.x - from.x, dy = to.y - from.y, len2 = dx * dx + dy * dy;
    p.ax.push_back(static_cast<float>(from.x));
    p.ay.push_back(static_cast<float>(from.y));
    p.dx.push_back(static_cast<float>(dx));
    p.dy.push_back(static_cast<float>(dy));
    p.inv_len2.push_back(len2 > 0.0 ? static_cast<float>(1.0 / len2) : 0.0f);
    p.length_m.push_back(static_cast<float>(std::sqrt(len2)));
  };
  const Pose2* from = global_path.empty() ? &goal : &global_path.front();
  for (std::size_t i = 1; i < global_path.size(); ++i) {
    addSegment(*from, global_path[i]);
    from = &global_path[i];
  }
  // A path of one pose still gives one (degenerate) segment.
  constexpr double kSamePointM = 1e-6;
  if (p.ax.empty() || distance(*from, goal) > kSamePointM) addSegment(*from, goal);
  const int count = static_cast<int>(p.ax.size());
  // DWB's pruned, shortened local plan: from the segment nearest the robot (passed parts
  // dropped, so a path that comes back near itself does not pull the critics onto a later part)
  // to the local goal forward_prune_distance_m further along.
  p.first = 0;
  p.end = count;
  float to_path_m = 0.0f, s = 0.0f;
  p.first = nearestSegment(static_cast<float>(pose.x), static_cast<float>(pose.y), to_path_m, s);
  double ahead_m = params_.forward_prune_distance_m + s * p.length_m[p.first];
  int j = p.first;
  for (; j + 1 < count && ahead_m > p.length_m[j]; ++j) ahead_m -= p.length_m[j];
  p.end = j + 1;
  const float t =
      p.length_m[j] > 0.0f ? std::min(1.0f, static_cast<float>(ahead_m) / p.length_m[j]) : 1.0f;
  p.goal_x = p.ax[j] + t * p.dx[j];
  p.goal_y = p.ay[j] + t * p.dy[j];
  // DWB's goal-align target: the local goal moved on by the forward point distance, away from
  // the robot, so the robot's nose rather than its centre is drawn to it.
  const double away = std::atan2(p.goal_y - pose.y, p.goal_x - pose.x);
  p.target_x = p.goal_x + static_cast<float>(params_.forward_point_distance_m * std::cos(away));
  p.target_y = p.goal_y + static_cast<float>(params_.forward_point_distance_m * std::sin(away));
}

int DwaController::nearestSegment(float x, float y, float& to_path_m, float& s) const {
  const PathWindow& p = path_;
  int best = p.first;
  float best_d2 = std::numeric_limits<float>::infinity();
  for (int j = p.first; j < p.end; ++j) {
    const float d2 =
        kernels::pointSegmentDistance2(x, y, p.ax[j], p.ay[j], p.dx[j], p.dy[j], p.inv_len2[j]);
    if (d2 < best_d2) {
      best_d2 = d2;
      best = j;
    }
  }
  to_path_m = std::sqrt(best_d2);
  s = std::clamp(((x - p.ax[best]) * p.dx[best] + (y - p.ay[best]) * p.dy[best]) * p.inv_len2[best],
                 0.0f, 1.0f);
  return best;
}

double DwaController::scoreSample(int k, bool path_align_enabled) const {
  const int steps = batch_.steps();
  const float radius = static_cast<float>(params_.robot_radius_m);
  float end_clearance = 0.0f;
  for (int t = 0; t < steps; ++t) {
    end_clearance = clearance(batch_.x(k, t), batch_.y(k, t));
    if (end_clearance < radius) return std::numeric_limits<double>::infinity();
  }
  // Linear decay over the inflation band: kMaxFreeCost at the radius, 0 at radius + inflation.
  const double beyond_m = end_clearance - radius, band_m = params_.inflation_radius_m;
  const double obstacle_cost = beyond_m < band_m ? kMaxFreeCost * (1.0 - beyond_m / band_m) : 0.0;
  const float ex = batch_.x(k, steps - 1), ey = batch_.y(k, steps - 1);
  const float eyaw = batch_.yaw(k, steps - 1);
  const float ahead = static_cast<float>(params_.forward_point_distance_m);
  const float fx = ex + ahead * std::cos(eyaw), fy = ey + ahead * std::sin(eyaw);
  float end_to_path_m = 0.0f, forward_to_path_m = 0.0f, s = 0.0f;
  nearestSegment(ex, ey, end_to_path_m, s);
  nearestSegment(fx, fy, forward_to_path_m, s);
  const double cells = 1.0 / geometry_.resolution;
  double score =
      params_.path_dist_scale * end_to_path_m * cells +
      params_.goal_dist_scale * std::hypot(ex - path_.goal_x, ey - path_.goal_y) * cells +
      params_.goal_align_scale * std::hypot(fx - path_.target_x, fy - path_.target_y) * cells +
      params_.obstacle_scale * obstacle_cost +
      params_.twirling_scale * std::abs(batch_.w(k, steps - 1));  // the sample's w once reached
  // DWB weighs path_align by scale x resolution / 2 per cell: half the scale per metre.
  if (path_align_enabled) score += 0.5 * params_.path_align_scale * forward_to_path_m;
  return score;
}

DwaCommand DwaController::computeCommand(const Pose2& pose, const Twist& current,
                                         const Path& global_path, const Pose2& goal) {
  fillSamples(current);
  model_.rollout(pose, current, params_.sim_dt_s, batch_);
  preparePath(pose, global_path, goal);
  // As in DWB: close to the goal, keeping the nose on the path destabilises the approach.
  const bool path_align_enabled = distance(pose, goal) > params_.forward_point_distance_m;
  DwaCommand out;
  out.status = DwaStatus::kNoValidTrajectory;  // and a (0, 0) twist until a sample is admissible
  out.best_score = std::numeric_limits<double>::infinity();
  int best = -1;
  for (int k = 0; k < batch_.samples(); ++k) {
    const double score = scoreSample(k, path_align_enabled);
    if (!std::isfinite(score)) continue;
    ++out.valid_samples;
    if (score < out.best_score) {  // strict: ties keep the first sample, so the choice repeats
      out.best_score = score;
      best = k;
    }
  }
  if (best < 0) {
    out.best_score = 0.0;
    return out;
  }
  out.status = DwaStatus::kOk;
  out.twist = sampleTwist(best, current);
  return out;
}

}  // namespace terranav
