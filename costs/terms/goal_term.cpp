// Distance of the rollout's last state to the goal.

#include <cmath>

#include "terranav/costs/cost_term.hpp"

namespace terranav {

namespace {

class GoalTerm final : public CostTermModel {
 public:
  void accumulate(const StepView&, float*) const override {}
  double finish(float, const TrajectoryEnd& end) const override {
    return std::hypot(end.x - end.goal.x, end.y - end.goal.y);
  }
};

}  // namespace

TermRegistration goalTerm() {
  return {"goal",
          nullptr,
          {true, 30.0, 1.0},
          {},
          [](const TermSettings&, const TermContext&) -> std::unique_ptr<CostTermModel> {
            return std::make_unique<GoalTerm>();
          },
          "distance of the last state to the goal (m)"};
}

}  // namespace terranav
