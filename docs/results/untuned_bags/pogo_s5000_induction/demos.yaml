# treward learn: the demonstrations of this run (treward evaluate --run reads them)
bag: bags/pogo_s5000.bag
non_expert_bag: bags/pogo_non_expert.bag
