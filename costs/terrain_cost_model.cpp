#include "terranav/costs/terrain_cost_model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "terranav/core/error.hpp"
#include "terranav/terrain/footprint_disk.hpp"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace terranav {

namespace {

constexpr float kNaNf = std::numeric_limits<float>::quiet_NaN();

// The TerrainNeed bits of one active term: its inputs, and the known-only layers when it does
// not read unknown cells as untraversable.
unsigned termNeeds(const TermSettings& t, const CostTermModel& model) {
  if (!model.isTerrain()) return kNeedsNothing;
  return model.needs() |
         (t.unknown_cells != UnknownCells::kUntraversable ? kNeedsKnownOnly : kNeedsNothing);
}

}  // namespace

TermContext termContext(const CostParams& p) {
  return {p.footprint_radius_m, p.slope_crit_rad,    p.roughness_crit_m,
          p.half_track_m,       p.half_wheel_base_m, p.com_height_m};
}

unsigned terrainNeeds(const CostParams& params) {
  const TermContext context = termContext(params);
  unsigned needs = kNeedsNothing;
  for (const TermSettings& t : params.terms)
    if (params.isActive(t)) {
      needs |= termNeeds(t, *t.spec->make(t, context));
    }
  return needs;
}

TerrainCostModel::TerrainCostModel(const ElevationMap& map, const TerrainLayers& layers,
                                   const CostParams& params)
    : map_(map), layers_(layers), params_(params) {
  params_.validate();
  const GridGeometry& g = map.geometry();
  const auto matches = [&](const auto& layer) {
    return layer.rows() == g.size_x && layer.cols() == g.size_y;
  };
  TERRANAV_REQUIRE(matches(layers.slope_rad) && matches(layers.roughness_m) &&
                       matches(layers.distance_to_untraversable_m),
                   "terrain cost model", "layers", "analysis layers do not match the map size",
                   toText(layers.slope_rad.rows()) + "x" + toText(layers.slope_rad.cols()));
  const TermContext context = termContext(params_);
  for (const TermSettings& t : params_.terms) {
    if (!params_.isActive(t)) continue;
    ActiveTerm a{&t, t.spec->make(t, context)};
    TERRANAV_REQUIRE(a.model->isTerrain() || t.unknown_cells == UnknownCells::kUntraversable,
                     t.source, "unknown_cells", "only terrain terms read map cells",
                     toString(t.unknown_cells));
    if (a.model->isTerrain()) {
      TERRANAV_REQUIRE(static_cast<int>(terrain_terms_.size()) < kMaxTerrainTerms, t.source,
                       t.spec->name, "too many terrain terms at once",
                       toText(terrain_terms_.size() + 1));
      a.model->slot = static_cast<int>(terrain_terms_.size());
      terrain_terms_.push_back(a.model.get());
      unknown_cells_.push_back(t.unknown_cells);
      needs_ |= termNeeds(t, *a.model);
      if (a.model->needs() & kNeedsClearance) {
        clearance_reads_strict_ |= t.unknown_cells != UnknownCells::kTraversable;
        clearance_reads_known_ |= t.unknown_cells != UnknownCells::kUntraversable;
      }
    }
    terms_.push_back(std::move(a));
  }
  if (params_.method == TerrainMethod::kSlopeRoughness && params_.require_clearance)
    needs_ |= kNeedsClearance;
  requireOptionalLayer(kNeedsNeighbourStep, layers.max_neighbour_step_m, "max_neighbour_step_m",
                       "neighbour_step_layer");
  requireOptionalLayer(kNeedsHeightStd, layers.max_height_std_m, "max_height_std_m",
                       "height_std_layer");
  // With unknown cells traversable for the analysis itself, its layers are the known-only ones.
  separate_known_only_ = (needs_ & kNeedsKnownOnly) && !layers.params.unknown_is_traversable;
  if (separate_known_only_) {
    const TerrainLayers::KnownOnly& k = layers.known_only;
    TERRANAV_REQUIRE(matches(k.slope_rad) && matches(k.roughness_m) && matches(k.traversable) &&
                         matches(k.distance_to_untraversable_m),
                     "terrain cost model", "known_only",
                     "a term reads unknown cells as traversable; analyse with "
                     "TerrainAnalysisParams::known_only_layers (TerrainSetup::resolved() sets it)",
                     toText(k.traversable.rows()) + "x" + toText(k.traversable.cols()));
  }
  stride_ = static_cast<int>(terrain_terms_.size()) + 1;
  origin_x_ = static_cast<float>(g.origin.x());
  origin_y_ = static_cast<float>(g.origin.y());
  inv_resolution_ = static_cast<float>(1.0 / g.resolution);
  size_x_f_ = static_cast<float>(g.size_x);
  size_y_f_ = static_cast<float>(g.size_y);
  size_x_ = g.size_x;
  off_map_index_ = static_cast<std::int32_t>(g.cellCount());
  footprint_reach_ = diskReach(params_.footprint_radius_m / g.resolution);
  buildTable();
}

