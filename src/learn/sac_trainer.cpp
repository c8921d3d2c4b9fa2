#include "treward/learn/sac_trainer.h"

#include <chrono>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>
#include <regex>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <mujoco/mujoco.h>

#include "treward/core/random.h"
#include "treward/io/files.h"

namespace treward::learn {

namespace {
using Clock = std::chrono::steady_clock;
double seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}
}  // namespace

SacTrainer::SacTrainer(const TrainConfig& cfg, std::shared_ptr<const core::RewardModel> reward)
    : cfg_(cfg), reward_(std::move(reward)), rng_(core::streams::kTrainerActions.derive(cfg.seed)) {
  if (cfg_.num_envs < 1) throw std::invalid_argument("num_envs must be >= 1");
  if (cfg_.updates_per_transition < 0) throw std::invalid_argument("updates_per_transition must be >= 0");
  sim::EnvOptions topts;
  topts.terminate_when_unhealthy = cfg_.terminate_when_unhealthy;
  topts.max_episode_steps = cfg_.max_episode_steps;
  env_ = std::make_unique<sim::VecEnv>(cfg_.task, cfg_.num_envs, topts, cfg_.env_threads);
  if (reward_ && reward_->dim() != env_->obsDim())
    throw std::invalid_argument("reward model has " + std::to_string(reward_->dim()) +
                                " state dimensions but task " + cfg_.task + " has " +
                                std::to_string(env_->obsDim()));
  cfg_.sac.obs_dim = env_->obsDim();
  cfg_.sac.act_dim = env_->actDim();
  if (cfg_.sac.seed == 0) cfg_.sac.seed = cfg_.seed;
  sac_ = std::make_unique<rl::Sac>(cfg_.sac);
  const int feat = reward_ ? reward_->numTerms() : 0;
  buffer_ = std::make_unique<rl::ReplayBuffer>(cfg_.buffer_capacity, env_->obsDim(), env_->actDim(), feat);
  if (reward_) {  // setActionPenalty() validates the penalty
    buffer_->setRewardWeights(reward_->weights());
    buffer_->setActionPenalty(cfg_.action_penalty);
  }
  obs_.resize(cfg_.num_envs, env_->obsDim());
  actions_.resize(cfg_.num_envs, env_->actDim());
  ep_gt_.assign(cfg_.num_envs, 0.0);
  ep_train_.assign(cfg_.num_envs, 0.0);
  ep_len_.assign(cfg_.num_envs, 0);
  for (int i = 0; i < cfg_.num_envs; ++i) resetEnv(i);
}

void SacTrainer::resetEnv(int i) {
  const uint64_t seed = core::streams::kTrainingEpisode.derive(cfg_.seed, episode_counter_++);
  env_->reset(i, seed, obs_.row(i).data());
  if (reset_prob_ > 0 && reset_states_.rows() > 0) {
    // Own stream per episode (seeded by the episode's seed), so resets do not shift rng_.
    std::mt19937_64 r(core::streams::kExpertReset.derive(seed));
    const double u = core::unitDouble(r);
    if (u < reset_prob_) {
      const auto row = static_cast<Eigen::Index>(r() % static_cast<uint64_t>(reset_states_.rows()));
      sim::Task& task = env_->env(i);
      task.setStateFromObservation(reset_states_.row(row).data());
      task.observe(obs_.row(i).data());
    }
  }
  ep_gt_[i] = ep_train_[i] = 0.0;
  ep_len_[i] = 0;
}

void SacTrainer::setResetStates(RowMatrixXd observations, double probability) {
  if (!(probability >= 0 && probability <= 1))
    throw std::invalid_argument("expert_reset_prob must be in [0, 1], got " + std::to_string(probability));
  if (probability > 0 && observations.rows() == 0)
    throw std::invalid_argument("expert-state resets need expert states (none given)");
  if (observations.rows() > 0 && observations.cols() != env_->obsDim())
    throw std::invalid_argument("expert states have " + std::to_string(observations.cols()) +
                                " dimensions but task " + cfg_.task + " observes " + std::to_string(env_->obsDim()));
  reset_states_ = std::move(observations);
  reset_prob_ = probability;
}

void SacTrainer::setRewardWeights(const Eigen::VectorXd& theta, double scale) {
  if (!reward_) throw std::invalid_argument("setRewardWeights: trainer uses the ground-truth reward");
  if (!(scale > 0) || !std::isfinite(scale))
    throw std::invalid_argument("setRewardWeights: the reward scale must be finite and > 0, got " +
                                std::to_string(scale));
  auto m = std::make_shared<core::RewardModel>(*reward_);
  m->setWeights(theta);  // validates size and finiteness
  reward_ = m;
  reward_scale_ = scale;
  buffer_->setRewardWeights(theta * scale);
}

