// |yaw - goal yaw| of the last state, counted only when that state is near the goal.

#include <cmath>

#include "terranav/costs/cost_term.hpp"
#include "terranav/costs/term_kernels.hpp"

namespace terranav {

namespace {

class GoalAngleTerm final : public CostTermModel {
 public:
  explicit GoalAngleTerm(double threshold_m) : threshold_m_(threshold_m) {}
  void accumulate(const StepView&, float*) const override {}
  double finish(float, const TrajectoryEnd& end) const override {
    if (!(std::hypot(end.x - end.goal.x, end.y - end.goal.y) < threshold_m_)) return 0.0;
    return kernels::angleDistance(end.yaw, static_cast<float>(end.goal.yaw));
  }

 private:
  double threshold_m_;
};

}  // namespace

TermRegistration goalAngleTerm() {
  return {"goal_angle",
          nullptr,
          {true, 1.0, 1.0},
          {{"threshold", 0.2, ParamRange::kNonNegative,
            "distance to the goal within which the angle counts (m)"}},
          [](const TermSettings& s, const TermContext&) -> std::unique_ptr<CostTermModel> {
            return std::make_unique<GoalAngleTerm>(s.param("threshold"));
          },
          "heading error of the last state near the goal (rad)"};
}

}  // namespace terranav
