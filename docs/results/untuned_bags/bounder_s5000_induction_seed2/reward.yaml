# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: examples/robots/bounder_description/config/bounder.yaml
revision: 75
expression: 0.4466*back_left_knee - 4.17*back_left_knee^2 + 3.146*front_right_hip - 6.214*front_right_hip^2 + 7.004*front_right_hip*back_left_knee - 2.165*front_right_hip^2*back_left_knee - 7.642*back_left_knee^3 + 0.7041*back_right_knee + 6.202*front_right_hip*back_right_knee - 7.936*front_right_hip^2*back_right_knee - 0.01392*back_right_knee^2 - 1.413*back_right_knee^3 + 104.8*rootx_vel - 0.6335*front_right_hip^2*back_left_hip - 50.72*back_right_hip*rootx_vel + 46.55*back_left_knee*rootx_vel - 120.7*rootz*rootx_vel - 71.41*rootx_vel*back_left_hip_vel*back_left_knee_vel + 15.39*front_left_knee*rootx_vel + 51.05*front_right_hip^2*rootx_vel
state_names: [rootz, rooty, front_left_hip, front_left_knee, front_right_hip, front_right_knee, back_left_hip, back_left_knee, back_right_hip, back_right_knee, rootx_vel, rootz_vel, rooty_vel, front_left_hip_vel, front_left_knee_vel, front_right_hip_vel, front_right_knee_vel, back_left_hip_vel, back_left_knee_vel, back_right_hip_vel, back_right_knee_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [0.76664940137468096, 5.3456169714267947, 1.9571116730660929, 2.8616305820039774, 2.0353109889377317, 2.8048896008390916, 2.006326045257512, 2.9523385567731504, 1.9070620418644664, 2.8690273621255122, 8.9162470205651623, 3.9914210223103233, 10.281780143967673, 59.980802134662639, 59.576674369664616, 65.833706647909537, 66.032469891167082, 62.181076522695712, 67.130041029535008, 54.564500072879902, 60.760521468693696]
  low: [-0.76664940137468096, -5.3456169714267947, -1.9571116730660929, -2.8616305820039774, -2.0353109889377317, -2.8048896008390916, -2.006326045257512, -2.9523385567731504, -1.9070620418644664, -2.8690273621255122, -8.9162470205651623, -3.9914210223103233, -10.281780143967673, -59.980802134662639, -59.576674369664616, -65.833706647909537, -66.032469891167082, -62.181076522695712, -67.130041029535008, -54.564500072879902, -60.760521468693696]
  high: [0.76664940137468096, 5.3456169714267947, 1.9571116730660929, 2.8616305820039774, 2.0353109889377317, 2.8048896008390916, 2.006326045257512, 2.9523385567731504, 1.9070620418644664, 2.8690273621255122, 8.9162470205651623, 3.9914210223103233, 10.281780143967673, 59.980802134662639, 59.576674369664616, 65.833706647909537, 66.032469891167082, 62.181076522695712, 67.130041029535008, 54.564500072879902, 60.760521468693696]
terms:
  - expr: back_left_knee
    weight: 0.44658466597634572
    index: [7]
    power: [1]
  - expr: back_left_knee^2
    weight: -4.1701557133232816
    index: [7]
    power: [2]
  - expr: front_right_hip
    weight: 3.1463701557276642
    index: [4]
    power: [1]
  - expr: front_right_hip^2
    weight: -6.2138587065348396
    index: [4]
    power: [2]
  - expr: front_right_hip*back_left_knee
    weight: 7.0035956387558986
    index: [4, 7]
    power: [1, 1]
  - expr: front_right_hip^2*back_left_knee
    weight: -2.1650090669059932
    index: [4, 7]
    power: [2, 1]
  - expr: back_left_knee^3
    weight: -7.6423073165486102
    index: [7]
    power: [3]
  - expr: back_right_knee
    weight: 0.70414933537433244
    index: [9]
    power: [1]
  - expr: front_right_hip*back_right_knee
    weight: 6.2018931930154491
    index: [4, 9]
    power: [1, 1]
  - expr: front_right_hip^2*back_right_knee
    weight: -7.9363789068734754
    index: [4, 9]
    power: [2, 1]
  - expr: back_right_knee^2
    weight: -0.013917313503734713
    index: [9]
    power: [2]
  - expr: back_right_knee^3
    weight: -1.412937174533851
    index: [9]
    power: [3]
  - expr: rootx_vel
    weight: 104.80021955130121
    index: [10]
    power: [1]
  - expr: front_right_hip^2*back_left_hip
    weight: -0.6334828199886845
    index: [4, 6]
    power: [2, 1]
  - expr: back_right_hip*rootx_vel
    weight: -50.715232819480093
    index: [8, 10]
    power: [1, 1]
  - expr: back_left_knee*rootx_vel
    weight: 46.549471654112594
    index: [7, 10]
    power: [1, 1]
  - expr: rootz*rootx_vel
    weight: -120.65729180017976
    index: [0, 10]
    power: [1, 1]
  - expr: rootx_vel*back_left_hip_vel*back_left_knee_vel
    weight: -71.413517025245525
    index: [10, 17, 18]
    power: [1, 1, 1]
  - expr: front_left_knee*rootx_vel
    weight: 15.385871212877767
    index: [3, 10]
    power: [1, 1]
  - expr: front_right_hip^2*rootx_vel
    weight: 51.053612780242183
    index: [4, 10]
    power: [2, 1]
