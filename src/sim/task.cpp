/// @file task.cpp
/// @brief A task from its task file's robot: section; the paper tasks keep Gymnasium-v4 semantics.
#include "treward/sim/task.h"

#include "treward/core/random.h"
#include "treward/core/strings.h"
#include "treward/io/task_file.h"

#include <fnmatch.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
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

std::vector<std::string> Task::names() { return io::shippedTaskNames(); }

std::unique_ptr<Task> Task::make(const std::string& task, const EnvOptions& opts) {
  return make(loadRobot(task), opts);  // throws invalid_argument first
}

std::unique_ptr<Task> Task::make(std::shared_ptr<const RobotSpec> spec, const EnvOptions& opts) {
  if (!spec) throw std::invalid_argument("treward::sim::Task::make: no robot");
  ModelPtr model;
  if (!opts.model_dir.empty()) {
    RobotSpec moved = *spec;
    const std::string file = spec->model.substr(spec->model.rfind('/') == std::string::npos ? 0 : spec->model.rfind('/') + 1);
    moved.model_path = findModelFile(file, opts.model_dir);
    model = compileRobotModel(moved);
  } else {
    model = compileRobotModel(*spec);
  }
  return std::make_unique<Task>(std::move(spec), std::move(model), opts);
}

Task::Entry Task::entryNamed(const std::string& name, const std::string& where) const {
  for (std::size_t i = 0; i < qpos_names_.size(); ++i)
    if (qpos_names_[i] == name) return Entry{false, static_cast<int>(i)};
  for (std::size_t i = 0; i < qvel_names_.size(); ++i)
    if (qvel_names_[i] == name) return Entry{true, static_cast<int>(i)};
  throw std::invalid_argument(spec_->task_file + ": " + where + ": '" + name + "' is no state entry of the model '" +
                              spec_->model + "' (positions: " + core::join(qpos_names_) +
                              "; velocities: " + core::join(qvel_names_) + ")");
}

