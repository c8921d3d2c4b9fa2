# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: walker2d
revision: 0
expression: -0.3476*foot_joint + 0.01399*foot_joint_vel + 0.01824*foot_joint*foot_joint_vel + 0.2998*foot_joint_vel^2 + 0.1611*foot_joint*foot_joint_vel^2 - 0.6075*rootz - 0.754*rooty - 0.5915*foot_left_joint - 1.457*rootz*rooty - 1.14*rootz*foot_left_joint + 0.7416*rooty*foot_left_joint + 1.455*rootz*rooty*foot_left_joint - 1.058*thigh_joint + 2.199*thigh_joint*foot_left_joint - 1.975*rootz*thigh_joint + 4.208*rootz*thigh_joint*foot_left_joint
state_names: [rootz, rooty, thigh_joint, leg_joint, foot_joint, thigh_left_joint, leg_left_joint, foot_left_joint, rootx_vel, rootz_vel, rooty_vel, thigh_joint_vel, leg_joint_vel, foot_joint_vel, thigh_left_joint_vel, leg_left_joint_vel, foot_left_joint_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [2.2083077192237619, 1.4964943453420059, 2.2920093419803491, 4.335701891176436, 2.2359221346784532, 4.0973381936988922, 4.2217611183818811, 2.1709241337177607, 10.202193064579458, 9.7282493917020325, 15, 15, 15, 15, 15, 15, 15]
  low: [-2.2083077192237619, -1.4964943453420059, -2.2920093419803491, -4.335701891176436, -2.2359221346784532, -4.0973381936988922, -4.2217611183818811, -2.1709241337177607, -10.202193064579458, -9.7282493917020325, -15, -15, -15, -15, -15, -15, -15]
  high: [2.2083077192237619, 1.4964943453420059, 2.2920093419803491, 4.335701891176436, 2.2359221346784532, 4.0973381936988922, 4.2217611183818811, 2.1709241337177607, 10.202193064579458, 9.7282493917020325, 15, 15, 15, 15, 15, 15, 15]
terms:
  - expr: foot_joint
    weight: -0.34756228226978958
    index: [4]
    power: [1]
  - expr: foot_joint_vel
    weight: 0.013986585512876966
    index: [13]
    power: [1]
  - expr: foot_joint*foot_joint_vel
    weight: 0.018242566362951695
    index: [4, 13]
    power: [1, 1]
  - expr: foot_joint_vel^2
    weight: 0.29984058160450694
    index: [13]
    power: [2]
  - expr: foot_joint*foot_joint_vel^2
    weight: 0.1610568181122235
    index: [4, 13]
    power: [1, 2]
  - expr: rootz
    weight: -0.60753635033448661
    index: [0]
    power: [1]
  - expr: rooty
    weight: -0.75396702383999314
    index: [1]
    power: [1]
  - expr: foot_left_joint
    weight: -0.59152649274194991
    index: [7]
    power: [1]
  - expr: rootz*rooty
    weight: -1.4574088039624737
    index: [0, 1]
    power: [1, 1]
  - expr: rootz*foot_left_joint
    weight: -1.1396741996666795
    index: [0, 7]
    power: [1, 1]
  - expr: rooty*foot_left_joint
    weight: 0.74161706251485249
    index: [1, 7]
    power: [1, 1]
  - expr: rootz*rooty*foot_left_joint
    weight: 1.4551171447958327
    index: [0, 1, 7]
    power: [1, 1, 1]
  - expr: thigh_joint
    weight: -1.0581379414917678
    index: [2]
    power: [1]
  - expr: thigh_joint*foot_left_joint
    weight: 2.1993668770830674
    index: [2, 7]
    power: [1, 1]
  - expr: rootz*thigh_joint
    weight: -1.975289590190207
    index: [0, 2]
    power: [1, 1]
  - expr: rootz*thigh_joint*foot_left_joint
    weight: 4.2082701782489265
    index: [0, 2, 7]
    power: [1, 1, 1]
selection:
  scores: [188.55264520843966, 361.27836152296373, 11.040283865815638, 406.24989722203298, 549.79566088800857, 464.68712997093888, 431.80981776968912, 476.96581148186391, 430.2226345133555, 471.94874423009418, 537.4320674189056, 541.66108879895035, 521.59019813276689, 534.18762819036931, 516.42526943737914, 533.64023997333913]
  expert_feature_expectations: [101.27675772493689, 41.652623272934648, -0.69696393685696667, 223.30219050488373, 20.022350748027947, 498.5558597666552, -155.53541412308658, -275.62092439211415, -80.48306135574785, -140.99643729215234, 50.058449556166707, 25.738169775676443, -291.21265865595075, 95.523298112612082, -150.19130625788196, 49.084663705838985]
  expert_mean_length: 965.60000000000002
  expectation: sum
  expectation_gamma: 0.98999999999999999
  candidates_evaluated: 1139
  mode: proposed
  feature_scale: [0.21068823191227093, 0.47056582820895498, 0.1010590277412832, 0.18342196967899796, 0.058721872453801456, 0.024782127979314658, 0.17005820065229377, 0.24112299852971544, 0.088064045313631586, 0.12563457287687022, 0.061280011735050002, 0.03188437735416149, 0.13001179605784161, 0.06309858236162745, 0.068355248756268597, 0.032760728622632171]
