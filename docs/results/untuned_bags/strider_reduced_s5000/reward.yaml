# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: strider_reduced/strider.yaml
revision: 75
expression: 182.4*rootx_vel - 0.8962*rooty_vel + 233.3*rootx_vel^2 - 33.92*rootx_vel*rooty_vel - 136.5*rootx_vel^2*rooty_vel - 143.9*back_knee - 337.9*back_knee*rootx_vel + 1.5*back_knee*rooty_vel + 56.75*back_knee*rootx_vel*rooty_vel + 0.1246*rootz_vel - 10.09*rootx_vel*rootz_vel - 45.87*rootx_vel^2*rootz_vel
state_names: [rootz, rooty, back_hip, back_knee, front_hip, front_knee, rootx_vel, rootz_vel, rooty_vel, back_hip_vel, back_knee_vel, front_hip_vel, front_knee_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [1.0117425796323829, 4.7934626504236997, 1.8861389517671983, 2.2511793270506151, 1.9517948145227786, 2.2458063055752158, 5.3267444536171187, 5.5136264877613934, 11.578521283230106, 45.69537581241417, 46.312593670743091, 52.770588084828567, 50.594793392337095]
  low: [-1.0117425796323829, -4.7934626504236997, -1.8861389517671983, -2.2511793270506151, -1.9517948145227786, -2.2458063055752158, -5.3267444536171187, -5.5136264877613934, -11.578521283230106, -45.69537581241417, -46.312593670743091, -52.770588084828567, -50.594793392337095]
  high: [1.0117425796323829, 4.7934626504236997, 1.8861389517671983, 2.2511793270506151, 1.9517948145227786, 2.2458063055752158, 5.3267444536171187, 5.5136264877613934, 11.578521283230106, 45.69537581241417, 46.312593670743091, 52.770588084828567, 50.594793392337095]
terms:
  - expr: rootx_vel
    weight: 182.39382758418716
    index: [6]
    power: [1]
  - expr: rooty_vel
    weight: -0.89619959012848982
    index: [8]
    power: [1]
  - expr: rootx_vel^2
    weight: 233.25894696258686
    index: [6]
    power: [2]
  - expr: rootx_vel*rooty_vel
    weight: -33.918087961235784
    index: [6, 8]
    power: [1, 1]
  - expr: rootx_vel^2*rooty_vel
    weight: -136.54814908120875
    index: [6, 8]
    power: [2, 1]
  - expr: back_knee
    weight: -143.94150053163662
    index: [3]
    power: [1]
  - expr: back_knee*rootx_vel
    weight: -337.8659173925725
    index: [3, 6]
    power: [1, 1]
  - expr: back_knee*rooty_vel
    weight: 1.4996876555070247
    index: [3, 8]
    power: [1, 1]
  - expr: back_knee*rootx_vel*rooty_vel
    weight: 56.748087000378582
    index: [3, 6, 8]
    power: [1, 1, 1]
  - expr: rootz_vel
    weight: 0.12463333875975151
    index: [7]
    power: [1]
  - expr: rootx_vel*rootz_vel
    weight: -10.085593677282111
    index: [6, 7]
    power: [1, 1]
  - expr: rootx_vel^2*rootz_vel
    weight: -45.873241800016025
    index: [6, 7]
    power: [2, 1]
