// Static tip-over margin on the footprint's fitted support plane, worst case over headings.
// About an edge at distance d from the centre of mass' foot point, with the centre of mass h
// above the support, the static margin on flat ground is atan(d / h); on a plane of slope s whose
// downhill direction makes the angle phi with the edge's outward normal, gravity leans
// atan(tan(s) cos(phi)) towards the edge. The worst heading turns the narrower support width
// downhill (phi = 0): margin = atan(d_min / h) - s, d_min = min(half track, half wheel base)
// (robot/stability.hpp computes the same per edge and heading; tests compare the two). Value
// 1 - margin / margin_flat = s / atan(d_min / h): 0 on flat ground, 1 at the tip-over slope. A
// state whose margin is at most min_margin_rad is a collision.

#include <algorithm>
#include <cmath>

#include "terranav/core/error.hpp"
#include "terranav/costs/cost_term.hpp"

namespace terranav {

namespace {

class StabilityTerm final : public TerrainTermModel {
 public:
  StabilityTerm(double flat_margin_rad, double min_margin_rad)
      : inv_flat_(static_cast<float>(1.0 / flat_margin_rad)),
        flat_(flat_margin_rad),
        min_margin_(min_margin_rad) {}
  float cellValue(const TerrainInputs& in) const override { return in.slope_rad * inv_flat_; }
  // Compared in double; a NaN slope (unknown footprint) is a collision.
  bool cellCollision(const TerrainInputs& in) const override {
    return !(flat_ - in.slope_rad > min_margin_);
  }
  unsigned needs() const override { return kNeedsPlaneFit; }

 private:
  float inv_flat_;
  double flat_, min_margin_;
};

// Static margin on flat ground about the narrower support width: atan(d_min / h).
double flatGroundTipMargin(const TermContext& c) {
  return std::atan(std::min(c.half_track_m, c.half_wheel_base_m) / c.com_height_m);
}

}  // namespace

TermRegistration stabilityTerm() {
  return {"stability",
          nullptr,
          {false, 10.0, 1.0},
          {{"min_margin_rad", 0.0, ParamRange::kNonNegative,
            "static margin at or below which a state is a collision (rad)"}},
          [](const TermSettings& s, const TermContext& c) -> std::unique_ptr<CostTermModel> {
            const double flat = flatGroundTipMargin(c);
            const double min_margin = s.param("min_margin_rad");
            TERRANAV_REQUIRE(
                min_margin < flat, s.source, "min_margin_rad",
                "must be below the robot's static margin on flat ground " + toText(flat) + " rad",
                toText(min_margin));
            return std::make_unique<StabilityTerm>(flat, min_margin);
          },
          "1 - static tip-over margin / its flat-ground value, worst heading"};
}

}  // namespace terranav
