# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: examples/robots/bounder_description/config/bounder.yaml
revision: 75
expression: 0.3593*back_left_knee - 1.923*back_left_knee^2 + 0.3578*front_right_hip - 0.7928*front_right_hip^2 - 0.8973*front_right_hip*back_left_knee + 0.2023*front_right_hip^2*back_left_knee - 0.2812*back_left_knee^3 + 1.616*back_right_knee - 0.4079*front_right_hip*back_right_knee + 2.471*front_right_hip^2*back_right_knee + 1.081*back_right_knee^2 - 0.2142*back_right_knee^3
state_names: [rootz, rooty, front_left_hip, front_left_knee, front_right_hip, front_right_knee, back_left_hip, back_left_knee, back_right_hip, back_right_knee, rootx_vel, rootz_vel, rooty_vel, front_left_hip_vel, front_left_knee_vel, front_right_hip_vel, front_right_knee_vel, back_left_hip_vel, back_left_knee_vel, back_right_hip_vel, back_right_knee_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [0.76664940137468096, 5.3456169714267947, 1.9571116730660929, 2.8616305820039774, 2.0353109889377317, 2.8048896008390916, 2.006326045257512, 2.9523385567731504, 1.9070620418644664, 2.8690273621255122, 8.9162470205651623, 3.9914210223103233, 10.281780143967673, 59.980802134662639, 59.576674369664616, 65.833706647909537, 66.032469891167082, 62.181076522695712, 67.130041029535008, 54.564500072879902, 60.760521468693696]
  low: [-0.76664940137468096, -5.3456169714267947, -1.9571116730660929, -2.8616305820039774, -2.0353109889377317, -2.8048896008390916, -2.006326045257512, -2.9523385567731504, -1.9070620418644664, -2.8690273621255122, -8.9162470205651623, -3.9914210223103233, -10.281780143967673, -59.980802134662639, -59.576674369664616, -65.833706647909537, -66.032469891167082, -62.181076522695712, -67.130041029535008, -54.564500072879902, -60.760521468693696]
  high: [0.76664940137468096, 5.3456169714267947, 1.9571116730660929, 2.8616305820039774, 2.0353109889377317, 2.8048896008390916, 2.006326045257512, 2.9523385567731504, 1.9070620418644664, 2.8690273621255122, 8.9162470205651623, 3.9914210223103233, 10.281780143967673, 59.980802134662639, 59.576674369664616, 65.833706647909537, 66.032469891167082, 62.181076522695712, 67.130041029535008, 54.564500072879902, 60.760521468693696]
terms:
  - expr: back_left_knee
    weight: 0.35929995885089749
    index: [7]
    power: [1]
  - expr: back_left_knee^2
    weight: -1.9231957105108681
    index: [7]
    power: [2]
  - expr: front_right_hip
    weight: 0.3578124649383283
    index: [4]
    power: [1]
  - expr: front_right_hip^2
    weight: -0.79275053145770191
    index: [4]
    power: [2]
  - expr: front_right_hip*back_left_knee
    weight: -0.89728843982269724
    index: [4, 7]
    power: [1, 1]
  - expr: front_right_hip^2*back_left_knee
    weight: 0.20232371380694761
    index: [4, 7]
    power: [2, 1]
  - expr: back_left_knee^3
    weight: -0.28123194976574339
    index: [7]
    power: [3]
  - expr: back_right_knee
    weight: 1.6164000408124914
    index: [9]
    power: [1]
  - expr: front_right_hip*back_right_knee
    weight: -0.40785975893848431
    index: [4, 9]
    power: [1, 1]
  - expr: front_right_hip^2*back_right_knee
    weight: 2.4708146500540527
    index: [4, 9]
    power: [2, 1]
  - expr: back_right_knee^2
    weight: 1.0814707468177001
    index: [9]
    power: [2]
  - expr: back_right_knee^3
    weight: -0.21424732609545036
    index: [9]
    power: [3]
