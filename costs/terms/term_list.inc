// The registered cost terms, one line each, in evaluation order (the order fixes the rounding
// of the total, so append new terms at the end). Each name N is defined as `N()` in N.cpp.
TERRANAV_COST_TERM(referenceTerm)
TERRANAV_COST_TERM(goalTerm)
TERRANAV_COST_TERM(goalAngleTerm)
TERRANAV_COST_TERM(backwardTerm)
TERRANAV_COST_TERM(controlEffortTerm)
TERRANAV_COST_TERM(slopeTraversabilityTerm)
TERRANAV_COST_TERM(slopeTerm)
TERRANAV_COST_TERM(roughnessTerm)
TERRANAV_COST_TERM(stepTerm)
TERRANAV_COST_TERM(stabilityTerm)
TERRANAV_COST_TERM(varianceTerm)
