/// @file task.cpp
/// @brief Gymnasium-v4 semantics of the four locomotion tasks.
#include "treward/sim/task.h"

#include "treward/core/random.h"
#include "treward/core/strings.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace treward::sim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

using core::unitDouble;

/// Uniform in [lo, hi).
double uniform(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * unitDouble(rng);
}

/// Standard normal by Box-Muller (one value per two uniforms; no cached state).
double standardNormal(std::mt19937_64& rng) {
  const double u1 = 1.0 - unitDouble(rng);  // (0, 1]
  const double u2 = unitDouble(rng);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

std::string nameOf(const mjModel* m, mjtObj type, int id) {
  const char* n = mj_id2name(m, type, id);
  return n ? std::string(n) : std::string();
}

/// Names of qpos and qvel entries built from the model's joint (or body) names.
void coordinateNames(const mjModel* m, std::vector<std::string>& qpos_names,
                     std::vector<std::string>& qvel_names) {
  qpos_names.assign(m->nq, "");
  qvel_names.assign(m->nv, "");
  for (int j = 0; j < m->njnt; ++j) {
    std::string jn = nameOf(m, mjOBJ_JOINT, j);
    if (jn.empty()) jn = "joint" + std::to_string(j);
    const int qa = m->jnt_qposadr[j];
    const int va = m->jnt_dofadr[j];
    switch (m->jnt_type[j]) {
      case mjJNT_FREE: {
        std::string bn = nameOf(m, mjOBJ_BODY, m->jnt_bodyid[j]);
        if (bn.empty()) bn = jn;
        const char* qs[] = {"_x", "_y", "_z", "_qw", "_qx", "_qy", "_qz"};
        const char* vs[] = {"_vx", "_vy", "_vz", "_wx", "_wy", "_wz"};
        for (int k = 0; k < 7; ++k) qpos_names[qa + k] = bn + qs[k];
        for (int k = 0; k < 6; ++k) qvel_names[va + k] = bn + vs[k];
        break;
      }
      case mjJNT_BALL: {
        const char* qs[] = {"_qw", "_qx", "_qy", "_qz"};
        const char* vs[] = {"_wx", "_wy", "_wz"};
        for (int k = 0; k < 4; ++k) qpos_names[qa + k] = jn + qs[k];
        for (int k = 0; k < 3; ++k) qvel_names[va + k] = jn + vs[k];
        break;
      }
      default:
        qpos_names[qa] = jn;
        qvel_names[va] = jn + "_vel";
        break;
    }
  }
}

}  // namespace

// The tasks' constants (Gymnasium v4, docs/tasks.md), one row per task, in TaskConstants'
// field order. The health columns of a task without a health rule are unused.
const std::vector<TaskConstants>& taskTable() {
  static const std::vector<TaskConstants> table = {
      //  name           model file           skip qpos0 vclip  fwd  ctrl   healthy x_body
      //  health               z  angle  z_lo z_hi  angle_lo angle_hi state_lo state_hi  noise  normal qvel noise
      {"hopper", "hopper.xml", 4, 1, 10.0, 1.0, 1e-3, 1.0, "",
       HealthRule::Hopper, 1, 2, 0.7, kInf, -0.2, 0.2, -100.0, 100.0, 5e-3, false},
      {"walker2d", "walker2d.xml", 4, 1, 10.0, 1.0, 1e-3, 1.0, "",
       HealthRule::Walker, 1, 2, 0.8, 2.0, -1.0, 1.0, 0.0, 0.0, 5e-3, false},
      {"half_cheetah", "half_cheetah.xml", 5, 1, 0.0, 1.0, 0.1, 0.0, "",
       HealthRule::None, 1, 2, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.1, true},
      {"ant", "ant.xml", 5, 2, 0.0, 1.0, 0.5, 1.0, "torso",
       HealthRule::Ant, 2, 2, 0.2, 1.0, 0.0, 0.0, 0.0, 0.0, 0.1, true},
  };
  return table;
}

std::vector<std::string> Task::names() {
  std::vector<std::string> out;
  for (const TaskConstants& t : taskTable()) out.push_back(t.name);
  return out;
}

TaskConstants Task::specFor(const std::string& name) {
  for (const TaskConstants& t : taskTable())
    if (t.name == name) return t;
  throw std::invalid_argument("treward::sim: unknown task '" + name + "'; valid names: " + core::join(names()));
}

