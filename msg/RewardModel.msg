# A transparent reward R(s) = sum_k terms[k].weight * monomial_k(z),
#   z = (clip(s, state_low, state_high) - state_offset) / state_scale
# (no clip when state_low and state_high are empty; a bounded model keeps every z in [-1, 1])
Header    header        # stamp: when this revision was made; frame_id unused
uint32    revision      # +1 on every change (IRL iteration, amendment)
string    run_id        # the learner run that made it (irl_learner: one id per process); a
                        # reward_server takes a model of a new run_id whatever its stamp; empty = none
string    task          # e.g. "half_cheetah"; free text for real robots
string[]  state_names   # one per state dimension, in state order
float64[] state_offset  # per dimension, same units as the state (e.g. m, rad, m/s)
float64[] state_scale   # per dimension, same units as the state; > 0
float64[] state_low     # clip bounds per dimension, state units (empty = no clip); low < high
float64[] state_high
Monomial[] terms        # the reward terms
string    expression    # the whole reward, readable, e.g. "1.59*rootx_vel - 0.83*rooty*bthigh_vel"
