# treward task file template: every key a task file may hold, at its default value.
#
# A task file (config/tasks/<task>.yaml, or any file given as config:= / --config) holds
# everything about one task: its state names, its feature selection, and the IRL and SAC
# settings the task needs whatever the budget. A key left out keeps the default shown here (the
# shipped recipe); an unknown key is an error naming the file and the key. The shipped task
# files list only what differs from these defaults. Profiles (config/profiles/) hold budgets.
# More on each key: docs/selection.md ("Configuration") and docs/irl.md ("Profiles").

# The robot (docs/robots.md): its model and everything a simulation of it needs. Every task
# file has one; the four paper tasks' are in config/tasks/*.yaml. Names of state entries: a hinge
# or slide joint's position is its joint name, its velocity <joint>_vel; a free joint's pose is
# <body>_x, _y, _z, _qw, _qx, _qy, _qz and its twist <body>_vx, _vy, _vz, _wx, _wy, _wz.
robot:
  name: ""                   # the task's name in logs and run directories; "" = this file's stem
  model: ""                  # required: an MJCF (.xml) or a URDF (.urdf) file, found beside this
                             # file, as package://<pkg>/<path> (ROS_PACKAGE_PATH), as an absolute
                             # path, or in the model search path (TREWARD_MODEL_DIR, models/);
                             # or param:/robot_description: the URDF on the parameter server (the
                             # nodes read it; the offline treward takes --robot-description FILE;
                             # a run directory keeps it as robot_description.urdf)
  urdf:                      # what a URDF cannot say (MuJoCo compiles the URDF, treward adds these)
    actuators: []            # required for a URDF: [{joint: J, type: motor | position,
                             # gear: 1 (motor), kp: (position, > 0), ctrl_range: [-1, 1]}, ...]
    floor: true              # add a ground plane at z = 0
    timestep: 0              # simulation timestep (s); 0 = MuJoCo's 0.002
    joint_damping: 0         # damping of every joint that has none of its own
    joint_armature: 0        # armature of every joint
    base: fixed              # the root link's joint to the world, which a legged robot's URDF
                             # does not state: fixed (the URDF as written) | floating (a free
                             # joint named after the root link: <link>_z, _qw.., _vx.. entries) |
                             # planar (slides rootx, rootz and hinge rooty: the x-z plane)
    base_height: 0           # floating / planar: the root link's start height (m) above the floor
                             # Meshes: package://, file:// and relative collision meshes are
                             # resolved (ROS_PACKAGE_PATH); STL, OBJ, MSH are used as they are, a
                             # COLLADA (.dae) collision is refused with the conversion command;
                             # <visual> elements are left out (physics needs none)
  frame_skip: 1              # simulation steps per control step; or instead:
  # control_rate: 20         # Hz; must be a whole number of timesteps (the error names both)
  episode_steps: 1000        # control steps of an episode (the default of sac.max_episode_steps
                             # and of evaluate's episodes)
  observation:               # the state the reward sees, by name
    positions: []            # position entries in order; empty = every one but a free joint's x, y
    velocities: []           # velocity entries in order; empty = every one
    exclude: []              # entries removed from the defaults (e.g. [rootx] for a planar robot)
    velocity_clip: 0         # > 0: observed velocities clipped to [-c, c]
  health:                    # when the robot is unhealthy (no bounds and finite false: never)
    terminate: true          # an unhealthy state ends the episode (sac.terminate_when_unhealthy
                             # can still switch termination off)
    finite: false            # unhealthy when any position or velocity is NaN or infinite
    bounds: []               # [{entries: [names or shell patterns, e.g. "*_vel"], except: [],
                             # low: -inf, high: inf, closed: false (strict)}, ...]
    demos: keep              # keep | drop: leave out the expert demos in which the robot becomes
                             # unhealthy (checked on their states: bounded entries must be observed)
  reset:
    keyframe: ""             # start from this model keyframe; "" = qpos0
    noise: 0                 # every position += U(-s, s); every velocity += noise below
    velocity_noise: uniform  # uniform: U(-s, s) | normal: s N(0, 1)
    # demos: 0.5             # share of learning episodes that start from a state of the demos
                             # instead, in [0, 1]: the task file's irl.expert_reset_prob (not
                             # given: the profile's)
  ground_truth:              # optional: the true reward, for train-expert, evaluate's return and
                             # the correlation. Without it, evaluate reports W1 and the
                             # feature-expectation gap only. reward = forward_weight * x velocity
                             # + healthy_reward - ctrl_cost_weight |a|^2 + sum of the terms
    forward: {}              # {body: B} (its frame's x) or {joint: J} (a slide joint's position)
    forward_weight: 1.0
    ctrl_cost_weight: 0
    healthy_reward: 0        # paid while healthy (or on every step when unhealthy terminates)
    terms: []                # [{monomial: "rooty^2", weight: -0.5}, ...] of raw named entries
  bag:                       # a bag of the robot's own topics (when it has no treward/State topic)
    joint_states: /joint_states  # sensor_msgs/JointState: the hinge and slide joints by name
    odometry: ""             # nav_msgs/Odometry of the base (pose and twist), or instead:
    base_pose: ""            # a motion-capture topic of the base in the world frame
                             # (geometry_msgs/PoseStamped or TransformStamped), or
                             # {topic: /mocap/robot, body: <base body>}; or instead:
    base_frames: {}          # {parent: world, child: <base body>}: the base pose from /tf (and
                             # /tf_static: the whole chain is looked up)
    ignore_joints: []        # joint-state names that are not the model's (others are ignored
                             # with a warning)

