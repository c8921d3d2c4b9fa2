#pragma once
/// @file task.h
/// @brief A MuJoCo task defined by a task file's `robot:` section (sim/robot.h): observation,
///        ground-truth reward, health, termination and reset noise. The four paper tasks
///        (Hopper, Walker2d, HalfCheetah, Ant) are four shipped task files with Gymnasium-v4
///        semantics.
///
/// ROS-free. See docs/tasks.md for the paper tasks and docs/robots.md for a robot of your own.
#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>
#include <Eigen/Core>

#include "treward/sim/model.h"
#include "treward/sim/robot.h"

namespace treward::sim {

/// The task a tool or node uses when none is given.
inline constexpr const char* kDefaultTask = "half_cheetah";

/// How an environment runs its episodes (termination, length, model files), for any task.
struct EnvOptions {
  /// Terminate (and pay the healthy reward on every step) when the robot becomes unhealthy.
  /// With false the episode never terminates and the healthy reward is paid only while healthy.
  bool terminate_when_unhealthy = true;
  /// StepInfo::truncated becomes true on this step of an episode (0: never truncate; < 0: the
  /// robot's episode_steps, 1000 for the paper tasks).
  int max_episode_steps = -1;
  /// Directory holding the model file. Empty = the task file's own lookup (beside the task
  /// file, then TREWARD_MODEL_DIR, then the package directories; see RobotSpec::fromYaml()).
  std::string model_dir;
};

/// Result of one environment step (one frame-skipped step).
struct StepInfo {
  double reward = 0;          ///< forward_reward + healthy_reward - ctrl_cost + terms_reward (0 without a ground truth)
  double forward_reward = 0;  ///< forward_weight * x_velocity
  double ctrl_cost = 0;       ///< ctrl_cost_weight * sum(clipped action^2), >= 0
  double healthy_reward = 0;  ///< healthy term (0 for HalfCheetah)
  double terms_reward = 0;    ///< the ground truth's named terms on the post-step state
  double x_velocity = 0;      ///< (x_after - x_before) / dt
  double x_position = 0;      ///< x after the step
  bool terminated = false;    ///< unhealthy and terminate_when_unhealthy
  bool truncated = false;     ///< episodeStep() reached max_episode_steps
};

/// @brief One MuJoCo task with Gymnasium-v4 step/reset semantics.
///
/// Differences from Gymnasium, on purpose: the action is clipped to the control range before
/// use and the control cost is computed from the clipped action (Gymnasium uses the raw one;
/// identical whenever the action lies in [-1, 1]); NaN/Inf actions are rejected. Reset noise
/// comes from a std::mt19937_64 seeded by reset(seed) (values differ from numpy's PCG64 but
/// follow the same distributions), so trajectories are bit-reproducible per seed.
/// Not thread-safe; use one Task per thread (VecEnv does).
class Task {
 public:
  /// @brief Create a task from its task file.
  /// @param task a shipped task name ("hopper", "walker2d", "half_cheetah", "ant": its
  ///        config/tasks/<task>.yaml) or the path of a task file with a `robot:` section
  /// @param opts options
  /// @throw std::invalid_argument for an unknown task (the message lists the shipped names) or
  ///        a bad task file (names the file and the key)
  /// @throw std::runtime_error when the model file is missing or invalid (names the file and
  ///        carries MuJoCo's message), or the model does not fit the task file (names the entry).
  static std::unique_ptr<Task> make(const std::string& task, const EnvOptions& opts = {});
  /// @brief Create a task of a robot already resolved (sim::ResolvedTask::robot); throws as
  ///        the above for the model.
  static std::unique_ptr<Task> make(std::shared_ptr<const RobotSpec> robot, const EnvOptions& opts = {});
  /// The shipped task names (config/tasks/*.yaml), sorted.
  static std::vector<std::string> names();

