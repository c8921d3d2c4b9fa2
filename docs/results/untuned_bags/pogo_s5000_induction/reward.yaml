# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: examples/robots/pogo/pogo.yaml
revision: 75
expression: -33.11*knee - 68.02*knee^2 + 3.84*hip_vel + 0.03648*ankle_vel + 54.94*hip_vel*ankle_vel - 213.6*knee^3 + 9.796*knee*hip_vel - 0.4921*knee*ankle_vel - 129.5*knee*hip_vel*ankle_vel - 13.23*rooty + 16.57*hip + 16.43*rooty*hip + 42.89*rootz - 56.78*rootz^2 + 107*rooty^2*knee - 13.87*rooty*hip^2 + 71.38*rootz*ankle^2 + 93.79*hip*rootx_vel - 385.5*knee*rootx_vel^2 - 342.5*knee*rootx_vel
state_names: [rootz, rooty, hip, knee, ankle, rootx_vel, rootz_vel, rooty_vel, hip_vel, knee_vel, ankle_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [0.19293179977524694, 0.58449760107390403, 0.87291494274808268, 0.28802871004619129, 1.3703225143295188, 1.6405173782089406, 2.2314255522235009, 9.6506752956741906, 20.451104425420166, 15.003740169727649, 22.874091252345231]
  low: [-0.19293179977524694, -0.58449760107390403, -0.87291494274808268, -0.28802871004619129, -1.3703225143295188, -1.6405173782089406, -2.2314255522235009, -9.6506752956741906, -20.451104425420166, -15.003740169727649, -22.874091252345231]
  high: [0.19293179977524694, 0.58449760107390403, 0.87291494274808268, 0.28802871004619129, 1.3703225143295188, 1.6405173782089406, 2.2314255522235009, 9.6506752956741906, 20.451104425420166, 15.003740169727649, 22.874091252345231]
terms:
  - expr: knee
    weight: -33.108431694014264
    index: [3]
    power: [1]
  - expr: knee^2
    weight: -68.01938532442567
    index: [3]
    power: [2]
  - expr: hip_vel
    weight: 3.8403316273067198
    index: [8]
    power: [1]
  - expr: ankle_vel
    weight: 0.036476843604357753
    index: [10]
    power: [1]
  - expr: hip_vel*ankle_vel
    weight: 54.941035787465097
    index: [8, 10]
    power: [1, 1]
  - expr: knee^3
    weight: -213.57764762633519
    index: [3]
    power: [3]
  - expr: knee*hip_vel
    weight: 9.7962806232258313
    index: [3, 8]
    power: [1, 1]
  - expr: knee*ankle_vel
    weight: -0.49214174607708217
    index: [3, 10]
    power: [1, 1]
  - expr: knee*hip_vel*ankle_vel
    weight: -129.45422025512761
    index: [3, 8, 10]
    power: [1, 1, 1]
  - expr: rooty
    weight: -13.233421669637758
    index: [1]
    power: [1]
  - expr: hip
    weight: 16.570652729670304
    index: [2]
    power: [1]
  - expr: rooty*hip
    weight: 16.434576594429078
    index: [1, 2]
    power: [1, 1]
  - expr: rootz
    weight: 42.893201265086887
    index: [0]
    power: [1]
  - expr: rootz^2
    weight: -56.778169254146327
    index: [0]
    power: [2]
  - expr: rooty^2*knee
    weight: 107.0044579719403
    index: [1, 3]
    power: [2, 1]
  - expr: rooty*hip^2
    weight: -13.865023439351265
    index: [1, 2]
    power: [1, 2]
  - expr: rootz*ankle^2
    weight: 71.382198503569725
    index: [0, 4]
    power: [1, 2]
  - expr: hip*rootx_vel
    weight: 93.787724433625655
    index: [2, 5]
    power: [1, 1]
  - expr: knee*rootx_vel^2
    weight: -385.51055506819728
    index: [3, 5]
    power: [1, 2]
  - expr: knee*rootx_vel
    weight: -342.50753261668638
    index: [3, 5]
    power: [1, 1]
