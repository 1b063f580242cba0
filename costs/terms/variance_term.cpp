// Variance-aware risk (an upper-confidence view of the map, as in STEP, Fan et al. 2021): per
// state the largest height standard deviation sqrt(variance) of the known cells in the
// footprint disk (the analysis layer max_height_std_m), so poorly mapped ground costs more.
// Ground-truth maps have variance 0; maps built by the mapper carry real variances. Unknown
// cells stay what they are elsewhere (the state's own cell unknown is a collision). With
// critical_m > 0 a state whose deviation exceeds it is a collision. Default weight 1000, the
// roughness term's: a deviation of 1 cm (the robots' critical roughness) costs 10.

#include "critical_value_term.hpp"

namespace terranav {

TermRegistration varianceTerm() {
  return {
      "variance",
      nullptr,
      {false, 1000.0, 1.0},
      {criticalParam("height standard deviation over which a state is a collision (m); 0: none")},
      [](const TermSettings& s, const TermContext&) -> std::unique_ptr<CostTermModel> {
        return std::make_unique<CriticalValueTerm>(&TerrainInputs::height_std_m, kNeedsHeightStd,
                                                   s.param("critical_m"));
      },
      "largest height standard deviation in the footprint (m)"};
}

}  // namespace terranav
