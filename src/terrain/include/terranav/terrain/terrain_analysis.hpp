#pragma once
// Terrain analysis layers, computed once per map (DESIGN section 4):
//  - plane fit z = a x + b y + c over the exact disk of radius r around every cell (least squares,
//    prefix sums of the moments): slope = angle of the plane normal from +z, roughness = RMS
//    point-to-plane distance (paper, Slope-Roughness);
//  - Sock traversability (paper, Path Planning): S_h, S_v, S = alpha S_h + (1 - alpha) S_v,
//    p = exp(-lambda S), traversable iff p > 0.5;
//  - exact Euclidean distance from every cell centre to the nearest untraversable cell centre;
//  - step height: max minus min elevation over the same disk;
//  - on request (the cost terms that read them): the largest height difference between two
//    8-connected neighbouring known cells inside the disk, and the largest height standard
//    deviation (sqrt of the map's variance) over the disk's known cells.
// Unknown cells (NaN): see TerrainAnalysisParams::unknown_is_traversable and each layer's comment;
// on request the layers a cost term reads are also computed as they read with unknown cells
// traversable (TerrainLayers::known_only), so each term can choose (costs.<term>.unknown_cells).

#include <cstdint>

#include <Eigen/Core>

#include "terranav/core/grid_geometry.hpp"
#include "terranav/terrain/elevation_map.hpp"
#include "terranav/terrain/footprint_disk.hpp"

namespace terranav {

/// Parameters of the terrain analysis; validate() throws InputError for impossible values.
struct TerrainAnalysisParams {
  double footprint_radius_m = 0.3;      ///< plane-fit / step-height disk radius r
  double sock_delta_m = 0.15;           ///< Sock's Delta in metres (rounded to whole cells, >= 1)
  double sock_lambda = 5.0;             ///< Sock's lambda (1/unit of S)
  double sock_alpha = 0.5;              ///< weight of S_h (x direction); 0.5 is the paper's mean
  bool unknown_is_traversable = false;  ///< treat unknown cells as traversable (never by default)
  /// Also compute max_neighbour_step_m (off by default: TerrainSetup::resolved() sets it when
  /// an active cost term reads the layer).
  bool neighbour_step_layer = false;
  /// Also compute max_height_std_m (off by default, set like neighbour_step_layer).
  bool height_std_layer = false;
  /// Also compute TerrainLayers::known_only (off by default; set like neighbour_step_layer when
  /// an active cost term reads unknown cells as anything but untraversable). Nothing is
  /// computed with unknown_is_traversable: the main layers are then the known-only ones.
  bool known_only_layers = false;

