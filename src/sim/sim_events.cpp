#include "terranav/sim/sim_events.hpp"

#include <algorithm>
#include <cstdio>

namespace terranav {

const char* toString(SimEventKind kind) {
  switch (kind) {
    case SimEventKind::kTipped:
      return "tipped";
    case SimEventKind::kSlid:
      return "slid";
    case SimEventKind::kStuck:
      return "stuck";
    case SimEventKind::kChassisContact:
      return "chassis_contact";
    case SimEventKind::kLeftMap:
      return "left_map";
  }
  return "?";
}

std::string describe(const SimEvent& e) {
  char buf[128];
  std::snprintf(buf, sizeof buf, "%s at t=%.2f s (x %.2f y %.2f z %.2f)", toString(e.kind),
                e.time_s, e.position.x(), e.position.y(), e.position.z());
  return e.detail.empty() ? std::string(buf) : std::string(buf) + ": " + e.detail;
}

EventMonitor::EventMonitor(const EventThresholds& thresholds) : th_(thresholds) {}

const SimEvent* EventMonitor::first(SimEventKind kind) const {
  for (const SimEvent& e : events_)
    if (e.kind == kind) return &e;
  return nullptr;
}

void EventMonitor::add(SimEventKind kind, const ChassisSample& s, const std::string& detail) {
  events_.push_back({kind, s.time_s, s.pose.translation(), detail});
}

void EventMonitor::update(const ChassisSample& s, double dt) {
  const Eigen::Vector3d up = s.pose.linear().col(2);
  const double tilt = std::acos(std::clamp(up.dot(s.terrain_normal), -1.0, 1.0));
  updateTip(s, tilt, dt);
  updateSlide(s, tilt, dt);
  updateStuck(s, dt);
  if (s.chassis_contact) {
    if (s.time_s - last_contact_s_ > th_.contact_gap_s)
      add(SimEventKind::kChassisContact, s, "the chassis touches the ground or a solid");
    last_contact_s_ = s.time_s;
  }
  if (!s.on_map && !left_map_) add(SimEventKind::kLeftMap, s, "the chassis left the map");
  left_map_ = left_map_ || !s.on_map;
}

void EventMonitor::updateTip(const ChassisSample& s, double tilt, double dt) {
  if (tipped_) return;
  tilted_for_s_ = tilt > th_.tip_tilt_rad ? tilted_for_s_ + dt : 0.0;
  char buf[96];
  if (s.pose.linear()(2, 2) < 0.0) {
    std::snprintf(buf, sizeof buf, "upside down (tilt %.0f deg)", tilt * 180.0 / M_PI);
  } else if (tilted_for_s_ >= th_.tip_sustain_s) {
    std::snprintf(buf, sizeof buf, "tilt from the terrain above %.0f deg for %.2f s",
                  th_.tip_tilt_rad * 180.0 / M_PI, tilted_for_s_);
  } else {
    return;
  }
  tipped_ = true;
  add(SimEventKind::kTipped, s, buf);
}

// Uncommanded downhill motion while the chassis still sits flat on the terrain (a falling robot
// also moves downhill; that is tipping). Leaky sum with a 1 s memory, so slow creep stays below.
void EventMonitor::updateSlide(const ChassisSample& s, double tilt, double dt) {
  const Eigen::Vector2d horizontal = s.terrain_normal.head<2>();  // points downhill
  double u = 0.0;
  if (tilt < th_.slide_max_tilt_rad && horizontal.norm() > std::sin(1.0 * M_PI / 180.0)) {
    const Eigen::Vector2d down = horizontal.normalized();
    const Eigen::Vector3d fwd3 = s.pose.linear().col(0);
    const Eigen::Vector2d forward = fwd3.head<2>().normalized();
    const Eigen::Vector2d v = s.velocity.head<2>();
    u = std::max(0.0, std::min(v.dot(down), (v - s.command.v * forward).dot(down)));
  }
  slide_m_ = slide_m_ * std::exp(-dt / 1.0) + u * dt;
  if (slide_m_ > th_.slide_distance_m && !sliding_) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "%.3f m downhill in the last second, command v %.2f m/s",
                  slide_m_, s.command.v);
    add(SimEventKind::kSlid, s, buf);
  }
  sliding_ = slide_m_ > 0.5 * th_.slide_distance_m && (sliding_ || slide_m_ > th_.slide_distance_m);
}

void EventMonitor::updateStuck(const ChassisSample& s, double dt) {
  const Eigen::Vector2d xy = s.pose.translation().head<2>();
  if (!started_) {
    started_ = true;
    window_start_s_ = s.time_s - dt;
    window_start_xy_ = xy;
  }
  window_command_m_ += std::abs(s.command.v) * dt;
  if (s.time_s - window_start_s_ < th_.stuck_window_s - 1e-9) return;
  const double moved = (xy - window_start_xy_).norm();
  const bool stuck_now = window_command_m_ >= th_.stuck_min_command_m &&
                         moved < th_.stuck_min_ratio * window_command_m_;
  if (stuck_now && !stuck_) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "moved %.3f m of %.3f m commanded in %.1f s", moved,
                  window_command_m_, th_.stuck_window_s);
    add(SimEventKind::kStuck, s, buf);
  }
  stuck_ = stuck_now;
  window_start_s_ = s.time_s;
  window_start_xy_ = xy;
  window_command_m_ = 0.0;
}

}  // namespace terranav
