// Slope-Roughness, slope part (paper): the footprint plane fit's slope per state; a state over
// the robot's critical slope is a collision.

#include "terranav/costs/cost_term.hpp"

namespace terranav {

namespace {

class SlopeTerm final : public TerrainTermModel {
 public:
  explicit SlopeTerm(double crit) : crit_(crit) {}
  float cellValue(const TerrainInputs& in) const override { return in.slope_rad; }
  // Compared in double: the critical value is given in double.
  bool cellCollision(const TerrainInputs& in) const override { return !(in.slope_rad <= crit_); }
  unsigned needs() const override { return kNeedsPlaneFit; }

 private:
  double crit_;
};

}  // namespace

TermRegistration slopeTerm() {
  return {"slope",
          "slope_roughness",
          {true, 10.0, 1.0},
          {},
          [](const TermSettings&, const TermContext& c) -> std::unique_ptr<CostTermModel> {
            return std::make_unique<SlopeTerm>(c.slope_crit_rad);
          },
          "footprint plane-fit slope (rad)"};
}

}  // namespace terranav
