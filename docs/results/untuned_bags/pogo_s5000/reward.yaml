# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: examples/robots/pogo/pogo.yaml
revision: 75
expression: -25.91*knee - 94.86*knee^2 + 4.525*hip_vel - 0.05847*ankle_vel + 8.36*hip_vel*ankle_vel - 99.96*knee^3 + 21.57*knee*hip_vel + 2.064*knee*ankle_vel - 32.33*knee*hip_vel*ankle_vel - 1.924*rooty + 12.68*hip - 8.44*rooty*hip
state_names: [rootz, rooty, hip, knee, ankle, rootx_vel, rootz_vel, rooty_vel, hip_vel, knee_vel, ankle_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [0.19293179977524694, 0.58449760107390403, 0.87291494274808268, 0.28802871004619129, 1.3703225143295188, 1.6405173782089406, 2.2314255522235009, 9.6506752956741906, 20.451104425420166, 15.003740169727649, 22.874091252345231]
  low: [-0.19293179977524694, -0.58449760107390403, -0.87291494274808268, -0.28802871004619129, -1.3703225143295188, -1.6405173782089406, -2.2314255522235009, -9.6506752956741906, -20.451104425420166, -15.003740169727649, -22.874091252345231]
  high: [0.19293179977524694, 0.58449760107390403, 0.87291494274808268, 0.28802871004619129, 1.3703225143295188, 1.6405173782089406, 2.2314255522235009, 9.6506752956741906, 20.451104425420166, 15.003740169727649, 22.874091252345231]
terms:
  - expr: knee
    weight: -25.914353593344707
    index: [3]
    power: [1]
  - expr: knee^2
    weight: -94.860588340811034
    index: [3]
    power: [2]
  - expr: hip_vel
    weight: 4.5253815933458528
    index: [8]
    power: [1]
  - expr: ankle_vel
    weight: -0.05847397128693145
    index: [10]
    power: [1]
  - expr: hip_vel*ankle_vel
    weight: 8.3599189209139304
    index: [8, 10]
    power: [1, 1]
  - expr: knee^3
    weight: -99.962263359603213
    index: [3]
    power: [3]
  - expr: knee*hip_vel
    weight: 21.572610912120087
    index: [3, 8]
    power: [1, 1]
  - expr: knee*ankle_vel
    weight: 2.0642818359209851
    index: [3, 10]
    power: [1, 1]
  - expr: knee*hip_vel*ankle_vel
    weight: -32.328446640854956
    index: [3, 8, 10]
    power: [1, 1, 1]
  - expr: rooty
    weight: -1.924487181334372
    index: [1]
    power: [1]
  - expr: hip
    weight: 12.675754807956082
    index: [2]
    power: [1]
  - expr: rooty*hip
    weight: -8.4397432910650565
    index: [1, 2]
    power: [1, 1]
