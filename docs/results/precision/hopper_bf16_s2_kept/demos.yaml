# treward learn: the demonstrations of this run (treward evaluate --run reads them)
bag: runs/hopper_demo.bag