state_names: []              # one name per state dimension, in the message's order; empty: the
                             # names in the bag, else s0, s1, ...

selection:
  preset: recipe             # the starting values: recipe (the defaults below, the shipped
                             # recipe) | paper (the paper's text: normalizer zscore, heredity none,
                             # labels joint, init_weights uniform); the keys below override it
  mode: proposed             # proposed (F-test ranking, the paper) | baselines: linear (every state
                             # dimension), random (num_features random candidates), manual (below)
  manual: []                 # monomials by state name, e.g. [rootx_vel, rooty^2]; used only by
                             # mode: manual (treward select/learn --mode manual)
  max_degree: 3              # candidates: all monomials of degree 1..max_degree (1-8)
  num_features: 12           # k, the number of terms (>= 1). Paper: 12 (HalfCheetah, Hopper),
                             # 16 (Walker2d), 20 (Ant)
  normalizer: box            # zscore (zero mean, unit std; the paper) | minmax (to [-1, 1]) |
                             # box: every state dimension clipped to a box and mapped to [-1, 1],
                             # so every monomial stays in [-1, 1]; the box is part of the reward
                             # model. Authors' code: minmax for selection, a clip box for the reward
  box:                       # used by normalizer: box
    low: []                  # box bounds in state units, one per dimension; empty: fitted on the
    high: []                 # expert + non-expert states. `treward box --task half_cheetah`
                             # prints the authors'-style box from random-action rollouts
    margin: 1.5              # fitted box: half width x margin about its centre (>= 1)
    symmetric: true          # true: the fitted box is centred on 0 (h = margin x max |s|), so
                             # z = 0 is s = 0; false: centred on the states' midrange
  ranking:                   # how the proposed mode turns F-scores into terms
    heredity: strong         # strong: a product enters with all its divisors (x*y^2 brings x, y,
                             # x*y, y^2); none: plain top k (the paper)
    max_correlation: 1.0     # skip a candidate correlated (|r|, over trajectories) above this
                             # with a chosen one; (0, 1], 1 = off
    expectation: same        # the expectations the ranking uses: same (as expectation: below) |
                             # sum | mean | discounted; mean ranks on per-state means
  expectation: sum           # feature expectation per trajectory: sum (the paper) | mean |
                             # discounted (authors' code). The IRL's mu_a uses the same
  gamma: 0.99                # discount of 'discounted' (divided by the number of states), (0, 1]
  labels: marginal           # marginal: sum_t log P(s_t) (authors' code); joint: the paper's
                             # log P(s1) + sum [log P(s_t,s_t+1) - log P(s_t)] (docs/selection.md)
  kde:
    bandwidth: scott         # scott | silverman | a number > 0; authors' code: silverman
    convention: scipy        # scipy: factor^2 x data covariance; sklearn: scalar h (authors' code)
    max_reference_points: 0  # 0 = exact over all states; N = subsample N reference points
    leave_one_out: false     # true: score each trajectory by a KDE of the other trajectories
                             # (removes the own-kernel dominance); false: all trajectories
  noise:                     # labels of non-expert trajectories
    mode: paper              # paper: uniform in [min, percentile] of expert labels; code: [min, 1.1*min]
    percentile: 10           # upper bound of mode paper, in (0, 100]
    num_trajectories: -1     # -1 = all non-expert trajectories given, else a count; authors' code: 0
  stability:                 # cross-validated ranking; off by default (the paper only mentions
                             # cross-validation); authors' code: on, 10-fold shuffled, seed 42
    enabled: false
    folds: 10                # >= 2
    seed: 42
    threshold: 0.6           # a candidate counts in a fold when F / the fold's max F exceeds this;
                             # authors' code: 0.6 (HalfCheetah, Ant), 0.3 (Walker2d)
  bootstrap:                 # stability of the selected set: the ranked trajectories resampled
                             # with replacement (experts and non-experts apart), the ranking
                             # rerun on each; each term's selection frequency goes into
                             # selection.yaml and the progress output
    resamples: 100           # 0 = off; up to 100000
    seed: 0                  # the resampling stream
    warn_below: 0.5          # warn about a selected term chosen in fewer resamples than this, [0, 1]
    prefer: false            # true: rank candidates by selection frequency first (then F), so the
                             # selected set is the stable one; false: measure and report only
  drop_top_outliers: 0       # drop N expert trajectories at one end of the label order before
                             # ranking (>= 0, 0 = off); authors' code: 20 on Walker2d and Ant
  drop_top_fraction: 0.0     # the same as a share of the experts given, round(f x n), in [0, 1),
                             # 0 = off; not together with drop_top_outliers
  drop_side: highest         # which end drop_top_* drops: highest | lowest (authors' code:
                             # highest on Walker2d, lowest on Ant)
  seed: 0                    # noise labels, initial weights, KDE subsampling
  init_weights: informed     # informed: one feature-matching step from the non-expert states
                             # (needs non-expert trajectories); uniform: Unif[-1, 1] (paper and
                             # code); or a list of num_features numbers
  init_gap: 2.0              # informed: expert minus non-expert reward per state (> 0)
  threads: 0                 # 0 = all cores; results do not depend on it

