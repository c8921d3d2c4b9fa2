#pragma once
/// @file task.h
/// @brief MuJoCo locomotion tasks (Hopper, Walker2d, HalfCheetah, Ant) with Gymnasium-v4
///        semantics: observation layout, ground-truth reward, termination and reset noise.
///
/// ROS-free. See docs/tasks.md for the per-task tables (state names, reward, termination).
#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>
#include <Eigen/Core>

#include "treward/sim/model.h"

namespace treward::sim {

/// The task a tool or node uses when none is given.
inline constexpr const char* kDefaultTask = "half_cheetah";

/// How an environment runs its episodes (termination, length, model files), for any task.
struct EnvOptions {
  /// Terminate (and pay the healthy reward on every step) when the robot becomes unhealthy.
  /// With false the episode never terminates and the healthy reward is paid only while healthy.
  bool terminate_when_unhealthy = true;
  /// StepInfo::truncated becomes true on this step of an episode (<= 0: never truncate).
  int max_episode_steps = 1000;
  /// Directory holding the model files. Empty = search TREWARD_MODEL_DIR (environment), then
  /// the package directories of core::packageDirs() (see modelSearchPath()).
  std::string model_dir;
};

/// Result of one environment step (one frame-skipped step).
struct StepInfo {
  double reward = 0;          ///< forward_reward + healthy_reward - ctrl_cost
  double forward_reward = 0;  ///< forward_reward_weight * x_velocity
  double ctrl_cost = 0;       ///< ctrl_cost_weight * sum(clipped action^2), >= 0
  double healthy_reward = 0;  ///< healthy term (0 for HalfCheetah)
  double x_velocity = 0;      ///< (x_after - x_before) / dt
  double x_position = 0;      ///< x after the step
  bool terminated = false;    ///< unhealthy and terminate_when_unhealthy
  bool truncated = false;     ///< episodeStep() reached max_episode_steps
};

/// Which health rule a task uses (see docs/tasks.md).
enum class HealthRule {
  None,    ///< always healthy (HalfCheetah)
  Hopper,  ///< state_vector[2:] in (lo,hi), z in (z_lo,z_hi), angle in (a_lo,a_hi): strict
  Walker,  ///< z in (z_lo,z_hi), angle in (a_lo,a_hi): strict
  Ant      ///< all of qpos/qvel finite and z in [z_lo,z_hi]: closed
};

/// The constants of one task (Gymnasium v4 defaults): model, frame skip, reward weights,
/// health rule, reset noise. One row per task in src/sim/task.cpp's table.
struct TaskConstants {
  std::string name;         ///< "hopper", "walker2d", "half_cheetah", "ant"
  std::string model_file;   ///< e.g. "hopper.xml"
  int frame_skip = 1;       ///< mj_step calls per env step
  int obs_qpos_start = 1;   ///< observation = qpos[obs_qpos_start:], then qvel
  double obs_vel_clip = 0;  ///< > 0: qvel in the observation clipped to [-c, c]
  double forward_reward_weight = 1.0;
  double ctrl_cost_weight = 0.0;
  double healthy_reward = 0.0;  ///< 0 = the task has no healthy term
  std::string x_body;           ///< empty: x = qpos[0]; otherwise x = data.xpos of this body
  HealthRule health = HealthRule::None;
  int z_index = 1;      ///< qpos index of the height tested by the health rule
  int angle_index = 2;  ///< qpos index of the pitch tested by the health rule
  double z_lo = 0, z_hi = 0, angle_lo = 0, angle_hi = 0, state_lo = 0, state_hi = 0;
  double reset_noise_scale = 0;    ///< qpos += U(-s, s); qvel += U(-s, s) or s * N(0,1)
  bool qvel_noise_normal = false;  ///< true: qvel noise s * N(0,1); false: U(-s, s)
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
  /// @brief Create a task by name.
  /// @param name "hopper", "walker2d", "half_cheetah" or "ant"
  /// @param opts options; the model file is looked up with findModelFile()
  /// @throw std::invalid_argument for an unknown name (the message lists the valid names)
  /// @throw std::runtime_error when the model file is missing or invalid (names the file and
  ///        carries MuJoCo's message), or the model does not fit the task (sizes).
  static std::unique_ptr<Task> make(const std::string& name, const EnvOptions& opts = {});
  /// Valid task names, in a fixed order.
  static std::vector<std::string> names();
  /// @brief The constants of a task.
  /// @throw std::invalid_argument for an unknown name.
  static TaskConstants specFor(const std::string& name);

  /// @brief Task on an already loaded model (used by make() and clone()).
  /// @throw std::runtime_error if the model does not fit the spec.
  Task(TaskConstants spec, ModelPtr model, const EnvOptions& opts);
  ~Task();
  Task(const Task&) = delete;
  Task& operator=(const Task&) = delete;

  /// @brief A new Task sharing this task's compiled model, with its own mjData holding a copy
  ///        of the current simulation state, episode step and options.
  std::unique_ptr<Task> clone() const;

  const std::string& name() const { return spec_.name; }
  const TaskConstants& spec() const { return spec_; }
  int obsDim() const { return obs_dim_; }
  int actDim() const { return model_->nu; }
  /// Duration of one env step: timestep * frame_skip (s).
  double dt() const { return model_->opt.timestep * spec_.frame_skip; }
  int frameSkip() const { return spec_.frame_skip; }
  /// Name of every observation dimension, from the model's joint names (e.g. "rootz", "rooty",
  /// "thigh_joint", ..., "rootx_vel"; for a free joint the body name with _z, _qw, .., _vx, _wx).
  const std::vector<std::string>& stateNames() const { return state_names_; }
  /// Name of every action dimension: the joint each actuator drives.
  const std::vector<std::string>& actionNames() const { return action_names_; }
  const Eigen::VectorXd& actionLow() const { return act_low_; }
  const Eigen::VectorXd& actionHigh() const { return act_high_; }
  const EnvOptions& options() const { return opts_; }

  /// @brief Reset: qpos = qpos0 + noise, qvel = noise (see TaskConstants), mj_forward, step 0.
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
  /// Env steps since the last reset.
  int episodeStep() const { return episode_step_; }

  /// @brief Set qpos (nq values) and qvel (nv values) and run mj_forward. The episode step is
  ///        kept. Quaternions are normalised by MuJoCo.
  void setState(const double* qpos, const double* qvel);
  /// @brief Write the observation of the current state (obsDim() values).
  void observe(double* obs) const;
  /// Observation of the current state.
  Eigen::VectorXd observation() const;
  /// The x position the forward reward is computed from (qpos[0], or Ant's torso xpos).
  double xPosition() const;

  const mjModel* model() const { return model_.get(); }
  const mjData* data() const { return data_; }

 private:
  TaskConstants spec_;
  ModelPtr model_;
  mjData* data_ = nullptr;
  EnvOptions opts_;
  int obs_dim_ = 0;
  int x_body_id_ = -1;
  int episode_step_ = 0;
  std::vector<std::string> state_names_;
  std::vector<std::string> action_names_;
  Eigen::VectorXd act_low_, act_high_;
  std::vector<double> ctrl_;  // clipped action scratch
  std::mt19937_64 rng_;
};

}  // namespace treward::sim
