// Control effort: mean of (v / v_scale)^2 + (w / w_scale)^2 over the rollout.

#include <algorithm>

#include "terranav/costs/cost_term.hpp"
#include "terranav/costs/term_kernels.hpp"

namespace terranav {

namespace {

class ControlEffortTerm final : public CostTermModel {
 public:
  ControlEffortTerm(double v_scale, double w_scale)
      : inv_sv_(static_cast<float>(1.0 / v_scale)), inv_sw_(static_cast<float>(1.0 / w_scale)) {}
  void accumulate(const StepView& s, float* acc) const override {
    for (int k = 0; k < s.samples; ++k)
      acc[k] += kernels::controlEffort(s.v[k], s.w[k], inv_sv_, inv_sw_);
  }
  double finish(float acc, const TrajectoryEnd& end) const override {
    return acc * (1.0 / std::max(1, end.steps));
  }

 private:
  float inv_sv_, inv_sw_;
};

}  // namespace

TermRegistration controlEffortTerm() {
  return {"control_effort",
          nullptr,
          {false, 1.0, 1.0},
          {{"v_scale_mps", 0.5, ParamRange::kPositive, "velocity that counts as 1"},
           {"w_scale_radps", 1.3, ParamRange::kPositive, "turn rate that counts as 1"}},
          [](const TermSettings& s, const TermContext&) -> std::unique_ptr<CostTermModel> {
            return std::make_unique<ControlEffortTerm>(s.param("v_scale_mps"),
                                                       s.param("w_scale_radps"));
          },
          "mean squared normalised command"};
}

}  // namespace terranav
