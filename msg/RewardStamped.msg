# The reward of one state, as published on /reward
Header    header          # stamp and frame of the State it was computed from
uint32    model_revision  # RewardModel.revision that produced it
float64   reward          # R(s), reward units
float64[] term_values     # contribution of each term (weight * monomial), in model term order; sums to reward
