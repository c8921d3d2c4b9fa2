# treward learn: the demonstrations of this run (treward evaluate --run reads them)
bag: bags/walker2d_s6000.bag