# The task's IRL and SAC settings: any key of a profile's irl: and sac: sections
# (docs/irl.md). They override the profile's, and a profile's tasks.<task>: block overrides
# them. Empty here: the profile decides.
irl: {}
sac: {}

# Feature induction during IRL (docs/irl.md, "Feature induction"): every `every` iterations
# from `start` on, while the verdict says the learner does not do what the demos do, each
# degree <= max_degree monomial of the normalised state gets its gap between the demos and the
# learner's latest rollouts; the largest |gap| >= min_gap not yet in the reward join it at
# weight 0, each as simple as the states allow. A profile may set the same section;
# induction.yaml in the run directory lists what was added and why.
induction:
  every: 5                   # iterations between inductions (>= 0); 0 = off: the selection's
                             # terms only (the paper)
  start: 10                  # first iteration that may induce (>= 1)
  per_step: 2                # most terms added at one induction (>= 1)
  min_gap: 1.0               # smallest |gap| that adds a term (>= 0), in the gap's std units
  max_added: 8               # most terms added over the run (>= 0)
  max_terms: 32              # the reward never holds more terms (>= 1)
  gap: gain                  # expert_std: per-state means over the expert's per-state std |
                             # pooled_std: over the std of expert and learner states together |
                             # trajectory: mu_e - mu_a with the IRL's own expectation, over the
                             # spread of mu_e across the demos (sees episodes that end early) |
                             # gain: over the learner's per-state std, the square root of twice
                             # the Della Pietra gain (a speed the learner lacks gains most)
  max_degree: 3              # the candidates' largest degree (1-5), the selection's 3
  max_correlation: 0.95      # (0, 1]: a candidate correlated at |r| >= this (over the demos'
                             # and the learner's states) with a monomial of some of its factors
                             # is added as that simpler term (torso_vx, not torso_qw^2*torso_vx,
                             # when qw is nearly constant); one correlated so with a term the
                             # reward holds is skipped as a near-copy
  only_while_failing: true   # induce only at iterations whose rollouts the verdict judges "does
                             # not do what the demos do" (docs/evaluation.md, "The verdict");
                             # false: at every scheduled iteration