TerrainCostModel::~TerrainCostModel() = default;

void TerrainCostModel::requireOptionalLayer(unsigned need, const Eigen::MatrixXf& layer,
                                            const char* name, const char* flag) const {
  if (!(needs_ & need)) return;
  const GridGeometry& g = map_.geometry();
  TERRANAV_REQUIRE(layer.rows() == g.size_x && layer.cols() == g.size_y, "terrain cost model", name,
                   std::string("an active term reads this analysis layer; analyse with "
                               "TerrainAnalysisParams::") +
                       flag + " (TerrainSetup::resolved() sets it)",
                   toText(layer.rows()) + "x" + toText(layer.cols()));
}

void TerrainCostModel::buildTable() {
  const GridGeometry& g = map_.geometry();
  table_.assign((static_cast<std::size_t>(g.cellCount()) + 1) * stride_, 0.0f);
  for (int iy = 0; iy < g.size_y; ++iy) {
    for (int ix = 0; ix < g.size_x; ++ix) {
      const TerrainState s = evaluate(ix, iy, 0, 0, TerrainEvaluation::kPrecomputed);
      float* r = table_.data() + static_cast<std::size_t>(ix + size_x_ * iy) * stride_;
      // Non-finite values enter the table as 0 with the collision flag set, so sums stay finite.
      for (int j = 0; j < s.value_count; ++j) r[j] = std::isfinite(s.values[j]) ? s.values[j] : 0;
      r[stride_ - 1] = s.collision ? 1.0f : 0.0f;
    }
  }
  float* off = table_.data() + static_cast<std::size_t>(off_map_index_) * stride_;
  for (std::size_t j = 0; j < terrain_terms_.size(); ++j) off[j] = terrain_terms_[j]->offMapValue();
  off[stride_ - 1] = 1.0f;
}

int TerrainCostModel::termIndex(const std::string& name) const {
  for (std::size_t i = 0; i < terms_.size(); ++i)
    if (name == terms_[i].settings->spec->name) return static_cast<int>(i);
  return -1;
}

