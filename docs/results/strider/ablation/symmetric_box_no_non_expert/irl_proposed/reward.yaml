# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: strider/strider.yaml
revision: 75
expression: -43.76*front_knee + 58.18*front_knee^2 - 105.4*front_knee^3 - 28.3*back_knee + 116.4*back_knee*front_knee - 140.5*back_knee*front_knee^2 + 38.6*back_knee^2 - 131.2*back_knee^2*front_knee - 19.33*back_knee^3 + 0.1627*back_hip + 4.613*back_hip^2 - 17.12*front_hip
state_names: [rootz, rooty, back_hip, back_knee, front_hip, front_knee, rootx_vel, rootz_vel, rooty_vel, back_hip_vel, back_knee_vel, front_hip_vel, front_knee_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [0.74283608385175792, 2.0083511547763591, 1.8905518127839409, 2.0256038898409554, 2.0370640443074057, 2.1741142373324465, 4.702742340702474, 4.4588686642902005, 11.368216431932918, 41.412978449866074, 46.425358128802998, 55.697761439234654, 40.96202523014238]
  low: [-0.74283608385175792, -2.0083511547763591, -1.8905518127839409, -2.0256038898409554, -2.0370640443074057, -2.1741142373324465, -4.702742340702474, -4.4588686642902005, -11.368216431932918, -41.412978449866074, -46.425358128802998, -55.697761439234654, -40.96202523014238]
  high: [0.74283608385175792, 2.0083511547763591, 1.8905518127839409, 2.0256038898409554, 2.0370640443074057, 2.1741142373324465, 4.702742340702474, 4.4588686642902005, 11.368216431932918, 41.412978449866074, 46.425358128802998, 55.697761439234654, 40.96202523014238]
terms:
  - expr: front_knee
    weight: -43.75590994873123
    index: [5]
    power: [1]
  - expr: front_knee^2
    weight: 58.181817236067317
    index: [5]
    power: [2]
  - expr: front_knee^3
    weight: -105.4435810885055
    index: [5]
    power: [3]
  - expr: back_knee
    weight: -28.304032137918171
    index: [3]
    power: [1]
  - expr: back_knee*front_knee
    weight: 116.44155479739659
    index: [3, 5]
    power: [1, 1]
  - expr: back_knee*front_knee^2
    weight: -140.45428913255591
    index: [3, 5]
    power: [1, 2]
  - expr: back_knee^2
    weight: 38.603187234921151
    index: [3]
    power: [2]
  - expr: back_knee^2*front_knee
    weight: -131.21405219017899
    index: [3, 5]
    power: [2, 1]
  - expr: back_knee^3
    weight: -19.332401398701624
    index: [3]
    power: [3]
  - expr: back_hip
    weight: 0.16269555366038457
    index: [2]
    power: [1]
  - expr: back_hip^2
    weight: 4.6131600888117763
    index: [2]
    power: [2]
  - expr: front_hip
    weight: -17.119113568291816
    index: [4]
    power: [1]
