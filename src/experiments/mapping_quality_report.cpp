// The report of the map-quality experiment: mapping_quality.md and the figures.

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <sstream>

#include "mapping_quality_detail.hpp"
#include "terranav/core/atomic_file.hpp"
#include "terranav/mapping/depth_camera.hpp"
#include "terranav/viz/map_figure.hpp"

namespace terranav::mapping_quality {
namespace {

std::string fmt(double v, int decimals = 1) {
  if (!std::isfinite(v)) return "-";
  std::ostringstream s;
  s << std::fixed << std::setprecision(decimals) << v;
  return s.str();
}
std::string mm(double metres) { return fmt(1000.0 * metres); }
std::string pct(long part, long whole) {
  return whole > 0 ? fmt(100.0 * static_cast<double>(part) / static_cast<double>(whole)) : "-";
}

// "n | RMSE | MAE | bias | max" of a class, errors in mm.
std::string statsCells(const ErrorStats& e) {
  return std::to_string(e.n) + " | " + mm(e.rmse()) + " | " + mm(e.mae()) + " | " + mm(e.bias()) +
         " | " + (e.n > 0 ? mm(e.max_abs) : "-");
}

std::string configName(const ConfigResult& r) {
  return r.map + " | " + toString(r.noise) + " | " + (r.drifting ? "drifting" : "exact") +
         (r.clearing ? "" : ", no clearing");
}

// Ground truth | fused map | error, side by side, for one run.
void writeFigure(const MapCase& mc, const RunPicture& p, const std::string& path) {
  const ElevationMap& truth = mc.scenario.map;
  viz::LayerFigureSpec spec = viz::elevationSpec("", truth);
  spec.width_px = 700;
  std::vector<viz::Figure> panels;
  spec.title = mc.id + ": ground truth";
  panels.push_back(viz::elevationFigure(truth, spec));
  spec.title = "fused map (active stereo, exact odometry)";
  panels.push_back(viz::elevationFigure(p.fused, spec));
  viz::LineStyle line;
  line.colour = {0.85, 0.1, 0.1, 1.0};
  line.width_px = 1.5;
  panels.back().drawPath(p.trajectory, line);
  panels.back().addLegendEntry("drive", line);
  Eigen::MatrixXf error = p.fused.elevation() - truth.elevation();
  viz::LayerFigureSpec err;
  err.title = "fused - truth";
  err.colour_bar_label = "error [m]";
  err.colormap = "diverging";
  err.width_px = spec.width_px;
  err.range = viz::ValueRange{-0.05, 0.05};
  panels.push_back(viz::layerFigure(error, truth.geometry(), err));
  viz::Figure::writePngRow(panels, path);
}

}  // namespace

std::string configLabel(const ConfigResult& r) {
  return std::string(toString(r.noise)) + ", " + (r.drifting ? "drifting" : "exact") + " odometry" +
         (r.clearing ? "" : ", no clearing");
}

std::string writeReport(const MappingQualityOptions& options, const DriveSettings& s,
                        const std::vector<MapCase>& maps, const std::vector<ConfigResult>& results,
                        const std::vector<RunPicture>& pictures) {
  std::filesystem::create_directories(options.output_dir);
  const DepthCameraParams camera = DepthCameraParams::paper();
  const ElevationMapperParams mapper;
  const OdometryParams drift = OdometryParams::drifting();
  std::ostringstream md;
  md << "# Map quality: `terranav bench mapping`\n\n" << options.run_info.markdown();
  md << "- drives (each leg planned by Theta* on the truth for the scenario's robot, straight "
        "where it finds no path): ";
  for (std::size_t i = 0; i < maps.size(); ++i) {
    const GridGeometry& g = maps[i].scenario.map.geometry();
    md << (i ? "; " : "") << maps[i].id << " (" << g.size_x << " x " << g.size_y << " cells of "
       << g.resolution * 100.0 << " cm: ";
    for (std::size_t d = 0; d < maps[i].drives.size(); ++d) {
      const DrivePlan& p = maps[i].drives[d];
      md << (d ? ", " : "") << p.label;
      if (p.straight_legs > 0)
        md << " [" << p.straight_legs << " of " << p.legs << " legs straight]";
    }
    md << ")";
  }
  md << "; seed " << options.seed << "\n"
     << "- robot: turns in place at " << s.turn_rate_radps << " rad/s, drives at " << s.speed_mps
     << " m/s, its base on the plane fitted to the truth over its footprint disk (the "
        "scenario's robot); odometry every "
     << s.step_s << " s, a scan every " << s.steps_per_scan * s.step_s << " s\n"
     << "- camera: " << camera.width_px << " x " << camera.height_px << " rays over "
     << fmt(camera.horizontal_fov_rad * 180.0 / M_PI, 0) << " x "
     << fmt(camera.vertical_fov_rad * 180.0 / M_PI, 0) << " degrees, " << camera.min_range_m << "-"
     << camera.max_range_m << " m, " << s.camera_height_m << " m above the base, pitched "
     << s.camera_pitch_rad << " rad down\n"
     << "- mapper: defaults (Mahalanobis threshold " << mapper.mahalanobis_threshold
     << ", footprint fill " << mapper.footprint_fill.startup_radius_m << " m then "
     << mapper.footprint_fill.radius_m << " m, visibility clearing, horizontal sigma "
     << mapper.min_horizontal_sigma_cells
     << " cell), the camera's noise model; fused once at "
        "the end of each drive\n"
     << "- drifting odometry: scale error " << drift.scale_error << ", heading drift "
     << fmt(drift.heading_drift_rad_per_m * 180.0 / M_PI, 2) << " deg/m, random walks "
     << drift.sigma_distance_per_sqrt_m * 1000.0 << " mm/sqrt(m), "
     << fmt(drift.sigma_heading_per_sqrt_m * 180.0 / M_PI, 2) << " deg/sqrt(m), "
     << fmt(drift.sigma_heading_per_sqrt_rad * 180.0 / M_PI, 2) << " deg/sqrt(rad), height "
     << drift.sigma_height_per_sqrt_m * 1000.0 << " mm/sqrt(m); IMU attitude noise "
     << fmt(drift.sigma_attitude_rad * 180.0 / M_PI, 2)
     << " deg; the mapper gets the estimated pose and the random walks' covariance\n"
     << "- classes of cells known in the fused map and the truth: step edges are the cells "
        "within "
     << s.edge_margin_cells << " cells of a truth cell whose second difference exceeds "
     << s.edge_curvature_m * 1000.0
     << " mm; flat = every other measured cell (flat ground and "
        "ramps); filled = footprint-filled and never measured; \"near\" = flat cells within "
     << s.near_range_m << " m of a camera position\n\n";

  md << "## Height error (mm; error = fused - truth)\n\n"
     << "| map | noise | odometry | flat n | RMSE | MAE | bias | max | flat near RMSE | edge n | "
        "RMSE | MAE | bias | max | filled n | RMSE | MAE | bias | max |\n"
     << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const ConfigResult& r : results)
    md << "| " << configName(r) << " | " << statsCells(r.flat) << " | " << mm(r.flat_near.rmse())
       << " | " << statsCells(r.edge) << " | " << statsCells(r.filled) << " |\n";

