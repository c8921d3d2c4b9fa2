# treward reward model: R(s) = sum_k weight_k * prod_j z[index_j]^power_j, z = (clip(s, low, high) - offset) / scale
task: half_cheetah
revision: 62
expression: 47.73*rootz - 3.021*bthigh + 64.05*rootx_vel + 8.891*rootz*bthigh - 166.4*rootz*rootx_vel - 4.381*bthigh*rootx_vel - 54.88*rootz*bthigh*rootx_vel - 5.035*rootz_vel - 0.7357*bthigh_vel - 58.22*rootz_vel*bthigh_vel + 1.605*ffoot_vel - 104.1*rootz_vel^2 - 274.4*rootx_vel*bthigh_vel*fshin_vel + 326.9*rootx_vel*fshin_vel^2 + 94.74*rootx_vel*bthigh_vel^2 + 139.3*fshin_vel^2 + 126*fthigh*rootx_vel^2 + 79.03*rootx_vel^3 + 135.5*ffoot*fshin_vel^2 - 317*fthigh*bthigh_vel*fshin_vel
state_names: [rootz, rooty, bthigh, bshin, bfoot, fthigh, fshin, ffoot, rootx_vel, rootz_vel, rooty_vel, bthigh_vel, bshin_vel, bfoot_vel, fthigh_vel, fshin_vel, ffoot_vel]
normalizer:
  offset: [0.070943022596999361, 0.44682389332532324, 0.091954265354529774, 0.025213242180398998, 0.16974140829665885, -0.10213939377823489, 0.024269548280734465, 0.039201414988823124, 2.968120018152721, 0.22233249521737175, 0.22078089009989732, -2.6272566609840275, 1.568113641235783, -2.5627877575921332, -0.56492157573140389, -0.60714532242490549, 2.0154743066586853]
  scale: [0.64809225454642494, 2.005177847068643, 1.1839921140070255, 1.2463220270421509, 1.1115105448659861, 1.4163709214636033, 1.5760971752464199, 0.97127912019840856, 7.801937204984366, 6.4578509445684906, 11.108208580865989, 31.391821930114642, 37.536651271914181, 34.983158018000026, 36.709312964506353, 41.187550402772246, 29.602019546641781]
  low: [-0.57714923194942558, -1.5583539537433198, -1.0920378486524958, -1.2211087848617519, -0.94176913656932726, -1.5185103152418382, -1.5518276269656854, -0.93207770520958544, -4.8338171868316451, -6.2355184493511189, -10.887427690766092, -34.019078591098669, -35.968537630678398, -37.545945775592159, -37.274234540237757, -41.794695725197151, -27.586545239983096]
  high: [0.7190352771434243, 2.4520017403939662, 1.2759463793615553, 1.2715352692225499, 1.281251953162645, 1.3142315276853684, 1.6003667235271544, 1.0104805351872317, 10.770057223137087, 6.6801834397858624, 11.328989470965887, 28.764565269130614, 39.104764913149964, 32.420370260407893, 36.144391388774949, 40.58040508034734, 31.617493853300466]
terms:
  - expr: rootz
    weight: 47.726003720458493
    index: [0]
    power: [1]
  - expr: bthigh
    weight: -3.0206566786576872
    index: [2]
    power: [1]
  - expr: rootx_vel
    weight: 64.054628332339263
    index: [8]
    power: [1]
  - expr: rootz*bthigh
    weight: 8.8912043857606147
    index: [0, 2]
    power: [1, 1]
  - expr: rootz*rootx_vel
    weight: -166.42177128944132
    index: [0, 8]
    power: [1, 1]
  - expr: bthigh*rootx_vel
    weight: -4.3806522590250943
    index: [2, 8]
    power: [1, 1]
  - expr: rootz*bthigh*rootx_vel
    weight: -54.879351581020096
    index: [0, 2, 8]
    power: [1, 1, 1]
  - expr: rootz_vel
    weight: -5.035444129321073
    index: [9]
    power: [1]
  - expr: bthigh_vel
    weight: -0.73565259334389377
    index: [11]
    power: [1]
  - expr: rootz_vel*bthigh_vel
    weight: -58.224150355130597
    index: [9, 11]
    power: [1, 1]
  - expr: ffoot_vel
    weight: 1.6053031344067412
    index: [16]
    power: [1]
  - expr: rootz_vel^2
    weight: -104.13688280946801
    index: [9]
    power: [2]
  - expr: rootx_vel*bthigh_vel*fshin_vel
    weight: -274.36047191165892
    index: [8, 11, 15]
    power: [1, 1, 1]
  - expr: rootx_vel*fshin_vel^2
    weight: 326.94322802173599
    index: [8, 15]
    power: [1, 2]
  - expr: rootx_vel*bthigh_vel^2
    weight: 94.740839379978382
    index: [8, 11]
    power: [1, 2]
  - expr: fshin_vel^2
    weight: 139.34117945409167
    index: [15]
    power: [2]
  - expr: fthigh*rootx_vel^2
    weight: 125.99068909405695
    index: [5, 8]
    power: [1, 2]
  - expr: rootx_vel^3
    weight: 79.0315636254238
    index: [8]
    power: [3]
  - expr: ffoot*fshin_vel^2
    weight: 135.49120290852065
    index: [7, 15]
    power: [1, 2]
  - expr: fthigh*bthigh_vel*fshin_vel
    weight: -316.98901965184342
    index: [5, 11, 15]
    power: [1, 1, 1]
