# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: walker2d
revision: 75
expression: 98.82*rootz + 7.719*rooty - 82.39*thigh_joint - 15.13*leg_joint + 14.87*foot_joint - 92.75*thigh_left_joint - 12.51*leg_left_joint - 27.97*foot_left_joint + 213.3*rootx_vel + 5.184*rootz_vel + 1.407*rooty_vel + 0.485*thigh_joint_vel + 0.2094*leg_joint_vel + 1.642*foot_joint_vel + 0.7392*thigh_left_joint_vel + 0.9917*leg_left_joint_vel + 4.561*foot_left_joint_vel
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, thigh_left_joint, leg_left_joint, foot_left_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel, thigh_left_joint_vel, leg_left_joint_vel, foot_left_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.573169454330106, 14.765724217833821, 4.713362964303017, 4.5357150033486713, 2.5029704732412226, 4.6101144484248211, 4.5043263478999727, 2.3998778120086315, 15, 15, 15, 15, 15, 15, 15, 15, 15]
  low: [-2.573169454330106, -14.765724217833821, -4.713362964303017, -4.5357150033486713, -2.5029704732412226, -4.6101144484248211, -4.5043263478999727, -2.3998778120086315, -15, -15, -15, -15, -15, -15, -15, -15, -15]
  high: [2.573169454330106, 14.765724217833821, 4.713362964303017, 4.5357150033486713, 2.5029704732412226, 4.6101144484248211, 4.5043263478999727, 2.3998778120086315, 15, 15, 15, 15, 15, 15, 15, 15, 15]
terms:
  - expr: rootz
    weight: 98.820187038272806
    index: [0]
    power: [1]
  - expr: rooty
    weight: 7.7193728153106038
    index: [1]
    power: [1]
  - expr: thigh_joint
    weight: -82.386734286179575
    index: [2]
    power: [1]
  - expr: leg_joint
    weight: -15.128274215606757
    index: [3]
    power: [1]
  - expr: foot_joint
    weight: 14.86745159006569
    index: [4]
    power: [1]
  - expr: thigh_left_joint
    weight: -92.74622602846749
    index: [5]
    power: [1]
  - expr: leg_left_joint
    weight: -12.507188246730692
    index: [6]
    power: [1]
  - expr: foot_left_joint
    weight: -27.970155436468122
    index: [7]
    power: [1]
  - expr: rootx_vel
    weight: 213.32384254024882
    index: [8]
    power: [1]
  - expr: rootz_vel
    weight: 5.1844234831283273
    index: [9]
    power: [1]
  - expr: rooty_vel
    weight: 1.4066946955877528
    index: [10]
    power: [1]
  - expr: thigh_joint_vel
    weight: 0.48499255495160032
    index: [11]
    power: [1]
  - expr: leg_joint_vel
    weight: 0.20936077886625798
    index: [12]
    power: [1]
  - expr: foot_joint_vel
    weight: 1.6417822072815138
    index: [13]
    power: [1]
  - expr: thigh_left_joint_vel
    weight: 0.73918725260236251
    index: [14]
    power: [1]
  - expr: leg_left_joint_vel
    weight: 0.99165983648708178
    index: [15]
    power: [1]
  - expr: foot_left_joint_vel
    weight: 4.5609110534331077
    index: [16]
    power: [1]