std::unique_ptr<Task> Task::make(const std::string& name, const EnvOptions& opts) {
  TaskConstants spec = specFor(name);  // throws invalid_argument first
  const std::string path = findModelFile(spec.model_file, opts.model_dir);
  ModelPtr model = loadModel(path);
  return std::make_unique<Task>(std::move(spec), std::move(model), opts);
}

Task::Task(TaskConstants spec, ModelPtr model, const EnvOptions& opts)
    : spec_(std::move(spec)), model_(std::move(model)), opts_(opts) {
  if (!model_) throw std::runtime_error("treward::sim: Task '" + spec_.name + "' got no model");
  const mjModel* m = model_.get();
  auto fail = [&](const std::string& what) {
    throw std::runtime_error("treward::sim: model for task '" + spec_.name +
                             "' does not fit: " + what);
  };
  if (spec_.frame_skip < 1) fail("frame_skip < 1");
  if (m->nu < 1) fail("no actuators");
  if (spec_.obs_qpos_start < 0 || spec_.obs_qpos_start > m->nq) fail("obs_qpos_start > nq");
  if (spec_.health != HealthRule::None && (spec_.z_index >= m->nq || spec_.angle_index >= m->nq)) {
    fail("health indices outside qpos");
  }
  if (spec_.x_body.empty()) {
    if (m->njnt < 1 || m->jnt_type[0] != mjJNT_SLIDE) fail("qpos[0] is not a slide joint");
  } else {
    x_body_id_ = mj_name2id(m, mjOBJ_BODY, spec_.x_body.c_str());
    if (x_body_id_ < 0) fail("no body named '" + spec_.x_body + "'");
  }
  obs_dim_ = (m->nq - spec_.obs_qpos_start) + m->nv;

  std::vector<std::string> qn, vn;
  coordinateNames(m, qn, vn);
  state_names_.assign(qn.begin() + spec_.obs_qpos_start, qn.end());
  state_names_.insert(state_names_.end(), vn.begin(), vn.end());

  act_low_.resize(m->nu);
  act_high_.resize(m->nu);
  action_names_.resize(m->nu);
  for (int a = 0; a < m->nu; ++a) {
    const bool limited = m->actuator_ctrllimited[a] != 0;
    act_low_[a] = limited ? m->actuator_ctrlrange[2 * a] : -kInf;
    act_high_[a] = limited ? m->actuator_ctrlrange[2 * a + 1] : kInf;
    const int j = m->actuator_trnid[2 * a];
    action_names_[a] = (m->actuator_trntype[a] == mjTRN_JOINT && j >= 0)
                           ? nameOf(m, mjOBJ_JOINT, j)
                           : nameOf(m, mjOBJ_ACTUATOR, a);
  }
  ctrl_.assign(m->nu, 0.0);

  data_ = mj_makeData(m);
  if (!data_) fail("could not allocate mjData");
  mj_forward(m, data_);
}

Task::~Task() {
  if (data_) mj_deleteData(data_);
}

std::unique_ptr<Task> Task::clone() const {
  auto t = std::make_unique<Task>(spec_, model_, opts_);
  mj_copyData(t->data_, model_.get(), data_);
  t->episode_step_ = episode_step_;
  t->rng_ = rng_;
  return t;
}

void Task::reset(uint64_t seed, double* obs) {
  const mjModel* m = model_.get();
  rng_.seed(seed);
  mj_resetData(m, data_);
  const double s = spec_.reset_noise_scale;
  // Order as in v4: all qpos noise first, then all qvel noise.
  for (int i = 0; i < m->nq; ++i) data_->qpos[i] = m->qpos0[i] + uniform(rng_, -s, s);
  for (int i = 0; i < m->nv; ++i) {
    data_->qvel[i] = spec_.qvel_noise_normal ? s * standardNormal(rng_) : uniform(rng_, -s, s);
  }
  mj_forward(m, data_);
  episode_step_ = 0;
  if (obs) observe(obs);
}

void Task::resetWithoutNoise(double* obs) {
  const mjModel* m = model_.get();
  mj_resetData(m, data_);  // qpos = qpos0, qvel = 0
  mj_forward(m, data_);
  episode_step_ = 0;
  if (obs) observe(obs);
}

