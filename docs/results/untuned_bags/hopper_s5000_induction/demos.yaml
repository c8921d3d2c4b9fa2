# treward learn: the demonstrations of this run (treward evaluate --run reads them)
bag: bags/hopper_s5000.bag
