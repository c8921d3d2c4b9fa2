# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: ant
revision: 75
expression: 1.057*hip_4 + 146.8*torso_vx + 0.2479*torso_wx + 11.05*hip_4*torso_vx - 55.25*hip_4*torso_wx + 4.665*torso_vx*torso_wx - 197*hip_4*torso_vx*torso_wx + 0.4218*torso_qx + 0.4077*hip_4_vel + 100.9*torso_qx*torso_vx + 107.2*torso_qx*hip_4_vel - 6.205*torso_vx*hip_4_vel + 1406*torso_qx*torso_vx*hip_4_vel + 246.6*torso_vx^2 + 20.33*hip_4*torso_vx^2 - 35.93*torso_qz - 12.64*torso_qx*torso_qz - 3.928*torso_qz*hip_4_vel - 920.7*torso_qx*torso_qz*hip_4_vel + 404.8*torso_vx^3 - 3.263*torso_qz^2*hip_4 - 10.43*torso_qz^2*hip_2 + 13.38*torso_qw*torso_qz*hip_2 + 17.31*torso_qz^2*hip_3 - 12.34*torso_qz*hip_2*hip_3 + 2.202*torso_qz*hip_2*ankle_2 + 53.48*torso_qz^2*ankle_2 + 22.19*torso_qz^3
state_names: [torso_z, torso_qw, torso_qx, torso_qy, torso_qz, hip_1, ankle_1, hip_2, ankle_2, hip_3, ankle_3, hip_4, ankle_4, torso_vx, torso_vy, torso_vz, torso_wx, torso_wy, torso_wz, hip_1_vel, ankle_1_vel, hip_2_vel, ankle_2_vel, hip_3_vel, ankle_3_vel, hip_4_vel, ankle_4_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [1.4998319131721773, 1.499938732669537, 1.4981117702395685, 1.4989640223098266, 1.3263490849848387, 0.94954024356393973, 2.0141339541926073, 1.0242952487486872, 1.9838689722231071, 0.98942954131250627, 2.025964577256937, 1.0159753773067268, 2.0229663213870106, 12.376856777647273, 5.8548846025032448, 5.0256006576502985, 10.262950333495438, 10.098672023611346, 9.7807347790744625, 21.774563387033826, 20.799864837278864, 24.110011610693896, 18.248257496720534, 25.144465254694921, 24.084963491274397, 24.263328782430989, 20.715240802019302]
  low: [-1.4998319131721773, -1.499938732669537, -1.4981117702395685, -1.4989640223098266, -1.3263490849848387, -0.94954024356393973, -2.0141339541926073, -1.0242952487486872, -1.9838689722231071, -0.98942954131250627, -2.025964577256937, -1.0159753773067268, -2.0229663213870106, -12.376856777647273, -5.8548846025032448, -5.0256006576502985, -10.262950333495438, -10.098672023611346, -9.7807347790744625, -21.774563387033826, -20.799864837278864, -24.110011610693896, -18.248257496720534, -25.144465254694921, -24.084963491274397, -24.263328782430989, -20.715240802019302]
  high: [1.4998319131721773, 1.499938732669537, 1.4981117702395685, 1.4989640223098266, 1.3263490849848387, 0.94954024356393973, 2.0141339541926073, 1.0242952487486872, 1.9838689722231071, 0.98942954131250627, 2.025964577256937, 1.0159753773067268, 2.0229663213870106, 12.376856777647273, 5.8548846025032448, 5.0256006576502985, 10.262950333495438, 10.098672023611346, 9.7807347790744625, 21.774563387033826, 20.799864837278864, 24.110011610693896, 18.248257496720534, 25.144465254694921, 24.084963491274397, 24.263328782430989, 20.715240802019302]
terms:
  - expr: hip_4
    weight: 1.0570376017958216
    index: [11]
    power: [1]
  - expr: torso_vx
    weight: 146.77816743547569
    index: [13]
    power: [1]
  - expr: torso_wx
    weight: 0.24790236371103563
    index: [16]
    power: [1]
  - expr: hip_4*torso_vx
    weight: 11.051500713022266
    index: [11, 13]
    power: [1, 1]
  - expr: hip_4*torso_wx
    weight: -55.25238765044756
    index: [11, 16]
    power: [1, 1]
  - expr: torso_vx*torso_wx
    weight: 4.6653499896777344
    index: [13, 16]
    power: [1, 1]
  - expr: hip_4*torso_vx*torso_wx
    weight: -197.04434212178055
    index: [11, 13, 16]
    power: [1, 1, 1]
  - expr: torso_qx
    weight: 0.42182792272061692
    index: [2]
    power: [1]
  - expr: hip_4_vel
    weight: 0.40765896604894508
    index: [25]
    power: [1]
  - expr: torso_qx*torso_vx
    weight: 100.90105521973052
    index: [2, 13]
    power: [1, 1]
  - expr: torso_qx*hip_4_vel
    weight: 107.22003364010401
    index: [2, 25]
    power: [1, 1]
  - expr: torso_vx*hip_4_vel
    weight: -6.2048703687420987
    index: [13, 25]
    power: [1, 1]
  - expr: torso_qx*torso_vx*hip_4_vel
    weight: 1405.8249535691104
    index: [2, 13, 25]
    power: [1, 1, 1]
  - expr: torso_vx^2
    weight: 246.63597057560094
    index: [13]
    power: [2]
  - expr: hip_4*torso_vx^2
    weight: 20.334921733806166
    index: [11, 13]
    power: [1, 2]
  - expr: torso_qz
    weight: -35.932979016654926
    index: [4]
    power: [1]
  - expr: torso_qx*torso_qz
    weight: -12.642188759259209
    index: [2, 4]
    power: [1, 1]
  - expr: torso_qz*hip_4_vel
    weight: -3.9276104055024468
    index: [4, 25]
    power: [1, 1]
  - expr: torso_qx*torso_qz*hip_4_vel
    weight: -920.72231325113137
    index: [2, 4, 25]
    power: [1, 1, 1]
  - expr: torso_vx^3
    weight: 404.7731205468113
    index: [13]
    power: [3]
  - expr: torso_qz^2*hip_4
    weight: -3.2627654735209681
    index: [4, 11]
    power: [2, 1]
  - expr: torso_qz^2*hip_2
    weight: -10.426688210631829
    index: [4, 7]
    power: [2, 1]
  - expr: torso_qw*torso_qz*hip_2
    weight: 13.379116973496171
    index: [1, 4, 7]
    power: [1, 1, 1]
  - expr: torso_qz^2*hip_3
    weight: 17.309569842044933
    index: [4, 9]
    power: [2, 1]
  - expr: torso_qz*hip_2*hip_3
    weight: -12.336645913499195
    index: [4, 7, 9]
    power: [1, 1, 1]
  - expr: torso_qz*hip_2*ankle_2
    weight: 2.2019330091752791
    index: [4, 7, 8]
    power: [1, 1, 1]
  - expr: torso_qz^2*ankle_2
    weight: 53.477269494296692
    index: [4, 8]
    power: [2, 1]
  - expr: torso_qz^3
    weight: 22.186986854101956
    index: [4]
    power: [3]
