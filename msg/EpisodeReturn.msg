# Summary of one recorded episode (demo bags carry one per episode)
Header  header               # stamp = sim time of the episode's last state
uint32  episode              # episode number, as in State.episode
uint32  steps                # number of states recorded for the episode
float64 ground_truth_return  # sum of the task's ground-truth reward over the episode
bool    terminated           # ended by the task's health rule (not the 1000-step limit)
