# treward learn: the demonstrations of this run (treward evaluate --run reads them)
bag: bags/walker2d_s5000.bag
