# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: strider/v2/strider.yaml
revision: 75
expression: 0.2279*back_hip + 0.06804*front_hip - 0.1482*rootz_vel - 7.56*back_hip*front_hip - 16.33*back_hip*rootz_vel - 11.22*front_hip*rootz_vel - 30.18*back_hip*front_hip*rootz_vel + 27.9*rootx_vel + 1.354*rooty_vel + 35.12*rootx_vel^2 - 57.22*rootx_vel*rooty_vel - 186.9*rootx_vel^2*rooty_vel
state_names: [rootz, rooty, back_hip, back_knee, front_hip, front_knee, rootx_vel, rootz_vel, rooty_vel, back_hip_vel, back_knee_vel, front_hip_vel, front_knee_vel]
normalizer:
  offset: [-0.212234913437403, -1.3261409973280347, -0.10900806179544431, -0.6244745120822226, -0.21235108845724193, -0.14640923146872864, 1.0629225655899424, -0.37715657384585999, 0.42368192628394752, -0.65699469325551973, 1.0418494028957639, -7.5456191651201578, -0.22202087457191055]
  scale: [0.70297034358839727, 2.8279434911460202, 1.7367469543697769, 1.1700020528841837, 1.7185374116215426, 1.9545003901293534, 4.3447473435603001, 4.3924391728009926, 12.003739321358839, 40.647176067366509, 49.611789018419046, 51.288505043178063, 47.719070661546823]
  low: [-0.91520525702580025, -4.1540844884740551, -1.8457550161652212, -1.7944765649664063, -1.9308885000787845, -2.100909621598082, -3.2818247779703578, -4.7695957466468526, -11.580057395074892, -41.304170760622029, -48.569939615523282, -58.834124208298221, -47.941091536118734]
  high: [0.49073543015099425, 1.5018024938179857, 1.6277388925743326, 0.54552754080196109, 1.5061863231643007, 1.8080911586606248, 5.4076699091502425, 4.0152825989551326, 12.427421247642787, 39.990181374110989, 50.65363842131481, 43.742885878057905, 47.497049786974912]
terms:
  - expr: back_hip
    weight: 0.2279081968121644
    index: [2]
    power: [1]
  - expr: front_hip
    weight: 0.068043990349761815
    index: [4]
    power: [1]
  - expr: rootz_vel
    weight: -0.14821287033728536
    index: [7]
    power: [1]
  - expr: back_hip*front_hip
    weight: -7.5596744406761491
    index: [2, 4]
    power: [1, 1]
  - expr: back_hip*rootz_vel
    weight: -16.329303093875509
    index: [2, 7]
    power: [1, 1]
  - expr: front_hip*rootz_vel
    weight: -11.216330049755305
    index: [4, 7]
    power: [1, 1]
  - expr: back_hip*front_hip*rootz_vel
    weight: -30.183179223280131
    index: [2, 4, 7]
    power: [1, 1, 1]
  - expr: rootx_vel
    weight: 27.900687605238989
    index: [6]
    power: [1]
  - expr: rooty_vel
    weight: 1.3535605033570093
    index: [8]
    power: [1]
  - expr: rootx_vel^2
    weight: 35.123957826453903
    index: [6]
    power: [2]
  - expr: rootx_vel*rooty_vel
    weight: -57.218980163706711
    index: [6, 8]
    power: [1, 1]
  - expr: rootx_vel^2*rooty_vel
    weight: -186.91978075470502
    index: [6, 8]
    power: [2, 1]
