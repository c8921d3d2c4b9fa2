# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: examples/robots/bounder_description/config/bounder.yaml
revision: 75
expression: 1.6*back_left_knee - 3.345*back_left_knee^2 - 0.5779*front_right_hip - 1.2*front_right_hip^2 - 6.948*front_right_hip*back_left_knee + 11.14*front_right_hip^2*back_left_knee - 6.874*back_left_knee^3 + 3.591*back_right_knee - 0.6405*front_right_hip*back_right_knee + 3.48*front_right_hip^2*back_right_knee + 7.428*back_right_knee^2 + 12.33*back_right_knee^3 + 117.3*rootx_vel - 11.44*front_right_knee
state_names: [rootz, rooty, front_left_hip, front_left_knee, front_right_hip, front_right_knee, back_left_hip, back_left_knee, back_right_hip, back_right_knee, rootx_vel, rootz_vel, rooty_vel, front_left_hip_vel, front_left_knee_vel, front_right_hip_vel, front_right_knee_vel, back_left_hip_vel, back_left_knee_vel, back_right_hip_vel, back_right_knee_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [0.76664940137468096, 5.3456169714267947, 1.9571116730660929, 2.8616305820039774, 2.0353109889377317, 2.8048896008390916, 2.006326045257512, 2.9523385567731504, 1.9070620418644664, 2.8690273621255122, 8.9162470205651623, 3.9914210223103233, 10.281780143967673, 59.980802134662639, 59.576674369664616, 65.833706647909537, 66.032469891167082, 62.181076522695712, 67.130041029535008, 54.564500072879902, 60.760521468693696]
  low: [-0.76664940137468096, -5.3456169714267947, -1.9571116730660929, -2.8616305820039774, -2.0353109889377317, -2.8048896008390916, -2.006326045257512, -2.9523385567731504, -1.9070620418644664, -2.8690273621255122, -8.9162470205651623, -3.9914210223103233, -10.281780143967673, -59.980802134662639, -59.576674369664616, -65.833706647909537, -66.032469891167082, -62.181076522695712, -67.130041029535008, -54.564500072879902, -60.760521468693696]
  high: [0.76664940137468096, 5.3456169714267947, 1.9571116730660929, 2.8616305820039774, 2.0353109889377317, 2.8048896008390916, 2.006326045257512, 2.9523385567731504, 1.9070620418644664, 2.8690273621255122, 8.9162470205651623, 3.9914210223103233, 10.281780143967673, 59.980802134662639, 59.576674369664616, 65.833706647909537, 66.032469891167082, 62.181076522695712, 67.130041029535008, 54.564500072879902, 60.760521468693696]
terms:
  - expr: back_left_knee
    weight: 1.5996889518470978
    index: [7]
    power: [1]
  - expr: back_left_knee^2
    weight: -3.3454789226180157
    index: [7]
    power: [2]
  - expr: front_right_hip
    weight: -0.57785803599414332
    index: [4]
    power: [1]
  - expr: front_right_hip^2
    weight: -1.2000583764158608
    index: [4]
    power: [2]
  - expr: front_right_hip*back_left_knee
    weight: -6.9475557755334512
    index: [4, 7]
    power: [1, 1]
  - expr: front_right_hip^2*back_left_knee
    weight: 11.139727730441166
    index: [4, 7]
    power: [2, 1]
  - expr: back_left_knee^3
    weight: -6.874073346958677
    index: [7]
    power: [3]
  - expr: back_right_knee
    weight: 3.5905576251881777
    index: [9]
    power: [1]
  - expr: front_right_hip*back_right_knee
    weight: -0.6405423254272804
    index: [4, 9]
    power: [1, 1]
  - expr: front_right_hip^2*back_right_knee
    weight: 3.4800006019764513
    index: [4, 9]
    power: [2, 1]
  - expr: back_right_knee^2
    weight: 7.4283708081818176
    index: [9]
    power: [2]
  - expr: back_right_knee^3
    weight: 12.33309706032562
    index: [9]
    power: [3]
  - expr: rootx_vel
    weight: 117.31433082570993
    index: [10]
    power: [1]
  - expr: front_right_knee
    weight: -11.444686836570996
    index: [5]
    power: [1]
