# treward learn: the demonstrations of this run (treward evaluate --run reads them)
bag: bags/bounder_s5000.bag
non_expert_bag: bags/bounder_non_expert.bag