void SacTrainer::setRewardModel(std::shared_ptr<const core::RewardModel> model, double scale) {
  if (!reward_) throw std::invalid_argument("setRewardModel: trainer uses the ground-truth reward");
  if (!model) throw std::invalid_argument("setRewardModel: no model");
  const int old_terms = reward_->numTerms();
  if (model->dim() != reward_->dim() || model->numTerms() < old_terms ||
      model->normalizer().offset() != reward_->normalizer().offset() ||
      model->normalizer().scale() != reward_->normalizer().scale())
    throw std::invalid_argument("setRewardModel: the new model must keep the dimension, normalizer and terms of the current one");
  for (int k = 0; k < old_terms; ++k)
    if (!(model->monomials()[static_cast<std::size_t>(k)] == reward_->monomials()[static_cast<std::size_t>(k)]))
      throw std::invalid_argument("setRewardModel: term " + std::to_string(k + 1) + " differs ('" + reward_->termExpr(k) +
                                  "' now, '" + model->termExpr(k) + "' in the new model); terms may only be appended");
  const int extra = model->numTerms() - old_terms;
  if (extra > 0) {
    const std::vector<core::Monomial> added(model->monomials().begin() + old_terms, model->monomials().end());
    const core::FeatureEvaluator fe(added, model->dim());
    const core::Normalizer& norm = model->normalizer();
    const double absorbing_scale = 1.0 / (1.0 - cfg_.sac.gamma);
    const int od = env_->obsDim();
    std::vector<double> s(static_cast<std::size_t>(od)), z(static_cast<std::size_t>(od));
    buffer_->appendFeatures(extra, [&](const float* next_obs, bool terminal, double* out) {
      for (int j = 0; j < od; ++j) s[static_cast<std::size_t>(j)] = next_obs[j];
      norm.apply(s.data(), z.data());
      fe.evaluate(z.data(), out);
      // the same scaling train() gives a terminal transition's features
      if (terminal && cfg_.absorbing_termination)
        for (int j = 0; j < extra; ++j) out[j] *= absorbing_scale;
    });
  }
  reward_ = std::move(model);
  setRewardWeights(reward_->weights(), scale);
}

void SacTrainer::resetAgent(uint64_t seed, long extra_updates) {
  rl::SacConfig c = cfg_.sac;
  c.seed = seed;
  sac_ = std::make_unique<rl::Sac>(c);
  if (buffer_->size() < static_cast<std::size_t>(c.batch_size)) return;
  const auto t0 = Clock::now();
  for (long i = 0; i < extra_updates; ++i) {
    checkStop();
    sac_->update(*buffer_);
  }
  timing_.updates_s += seconds(t0, Clock::now());
  timing_.updates += extra_updates;
}

void SacTrainer::act(const Eigen::Ref<const RowMatrixXd>& obs, RowMatrixXd& actions) {
  const Eigen::Index n = obs.rows();
  RowMatrixXf o = obs.cast<float>();
  RowMatrixXf a(n, actDim());
  sac_->act(o.data(), static_cast<int>(n), a.data(), /*deterministic=*/true);
  actions = a.cast<double>();
}

