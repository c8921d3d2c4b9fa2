# treward learn: the demonstrations of this run (treward evaluate --run reads them)
bag: bags/hopper_s7000.bag
