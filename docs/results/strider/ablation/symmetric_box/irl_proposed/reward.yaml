# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: strider/strider.yaml
revision: 75
expression: 58.77*back_knee_vel + 18.36*front_knee_vel - 320.2*back_knee_vel*front_knee_vel - 641.5*back_knee_vel^2 + 467.1*back_knee_vel^2*front_knee_vel + 21.59*rootz - 4.044*front_hip - 0.6656*front_hip_vel - 15.24*rootz*front_hip - 135.8*rootz*front_hip_vel + 0.9247*front_hip*front_hip_vel + 520.3*rootz*front_hip*front_hip_vel
state_names: [rootz, rooty, back_hip, back_knee, front_hip, front_knee, rootx_vel, rootz_vel, rooty_vel, back_hip_vel, back_knee_vel, front_hip_vel, front_knee_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [1.0213227137445018, 4.8171549871380721, 1.9002590470629437, 2.1067138210075176, 2.0370640443074057, 2.1741142373324465, 5.9391311919452141, 4.9581740335697821, 12.639262210784761, 41.632668107249785, 51.174563122762692, 62.606933790858299, 48.052101973404696]
  low: [-1.0213227137445018, -4.8171549871380721, -1.9002590470629437, -2.1067138210075176, -2.0370640443074057, -2.1741142373324465, -5.9391311919452141, -4.9581740335697821, -12.639262210784761, -41.632668107249785, -51.174563122762692, -62.606933790858299, -48.052101973404696]
  high: [1.0213227137445018, 4.8171549871380721, 1.9002590470629437, 2.1067138210075176, 2.0370640443074057, 2.1741142373324465, 5.9391311919452141, 4.9581740335697821, 12.639262210784761, 41.632668107249785, 51.174563122762692, 62.606933790858299, 48.052101973404696]
terms:
  - expr: back_knee_vel
    weight: 58.774516976555454
    index: [10]
    power: [1]
  - expr: front_knee_vel
    weight: 18.362996794596413
    index: [12]
    power: [1]
  - expr: back_knee_vel*front_knee_vel
    weight: -320.24225415495579
    index: [10, 12]
    power: [1, 1]
  - expr: back_knee_vel^2
    weight: -641.51054936387845
    index: [10]
    power: [2]
  - expr: back_knee_vel^2*front_knee_vel
    weight: 467.08990079257546
    index: [10, 12]
    power: [2, 1]
  - expr: rootz
    weight: 21.590943366361117
    index: [0]
    power: [1]
  - expr: front_hip
    weight: -4.0435200359020387
    index: [4]
    power: [1]
  - expr: front_hip_vel
    weight: -0.66560023386325795
    index: [11]
    power: [1]
  - expr: rootz*front_hip
    weight: -15.237808878436086
    index: [0, 4]
    power: [1, 1]
  - expr: rootz*front_hip_vel
    weight: -135.77576121233417
    index: [0, 11]
    power: [1, 1]
  - expr: front_hip*front_hip_vel
    weight: 0.92470604140238832
    index: [4, 11]
    power: [1, 1]
  - expr: rootz*front_hip*front_hip_vel
    weight: 520.33462069718757
    index: [0, 4, 11]
    power: [1, 1, 1]