StepInfo Task::step(const double* action, double* obs) {
  const mjModel* m = model_.get();
  for (int a = 0; a < m->nu; ++a) {
    if (!std::isfinite(action[a])) {
      std::ostringstream os;
      os << "treward::sim: task '" << spec_.name << "': action[" << a << "] (" << action_names_[a]
         << ") is not finite: " << action[a];
      throw std::invalid_argument(os.str());
    }
    ctrl_[a] = std::min(std::max(action[a], act_low_[a]), act_high_[a]);
  }

  const double x_before = xPosition();
  double ctrl_sq = 0.0;
  for (int a = 0; a < m->nu; ++a) {
    data_->ctrl[a] = ctrl_[a];
    ctrl_sq += ctrl_[a] * ctrl_[a];
  }
  for (int k = 0; k < spec_.frame_skip; ++k) mj_step(m, data_);
  mj_rnePostConstraint(m, data_);
  const double x_after = xPosition();

  StepInfo info;
  info.x_position = x_after;
  info.x_velocity = (x_after - x_before) / dt();
  info.forward_reward = spec_.forward_reward_weight * info.x_velocity;
  info.ctrl_cost = spec_.ctrl_cost_weight * ctrl_sq;
  const bool healthy = isHealthy();
  if (spec_.health != HealthRule::None) {
    info.healthy_reward = (healthy || opts_.terminate_when_unhealthy) ? spec_.healthy_reward : 0.0;
    info.terminated = opts_.terminate_when_unhealthy && !healthy;
  }
  info.reward = info.forward_reward + info.healthy_reward - info.ctrl_cost;
  ++episode_step_;
  info.truncated = opts_.max_episode_steps > 0 && episode_step_ >= opts_.max_episode_steps;
  if (obs) observe(obs);
  return info;
}

bool Task::isHealthy() const {
  const mjModel* m = model_.get();
  const double* qpos = data_->qpos;
  const double* qvel = data_->qvel;
  switch (spec_.health) {
    case HealthRule::None:
      return true;
    case HealthRule::Hopper: {
      // state_vector()[2:] = qpos[2:] and all of qvel, strictly inside (state_lo, state_hi).
      for (int i = 2; i < m->nq; ++i) {
        if (!(qpos[i] > spec_.state_lo && qpos[i] < spec_.state_hi)) return false;
      }
      for (int i = 0; i < m->nv; ++i) {
        if (!(qvel[i] > spec_.state_lo && qvel[i] < spec_.state_hi)) return false;
      }
      const double z = qpos[spec_.z_index], ang = qpos[spec_.angle_index];
      return z > spec_.z_lo && z < spec_.z_hi && ang > spec_.angle_lo && ang < spec_.angle_hi;
    }
    case HealthRule::Walker: {
      const double z = qpos[spec_.z_index], ang = qpos[spec_.angle_index];
      return z > spec_.z_lo && z < spec_.z_hi && ang > spec_.angle_lo && ang < spec_.angle_hi;
    }
    case HealthRule::Ant: {
      for (int i = 0; i < m->nq; ++i) {
        if (!std::isfinite(qpos[i])) return false;
      }
      for (int i = 0; i < m->nv; ++i) {
        if (!std::isfinite(qvel[i])) return false;
      }
      const double z = qpos[spec_.z_index];
      return z >= spec_.z_lo && z <= spec_.z_hi;
    }
  }
  return true;
}

void Task::setState(const double* qpos, const double* qvel) {
  const mjModel* m = model_.get();
  std::copy(qpos, qpos + m->nq, data_->qpos);
  std::copy(qvel, qvel + m->nv, data_->qvel);
  mj_forward(m, data_);
}

void Task::observe(double* obs) const {
  const mjModel* m = model_.get();
  int k = 0;
  for (int i = spec_.obs_qpos_start; i < m->nq; ++i) obs[k++] = data_->qpos[i];
  const double c = spec_.obs_vel_clip;
  if (c > 0) {
    for (int i = 0; i < m->nv; ++i) obs[k++] = std::min(std::max(data_->qvel[i], -c), c);
  } else {
    for (int i = 0; i < m->nv; ++i) obs[k++] = data_->qvel[i];
  }
}

Eigen::VectorXd Task::observation() const {
  Eigen::VectorXd o(obs_dim_);
  observe(o.data());
  return o;
}

double Task::xPosition() const {
  return x_body_id_ >= 0 ? data_->xpos[3 * x_body_id_] : data_->qpos[0];
}

}  // namespace treward::sim