  void validate(const char* source = "terrain analysis") const;
  /// Delta in whole cells for a given resolution (at least 1).
  int sockDeltaCells(double resolution) const;
  /// Disk radius in cells (r / res, not rounded).
  double radiusCells(double resolution) const { return footprint_radius_m / resolution; }
};

using MaskLayer = Eigen::Matrix<std::uint8_t, Eigen::Dynamic, Eigen::Dynamic>;

/// Typed analysis layers over the map's geometry, all indexed (ix, iy).
struct TerrainLayers {
  GridGeometry geometry;
  TerrainAnalysisParams params;
  Eigen::MatrixXf slope_rad;    ///< NaN if any cell of the disk is unknown (unless allowed)
  Eigen::MatrixXf roughness_m;  ///< NaN like slope_rad
  Eigen::MatrixXf
      sock_score;  ///< S; NaN if the cell or one of its 4 neighbours at Delta is unknown
  Eigen::MatrixXf traversability;  ///< p = exp(-lambda S); NaN where S is NaN
  MaskLayer traversable;           ///< 1 iff p > 0.5; unknown -> unknown_is_traversable
  Eigen::MatrixXf distance_to_untraversable_m;  ///< +inf if no untraversable cell exists
  Eigen::MatrixXf step_height_m;  ///< max - min over the disk's known cells; NaN if none known
  /// Largest |z_a - z_b| over 8-connected neighbours a, b, both known and both in the disk; NaN
  /// if the disk holds no such pair. Empty (0 x 0) unless params.neighbour_step_layer.
  Eigen::MatrixXf max_neighbour_step_m;
  /// Largest sqrt(variance) over the disk's known cells; NaN if none known. Empty (0 x 0)
  /// unless params.height_std_layer.
  Eigen::MatrixXf max_height_std_m;
  /// The layers as they read with unknown cells traversable: the plane fit over the disk's
  /// known cells, the mask with every undecided cell (S is NaN) free, and the distance to the
  /// cells known to be untraversable. Empty unless params.known_only_layers and not
  /// params.unknown_is_traversable.
  struct KnownOnly {
    Eigen::MatrixXf slope_rad, roughness_m;
    MaskLayer traversable;
    Eigen::MatrixXf distance_to_untraversable_m;
    bool empty() const { return traversable.size() == 0; }
  } known_only;
};

/// Full analysis of a map (plane fit, Sock traversability, distance transform, step height, and
/// the requested optional layers).
TerrainLayers analyzeTerrain(const ElevationMap& map, const TerrainAnalysisParams& params);
/// The same into existing layers, reusing their storage when the map size is unchanged.
void analyzeTerrain(const ElevationMap& map, const TerrainAnalysisParams& params,
                    TerrainLayers& layers);

/// Plane-fit slope and roughness layers only (prefix-sum implementation).
void computePlaneFitLayers(const ElevationMap& map, const TerrainAnalysisParams& params,
                           Eigen::MatrixXf& slope_rad, Eigen::MatrixXf& roughness_m);

/// Sock score S and traversability p layers, and the traversable mask. S_h is the difference
/// along x (ix +- Delta; the paper's column index j), S_v along y; at the border the missing
/// neighbour is the outermost cell and the denominator its actual distance (one-sided).
void computeSockLayers(const ElevationMap& map, const TerrainAnalysisParams& params,
                       Eigen::MatrixXf& sock_score, Eigen::MatrixXf& traversability,
                       MaskLayer& traversable);

/// Step height layer: max - min of the known elevations over the disk of radius
/// params.footprint_radius_m around every cell (NaN where the disk holds no known cell).
void computeStepHeightLayer(const ElevationMap& map, const TerrainAnalysisParams& params,
                            Eigen::MatrixXf& step_height_m);

/// Neighbour step layer: per cell, the largest absolute height difference between two
/// 8-connected neighbouring known cells that both lie in the disk of radius
/// params.footprint_radius_m around it (NaN where the disk holds no such pair). Per-direction
/// pair layers followed by one row-interval max filter (O(r) per cell, O(nx log r) memory).
void computeNeighbourStepLayer(const ElevationMap& map, const TerrainAnalysisParams& params,
                               Eigen::MatrixXf& max_step_m);

/// Height standard deviation layer: per cell the largest sqrt(variance) of the known cells in
/// the disk of radius params.footprint_radius_m (NaN where the disk holds no known cell).
void computeHeightStdLayer(const ElevationMap& map, const TerrainAnalysisParams& params,
                           Eigen::MatrixXf& max_std_m);

/// Exact Euclidean distance (m) from each cell centre to the nearest cell with mask == 0
/// (linear-time separable transform, Felzenszwalb and Huttenlocher). +inf if there is none.
Eigen::MatrixXf distanceToBlocked(const MaskLayer& free_mask, double resolution);
/// The same into `out`, reusing its storage.
void distanceToBlocked(const MaskLayer& free_mask, double resolution, Eigen::MatrixXf& out);

/// Result of one least-squares plane fit.
struct PlaneFit {
  double a = 0.0, b = 0.0, c = 0.0;  ///< z = a x + b y + c, x and y relative to the disk centre
  double slope_rad = 0.0;
  double roughness_m = 0.0;
  int point_count = 0;
  bool valid = false;  ///< false when fewer than 3 non-collinear known points (or unknown in disk)
};

/// The paper's literal per-point plane fit over the cells whose centres lie within r of
/// `center` (kept for tests and speed comparisons).
PlaneFit referencePlaneFit(const ElevationMap& map, const Eigen::Vector2d& center, double radius_m,
                           bool allow_unknown = false);

/// Literal neighbour step: the largest |z_a - z_b| over every pair of 8-connected neighbouring
/// known cells whose centres both lie within radius_m of `center`; NaN if there is none.
double referenceNeighbourStep(const ElevationMap& map, const Eigen::Vector2d& center,
                              double radius_m);

/// Literal largest sqrt(variance) over the known cells whose centres lie within radius_m of
/// `center`; NaN if there is none.
double referenceMaxHeightStd(const ElevationMap& map, const Eigen::Vector2d& center,
                             double radius_m);

/// Literal nearest-untraversable search: distance (m) from `center` to the nearest cell centre
/// with traversable == 0, scanning outward ring by ring. +inf if none.
double referenceDistanceToBlocked(const MaskLayer& free_mask, const GridGeometry& geometry,
                                  const Eigen::Vector2d& center);

}  // namespace terranav