Task::Task(std::shared_ptr<const RobotSpec> spec, ModelPtr model, const EnvOptions& opts)
    : spec_(std::move(spec)), model_(std::move(model)), opts_(opts) {
  if (!spec_) throw std::invalid_argument("treward::sim: Task got no robot spec");
  if (!model_) throw std::runtime_error("treward::sim: Task '" + spec_->name + "' got no model");
  const mjModel* m = model_.get();
  const RobotSpec& s = *spec_;
  const std::string file = s.task_file.empty() ? "robot '" + s.name + "'" : s.task_file;
  auto bad = [&](const std::string& key, const std::string& what) {
    throw std::invalid_argument(file + ": robot." + key + ": " + what);
  };
  if (m->nu < 1) bad("model", "the model '" + s.model + "' has no actuators");
  if (opts_.max_episode_steps < 0) opts_.max_episode_steps = s.episode_steps;

  frame_skip_ = s.frame_skip;
  if (s.control_rate > 0) {
    const double steps = 1.0 / (s.control_rate * m->opt.timestep);
    frame_skip_ = static_cast<int>(std::lround(steps));
    if (frame_skip_ < 1 || std::abs(steps - frame_skip_) > 1e-6 * std::max(1.0, steps))
      bad("control_rate", "a control rate of " + core::formatNumber(s.control_rate, 8) + " Hz is not a whole number of " +
                              "the model's timesteps of " + core::formatNumber(m->opt.timestep, 8) + " s (" +
                              core::formatNumber(steps, 8) + " steps per control period); give a rate that divides " +
                              core::formatNumber(1.0 / m->opt.timestep, 8) + " Hz, or frame_skip");
  }
  if (frame_skip_ < 1) bad("frame_skip", "must be >= 1");

  coordinateNames(m, qpos_names_, qvel_names_);
  auto pick = [&](const std::vector<std::string>& names, bool velocity, const std::string& key) {
    std::vector<int> idx;
    for (std::size_t i = 0; i < names.size(); ++i) {
      const Entry e = entryNamed(names[i], "observation." + key + "[" + std::to_string(i) + "]");
      if (e.velocity != velocity)
        bad("observation." + key + "[" + std::to_string(i) + "]",
            "'" + names[i] + "' is a " + (e.velocity ? "velocity" : "position") + " entry; list it under " +
                (e.velocity ? "velocities" : "positions"));
      idx.push_back(e.index);
    }
    return idx;
  };
  for (std::size_t i = 0; i < s.obs_exclude.size(); ++i)
    entryNamed(s.obs_exclude[i], "observation.exclude[" + std::to_string(i) + "]");
  auto excluded = [&](const std::string& n) {
    return std::find(s.obs_exclude.begin(), s.obs_exclude.end(), n) != s.obs_exclude.end();
  };
  if (!s.obs_positions.empty()) {
    obs_qpos_ = pick(s.obs_positions, false, "positions");
  } else {
    // Default: every position entry except a free joint's x and y (as in the paper's tasks).
    std::vector<bool> planar_free(m->nq, false);
    for (int j = 0; j < m->njnt; ++j)
      if (m->jnt_type[j] == mjJNT_FREE) planar_free[m->jnt_qposadr[j]] = planar_free[m->jnt_qposadr[j] + 1] = true;
    for (int i = 0; i < m->nq; ++i)
      if (!planar_free[i] && !excluded(qpos_names_[i])) obs_qpos_.push_back(i);
  }
  if (!s.obs_velocities.empty()) {
    obs_qvel_ = pick(s.obs_velocities, true, "velocities");
  } else {
    for (int i = 0; i < m->nv; ++i)
      if (!excluded(qvel_names_[i])) obs_qvel_.push_back(i);
  }
  obs_dim_ = static_cast<int>(obs_qpos_.size() + obs_qvel_.size());
  if (obs_dim_ == 0) bad("observation", "observes nothing");
  for (int i : obs_qpos_) state_names_.push_back(qpos_names_[i]);
  for (int i : obs_qvel_) state_names_.push_back(qvel_names_[i]);

  for (std::size_t b = 0; b < s.bounds.size(); ++b) {
    const BoundSpec& bs = s.bounds[b];
    const std::string where = "health.bounds[" + std::to_string(b) + "]";
    auto matches = [](const std::vector<std::string>& patterns, const std::string& n) {
      for (const auto& p : patterns)
        if (::fnmatch(p.c_str(), n.c_str(), 0) == 0) return true;
      return false;
    };
    std::vector<Entry> hit;
    for (std::size_t k = 0; k < bs.entries.size(); ++k) {
      const std::string& pat = bs.entries[k];
      if (pat.find_first_of("*?[") == std::string::npos) {
        entryNamed(pat, where + ".entries[" + std::to_string(k) + "]");  // a plain name must exist
      }
    }
    for (int i = 0; i < m->nq; ++i)
      if (matches(bs.entries, qpos_names_[i]) && !matches(bs.except, qpos_names_[i])) hit.push_back({false, i});
    for (int i = 0; i < m->nv; ++i)
      if (matches(bs.entries, qvel_names_[i]) && !matches(bs.except, qvel_names_[i])) hit.push_back({true, i});
    if (hit.empty()) bad(where + ".entries", "matches no state entry of the model '" + s.model + "'");
    for (const Entry& e : hit) {
      const std::vector<int>& observed = e.velocity ? obs_qvel_ : obs_qpos_;
      const auto at = std::find(observed.begin(), observed.end(), e.index);
      const int obs_index = at == observed.end() ? -1
                                                 : static_cast<int>(at - observed.begin()) +
                                                       (e.velocity ? static_cast<int>(obs_qpos_.size()) : 0);
      bounds_.push_back(Bound{e, bs.low, bs.high, bs.closed, obs_index});
    }
  }
  terminate_ = s.terminate;

  if (!s.reset_keyframe.empty()) {
    keyframe_ = mj_name2id(m, mjOBJ_KEY, s.reset_keyframe.c_str());
    if (keyframe_ < 0) bad("reset.keyframe", "the model '" + s.model + "' has no keyframe '" + s.reset_keyframe + "'");
  }
  if (!s.forward_body.empty()) {
    x_body_id_ = mj_name2id(m, mjOBJ_BODY, s.forward_body.c_str());
    if (x_body_id_ < 0) bad("ground_truth.forward.body", "the model '" + s.model + "' has no body '" + s.forward_body + "'");
  } else if (!s.forward_entry.empty()) {
    const int j = mj_name2id(m, mjOBJ_JOINT, s.forward_entry.c_str());
    if (j < 0 || m->jnt_type[j] != mjJNT_SLIDE)
      bad("ground_truth.forward.joint", "'" + s.forward_entry + "' is not a slide joint of the model '" + s.model + "'");
    x_qpos_ = m->jnt_qposadr[j];
  }
  for (std::size_t t = 0; t < s.terms.size(); ++t) {
    const std::string where = "ground_truth.terms[" + std::to_string(t) + "].monomial";
    Term term;
    term.weight = s.terms[t].weight;
    std::stringstream ss(s.terms[t].monomial);
    std::string factor;
    while (std::getline(ss, factor, '*')) {
      std::string name = factor;
      int power = 1;
      if (const auto caret = factor.find('^'); caret != std::string::npos) {
        name = factor.substr(0, caret);
        try {
          std::size_t used = 0;
          power = std::stoi(factor.substr(caret + 1), &used);
          if (used != factor.size() - caret - 1 || power < 1) throw std::invalid_argument("");
        } catch (const std::exception&) {
          bad(where, "bad power in '" + factor + "' (expected name^k with k >= 1)");
        }
      }
      name.erase(0, name.find_first_not_of(' '));
      name.erase(name.find_last_not_of(' ') + 1);
      term.factors.emplace_back(entryNamed(name, where), power);
    }
    if (term.factors.empty()) bad(where, "empty monomial");
    terms_.push_back(term);
  }

  if (!s.bag.base_child.empty() || !s.bag.base_pose_body.empty()) {
    const bool tf = !s.bag.base_child.empty();
    const std::string& body = tf ? s.bag.base_child : s.bag.base_pose_body;
    base_body_ = mj_name2id(m, mjOBJ_BODY, body.c_str());
    if (base_body_ < 0)
      bad(tf ? "bag.base_frames.child" : "bag.base_pose.body",
          "the model '" + s.model + "' has no body '" + body + "' (the base frame must be a body's name)");
  } else if (m->njnt > 0 && (m->jnt_type[0] == mjJNT_FREE || m->jnt_type[0] == mjJNT_SLIDE)) {
    base_body_ = m->jnt_bodyid[0];
  }
  std::vector<bool> is_base(m->njnt, false);
  for (int b = base_body_; b > 0; b = m->body_parentid[b])
    for (int j = 0; j < m->njnt; ++j)
      if (m->jnt_bodyid[j] == b) is_base[j] = true;
  for (int j = 0; j < m->njnt; ++j) {
    if (is_base[j]) base_joints_.push_back(j);
    else if (m->jnt_type[j] == mjJNT_HINGE || m->jnt_type[j] == mjJNT_SLIDE) joint_state_joints_.push_back(j);
  }
  std::sort(base_joints_.begin(), base_joints_.end());
  {
    // The base's horizontal velocity in the observation (the joint axes at the reset pose).
    std::unique_ptr<mjData, void (*)(mjData*)> d(mj_makeData(m), mj_deleteData);
    mj_kinematics(m, d.get());
    std::vector<int> dofs;
    for (int j : base_joints_) {
      if (m->jnt_type[j] == mjJNT_FREE) {
        dofs.push_back(m->jnt_dofadr[j]);
        dofs.push_back(m->jnt_dofadr[j] + 1);
      } else if (m->jnt_type[j] == mjJNT_SLIDE && std::abs(d->xaxis[3 * j + 2]) < 0.5) {
        dofs.push_back(m->jnt_dofadr[j]);
      }
    }
    for (int dof : dofs)
      for (std::size_t k = 0; k < obs_qvel_.size(); ++k)
        if (obs_qvel_[k] == dof) base_travel_states_.push_back(static_cast<int>(obs_qpos_.size() + k));
  }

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
  if (!data_) throw std::runtime_error("treward::sim: task '" + s.name + "': could not allocate mjData");
  mj_forward(m, data_);
}

