# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: bounder.yaml
revision: 75
expression: 0.5067*back_left_knee - 5.479*back_left_knee^2 - 0.1313*front_right_hip + 1.723*front_right_hip^2 - 4.882*front_right_hip*back_left_knee + 8.57*front_right_hip^2*back_left_knee - 10.77*back_left_knee^3 + 2.127*back_right_knee + 0.004418*front_right_hip*back_right_knee + 6.642*front_right_hip^2*back_right_knee + 2.145*back_right_knee^2 + 1.986*back_right_knee^3 - 11.2*front_right_knee + 101.1*rootx_vel + 43.48*back_left_knee*rootx_vel - 59.33*back_right_hip*rootx_vel - 104.6*rootz*rootx_vel + 81.01*front_right_hip^2*rootx_vel + 72.72*front_left_knee*rootx_vel + 49.48*back_left_hip^2*rootx_vel
state_names: [rootz, rooty, front_left_hip, front_left_knee, front_right_hip, front_right_knee, back_left_hip, back_left_knee, back_right_hip, back_right_knee, rootx_vel, rootz_vel, rooty_vel, front_left_hip_vel, front_left_knee_vel, front_right_hip_vel, front_right_knee_vel, back_left_hip_vel, back_left_knee_vel, back_right_hip_vel, back_right_knee_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [0.76664940137468096, 5.3456169714267947, 1.9571116730660929, 2.8616305820039774, 2.0353109889377317, 2.8048896008390916, 2.006326045257512, 2.9523385567731504, 1.9070620418644664, 2.8690273621255122, 8.9162470205651623, 3.9914210223103233, 10.281780143967673, 59.980802134662639, 59.576674369664616, 65.833706647909537, 66.032469891167082, 62.181076522695712, 67.130041029535008, 54.564500072879902, 60.760521468693696]
  low: [-0.76664940137468096, -5.3456169714267947, -1.9571116730660929, -2.8616305820039774, -2.0353109889377317, -2.8048896008390916, -2.006326045257512, -2.9523385567731504, -1.9070620418644664, -2.8690273621255122, -8.9162470205651623, -3.9914210223103233, -10.281780143967673, -59.980802134662639, -59.576674369664616, -65.833706647909537, -66.032469891167082, -62.181076522695712, -67.130041029535008, -54.564500072879902, -60.760521468693696]
  high: [0.76664940137468096, 5.3456169714267947, 1.9571116730660929, 2.8616305820039774, 2.0353109889377317, 2.8048896008390916, 2.006326045257512, 2.9523385567731504, 1.9070620418644664, 2.8690273621255122, 8.9162470205651623, 3.9914210223103233, 10.281780143967673, 59.980802134662639, 59.576674369664616, 65.833706647909537, 66.032469891167082, 62.181076522695712, 67.130041029535008, 54.564500072879902, 60.760521468693696]
terms:
  - expr: back_left_knee
    weight: 0.50674538632033361
    index: [7]
    power: [1]
  - expr: back_left_knee^2
    weight: -5.4790443990086484
    index: [7]
    power: [2]
  - expr: front_right_hip
    weight: -0.13128291213753684
    index: [4]
    power: [1]
  - expr: front_right_hip^2
    weight: 1.722587613896942
    index: [4]
    power: [2]
  - expr: front_right_hip*back_left_knee
    weight: -4.8821084607158118
    index: [4, 7]
    power: [1, 1]
  - expr: front_right_hip^2*back_left_knee
    weight: 8.5695779180730707
    index: [4, 7]
    power: [2, 1]
  - expr: back_left_knee^3
    weight: -10.77406377025499
    index: [7]
    power: [3]
  - expr: back_right_knee
    weight: 2.1269230052252786
    index: [9]
    power: [1]
  - expr: front_right_hip*back_right_knee
    weight: 0.0044180431128962565
    index: [4, 9]
    power: [1, 1]
  - expr: front_right_hip^2*back_right_knee
    weight: 6.642173604663105
    index: [4, 9]
    power: [2, 1]
  - expr: back_right_knee^2
    weight: 2.1452562399894499
    index: [9]
    power: [2]
  - expr: back_right_knee^3
    weight: 1.9861954640190587
    index: [9]
    power: [3]
  - expr: front_right_knee
    weight: -11.203482883943396
    index: [5]
    power: [1]
  - expr: rootx_vel
    weight: 101.09698722960982
    index: [10]
    power: [1]
  - expr: back_left_knee*rootx_vel
    weight: 43.478456678439528
    index: [7, 10]
    power: [1, 1]
  - expr: back_right_hip*rootx_vel
    weight: -59.334941215739384
    index: [8, 10]
    power: [1, 1]
  - expr: rootz*rootx_vel
    weight: -104.56408240580879
    index: [0, 10]
    power: [1, 1]
  - expr: front_right_hip^2*rootx_vel
    weight: 81.005792188707872
    index: [4, 10]
    power: [2, 1]
  - expr: front_left_knee*rootx_vel
    weight: 72.724490547006482
    index: [3, 10]
    power: [1, 1]
  - expr: back_left_hip^2*rootx_vel
    weight: 49.4765755239847
    index: [6, 10]
    power: [2, 1]
