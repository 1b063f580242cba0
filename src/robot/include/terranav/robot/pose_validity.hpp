#pragma once
// The one validity predicate of a robot pose (x, y, yaw) on an analysed elevation map, shared
// by every planner and by the path re-check. A pose is evaluated at the cell containing it
// (nearest lookup: its support plane, slope, roughness and footprint are that cell's), so the
// predicate is constant over a cell for a given heading and segments can be checked exactly.
// A pose is valid when:
//  - it is on the map with its whole footprint disk (the world ends at the map's edge; unknown
//    cells may be allowed, cells beyond the edge never are);
//  - every cell of the footprint disk (robot.footprint_radius_m) is known (unless allowed) and
//    traversable (terrain analysis mask);
//  - the plane-fit slope and roughness are within robot.max_slope_rad / max_roughness_m;
//  - the static tip-over margin at that heading exceeds min_tip_over_margin_rad (tip_over.hpp);
//  - the chassis box does not intersect the terrain (chassis_collision.hpp, direct grid query).
// The heading-independent part is precomputed per cell (baseMask), as is validity at every
// heading (allYawsMask, used by the grid planners whose robot turns in place).

#include <cstdint>
#include <string>

#include <Eigen/Core>

#include "terranav/core/pose.hpp"
#include "terranav/robot/chassis_collision.hpp"
#include "terranav/robot/robot_params.hpp"
#include "terranav/terrain/elevation_map.hpp"
#include "terranav/terrain/terrain_analysis.hpp"

namespace terranav {

/// Options of the validity predicate; validate() throws InputError for impossible values.
struct ValidityParams {
  bool allow_unknown = false;            ///< unknown cells and layers count as valid
  bool check_tip_over = true;            ///< require a positive static tip-over margin
  bool check_chassis = true;             ///< require a chassis free of the terrain
  double min_tip_over_margin_rad = 0.0;  ///< margin must exceed this

  void validate(const std::string& source = "validity") const;
};

/// Why a pose is invalid (kNone = valid).
enum class PoseFault : std::uint8_t {
  kNone,
  kOffMap,
  kUnknown,
  kUntraversable,
  kSlope,
  kRoughness,
  kTipOver,
  kChassis
};

/// Lower-case name of a fault for messages and tables.
const char* toString(PoseFault fault);

/// Validity of robot poses over one analysed map. Keeps references to `map` and `layers`
/// (they must outlive it); const use is thread-safe.
class PoseValidity {
 public:
  /// Precomputes the per-cell layers. Throws InputError if the layers do not match the map.
  PoseValidity(const ElevationMap& map, const TerrainLayers& layers, const RobotParams& robot,
               const ValidityParams& params = {});

  /// First failed condition at the pose, or kNone.
  PoseFault check(const Pose2& pose) const;
  /// check(pose) == kNone.
  bool isValid(const Pose2& pose) const { return check(pose) == PoseFault::kNone; }
  /// Heading-independent fault of a cell (precomputed).
  PoseFault cellFault(int ix, int iy) const { return static_cast<PoseFault>(fault_(ix, iy)); }

  /// 1 where the heading-independent conditions hold.
  const MaskLayer& baseMask() const { return base_mask_; }
  /// 1 where the pose is valid at every heading.
  const MaskLayer& allYawsMask() const { return all_yaws_mask_; }

  /// Clearance: distance (m) from the containing cell's centre to the nearest untraversable
  /// cell centre (terrain analysis layer); 0 off the map.
  double clearance(const Eigen::Vector2d& p) const;
  /// Plane-fit slope (rad) of the containing cell; NaN off the map or unknown.
  double slope(const Eigen::Vector2d& p) const;
  /// Support plane of a cell: through its centre at its height, gradient by central differences
  /// over +-footprint radius (one-sided at the border); NaN gradient when unknown.
  SupportPlane supportPlane(int ix, int iy) const;

  const ElevationMap& map() const { return map_; }
  const TerrainLayers& layers() const { return layers_; }
  const RobotParams& robot() const { return robot_; }
  const ValidityParams& params() const { return params_; }

 private:
  const ElevationMap& map_;
  const TerrainLayers& layers_;
  RobotParams robot_;
  ValidityParams params_;
  Eigen::MatrixXf grad_x_, grad_y_;
  Eigen::Matrix<std::uint8_t, Eigen::Dynamic, Eigen::Dynamic> fault_;
  MaskLayer base_mask_, all_yaws_mask_;
};

}  // namespace terranav