Task::~Task() {
  if (data_) mj_deleteData(data_);
}

std::unique_ptr<Task> Task::clone() const {
  auto t = std::make_unique<Task>(spec_, model_, opts_);  // opts_ holds the resolved episode length
  mj_copyData(t->data_, model_.get(), data_);
  t->episode_step_ = episode_step_;
  t->rng_ = rng_;
  return t;
}

void Task::reset(uint64_t seed, double* obs) {
  const mjModel* m = model_.get();
  rng_.seed(seed);
  if (keyframe_ >= 0) mj_resetDataKeyframe(m, data_, keyframe_);
  else mj_resetData(m, data_);
  const double s = spec_->reset_noise;
  const double* qpos0 = keyframe_ >= 0 ? m->key_qpos + keyframe_ * m->nq : m->qpos0;
  const double* qvel0 = keyframe_ >= 0 ? m->key_qvel + keyframe_ * m->nv : nullptr;
  // Order as in v4: all qpos noise first, then all qvel noise.
  for (int i = 0; i < m->nq; ++i) data_->qpos[i] = qpos0[i] + uniform(rng_, -s, s);
  for (int i = 0; i < m->nv; ++i) {
    const double noise = spec_->velocity_noise_normal ? s * standardNormal(rng_) : uniform(rng_, -s, s);
    data_->qvel[i] = (qvel0 ? qvel0[i] : 0.0) + noise;
  }
  mj_forward(m, data_);
  episode_step_ = 0;
  if (obs) observe(obs);
}

void Task::resetWithoutNoise(double* obs) {
  const mjModel* m = model_.get();
  if (keyframe_ >= 0) mj_resetDataKeyframe(m, data_, keyframe_);
  else mj_resetData(m, data_);  // qpos = qpos0, qvel = 0
  mj_forward(m, data_);
  episode_step_ = 0;
  if (obs) observe(obs);
}

