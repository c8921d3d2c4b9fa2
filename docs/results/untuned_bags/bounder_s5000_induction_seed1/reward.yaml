# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: examples/robots/bounder_description/config/bounder.yaml
revision: 75
expression: -5.27*back_left_knee - 12.21*back_left_knee^2 + 2.859*front_right_hip - 4.87*front_right_hip^2 + 0.3109*front_right_hip*back_left_knee - 12.49*front_right_hip^2*back_left_knee - 19.49*back_left_knee^3 + 0.9604*back_right_knee + 5.506*front_right_hip*back_right_knee - 5.143*front_right_hip^2*back_right_knee + 0.7285*back_right_knee^2 - 0.1495*back_right_knee^3 + 107.6*rootx_vel + 3.163*front_left_knee - 62.97*back_right_hip*rootx_vel + 41.77*back_left_knee*rootx_vel - 281.2*rootz*rootx_vel^2 - 40.12*back_left_knee*back_right_hip*rootx_vel + 52.28*front_left_knee*rootx_vel + 51.04*back_right_hip^2*rootx_vel
state_names: [rootz, rooty, front_left_hip, front_left_knee, front_right_hip, front_right_knee, back_left_hip, back_left_knee, back_right_hip, back_right_knee, rootx_vel, rootz_vel, rooty_vel, front_left_hip_vel, front_left_knee_vel, front_right_hip_vel, front_right_knee_vel, back_left_hip_vel, back_left_knee_vel, back_right_hip_vel, back_right_knee_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [0.76664940137468096, 5.3456169714267947, 1.9571116730660929, 2.8616305820039774, 2.0353109889377317, 2.8048896008390916, 2.006326045257512, 2.9523385567731504, 1.9070620418644664, 2.8690273621255122, 8.9162470205651623, 3.9914210223103233, 10.281780143967673, 59.980802134662639, 59.576674369664616, 65.833706647909537, 66.032469891167082, 62.181076522695712, 67.130041029535008, 54.564500072879902, 60.760521468693696]
  low: [-0.76664940137468096, -5.3456169714267947, -1.9571116730660929, -2.8616305820039774, -2.0353109889377317, -2.8048896008390916, -2.006326045257512, -2.9523385567731504, -1.9070620418644664, -2.8690273621255122, -8.9162470205651623, -3.9914210223103233, -10.281780143967673, -59.980802134662639, -59.576674369664616, -65.833706647909537, -66.032469891167082, -62.181076522695712, -67.130041029535008, -54.564500072879902, -60.760521468693696]
  high: [0.76664940137468096, 5.3456169714267947, 1.9571116730660929, 2.8616305820039774, 2.0353109889377317, 2.8048896008390916, 2.006326045257512, 2.9523385567731504, 1.9070620418644664, 2.8690273621255122, 8.9162470205651623, 3.9914210223103233, 10.281780143967673, 59.980802134662639, 59.576674369664616, 65.833706647909537, 66.032469891167082, 62.181076522695712, 67.130041029535008, 54.564500072879902, 60.760521468693696]
terms:
  - expr: back_left_knee
    weight: -5.2697139610134576
    index: [7]
    power: [1]
  - expr: back_left_knee^2
    weight: -12.206983993731608
    index: [7]
    power: [2]
  - expr: front_right_hip
    weight: 2.8586295677284563
    index: [4]
    power: [1]
  - expr: front_right_hip^2
    weight: -4.8701657195515056
    index: [4]
    power: [2]
  - expr: front_right_hip*back_left_knee
    weight: 0.31090113404319675
    index: [4, 7]
    power: [1, 1]
  - expr: front_right_hip^2*back_left_knee
    weight: -12.490294539646655
    index: [4, 7]
    power: [2, 1]
  - expr: back_left_knee^3
    weight: -19.487787456884973
    index: [7]
    power: [3]
  - expr: back_right_knee
    weight: 0.96039740035408916
    index: [9]
    power: [1]
  - expr: front_right_hip*back_right_knee
    weight: 5.5063265537318085
    index: [4, 9]
    power: [1, 1]
  - expr: front_right_hip^2*back_right_knee
    weight: -5.1430194096273061
    index: [4, 9]
    power: [2, 1]
  - expr: back_right_knee^2
    weight: 0.72845462171814435
    index: [9]
    power: [2]
  - expr: back_right_knee^3
    weight: -0.1494637390412728
    index: [9]
    power: [3]
  - expr: rootx_vel
    weight: 107.61219974569795
    index: [10]
    power: [1]
  - expr: front_left_knee
    weight: 3.1626806298929728
    index: [3]
    power: [1]
  - expr: back_right_hip*rootx_vel
    weight: -62.967958801735627
    index: [8, 10]
    power: [1, 1]
  - expr: back_left_knee*rootx_vel
    weight: 41.769694080395588
    index: [7, 10]
    power: [1, 1]
  - expr: rootz*rootx_vel^2
    weight: -281.2233898004452
    index: [0, 10]
    power: [1, 2]
  - expr: back_left_knee*back_right_hip*rootx_vel
    weight: -40.115547825828934
    index: [7, 8, 10]
    power: [1, 1, 1]
  - expr: front_left_knee*rootx_vel
    weight: 52.284889060058312
    index: [3, 10]
    power: [1, 1]
  - expr: back_right_hip^2*rootx_vel
    weight: 51.035106839879738
    index: [8, 10]
    power: [2, 1]
