// Largest height step inside the footprint: per state the largest |z_a - z_b| over pairs of
// 8-connected neighbouring known cells that both lie in the footprint disk (the analysis layer
// max_neighbour_step_m). It sees pits and ledges with vertical walls that the plane fit's slope
// and roughness average away; a smooth ramp of slope s gives at most res * sqrt(2) * tan(s) per
// pair (6 mm for 0.12 rad at 5 cm cells). With critical_m > 0 a state whose step exceeds it is
// a collision; 0 leaves it a cost only. Default weight 500: a 2 cm step (the shipped robots'
// ground clearance) costs 10, what the roughness term costs at its 1 cm critical value.

#include "critical_value_term.hpp"

namespace terranav {

TermRegistration stepTerm() {
  return {"step",
          nullptr,
          {false, 500.0, 1.0},
          {criticalParam("step over which a state is a collision (m); 0: none")},
          [](const TermSettings& s, const TermContext&) -> std::unique_ptr<CostTermModel> {
            return std::make_unique<CriticalValueTerm>(&TerrainInputs::neighbour_step_m,
                                                       kNeedsNeighbourStep, s.param("critical_m"));
          },
          "largest step between neighbouring cells in the footprint (m)"};
}

}  // namespace terranav