TerrainInputs TerrainCostModel::inputsAt(int ix, int iy, double x, double y, TerrainEvaluation mode,
                                         bool known_only) const {
  // The optional layers exist only when a term reads them. The neighbour step and height
  // deviation read known cells only, in both readings.
  const bool k = known_only && separate_known_only_;
  const TerrainLayers::KnownOnly& ko = layers_.known_only;
  TerrainInputs in{
      k ? ko.slope_rad(ix, iy) : layers_.slope_rad(ix, iy),
      k ? ko.roughness_m(ix, iy) : layers_.roughness_m(ix, iy),
      k ? ko.distance_to_untraversable_m(ix, iy) : layers_.distance_to_untraversable_m(ix, iy),
      (needs_ & kNeedsNeighbourStep) ? layers_.max_neighbour_step_m(ix, iy) : kNaNf,
      (needs_ & kNeedsHeightStd) ? layers_.max_height_std_m(ix, iy) : kNaNf};
  if (mode == TerrainEvaluation::kPrecomputed) return in;
  // Reference mode: the paper's literal per-point formulas at the exact position, for the
  // inputs the active terms read.
  in.slope_rad = in.roughness_m = kNaNf;
  const double r = params_.footprint_radius_m;
  if (needs_ & kNeedsNeighbourStep)
    in.neighbour_step_m = static_cast<float>(referenceNeighbourStep(map_, {x, y}, r));
  if (needs_ & kNeedsHeightStd)
    in.height_std_m = static_cast<float>(referenceMaxHeightStd(map_, {x, y}, r));
  if (needs_ & kNeedsPlaneFit) {
    const PlaneFit fit = referencePlaneFit(map_, {x, y}, params_.footprint_radius_m,
                                           k || layers_.params.unknown_is_traversable);
    if (fit.valid) {
      in.slope_rad = static_cast<float>(fit.slope_rad);
      in.roughness_m = static_cast<float>(fit.roughness_m);
    }
  }
  if (needs_ & kNeedsClearance)
    in.clearance_m = static_cast<float>(referenceDistanceToBlocked(
        k ? ko.traversable : layers_.traversable, map_.geometry(), {x, y}));
  return in;
}

TerrainState TerrainCostModel::evaluate(int ix, int iy, double x, double y,
                                        TerrainEvaluation mode) const {
  const TerrainInputs in = inputsAt(ix, iy, x, y, mode, false);
  const TerrainInputs known_in = separate_known_only_ ? inputsAt(ix, iy, x, y, mode, true) : in;
  TerrainState s;
  s.inputs = in;
  s.known = map_.isKnown(ix, iy);
  s.collision = !s.known || !diskOnGrid(map_.geometry(), ix, iy, footprint_reach_);
  s.value_count = static_cast<int>(terrain_terms_.size());
  for (std::size_t j = 0; j < terrain_terms_.size(); ++j) {
    const CostTermModel& term = *terrain_terms_[j];
    const UnknownCells u = unknown_cells_[j];
    s.values[j] = term.cellValue(u == UnknownCells::kUntraversable ? in : known_in);
    if ((u != UnknownCells::kTraversable && term.cellCollision(in)) ||
        (u != UnknownCells::kUntraversable && term.cellCollision(known_in)))
      s.collision = true;
  }
  if (params_.method == TerrainMethod::kSlopeRoughness && params_.require_clearance &&
      !(in.clearance_m >= params_.footprint_radius_m))
    s.collision = true;
  return s;
}

float TerrainCostModel::clearanceAt(double x, double y) const {
  const std::optional<CellIndex> cell = map_.geometry().cellAt({x, y});
  if (!cell) return 0.0f;
  const float strict = layers_.distance_to_untraversable_m(cell->ix, cell->iy);
  const float known = separate_known_only_
                          ? layers_.known_only.distance_to_untraversable_m(cell->ix, cell->iy)
                          : strict;
  if (!clearance_reads_known_) return strict;  // also when no term tests clearance
  return clearance_reads_strict_ ? std::min(strict, known) : known;
}

TerrainState TerrainCostModel::stateAt(double x, double y) const {
  return stateAt(x, y, params_.evaluation);
}

TerrainState TerrainCostModel::stateAt(double x, double y, TerrainEvaluation mode) const {
  const std::optional<CellIndex> cell = map_.geometry().cellAt({x, y});
  if (!cell) {
    TerrainState off;
    off.inputs = {kNaNf, kNaNf, 0.0f, kNaNf, kNaNf};
    off.collision = true;
    off.value_count = static_cast<int>(terrain_terms_.size());
    for (std::size_t j = 0; j < terrain_terms_.size(); ++j)
      off.values[j] = terrain_terms_[j]->offMapValue();
    return off;
  }
  return evaluate(cell->ix, cell->iy, x, y, mode);
}