void SacTrainer::train(long env_steps, const std::function<void(const TrainProgress&)>& progress,
                       double progress_every_s) {
  const int n = cfg_.num_envs, od = env_->obsDim(), ad = env_->actDim();
  const int feat = reward_ ? reward_->numTerms() : 0;
  const long target = env_steps_ + env_steps;
  RowMatrixXf obs_f(n, od), act_f(n, ad);
  std::vector<float> next_f(od);
  std::vector<double> phi(feat);
  const double absorbing_scale = 1.0 / (1.0 - cfg_.sac.gamma);
  const Eigen::VectorXd& lo = env_->env(0).actionLow();
  const Eigen::VectorXd& hi = env_->env(0).actionHigh();
  const auto t_start = Clock::now();
  auto t_last = t_start;
  const long updates_start = sac_->updates();
  const long steps_start = env_steps_;

  const auto report = [&](Clock::time_point now) {
    if (!progress) return;
    TrainProgress p;
    p.env_steps = env_steps_;
    p.target_steps = target;
    p.updates = sac_->updates();
    p.episodes = static_cast<int>(episodes_.size());
    const int k = std::min<int>(10, static_cast<int>(episodes_.size()));
    for (int j = 0; j < k; ++j) {
      p.recent_return_gt += episodes_[episodes_.size() - 1 - j].return_gt / k;
      p.recent_return_train += episodes_[episodes_.size() - 1 - j].return_train / k;
    }
    const double el = std::max(1e-9, seconds(t_start, now));
    p.updates_per_s = (sac_->updates() - updates_start) / el;
    p.env_steps_per_s = (env_steps_ - steps_start) / el;
    p.eta_s = p.env_steps_per_s > 0 ? (target - env_steps_) / p.env_steps_per_s : 0;
    progress(p);
  };

  // this call's time in updates; the rest of it is env_s (accounted also when a stop request
  // ends the loop with an exception)
  double update_s = 0;
  long updates = 0;
  struct AtExit {
    std::function<void()> fn;
    ~AtExit() { fn(); }
  } account{[&] {
    timing_.updates_s += update_s;
    timing_.env_s += seconds(t_start, Clock::now()) - update_s;
    timing_.updates += updates;
  }};
  while (env_steps_ < target) {
    checkStop();
    obs_f = obs_.cast<float>();  // float copy of this step's observations (policy input, buffer)
    if (env_steps_ < cfg_.learning_starts) {
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < ad; ++j) actions_(i, j) = lo[j] + (hi[j] - lo[j]) * core::uniformReal(rng_, 0.0, 1.0);
    } else {
      sac_->act(obs_f.data(), n, act_f.data(), /*deterministic=*/false);
      actions_ = act_f.cast<double>();
    }
    env_->step(actions_, next_obs_, info_);
    act_f = actions_.cast<float>();
    for (int i = 0; i < n; ++i) {
      const sim::StepInfo& inf = info_[i];
      const double* s_next = next_obs_.row(i).data();
      double r, r_units;
      if (reward_) {
        reward_->featuresOf(s_next, phi.data());
        if (inf.terminated && cfg_.absorbing_termination)  // relabelled as theta . phi / (1 - gamma)
          for (double& v : phi) v *= absorbing_scale;
        const double learned = reward_->weights().dot(Eigen::Map<const Eigen::VectorXd>(phi.data(), feat));
        const double penalty = cfg_.action_penalty > 0 ? cfg_.action_penalty * actions_.row(i).squaredNorm() : 0.0;
        r = reward_scale_ * learned - penalty;  // what SAC trains on (as the relabelled buffer)
        r_units = learned - penalty;             // the same in the learned reward's units
      } else {
        r = r_units = inf.reward;
      }
      for (int j = 0; j < od; ++j) next_f[j] = static_cast<float>(s_next[j]);
      buffer_->add(obs_f.row(i).data(), act_f.row(i).data(), static_cast<float>(r), next_f.data(),
                   inf.terminated, reward_ ? phi.data() : nullptr);
      ep_gt_[i] += inf.reward;
      ep_train_[i] += r_units;
      ++ep_len_[i];
      ++env_steps_;
      if (inf.terminated || inf.truncated) {
        episodes_.push_back({env_steps_, ep_len_[i], ep_gt_[i], ep_train_[i], inf.terminated});
        resetEnv(i);
      } else {
        obs_.row(i) = next_obs_.row(i);
      }
    }
    if (env_steps_ >= cfg_.learning_starts && buffer_->size() >= static_cast<std::size_t>(cfg_.sac.batch_size)) {
      update_debt_ += cfg_.updates_per_transition * n;
      if (update_debt_ >= 1.0) {
        const auto t_u = Clock::now();
        while (update_debt_ >= 1.0) {
          sac_->update(*buffer_);
          update_debt_ -= 1.0;
          ++updates;
        }
        update_s += seconds(t_u, Clock::now());
      }
    }
    const auto now = Clock::now();
    if (seconds(t_last, now) >= progress_every_s) {
      report(now);
      t_last = now;
    }
  }
  report(Clock::now());
}

namespace {
constexpr char kBufferFileTag[] = ".buffer.";  // <trainer file>.buffer.<whole|from-to>
}  // namespace

void SacTrainer::saveCheckpoint(const std::string& path, bool with_buffer) const {
  sac_->saveCheckpoint(path + ".sac", nullptr);
  BufferFiles& f = buffer_files_;
  const std::filesystem::path p(path);
  const std::string dir = p.has_parent_path() ? p.parent_path().string() : ".";
  if (!with_buffer) {
    f = BufferFiles{dir, {}, 0, 0, 0};
  } else {
    const std::uint64_t added = buffer_->added();
    const bool whole = f.names.empty() || f.dir != dir || f.layout != buffer_->layoutRevision() ||
                       added < f.saved_to || added - f.whole_at > buffer_->capacity();
    if (whole) {
      const std::string name = p.filename().string() + kBufferFileTag + "whole." + std::to_string(added);
      rl::saveBufferFile(*buffer_, dir + "/" + name, std::nullopt);
      f = BufferFiles{dir, {name}, added, added, buffer_->layoutRevision()};
    } else if (added > f.saved_to) {
      const std::string name = p.filename().string() + kBufferFileTag + std::to_string(f.saved_to) + "-" +
                               std::to_string(added);
      rl::saveBufferFile(*buffer_, dir + "/" + name, f.saved_to);
      f.names.push_back(name);
      f.saved_to = added;
    }
  }
  std::ostringstream os;
  os << "treward-trainer 2\n"
     << env_steps_ << " " << episode_counter_ << " " << update_debt_ << " " << episodes_.size() << "\n";
  os.precision(17);
  for (const auto& e : episodes_)
    os << e.env_steps << " " << e.length << " " << e.return_gt << " " << e.return_train << " "
       << e.terminated << "\n";
  os << rng_ << "\n";
  os << "buffer_files " << f.names.size();
  for (const std::string& n : f.names) os << " " << n;
  os << "\n";
  io::writeFileAtomic(path, os.str());
}

