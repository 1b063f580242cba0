// Slope-Traversability (paper): per state (r/d - r/R) / (1 - r/R) for r <= d < R, inversely
// proportional to the distance d to the nearest untraversable cell, 0 beyond R; d < r is a
// collision (r = footprint radius, R = inflation radius).

#include "terranav/core/error.hpp"
#include "terranav/costs/cost_term.hpp"

namespace terranav {

namespace {

class SlopeTraversabilityTerm final : public TerrainTermModel {
 public:
  SlopeTraversabilityTerm(double r, double big_r)
      : r_(static_cast<float>(r)), big_r_(static_cast<float>(big_r)), r_exact_(r) {}
  float cellValue(const TerrainInputs& in) const override {
    const float d = in.clearance_m;
    if (!(d < big_r_)) return 0.0f;
    if (d <= r_) return 1.0f;
    return (r_ / d - r_ / big_r_) / (1.0f - r_ / big_r_);
  }
  bool cellCollision(const TerrainInputs& in) const override {
    return !(in.clearance_m >= r_exact_);
  }
  float offMapValue() const override { return 1.0f; }
  unsigned needs() const override { return kNeedsClearance; }

 private:
  float r_, big_r_;
  double r_exact_;  ///< the collision test compares in double
};

}  // namespace

TermRegistration slopeTraversabilityTerm() {
  return {"slope_traversability",
          "slope_traversability",
          {true, 20.0, 1.0},
          {{"inflation_radius", 0.75, ParamRange::kPositive,
            "clearance R beyond which the term is 0 (m)"}},
          [](const TermSettings& s, const TermContext& c) -> std::unique_ptr<CostTermModel> {
            const double big_r = s.param("inflation_radius");
            TERRANAV_REQUIRE(
                big_r > c.footprint_radius_m, s.source, "inflation_radius",
                "must be larger than the robot's footprint radius " + toText(c.footprint_radius_m),
                toText(big_r));
            return std::make_unique<SlopeTraversabilityTerm>(c.footprint_radius_m, big_r);
          },
          "closeness to untraversable cells, 1 at the footprint radius"};
}

}  // namespace terranav
