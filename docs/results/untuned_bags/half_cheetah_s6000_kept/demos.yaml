# treward learn: the demonstrations of this run (treward evaluate --run reads them)
bag: bags/half_cheetah_s6000.bag
