# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: ant
revision: 75
expression: 16.33*hip_1 + 0.04182*torso_vz - 0.675*torso_wx - 8.172*hip_1*torso_vz - 6.841*hip_1*torso_wx + 59.02*torso_vz*torso_wx + 82.46*hip_1*torso_vz*torso_wx + 0.09062*torso_wy + 0.1578*hip_2_vel - 0.3853*hip_3_vel - 62.08*torso_wy*hip_2_vel + 16.61*torso_wy*hip_3_vel + 59.61*hip_2_vel*hip_3_vel - 219.7*torso_wy*hip_2_vel*hip_3_vel + 55.63*torso_wx^2 - 33.19*torso_vz*torso_wx^2 - 12.32*ankle_1 + 3.296*ankle_1*torso_vz - 29.64*ankle_1*torso_wx + 71.24*ankle_1*torso_vz*torso_wx - 11.36*torso_qx*hip_1_vel*ankle_2_vel - 62.18*torso_qy*hip_1_vel*ankle_2_vel - 0.8309*torso_qw*ankle_1*hip_2 - 4.437*torso_qw*hip_2*hip_3 + 1.42*torso_qw*ankle_3*hip_4 - 4.087*torso_qw*hip_4*ankle_4 - 1.346*torso_qw*ankle_1*hip_4 - 6.349*torso_qw*ankle_2*hip_4
state_names: [torso_z, torso_qw, torso_qx, torso_qy, torso_qz, hip_1, ankle_1, hip_2, ankle_2, hip_3, ankle_3, hip_4, ankle_4, torso_vx, torso_vy, torso_vz, torso_wx, torso_wy, torso_wz, hip_1_vel, ankle_1_vel, hip_2_vel, ankle_2_vel, hip_3_vel, ankle_3_vel, hip_4_vel, ankle_4_vel]
normalizer:
  offset: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  scale: [1.4983501741751379, 1.4999085012396538, 1.49665575365972, 1.4979431737511661, 1.4955554296162961, 0.98724247992592651, 2.0156092826234957, 0.99980981535756885, 2.0032481830051658, 0.97960633471674818, 2.0411823471448951, 1.0086319219340854, 2.0349291482704608, 12.144306155890025, 6.1774390627260942, 5.0055710894012595, 11.745396505697977, 9.9157069315876836, 10.588031821859616, 19.918337000512526, 20.82630808330287, 24.174322294938364, 18.3553817193344, 23.757004486914731, 23.35643405926772, 24.233489204253637, 19.172875152933134]
  low: [-1.4983501741751379, -1.4999085012396538, -1.49665575365972, -1.4979431737511661, -1.4955554296162961, -0.98724247992592651, -2.0156092826234957, -0.99980981535756885, -2.0032481830051658, -0.97960633471674818, -2.0411823471448951, -1.0086319219340854, -2.0349291482704608, -12.144306155890025, -6.1774390627260942, -5.0055710894012595, -11.745396505697977, -9.9157069315876836, -10.588031821859616, -19.918337000512526, -20.82630808330287, -24.174322294938364, -18.3553817193344, -23.757004486914731, -23.35643405926772, -24.233489204253637, -19.172875152933134]
  high: [1.4983501741751379, 1.4999085012396538, 1.49665575365972, 1.4979431737511661, 1.4955554296162961, 0.98724247992592651, 2.0156092826234957, 0.99980981535756885, 2.0032481830051658, 0.97960633471674818, 2.0411823471448951, 1.0086319219340854, 2.0349291482704608, 12.144306155890025, 6.1774390627260942, 5.0055710894012595, 11.745396505697977, 9.9157069315876836, 10.588031821859616, 19.918337000512526, 20.82630808330287, 24.174322294938364, 18.3553817193344, 23.757004486914731, 23.35643405926772, 24.233489204253637, 19.172875152933134]
terms:
  - expr: hip_1
    weight: 16.329207461473725
    index: [5]
    power: [1]
  - expr: torso_vz
    weight: 0.041816294249364526
    index: [15]
    power: [1]
  - expr: torso_wx
    weight: -0.6749585243042342
    index: [16]
    power: [1]
  - expr: hip_1*torso_vz
    weight: -8.172332032298133
    index: [5, 15]
    power: [1, 1]
  - expr: hip_1*torso_wx
    weight: -6.8410068341729673
    index: [5, 16]
    power: [1, 1]
  - expr: torso_vz*torso_wx
    weight: 59.022998073723592
    index: [15, 16]
    power: [1, 1]
  - expr: hip_1*torso_vz*torso_wx
    weight: 82.459961740522047
    index: [5, 15, 16]
    power: [1, 1, 1]
  - expr: torso_wy
    weight: 0.090615817383566971
    index: [17]
    power: [1]
  - expr: hip_2_vel
    weight: 0.15779597402442788
    index: [21]
    power: [1]
  - expr: hip_3_vel
    weight: -0.38529267292080932
    index: [23]
    power: [1]
  - expr: torso_wy*hip_2_vel
    weight: -62.078031771217269
    index: [17, 21]
    power: [1, 1]
  - expr: torso_wy*hip_3_vel
    weight: 16.606712675349325
    index: [17, 23]
    power: [1, 1]
  - expr: hip_2_vel*hip_3_vel
    weight: 59.61280170107662
    index: [21, 23]
    power: [1, 1]
  - expr: torso_wy*hip_2_vel*hip_3_vel
    weight: -219.67405495328373
    index: [17, 21, 23]
    power: [1, 1, 1]
  - expr: torso_wx^2
    weight: 55.63352675479193
    index: [16]
    power: [2]
  - expr: torso_vz*torso_wx^2
    weight: -33.190538092197265
    index: [15, 16]
    power: [1, 2]
  - expr: ankle_1
    weight: -12.324237363390978
    index: [6]
    power: [1]
  - expr: ankle_1*torso_vz
    weight: 3.2959454740547485
    index: [6, 15]
    power: [1, 1]
  - expr: ankle_1*torso_wx
    weight: -29.637180285519335
    index: [6, 16]
    power: [1, 1]
  - expr: ankle_1*torso_vz*torso_wx
    weight: 71.243532336689
    index: [6, 15, 16]
    power: [1, 1, 1]
  - expr: torso_qx*hip_1_vel*ankle_2_vel
    weight: -11.360522435970989
    index: [2, 19, 22]
    power: [1, 1, 1]
  - expr: torso_qy*hip_1_vel*ankle_2_vel
    weight: -62.18247372209585
    index: [3, 19, 22]
    power: [1, 1, 1]
  - expr: torso_qw*ankle_1*hip_2
    weight: -0.83087606468038289
    index: [1, 6, 7]
    power: [1, 1, 1]
  - expr: torso_qw*hip_2*hip_3
    weight: -4.436691665646662
    index: [1, 7, 9]
    power: [1, 1, 1]
  - expr: torso_qw*ankle_3*hip_4
    weight: 1.4195245053847396
    index: [1, 10, 11]
    power: [1, 1, 1]
  - expr: torso_qw*hip_4*ankle_4
    weight: -4.0869139936924643
    index: [1, 11, 12]
    power: [1, 1, 1]
  - expr: torso_qw*ankle_1*hip_4
    weight: -1.346272134116167
    index: [1, 6, 11]
    power: [1, 1, 1]
  - expr: torso_qw*ankle_2*hip_4
    weight: -6.3494653682502431
    index: [1, 8, 11]
    power: [1, 1, 1]