void SacTrainer::removeUnlistedBufferFiles() const {
  const BufferFiles& f = buffer_files_;
  if (f.dir.empty()) return;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(f.dir, ec)) {
    const std::string name = e.path().filename().string();
    static const std::regex ours(R"(.+\.buffer\.(whole\.[0-9]+|[0-9]+-[0-9]+))");
    if (!std::regex_match(name, ours)) continue;
    if (std::find(f.names.begin(), f.names.end(), name) == f.names.end()) std::filesystem::remove(e.path(), ec);
  }
}

void SacTrainer::loadCheckpoint(const std::string& path, bool with_buffer) {
  std::istringstream is(io::readFile(path));
  std::string magic;
  int version = 0;
  is >> magic >> version;
  if (magic != "treward-trainer" || (version != 1 && version != 2))
    throw std::runtime_error(path + ": not a treward trainer checkpoint");
  std::size_t n_ep = 0;
  is >> env_steps_ >> episode_counter_ >> update_debt_ >> n_ep;
  episodes_.resize(n_ep);
  for (auto& e : episodes_) is >> e.env_steps >> e.length >> e.return_gt >> e.return_train >> e.terminated;
  is >> rng_;
  std::vector<std::string> names;
  if (version == 2) {
    std::string tag;
    std::size_t n = 0;
    is >> tag >> n;
    if (tag != "buffer_files") throw std::runtime_error(path + ": no buffer_files line (truncated trainer checkpoint)");
    names.resize(n);
    for (std::string& name : names) is >> name;
  }
  if (!is) throw std::runtime_error(path + ": truncated trainer checkpoint");
  const std::filesystem::path p(path);
  const std::string dir = p.has_parent_path() ? p.parent_path().string() : ".";
  if (version == 1) {  // the buffer inside the SAC file
    sac_->loadCheckpoint(path + ".sac", with_buffer ? buffer_.get() : nullptr);
    buffer_files_ = BufferFiles{dir, {}, 0, 0, 0};
  } else {
    sac_->loadCheckpoint(path + ".sac", nullptr);
    if (with_buffer) {
      if (names.empty()) throw std::runtime_error(path + ": the checkpoint lists no replay-buffer files");
      std::uint64_t whole_at = 0;
      for (std::size_t i = 0; i < names.size(); ++i) {
        const bool whole = rl::loadBufferFile(*buffer_, dir + "/" + names[i]);
        if (whole != (i == 0))
          throw std::runtime_error(dir + "/" + names[i] + ": expected " + (i == 0 ? "a whole replay buffer" : "a chunk") +
                                   " at position " + std::to_string(i + 1) + " of the files " + path + " lists");
        if (whole) whole_at = buffer_->added();
      }
      buffer_files_ = BufferFiles{dir, names, buffer_->added(), whole_at, buffer_->layoutRevision()};
    } else {
      buffer_files_ = BufferFiles{dir, {}, 0, 0, 0};
    }
  }
  if (with_buffer && buffer_->capacity() != cfg_.buffer_capacity) {
    // The dump brought its own capacity: a resume may grow it (sac.buffer_capacity raised to
    // extend a run, e.g. standard -> long), never shrink it (that would drop transitions).
    if (buffer_->capacity() > cfg_.buffer_capacity)
      throw std::runtime_error(path + ": the checkpoint's replay buffer holds up to " +
                               std::to_string(buffer_->capacity()) + " transitions, more than sac.buffer_capacity = " +
                               std::to_string(cfg_.buffer_capacity) +
                               "; a resume may raise sac.buffer_capacity, not lower it");
    buffer_->growCapacity(cfg_.buffer_capacity);  // the next checkpoint writes the whole buffer
  }
  if (reward_) {
    buffer_->setRewardWeights(reward_->weights() * reward_scale_);
    buffer_->setActionPenalty(cfg_.action_penalty);
  }
  for (int i = 0; i < cfg_.num_envs; ++i) resetEnv(i);
}

}  // namespace treward::learn
