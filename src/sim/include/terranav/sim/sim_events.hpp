#pragma once
// What can go wrong physically in a rigid-body run, as values: tipped, slid, stuck, chassis
// contact, left the map. EventMonitor turns a stream of per-step samples of the chassis into
// events; it knows nothing of Bullet, so the rules are testable on synthetic samples.

#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "terranav/core/pose.hpp"

namespace terranav {

/// Kinds of physical events.
enum class SimEventKind { kTipped, kSlid, kStuck, kChassisContact, kLeftMap };

/// Lower-case name ("tipped", "slid", "stuck", "chassis_contact", "left_map").
const char* toString(SimEventKind kind);

/// One event: what, when, where (chassis centre) and a short explanation.
struct SimEvent {
  SimEventKind kind = SimEventKind::kTipped;
  double time_s = 0.0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  std::string detail;
};

/// One line: "tipped at t=3.20 s (x 1.00 y 2.00 z 0.30): <detail>".
std::string describe(const SimEvent& event);

/// Thresholds of the event rules.
struct EventThresholds {
  double tip_tilt_rad = 60.0 * M_PI / 180.0;  ///< tilt from the local terrain that counts
  double tip_sustain_s = 0.25;                ///< ... when held this long (upside down: at once)
  double slide_distance_m = 0.03;             ///< uncommanded downhill motion (1 s memory)
  double slide_max_tilt_rad =
      10.0 * M_PI / 180.0;           ///< above this the robot is falling, not sliding
  double stuck_window_s = 2.0;       ///< progress is judged over windows this long
  double stuck_min_ratio = 0.2;      ///< moved less than this fraction of the commanded distance
  double stuck_min_command_m = 0.1;  ///< only when at least this much was commanded in a window
  double contact_gap_s = 0.5;        ///< a new chassis contact after this long without one
};

/// The chassis at the end of one fixed step.
struct ChassisSample {
  double time_s = 0.0;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< chassis box centre, map frame
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();      ///< linear velocity, m/s
  Eigen::Vector3d terrain_normal = Eigen::Vector3d::UnitZ();
  Twist command;                 ///< body twist the wheels were driven at
  bool chassis_contact = false;  ///< the chassis box touches the terrain or a solid
  bool on_map = true;
};

/// Applies the event rules to the samples of one run, one step at a time.
class EventMonitor {
 public:
  /// Rules with the given thresholds.
  explicit EventMonitor(const EventThresholds& thresholds = {});
  /// Feeds the sample after a step of dt seconds.
  void update(const ChassisSample& sample, double dt);
  /// Events so far, in time order.
  const std::vector<SimEvent>& events() const { return events_; }
  /// True once a tipped event was raised.
  bool tipped() const { return tipped_; }
  /// First event of a kind (nullptr if none).
  const SimEvent* first(SimEventKind kind) const;

 private:
  void add(SimEventKind kind, const ChassisSample& s, const std::string& detail);
  void updateTip(const ChassisSample& s, double tilt, double dt);
  void updateSlide(const ChassisSample& s, double tilt, double dt);
  void updateStuck(const ChassisSample& s, double dt);

  EventThresholds th_;
  std::vector<SimEvent> events_;
  bool tipped_ = false;
  double tilted_for_s_ = 0.0;
  double slide_m_ = 0.0;
  bool sliding_ = false;
  double window_start_s_ = 0.0;
  Eigen::Vector2d window_start_xy_ = Eigen::Vector2d::Zero();
  double window_command_m_ = 0.0;
  bool started_ = false;
  bool stuck_ = false;
  double last_contact_s_ = -1e9;
  bool left_map_ = false;
};

}  // namespace terranav