  /// @brief Task on an already compiled model (used by make() and clone()).
  /// @throw std::invalid_argument if the task file names an entry, body or keyframe the model
  ///        lacks, or its control rate does not divide the model's timestep.
  Task(std::shared_ptr<const RobotSpec> spec, ModelPtr model, const EnvOptions& opts);
  ~Task();
  Task(const Task&) = delete;
  Task& operator=(const Task&) = delete;

  /// @brief A new Task sharing this task's compiled model, with its own mjData holding a copy
  ///        of the current simulation state, episode step and options.
  std::unique_ptr<Task> clone() const;

  const std::string& name() const { return spec_->name; }
  const RobotSpec& spec() const { return *spec_; }
  /// True when the task file gives a ground-truth reward (StepInfo::reward is 0 otherwise).
  bool hasGroundTruth() const { return spec_->has_ground_truth; }
  int obsDim() const { return obs_dim_; }
  int actDim() const { return model_->nu; }
  /// Duration of one env step: timestep * frame_skip (s).
  double dt() const { return model_->opt.timestep * frame_skip_; }
  int frameSkip() const { return frame_skip_; }
  /// Name of every observation dimension, from the model's joint names (e.g. "rootz", "rooty",
  /// "thigh_joint", ..., "rootx_vel"; for a free joint the body name with _z, _qw, .., _vx, _wx).
  const std::vector<std::string>& stateNames() const { return state_names_; }
  /// qpos index of each observed position, then (after them in the observation) the qvel index
  /// of each observed velocity.
  const std::vector<int>& observedQpos() const { return obs_qpos_; }
  const std::vector<int>& observedQvel() const { return obs_qvel_; }
  /// @brief The base body: robot.bag.base_frames.child (or robot.bag.base_pose.body) when the
  ///        model has such a body, else the
  ///        body of the model's first joint when that is a free or slide joint; -1 = a fixed
  ///        base. Its pose is what a bag gives through tf or odometry.
  int baseBody() const { return base_body_; }
  /// Joints of the base body and of its ancestors (the base's degrees of freedom).
  const std::vector<int>& baseJoints() const { return base_joints_; }
  /// @brief Observation dimensions of the base's horizontal velocity: the observed velocity of
  ///        each base slide joint whose axis is horizontal at the reset pose (|axis z| < 0.5),
  ///        and a free base's world vx, vy. Empty for a fixed base or one whose horizontal
  ///        velocity is not observed. What the verdict measures the base's travel by
  ///        (core::VerdictOptions::travel_states); no ground truth enters it.
  const std::vector<int>& baseTravelStates() const { return base_travel_states_; }
  /// Hinge and slide joints that are not base joints: what a robot's /joint_states names.
  const std::vector<int>& jointStateJoints() const { return joint_state_joints_; }
  /// Name of every action dimension: the joint each actuator drives.
  const std::vector<std::string>& actionNames() const { return action_names_; }
  const Eigen::VectorXd& actionLow() const { return act_low_; }
  const Eigen::VectorXd& actionHigh() const { return act_high_; }
  const EnvOptions& options() const { return opts_; }

  /// @brief Reset: qpos = qpos0 (or the keyframe's) + noise, qvel = noise (see RobotSpec),
  ///        mj_forward, step 0.
  /// @param seed seeds the task's RNG; the same seed gives a bit-identical reset
  /// @param obs output, obsDim() values (may be nullptr)
  void reset(uint64_t seed, double* obs);
  /// @brief Reset to qpos0 and zero qvel without noise (as used by the sanity rollouts).
  /// @param obs output, obsDim() values (may be nullptr)
  void resetWithoutNoise(double* obs);
  /// @brief Advance one env step (frame_skip substeps) with @p action.
  /// @param action actDim() values; clipped to [actionLow, actionHigh]
  /// @param obs output, obsDim() values of the post-step observation (may be nullptr)
  /// @return reward terms and episode flags
  /// @throw std::invalid_argument if an action value is NaN or infinite (names the index);
  ///        the state is then unchanged.
  StepInfo step(const double* action, double* obs);