StepInfo Task::step(const double* action, double* obs) {
  const mjModel* m = model_.get();
  for (int a = 0; a < m->nu; ++a) {
    if (!std::isfinite(action[a])) {
      std::ostringstream os;
      os << "treward::sim: task '" << spec_->name << "': action[" << a << "] (" << action_names_[a]
         << ") is not finite: " << action[a];
      throw std::invalid_argument(os.str());
    }
    ctrl_[a] = std::min(std::max(action[a], act_low_[a]), act_high_[a]);
  }
  const RobotSpec& spec = *spec_;

  const double x_before = xPosition();
  double ctrl_sq = 0.0;
  for (int a = 0; a < m->nu; ++a) {
    data_->ctrl[a] = ctrl_[a];
    ctrl_sq += ctrl_[a] * ctrl_[a];
  }
  for (int k = 0; k < frame_skip_; ++k) mj_step(m, data_);
  mj_rnePostConstraint(m, data_);
  const double x_after = xPosition();

  StepInfo info;
  info.x_position = x_after;
  info.x_velocity = (x_after - x_before) / dt();
  const bool healthy = isHealthy();
  const bool terminate = opts_.terminate_when_unhealthy && terminate_;
  info.terminated = terminate && !healthy;
  if (spec.has_ground_truth) {
    info.forward_reward = spec.forward_weight * info.x_velocity;
    info.ctrl_cost = spec.ctrl_cost_weight * ctrl_sq;
    info.healthy_reward = (healthy || terminate) ? spec.healthy_reward : 0.0;
    for (const Term& t : terms_) {
      double v = t.weight;
      for (const auto& [e, p] : t.factors) v *= p == 1 ? value(e) : std::pow(value(e), p);
      info.terms_reward += v;
    }
    info.reward = info.forward_reward + info.healthy_reward - info.ctrl_cost + info.terms_reward;
  }
  ++episode_step_;
  info.truncated = opts_.max_episode_steps > 0 && episode_step_ >= opts_.max_episode_steps;
  if (obs) observe(obs);
  return info;
}

bool Task::isHealthy() const {
  const mjModel* m = model_.get();
  if (spec_->require_finite) {
    for (int i = 0; i < m->nq; ++i)
      if (!std::isfinite(data_->qpos[i])) return false;
    for (int i = 0; i < m->nv; ++i)
      if (!std::isfinite(data_->qvel[i])) return false;
  }
  for (const Bound& b : bounds_)
    if (!b.contains(value(b.entry))) return false;
  return true;
}

bool Task::isHealthyObservation(const double* obs) const {
  if (spec_->require_finite)
    for (int k = 0; k < obs_dim_; ++k)
      if (!std::isfinite(obs[k])) return false;
  for (const Bound& b : bounds_) {
    if (b.obs_index < 0)
      throw std::invalid_argument(
          "the health bound on '" +
          (b.entry.velocity ? qvel_names_ : qpos_names_)[static_cast<std::size_t>(b.entry.index)] +
          "' of task " + spec_->name +
          " is not in the observation, so a demo's health cannot be checked: observe it "
          "(robot.observation) or keep the demos (robot.health.demos: keep)");
    if (!b.contains(obs[b.obs_index])) return false;
  }
  return true;
}

void Task::setState(const double* qpos, const double* qvel) {
  const mjModel* m = model_.get();
  std::copy(qpos, qpos + m->nq, data_->qpos);
  std::copy(qvel, qvel + m->nv, data_->qvel);
  mj_forward(m, data_);
}

void Task::setStateFromObservation(const double* obs) {
  std::size_t k = 0;
  for (int i : obs_qpos_) data_->qpos[i] = obs[k++];
  for (int i : obs_qvel_) data_->qvel[i] = obs[k++];
  mj_forward(model_.get(), data_);
}

void Task::observe(double* obs) const {
  int k = 0;
  for (int i : obs_qpos_) obs[k++] = data_->qpos[i];
  const double c = spec_->velocity_clip;
  if (c > 0) {
    for (int i : obs_qvel_) obs[k++] = std::min(std::max(data_->qvel[i], -c), c);
  } else {
    for (int i : obs_qvel_) obs[k++] = data_->qvel[i];
  }
}

const mjData* Task::kinematics() const {
  const mjModel* m = model_.get();
  if (!scratch_) scratch_.reset(mj_makeData(m), [](mjData* d) { mj_deleteData(d); });
  std::copy(data_->qpos, data_->qpos + m->nq, scratch_->qpos);
  mj_kinematics(m, scratch_.get());
  return scratch_.get();
}

Eigen::VectorXd Task::observation() const {
  Eigen::VectorXd o(obs_dim_);
  observe(o.data());
  return o;
}

double Task::xPosition() const {
  if (x_body_id_ >= 0) return data_->xpos[3 * x_body_id_];
  return x_qpos_ >= 0 ? data_->qpos[x_qpos_] : 0.0;
}

}  // namespace treward::sim
