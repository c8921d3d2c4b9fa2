# One expert or simulated state sample (what demo bags hold)
Header    header   # stamp = time of the sample (sim time for simulated data)
uint32    episode  # episode (trajectory) number, 0-based; a change starts a new trajectory
uint32    step     # step within the episode, 0-based
float64[] data     # the state vector, in the order of the task's state names (SI units: m, rad, m/s, rad/s)