  void setTerminateWhenUnhealthy(bool on) { opts_.terminate_when_unhealthy = on; }
  bool terminateWhenUnhealthy() const { return opts_.terminate_when_unhealthy; }
  /// Health rule of the task evaluated on the current state.
  bool isHealthy() const;
  /// @brief The health rule evaluated on an observation (obsDim() values, e.g. a state of a
  ///        demo) instead of the simulation's state; the current state is not changed. Bounds
  ///        on velocities see the observation's (clipped) values.
  /// @throw std::invalid_argument when a bound's entry is not observed (its name, and that the
  ///        observation would need it)
  bool isHealthyObservation(const double* obs) const;
  /// Env steps since the last reset.
  int episodeStep() const { return episode_step_; }

  /// @brief Set qpos (nq values) and qvel (nv values) and run mj_forward. The episode step is
  ///        kept. Quaternions are normalised by MuJoCo.
  void setState(const double* qpos, const double* qvel);
  /// @brief Set the observed entries of the state from an observation (obsDim() values); the
  ///        entries it does not observe keep their current values. mj_forward runs.
  void setStateFromObservation(const double* obs);
  /// @brief Write the observation of the current state (obsDim() values).
  void observe(double* obs) const;
  /// Observation of the current state.
  Eigen::VectorXd observation() const;
  /// The x position the forward reward is computed from (the forward joint's qpos, or the
  /// forward body's xpos; 0 without one).
  double xPosition() const;

  const mjModel* model() const { return model_.get(); }
  /// The simulation data. After step(), its body poses (xpos, xquat) are those MuJoCo computed
  /// before the last substep's integration, as Gymnasium reads them; see kinematics().
  const mjData* data() const { return data_; }
  /// @brief Scratch data whose body poses are computed from the current qpos (mj_kinematics):
  ///        the pose a robot's tf would report for this state. Valid until the next call.
  const mjData* kinematics() const;

 private:
  /// One compiled health bound or term factor: a qpos (or qvel) index.
  struct Entry {
    bool velocity = false;
    int index = 0;
  };
  struct Bound {
    Entry entry;
    double low, high;
    bool closed;
    int obs_index = -1;  ///< the entry's place in the observation; -1 = not observed
    bool contains(double v) const { return closed ? v >= low && v <= high : v > low && v < high; }
  };
  struct Term {
    std::vector<std::pair<Entry, int>> factors;  // entry, power
    double weight;
  };
  double value(const Entry& e) const { return e.velocity ? data_->qvel[e.index] : data_->qpos[e.index]; }
  /// The qpos / qvel entry named @p name; throws invalid_argument naming @p where and the names.
  Entry entryNamed(const std::string& name, const std::string& where) const;

  std::shared_ptr<const RobotSpec> spec_;
  ModelPtr model_;
  mjData* data_ = nullptr;
  EnvOptions opts_;
  int frame_skip_ = 1;
  int obs_dim_ = 0;
  int x_body_id_ = -1;
  int x_qpos_ = -1;
  int keyframe_ = -1;
  bool terminate_ = true;
  std::vector<int> obs_qpos_, obs_qvel_;
  int base_body_ = -1;
  std::vector<int> base_joints_, joint_state_joints_;
  std::vector<int> base_travel_states_;
  std::vector<Bound> bounds_;
  std::vector<Term> terms_;
  std::vector<std::string> qpos_names_, qvel_names_;
  int episode_step_ = 0;
  std::vector<std::string> state_names_;
  std::vector<std::string> action_names_;
  Eigen::VectorXd act_low_, act_high_;
  std::vector<double> ctrl_;  // clipped action scratch
  mutable std::shared_ptr<mjData> scratch_;  // kinematics()
  std::mt19937_64 rng_;
};

}  // namespace treward::sim
