// Slope-Roughness, roughness part (paper): RMS distance of the footprint's cells to their
// fitted plane per state; a state over the robot's critical roughness is a collision.

#include "terranav/costs/cost_term.hpp"

namespace terranav {

namespace {

class RoughnessTerm final : public TerrainTermModel {
 public:
  explicit RoughnessTerm(double crit) : crit_(crit) {}
  float cellValue(const TerrainInputs& in) const override { return in.roughness_m; }
  bool cellCollision(const TerrainInputs& in) const override { return !(in.roughness_m <= crit_); }
  unsigned needs() const override { return kNeedsPlaneFit; }

 private:
  double crit_;
};

}  // namespace

TermRegistration roughnessTerm() {
  return {"roughness",
          "slope_roughness",
          {true, 1000.0, 1.0},
          {},
          [](const TermSettings&, const TermContext& c) -> std::unique_ptr<CostTermModel> {
            return std::make_unique<RoughnessTerm>(c.roughness_crit_m);
          },
          "footprint plane-fit RMS residual (m)"};
}

}  // namespace terranav