  md << "\n## Coverage, calibration, untraversable mask, speed\n\n"
     << "| map | noise | odometry | drives | scans | corridor covered % | truth within 2 sigma: "
        "raw map % | fused map % | fused, flat near % | untraversable: truth cells / decided | "
        "precision % | recall % | "
        "odometry error at the end m | scan update ms | fusion ms |\n"
     << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const ConfigResult& r : results) {
    const double update = r.scans > 0 ? 1e3 * r.update_s / r.scans : std::nan("");
    const double fuse = r.drives > 0 ? 1e3 * r.fuse_s / r.drives : std::nan("");
    md << "| " << configName(r) << " | " << r.drives << " | " << r.scans << " | "
       << pct(r.corridor_known, r.corridor_cells) << " | " << pct(r.sigma_raw_inside, r.sigma_known)
       << " | " << pct(r.sigma_inside, r.sigma_known) << " | "
       << pct(r.sigma_near_inside, r.sigma_near_known) << " | " << r.true_pos + r.false_neg << " / "
       << r.mask_cells << " | " << pct(r.true_pos, r.true_pos + r.false_pos) << " | "
       << pct(r.true_pos, r.true_pos + r.false_neg) << " | "
       << fmt(r.final_position_error_m / std::max(1, r.drives), 3) << " | " << fmt(update) << " | "
       << fmt(fuse) << " |\n";
  }
  bool any_feature = false;
  for (const ConfigResult& r : results) any_feature = any_feature || r.ledge.cells > 0;
  if (any_feature) {
    md << "\n## The ledge and the pit of sim_world (cm; feature minus the platform around it)\n\n"
       << "| noise | odometry | ledge: truth | raw map | fused map | highest fused cell | "
          "cells known | pit: truth | raw | fused |\n|---|---|---|---|---|---|---|---|---|---|\n";
    for (const ConfigResult& r : results) {
      if (r.ledge.cells == 0) continue;
      md << "| " << toString(r.noise) << " | " << (r.drifting ? "drifting" : "exact")
         << (r.clearing ? "" : ", no clearing") << " | " << fmt(100 * r.ledge.truth_m, 2) << " | "
         << fmt(100 * r.ledge.raw_m, 2) << " | " << fmt(100 * r.ledge.fused_m, 2) << " | "
         << fmt(100 * r.ledge.max_fused_m, 2) << " | " << r.ledge.cells_known << "/"
         << r.ledge.cells << " | " << fmt(-100 * r.pit.truth_m, 2) << " | "
         << fmt(-100 * r.pit.raw_m, 2) << " | " << fmt(-100 * r.pit.fused_m, 2) << " |\n";
    }
  }
  if (options.figures && !pictures.empty()) {
    md << "\n## Figures\n\n";
    for (const RunPicture& p : pictures) {
      const MapCase* mc = nullptr;
      for (const MapCase& m : maps)
        if (m.id == p.map) mc = &m;
      const std::string name = "quality_" + p.map + ".png";
      writeFigure(*mc, p, options.output_dir + "/" + name);
      md << "![" << p.map << ": ground truth, fused map, error](" << name << ")\n\n";
    }
  }
  const std::string text = md.str();
  writeFileAtomically(options.output_dir + "/mapping_quality.md", text);
  return text;
}

}  // namespace terranav::mapping_quality
