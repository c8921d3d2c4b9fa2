# treward learn: the demonstrations of this run (treward evaluate --run reads them)
bag: bags/ant_s6000.bag
