#include "treward/learn/adversarial.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "treward/core/random.h"
#include "treward/core/strings.h"
#include "treward/io/files.h"
#include "treward/io/learner_files.h"
#include "treward/learn/rollout.h"
#include "treward/learn/run_dir.h"

namespace treward::learn {

const core::EnumNames<LearnerKind>& learnerKindNames() {
  static const core::EnumNames<LearnerKind> names{
      "learner",
      {{"irl", LearnerKind::Irl}, {"gail", LearnerKind::Gail}, {"airl", LearnerKind::Airl},
       {"ground_truth", LearnerKind::GroundTruth}}};
  return names;
}

namespace {


RowMatrixXd rowsOf(const RowMatrixXd& m, const std::vector<Eigen::Index>& idx) {
  RowMatrixXd out(static_cast<Eigen::Index>(idx.size()), m.cols());
  for (std::size_t r = 0; r < idx.size(); ++r) out.row(static_cast<Eigen::Index>(r)) = m.row(idx[r]);
  return out;
}

Eigen::VectorXd entriesOf(const Eigen::VectorXd& v, const std::vector<Eigen::Index>& idx) {
  Eigen::VectorXd out(static_cast<Eigen::Index>(idx.size()));
  for (std::size_t r = 0; r < idx.size(); ++r) out[static_cast<Eigen::Index>(r)] = v[idx[r]];
  return out;
}

}  // namespace

// ---- expert pairs ------------------------------------------------------------------------------

ExpertTransitions ExpertTransitions::of(const std::vector<StateTrajectory>& trajectories, int max_episode_steps) {
  Eigen::Index n = 0, dim = -1;
  for (std::size_t k = 0; k < trajectories.size(); ++k) {
    const StateTrajectory& t = trajectories[k];
    if (dim < 0) dim = t.cols();
    if (t.cols() != dim)
      throw std::invalid_argument("expert trajectory " + std::to_string(k) + " has " + std::to_string(t.cols()) +
                                  " state dimensions, trajectory 0 has " + std::to_string(dim));
    n += std::max<Eigen::Index>(0, t.rows() - 1);
  }
  if (n == 0) throw std::invalid_argument("adversarial learning: the expert trajectories hold no (s, s') pair");
  ExpertTransitions e;
  e.s.resize(n, dim);
  e.s_next.resize(n, dim);
  e.terminal = Eigen::VectorXd::Zero(n);
  Eigen::Index r = 0;
  for (const StateTrajectory& t : trajectories) {
    if (t.rows() < 2) continue;
    const Eigen::Index m = t.rows() - 1;
    e.s.middleRows(r, m) = t.topRows(m);
    e.s_next.middleRows(r, m) = t.bottomRows(m);
    // A demonstration that stopped before the time limit ended in a terminal state.
    if (t.rows() < max_episode_steps) e.terminal[r + m - 1] = 1.0;
    r += m;
  }
  return e;
}

// ---- the reward ----------------------------------------------------------------------------------

AdversarialReward::AdversarialReward(LearnerKind kind, const AdversarialConfig& cfg, double gamma,
                                     Eigen::VectorXd mean, Eigen::VectorXd scale, uint64_t seed)
    : kind_(kind), hidden_(cfg.hidden), gamma_(gamma), mean_(std::move(mean)), scale_(std::move(scale)) {
  if (kind_ != LearnerKind::Gail && kind_ != LearnerKind::Airl)
    throw std::invalid_argument("AdversarialReward: kind must be gail or airl");
  if (mean_.size() < 1 || scale_.size() != mean_.size() || !(scale_.array() > 0).all())
    throw std::invalid_argument("AdversarialReward: the standardisation needs one mean and one positive scale per "
                                "state dimension");
  const int d = static_cast<int>(mean_.size());
  const uint64_t s = core::mixedStream(seed, core::streams::mixed::kDiscriminatorInit);
  if (kind_ == LearnerKind::Gail)
    gail_ = std::make_unique<rl::GailDiscriminator>(2 * d, hidden_, cfg.lr, cfg.logit_penalty, s);
  else
    airl_ = std::make_unique<rl::AirlDiscriminator>(d, hidden_, gamma_, cfg.lr, cfg.logit_penalty, s);
}

AdversarialReward::AdversarialReward(const rl::DiscriminatorFile& f)
    : kind_(f.kind == rl::DiscriminatorKind::Gail ? LearnerKind::Gail : LearnerKind::Airl),
      hidden_(f.hidden),
      gamma_(f.gamma),
      mean_(f.input_mean),
      scale_(f.input_scale) {
  // lr and penalty only matter for training; a resumed learner sets its own via the config
  AdversarialConfig c;
  c.hidden = f.hidden;
  if (kind_ == LearnerKind::Gail)
    gail_ = std::make_unique<rl::GailDiscriminator>(2 * f.state_dim, hidden_, c.lr, c.logit_penalty, 0);
  else if (kind_ == LearnerKind::Airl)
    airl_ = std::make_unique<rl::AirlDiscriminator>(f.state_dim, hidden_, gamma_, c.lr, c.logit_penalty, 0);
  else
    throw std::invalid_argument("discriminator file: kind must be gail or airl");
  restore(f);
}

void AdversarialReward::restore(const rl::DiscriminatorFile& f) {
  if (f.kind != discriminatorKind() || f.state_dim != stateDim() || f.hidden != hidden_)
    throw std::invalid_argument("discriminator file: a " + rl::discriminatorKindName(f.kind) +
                                " network of another architecture");
  std::vector<double>& p = gail_ ? gail_->params() : airl_->params();
  if (p.size() != f.params.size())
    throw std::invalid_argument("discriminator file: " + std::to_string(f.params.size()) + " parameters, expected " +
                                std::to_string(p.size()));
  p = f.params;
  mean_ = f.input_mean;
  scale_ = f.input_scale;
  if (!f.adam_m.empty()) {
    rl::Adam<double>& a = gail_ ? gail_->optimiser() : airl_->optimiser();
    a.m() = f.adam_m;
    a.v() = f.adam_v;
    a.setSteps(f.adam_steps);
  }
}

AdversarialReward AdversarialReward::load(const std::string& path) {
  const rl::DiscriminatorFile f = rl::DiscriminatorFile::load(path);
  try {
    return AdversarialReward(f);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
}

rl::DiscriminatorFile AdversarialReward::toFile(bool with_optimiser) const {
  rl::DiscriminatorFile f;
  f.kind = discriminatorKind();
  f.state_dim = stateDim();
  f.hidden = hidden_;
  f.gamma = gamma_;
  f.input_mean = mean_;
  f.input_scale = scale_;
  f.params = gail_ ? gail_->params() : airl_->params();
  if (with_optimiser) {
    const rl::Adam<double>& a = gail_ ? gail_->optimiser() : airl_->optimiser();
    f.adam_steps = a.steps();
    f.adam_m = a.m();
    f.adam_v = a.v();
  }
  return f;
}

int AdversarialReward::parameterCount() const {
  return static_cast<int>(gail_ ? gail_->params().size() : airl_->params().size());
}

std::string AdversarialReward::description() const {
  const auto sizes = [&](int in) {
    std::string s = std::to_string(in);
    for (int h : hidden_) s += "-" + std::to_string(h);
    return s + "-1";
  };
  if (gail_)
    return "GAIL discriminator D(s, s'), MLP " + sizes(2 * stateDim()) + ", reward -log(1 - D), " +
           std::to_string(parameterCount()) + " parameters";
  return "AIRL f(s, s') = g(s) + " + core::formatNumber(gamma_) + " h(s') - h(s), g and h MLPs " + sizes(stateDim()) +
         ", recovered reward g(s), " + std::to_string(parameterCount()) + " parameters";
}

RowMatrixXd AdversarialReward::standardise(const RowMatrixXd& s) const {
  if (s.cols() != mean_.size())
    throw std::invalid_argument("adversarial reward: states have " + std::to_string(s.cols()) +
                                " dimensions, the discriminator " + std::to_string(mean_.size()));
  RowMatrixXd z = (s.rowwise() - mean_.transpose()).array().rowwise() / scale_.transpose().array();
  return z.cwiseMax(-10.0).cwiseMin(10.0);  // far-off learner states do not saturate the net
}

Eigen::VectorXd AdversarialReward::transitionReward(const RowMatrixXd& s, const RowMatrixXd& s_next,
                                                    const Eigen::VectorXd& terminal) const {
  if (s_next.rows() != s.rows() || terminal.size() != s.rows())
    throw std::invalid_argument("adversarial reward: s, s_next and terminal differ in length");
  if (gail_) {
    RowMatrixXd x(s.rows(), 2 * stateDim());
    x << standardise(s), standardise(s_next);
    return gail_->reward(x);
  }
  rl::AirlBatch b{standardise(s), standardise(s_next), terminal, Eigen::VectorXd::Zero(s.rows())};
  return airl_->f(b);
}

Eigen::VectorXd AdversarialReward::stateRewards(const StateTrajectory& t) const {
  Eigen::VectorXd r = Eigen::VectorXd::Zero(t.rows());
  if (t.rows() == 0) return r;
  if (airl_) return airl_->g(standardise(t));
  if (t.rows() < 2) return r;
  const Eigen::Index m = t.rows() - 1;
  r.head(m) = transitionReward(t.topRows(m), t.bottomRows(m), Eigen::VectorXd::Zero(m));
  return r;
}

double AdversarialReward::trajectoryReturn(const StateTrajectory& t) const { return stateRewards(t).sum(); }

rl::ClassifierLoss AdversarialReward::update(const ExpertTransitions& e, const ExpertTransitions& l,
                                             const Eigen::VectorXd& expert_log_pi,
                                             const Eigen::VectorXd& learner_log_pi) {
  if (gail_) {
    RowMatrixXd xe(e.size(), 2 * stateDim()), xl(l.size(), 2 * stateDim());
    xe << standardise(e.s), standardise(e.s_next);
    xl << standardise(l.s), standardise(l.s_next);
    return gail_->update(xe, xl);
  }
  const rl::AirlBatch be{standardise(e.s), standardise(e.s_next), e.terminal, expert_log_pi};
  const rl::AirlBatch bl{standardise(l.s), standardise(l.s_next), l.terminal, learner_log_pi};
  return airl_->update(be, bl);
}

TrajectoryReward trajectoryReward(std::shared_ptr<const AdversarialReward> reward, const std::string& task) {
  TrajectoryReward r;
  r.task = task;
  r.description = reward->description();
  r.parameters = reward->parameterCount();
  r.dim = reward->stateDim();
  r.scale = reward->toFile(false).input_scale;
  r.scale_units = "states divided by the expert's per-dimension std (the discriminator's standardisation)";
  r.scale_label = "expert-std units";
  r.trajectory_return = [reward](const StateTrajectory& t) { return reward->trajectoryReturn(t); };
  r.return_form = reward->kind() == LearnerKind::Gail
                      ? "sum over the trajectory's (s, s') pairs of the GAIL reward -log(1 - D(s, s'))"
                      : "sum over the trajectory's states of the AIRL recovered reward g(s)";
  return r;
}

// ---- the learner ---------------------------------------------------------------------------------

const std::vector<std::string>& discriminatorColumns() {
  static const std::vector<std::string> c = {"discriminator_steps",          "discriminator_loss",
                                             "discriminator_accuracy_expert", "discriminator_accuracy_learner",
                                             "discriminator_reward_expert",  "discriminator_reward_learner"};
  return c;
}

Eigen::VectorXd expertScale(const RowMatrixXd& states) {
  const Eigen::RowVectorXd mean = states.colwise().mean();
  Eigen::VectorXd scale =
      ((states.rowwise() - mean).array().square().colwise().sum() / static_cast<double>(states.rows())).sqrt().transpose();
  for (Eigen::Index j = 0; j < scale.size(); ++j) scale[j] = std::max(scale[j], 1e-3);  // constant dimensions
  return scale;
}

void trainInRounds(SacTrainer& trainer, int it, long steps, long every, long warmup, const std::function<void()>& round,
                   const std::function<double()>& loss, const LogFn& log) {
  const long before = trainer.envSteps(), target = before + steps;
  auto t_log = std::chrono::steady_clock::now();
  while (trainer.envSteps() < target) {
    // up to the next multiple of every (the vectorised envs may step past it), then a round
    // once it is crossed
    const long due = (trainer.envSteps() / every + 1) * every;
    trainer.train(std::min(target, due) - trainer.envSteps());
    if (trainer.envSteps() >= due && trainer.envSteps() >= warmup) round();
    if (log && core::secondsSince(t_log) >= 20.0) {
      t_log = std::chrono::steady_clock::now();
      char buf[256];
      const auto& ep = trainer.episodes();
      double recent = 0;
      const int k = std::min<int>(10, static_cast<int>(ep.size()));
      for (int j = 0; j < k; ++j) recent += ep[ep.size() - 1 - j].return_gt / k;
      std::snprintf(buf, sizeof buf, "iteration %d: SAC %ld/%ld steps, return(gt) %.1f, D loss %.3f", it,
                    trainer.envSteps() - before, steps, recent, loss());
      log(buf);
    }
  }
}

AdversarialLearner::AdversarialLearner(RunConfig cfg, const std::vector<StateTrajectory>& expert, std::string run_dir)
    : Learner(std::move(cfg), std::move(run_dir), stackTrajectories(expert), trajectoryLengths(expert)),
      expert_(ExpertTransitions::of(expert, cfg_.train.max_episode_steps)),
      rng_(core::mixedStream(cfg_.seed, core::streams::mixed::kDiscriminatorBatches)) {
  const AdversarialConfig& a = cfg_.adversarial;
  if (cfg_.learner == LearnerKind::Irl)
    throw std::invalid_argument("AdversarialLearner: the learner is irl (use IrlLearner)");
  if (cfg_.learner == LearnerKind::GroundTruth)
    throw std::invalid_argument("AdversarialLearner: the learner is ground_truth (use GroundTruthLearner)");
  if (a.hidden.empty()) throw std::invalid_argument("adversarial.hidden: needs at least one hidden layer");
  newTrainer(cfg_.seed, nullptr);
  if (expert_states_.cols() != trainer_->obsDim())
    throw std::invalid_argument("the expert states have " + std::to_string(expert_states_.cols()) +
                                " dimensions but task " + cfg_.train.task + " observes " +
                                std::to_string(trainer_->obsDim()));
  const Eigen::RowVectorXd mean = expert_states_.colwise().mean();
  wasserstein_scale_ = expertScale(expert_states_);
  reward_ = std::make_unique<AdversarialReward>(cfg_.learner, a, cfg_.train.sac.gamma, mean.transpose(), wasserstein_scale_, cfg_.seed);
  // SAC trains on the discriminator of the moment, for every stored transition.
  trainer_->setRewardFunction([this](rl::Batch& b) {
    const RowMatrixXd s = b.obs.cast<double>(), sn = b.next_obs.cast<double>();
    const Eigen::VectorXd term = b.done.col(0).cast<double>();
    b.reward.col(0) = reward_->transitionReward(s, sn, term).cast<float>();
  });
  prepareRunDirectory();
}

AdversarialLearner::~AdversarialLearner() = default;

void AdversarialLearner::discriminatorRound(DiscriminatorRecord& acc) {
  const AdversarialConfig& a = cfg_.adversarial;
  const rl::ReplayBuffer& buf = trainer_->buffer();
  if (buf.size() == 0 || a.updates == 0) return;
  const bool airl = cfg_.learner == LearnerKind::Airl;
  const bool log_pi = airl && a.airl_log_pi;  // AIRL's logit f - log pi (else f alone)
  const rl::Policy policy = log_pi ? trainer_->sac().policy() : rl::Policy();
  const std::size_t window = std::min<std::size_t>(buf.size(), static_cast<std::size_t>(a.learner_window));
  const int n = a.batch_size;
  rl::Batch lb;
  for (int u = 0; u < a.updates; ++u) {
    std::vector<Eigen::Index> ei(static_cast<std::size_t>(n));
    for (auto& i : ei) i = static_cast<Eigen::Index>(core::uniformBelow(rng_, static_cast<uint64_t>(expert_.size())));
    std::vector<std::size_t> slots(static_cast<std::size_t>(n));
    for (auto& sl : slots) sl = buf.slotOfAge(buf.size() - 1 - core::uniformBelow(rng_, window));
    buf.gather(slots, lb);  // (its reward column is the discriminator's; not used here)
    ExpertTransitions e{rowsOf(expert_.s, ei), rowsOf(expert_.s_next, ei), entriesOf(expert_.terminal, ei)};
    ExpertTransitions l{lb.obs.cast<double>(), lb.next_obs.cast<double>(), lb.done.col(0).cast<double>()};
    Eigen::VectorXd elp, llp;
    if (log_pi) {
      llp = policy.logProb(l.s, lb.act.cast<double>());
      elp = policy.sampledLogProb(e.s, rng_);
    } else if (airl) {
      llp = Eigen::VectorXd::Zero(n);
      elp = Eigen::VectorXd::Zero(n);
    }
    const rl::ClassifierLoss loss = reward_->update(e, l, elp, llp);
    acc.loss += loss.loss;
    acc.accuracy_expert += loss.accuracy_expert;
    acc.accuracy_learner += loss.accuracy_learner;
    ++acc.steps;
    if (u + 1 == a.updates) {
      acc.mean_reward_expert = reward_->transitionReward(e.s, e.s_next, e.terminal).mean();
      acc.mean_reward_learner = reward_->transitionReward(l.s, l.s_next, l.terminal).mean();
    }
  }
}

void AdversarialLearner::begin(int it, IterationRecord& rec, const LogFn&) {
  rec.learning_rate = cfg_.adversarial.lr;
  current_ = DiscriminatorRecord{};
  current_.iteration = it;
}

void AdversarialLearner::train(int it, long steps, const LogFn& log) {
  const AdversarialConfig& a = cfg_.adversarial;
  DiscriminatorRecord& d = current_;
  trainInRounds(*trainer_, it, steps, a.update_every, a.warmup, [&] { discriminatorRound(d); },
                [&] { return d.steps ? d.loss / d.steps : NAN; }, log);
  if (d.steps > 0) {
    d.loss /= d.steps;
    d.accuracy_expert /= d.steps;
    d.accuracy_learner /= d.steps;
  }
}

void AdversarialLearner::update(int, const std::vector<Rollout>&, IterationRecord& rec, const LogFn&) {
  rec.grad_norm = current_.steps > 0 ? current_.loss : std::nan("");
  disc_history_.push_back(current_);
}

std::string AdversarialLearner::report(const IterationRecord& r) const {
  DiscriminatorRecord d;
  for (const auto& h : disc_history_)
    if (h.iteration == r.iteration) d = h;
  const std::string verdict = verdictLine(r);
  return adversarialSummary(r, d, cfg_.iterations) + (verdict.empty() ? "" : "\n  " + verdict);
}

Learner::Description AdversarialLearner::describe() const {
  return {learnerKindNames().name(kind()) + " discriminator (" + run_dir_ + "/" + run_files::kDiscriminatorYaml + ")",
          run_dir_ + "/" + run_files::kPolicy + ", " + run_dir_ + "/" + run_files::kDiscriminator + " (" +
              std::to_string(completedIterations()) + " iterations)"};
}

io::CheckpointFields AdversarialLearner::save(const IterationRecord&, const std::string& dir, const std::string& tag) {
  // the run directory's files
  reward_->toFile(false).save(run_dir_ + "/" + run_files::kDiscriminator);
  std::ostringstream os;
  os.precision(10);
  os << "iteration,steps,loss,accuracy_expert,accuracy_learner,mean_reward_expert,mean_reward_learner\n";
  for (const auto& h : disc_history_)
    os << h.iteration << "," << h.steps << "," << h.loss << "," << h.accuracy_expert << "," << h.accuracy_learner << ","
       << h.mean_reward_expert << "," << h.mean_reward_learner << "\n";
  io::writeFileAtomic(run_dir_ + "/" + run_files::kDiscriminatorCsv, os.str());
  const rl::DiscriminatorFile f = reward_->toFile(false);
  io::DiscriminatorSummary ds;
  ds.kind = rl::discriminatorKindName(f.kind);
  ds.task = cfg_.train.task;
  ds.description = reward_->description();
  ds.parameters = reward_->parameterCount();
  ds.hidden = f.hidden;
  const bool gail = f.kind == rl::DiscriminatorKind::Gail;
  ds.input = gail ? "(s, s') standardised, 2 x state_dim" : "s (g, h) and s' (h) standardised";
  ds.learner_reward = gail ? "-log(1 - D(s, s')) = softplus(logit)"
                           : "f(s, s') = g(s) + gamma h(s') - h(s) (SAC's entropy bonus stands for -log pi)";
  ds.recovered_reward = gail ? "the learner reward per (s, s')" : "g(s)";
  ds.gamma = f.gamma;
  ds.iterations = completedIterations();
  for (const auto& h : disc_history_) ds.discriminator_steps += h.steps;
  ds.input_mean.assign(f.input_mean.data(), f.input_mean.data() + f.input_mean.size());
  ds.input_scale.assign(f.input_scale.data(), f.input_scale.data() + f.input_scale.size());
  io::writeFileAtomic(run_dir_ + "/" + run_files::kDiscriminatorYaml, io::discriminatorSummaryText(ds));
  // the checkpoint: the network with its optimiser, the batches' random state, the statistics
  io::CheckpointFields c;
  const std::string disc_file = "discriminator_" + tag + ".bin";
  reward_->toFile(true).save(dir + "/" + disc_file);
  std::ostringstream rng;
  rng << rng_;
  c.keys.emplace_back("discriminator", io::CheckpointValue::ofText(disc_file));
  c.keys.emplace_back("rng", io::CheckpointValue::ofText(rng.str()));
  c.files = {disc_file};
  c.columns = discriminatorColumns();
  for (const DiscriminatorRecord& d : disc_history_)
    c.rows.push_back({static_cast<double>(d.steps), d.loss, d.accuracy_expert, d.accuracy_learner, d.mean_reward_expert,
                      d.mean_reward_learner});
  return c;
}

std::vector<std::string> AdversarialLearner::restore(const io::CheckpointState& st, const std::string& dir,
                                                     const std::string& state, std::vector<IterationRecord>& history) {
  const std::string df = st.own.text("discriminator");
  reward_->restore(rl::DiscriminatorFile::load(dir + "/" + df));
  std::istringstream rng(st.own.text("rng"));
  rng >> rng_;
  if (!rng) throw std::runtime_error(state + ": unreadable rng state");
  disc_history_.clear();
  for (std::size_t r = 0; r < history.size(); ++r) {
    std::vector<double> v;
    for (const std::string& c : discriminatorColumns()) {
      const std::optional<double> x = st.value(r, c);
      if (!x) throw std::invalid_argument("history_columns: no column '" + c + "'");
      v.push_back(*x);
    }
    DiscriminatorRecord d;
    d.iteration = history[r].iteration;
    d.steps = static_cast<int>(v[0]);
    d.loss = v[1];
    d.accuracy_expert = v[2];
    d.accuracy_learner = v[3];
    d.mean_reward_expert = v[4];
    d.mean_reward_learner = v[5];
    disc_history_.push_back(d);
  }
  return {df};
}

std::string adversarialSummary(const IterationRecord& r, const DiscriminatorRecord& d, int iterations) {
  char buf[400];
  if (d.steps == 0) {  // the ground-truth reference (or no round yet)
    std::snprintf(buf, sizeof buf,
                  "iteration %d/%d  return(gt) %.1f +- %.1f  vx %.2f  W1 %.3g  env steps %ld (+%ld)  %.0f s  ETA %.0f s",
                  r.iteration, iterations, r.return_gt_mean, r.return_gt_std, r.x_velocity_mean, r.wasserstein,
                  r.env_steps_total, r.env_steps_iteration, r.wall_s_iteration, r.eta_s);
    return buf;
  }
  std::snprintf(buf, sizeof buf,
                "iteration %d/%d  D loss %.4f (accuracy expert %.2f, learner %.2f; reward expert %.3f, learner %.3f)  "
                "return(gt) %.1f +- %.1f  vx %.2f  W1 %.3g  env steps %ld (+%ld)  %.0f s  ETA %.0f s",
                r.iteration, iterations, d.loss, d.accuracy_expert, d.accuracy_learner, d.mean_reward_expert,
                d.mean_reward_learner, r.return_gt_mean, r.return_gt_std, r.x_velocity_mean, r.wasserstein,
                r.env_steps_total, r.env_steps_iteration, r.wall_s_iteration, r.eta_s);
  return buf;
}

}  // namespace treward::learn
