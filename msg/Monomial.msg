# One term of a transparent reward: weight * prod_j z[index[j]]^power[j]
# where z = (s - state_offset) / state_scale is the normalized state (see RewardModel).
uint16[] index    # state dimensions used by the term, 0-based, strictly increasing
uint16[] power    # exponent of each index, >= 1 (uint16, not uint8: rospy hands uint8[] over as bytes)
float64  weight   # coefficient theta of the term (reward units per unit of the monomial)
string   expr     # readable monomial with state names, e.g. "rootx_vel*rooty^2" (informative; index/power rule)