void TerrainCostModel::rowsAt(const float* x, const float* y, int n, const float** rows) const {
  int k = 0;
#if defined(__SSE2__)
  // cellIndex four states at a time: the same float operations and comparisons (ordered, so a
  // NaN is off the map) and the same truncation; SSE2 has no 32-bit multiply, so the row
  // offset is taken in the scalar loop that forms the pointers.
  const __m128 ox = _mm_set1_ps(origin_x_), oy = _mm_set1_ps(origin_y_);
  const __m128 inv = _mm_set1_ps(inv_resolution_);
  const __m128 sx = _mm_set1_ps(size_x_f_), sy = _mm_set1_ps(size_y_f_), zero = _mm_setzero_ps();
  alignas(16) std::int32_t ix[4], iy[4], inside[4];
  for (; k + 4 <= n; k += 4) {
    const __m128 fx = _mm_mul_ps(_mm_sub_ps(_mm_loadu_ps(x + k), ox), inv);
    const __m128 fy = _mm_mul_ps(_mm_sub_ps(_mm_loadu_ps(y + k), oy), inv);
    const __m128 in = _mm_and_ps(_mm_and_ps(_mm_cmpge_ps(fx, zero), _mm_cmpge_ps(fy, zero)),
                                 _mm_and_ps(_mm_cmplt_ps(fx, sx), _mm_cmplt_ps(fy, sy)));
    _mm_store_si128(reinterpret_cast<__m128i*>(ix), _mm_cvttps_epi32(fx));
    _mm_store_si128(reinterpret_cast<__m128i*>(iy), _mm_cvttps_epi32(fy));
    _mm_store_si128(reinterpret_cast<__m128i*>(inside), _mm_castps_si128(in));
    for (int j = 0; j < 4; ++j)
      rows[k + j] = row(inside[j] ? ix[j] + size_x_ * iy[j] : off_map_index_);
  }
#endif
  for (; k < n; ++k) rows[k] = row(cellIndex(x[k], y[k]));
}

void TerrainCostModel::referenceRow(float x, float y, float* out) const {
  const TerrainState s = stateAt(x, y, TerrainEvaluation::kReference);
  for (int j = 0; j < s.value_count; ++j) out[j] = std::isfinite(s.values[j]) ? s.values[j] : 0;
  out[stride_ - 1] = s.collision ? 1.0f : 0.0f;
}

float TerrainCostModel::termValue(const std::string& name, double x, double y) const {
  const int i = termIndex(name);
  if (i < 0 || !terms_[static_cast<std::size_t>(i)].model->isTerrain()) return 0.0f;
  return stateAt(x, y).values[static_cast<std::size_t>(terms_[i].model->slot)];
}

StateCost TerrainCostModel::stateCost(double x, double y) const {
  const TerrainState s = stateAt(x, y);
  StateCost c;
  c.collision = s.collision;
  for (const ActiveTerm& t : terms_) {
    if (!t.model->isTerrain()) continue;
    const float v = s.values[static_cast<std::size_t>(t.model->slot)];
    c.cost += t.settings->apply(std::isfinite(v) ? v : 0.0);
  }
  return c;
}

double TerrainCostModel::segmentCost(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
  const double length = (b - a).norm();
  const double step = 0.5 * map_.resolution();
  const int n = std::max(1, static_cast<int>(std::ceil(length / step)));
  // Trapezoidal rule over n + 1 samples of (1 + state cost).
  double sum = 0.0;
  for (int i = 0; i <= n; ++i) {
    const Eigen::Vector2d p = a + (b - a) * (static_cast<double>(i) / n);
    const StateCost c = stateCost(p.x(), p.y());
    if (c.collision) return std::numeric_limits<double>::infinity();
    const double weight = (i == 0 || i == n) ? 0.5 : 1.0;
    sum += weight * (1.0 + c.cost);
  }
  return sum * length / n;
}

}  // namespace terranav
