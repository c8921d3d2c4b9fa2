#include "treward/rl/sac_core.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "treward/core/parallel.h"
#include "treward/rl/gemm.h"

namespace treward::rl {

// ---------------------------------------------------------------------------------------------
// SacConfig
// ---------------------------------------------------------------------------------------------
namespace {
[[noreturn]] void badConfig(const std::string& field, const std::string& msg) {
  throw std::invalid_argument("SacConfig." + field + ": " + msg);
}
}  // namespace

int SacConfig::autoThreads() { return core::availableCpus() >= 2 ? 2 : 1; }

gemm::Precision SacConfig::resolvedPrecision() const {
  if (precision != gemm::Precision::Auto) return precision;
  return gemm::bf16Available() ? gemm::Precision::Bf16 : gemm::Precision::Fp32;
}

int SacConfig::resolvedThreads() const { return threads == 0 ? autoThreads() : std::min(threads, 2); }

void SacConfig::validate() const {
  if (obs_dim < 1) badConfig("obs_dim", "must be >= 1, got " + std::to_string(obs_dim));
  if (act_dim < 1) badConfig("act_dim", "must be >= 1, got " + std::to_string(act_dim));
  if (hidden.empty()) badConfig("hidden", "needs at least one hidden layer");
  for (std::size_t i = 0; i < hidden.size(); ++i)
    if (hidden[i] < 1)
      badConfig("hidden[" + std::to_string(i) + "]",
                "must be >= 1, got " + std::to_string(hidden[i]));
  auto inside = [](const char* field, double v, const core::Interval& range) {
    const std::string r = range.text();
    if (!range.contains(v))
      badConfig(field, "must be " + std::string(r[0] == '(' || r[0] == '[' ? "in " : "") + r + ", got " +
                           std::to_string(v));
  };
  inside("gamma", gamma, kGammaRange);
  inside("tau", tau, kTauRange);
  inside("lr", lr, kLrRange);
  if (batch_size < 1) badConfig("batch_size", "must be >= 1, got " + std::to_string(batch_size));
  inside("init_alpha", init_alpha, kInitAlphaRange);
  if (!std::isnan(target_entropy) && !std::isfinite(target_entropy))
    badConfig("target_entropy", "must be finite or NaN (= -act_dim)");
  if (!(log_std_min < log_std_max) || !std::isfinite(log_std_min) || !std::isfinite(log_std_max))
    badConfig("log_std_min/log_std_max", "need finite log_std_min < log_std_max, got " +
                                             std::to_string(log_std_min) + ", " +
                                             std::to_string(log_std_max));
  if (threads < 0) badConfig("threads", "must be >= 0 (0 = auto), got " + std::to_string(threads));
  if (precision == gemm::Precision::Bf16 && !gemm::bf16Available())
    badConfig("precision", std::string("bf16 needs ") +
                               (gemm::detail::bf16Compiled() ? "a CPU with AVX512-BF16, which this one has not"
                                                             : "a build with oneDNN (libdnnl-dev; ./scripts/setup)") +
                               ": use fp32");
  if (action_low.size() != action_high.size())
    badConfig("action_low/action_high", "sizes differ (" + std::to_string(action_low.size()) +
                                            " vs " + std::to_string(action_high.size()) + ")");
  if (action_low.size() != 0) {
    if (action_low.size() != act_dim)
      badConfig("action_low", "has " + std::to_string(action_low.size()) + " values, act_dim is " +
                                  std::to_string(act_dim));
    for (int j = 0; j < act_dim; ++j)
      if (!(action_low[j] < action_high[j]) || !std::isfinite(action_low[j]) ||
          !std::isfinite(action_high[j]))
        badConfig("action_low/action_high[" + std::to_string(j) + "]",
                  "need finite low < high, got " + std::to_string(action_low[j]) + ", " +
                      std::to_string(action_high[j]));
  }
}

double SacConfig::targetEntropy() const {
  return std::isnan(target_entropy) ? -static_cast<double>(act_dim) : target_entropy;
}
Eigen::VectorXf SacConfig::low() const {
  return action_low.size() ? action_low : Eigen::VectorXf::Constant(act_dim, -1.0f);
}
Eigen::VectorXf SacConfig::high() const {
  return action_high.size() ? action_high : Eigen::VectorXf::Constant(act_dim, 1.0f);
}

// ---------------------------------------------------------------------------------------------
// Squashed Gaussian
// ---------------------------------------------------------------------------------------------
template <class S>
void squashForward(int n, int A, const S* out, const S* eps, S lo, S hi, S* a, S* logp, S* sigma,
                   S* work) {
  using Arr = Eigen::Array<S, Eigen::Dynamic, 1>;
  const Eigen::Index nA = static_cast<Eigen::Index>(n) * A;
  if (eps == nullptr) {
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < A; ++j) work[i * A + j] = out[i * 2 * A + j];
    Eigen::Map<Arr>(a, nA) = Eigen::Map<const Arr>(work, nA).tanh();
    return;
  }
  // sigma <- clamp(log_std); a <- mean (contiguous copies so the math below is 1-D vectorised)
  for (int i = 0; i < n; ++i) {
    const S* row = out + static_cast<std::ptrdiff_t>(i) * 2 * A;
    for (int j = 0; j < A; ++j) {
      a[i * A + j] = row[j];
      sigma[i * A + j] = std::min(std::max(row[A + j], lo), hi);
    }
  }
  Eigen::Map<Arr> ls(sigma, nA), u(a, nA), w(work, nA);
  const Eigen::Map<const Arr> e(eps, nA);
  // Gaussian part of log p, per element: -eps^2/2 - log_std
  w = S(-0.5) * e.square() - ls;
  // Row sums by explicit loops (fixed order, independent of buffer addresses).
  for (int i = 0; i < n; ++i) {
    S sum = 0;
    for (int j = 0; j < A; ++j) sum += work[i * A + j];
    logp[i] = sum;
  }
  ls = ls.exp();   // sigma
  u = u + ls * e;  // u = mean + sigma eps
  // tanh correction 2 (log 2 - u - softplus(-2u)), softplus(x) = max(x, 0) + log1p(exp(-|x|))
  const S log2 = static_cast<S>(0.69314718055994530942);
  w = S(2) * (log2 - u - ((S(-2) * u).max(S(0)) + (S(-2) * u.abs()).exp().log1p()));
  const S c = static_cast<S>(-0.5 * std::log(2.0 * 3.14159265358979323846) * A);
  for (int i = 0; i < n; ++i) {
    S sum = 0;
    for (int j = 0; j < A; ++j) sum += work[i * A + j];
    logp[i] = logp[i] + c - sum;
  }
  u = u.tanh();
}

template <class S>
void squashBackward(int n, int A, const S* out, const S* eps, const S* a, const S* sigma,
                    const S* da, const S* dlogp, S lo, S hi, S* dout) {
  for (int i = 0; i < n; ++i) {
    const S g = dlogp[i];
    const S* row = out + static_cast<std::ptrdiff_t>(i) * 2 * A;
    S* drow = dout + static_cast<std::ptrdiff_t>(i) * 2 * A;
    for (int j = 0; j < A; ++j) {
      const int k = i * A + j;
      // d logp / du = 2 tanh(u) (from the correction term); d a / du = 1 - a^2
      const S du = da[k] * (S(1) - a[k] * a[k]) + g * S(2) * a[k];
      drow[j] = du;
      const S ls = row[A + j];
      const bool inside = ls >= lo && ls <= hi;
      drow[A + j] = inside ? du * sigma[k] * eps[k] - g : S(0);
    }
  }
}

void scaleActions(int n, int A, const float* a_norm, const Eigen::VectorXf& low,
                  const Eigen::VectorXf& high, float* a_env) {
  for (int j = 0; j < A; ++j) {
    const float half = 0.5f * (high[j] - low[j]);
    const float lo = low[j];
    for (int i = 0; i < n; ++i) a_env[i * A + j] = lo + (a_norm[i * A + j] + 1.0f) * half;
  }
}

void unscaleActions(int n, int A, const float* a_env, const Eigen::VectorXf& low,
                    const Eigen::VectorXf& high, float* a_norm) {
  for (int j = 0; j < A; ++j) {
    const float inv_half = 2.0f / (high[j] - low[j]);
    const float lo = low[j];
    for (int i = 0; i < n; ++i) a_norm[i * A + j] = (a_env[i * A + j] - lo) * inv_half - 1.0f;
  }
}

// ---------------------------------------------------------------------------------------------
// SacCore
// ---------------------------------------------------------------------------------------------
namespace {
// Mean in a fixed order (double accumulation), independent of the vector's address.
template <class S>
double mean(const Vec<S>& v) {
  double s = 0;
  for (Eigen::Index i = 0; i < v.size(); ++i) s += static_cast<double>(v[i]);
  return v.size() ? s / static_cast<double>(v.size()) : 0.0;
}
}  // namespace

template <class S>
struct SacCore<S>::Lane {
  MlpActivations<S> cur;  // critic k on [obs | act]
  MlpActivations<S> tgt;  // target k on [next_obs | a'], then critic k on [obs | a~]
  Vec<S> q, qt, dq;       // Q_k(s, a), Qt_k(s', a'), dLoss/dQ_k
  Vec<S> qp;              // Q_k(s, a~)
  MlpBackwardScratch<S> scratch;
  std::vector<int> idx;  // rows where this critic is the minimum in the actor step
  RowMat<S> g0, g1, da;  // compact gradients of the actor-step critic backward
};

template <class S>
SacCore<S>::SacCore(const SacConfig& cfg) : cfg_(cfg) {
  cfg_.validate();
  cfg_.precision = cfg_.resolvedPrecision();  // the products run at Fp32 or Bf16, never at Auto
  O_ = cfg_.obs_dim;
  A_ = cfg_.act_dim;
  X_ = O_ + A_;
  std::vector<int> as{O_}, cs{X_};
  for (int h : cfg_.hidden) {
    as.push_back(h);
    cs.push_back(h);
  }
  as.push_back(2 * A_);
  cs.push_back(1);
  actor_shape_ = MlpShape(as);
  critic_shape_ = MlpShape(cs);
  actor_.assign(actor_shape_.paramCount(), S(0));
  critics_.assign(2 * criticSize(), S(0));
  targets_.assign(2 * criticSize(), S(0));
  actor_grad_.assign(actor_.size(), S(0));
  critic_grad_.assign(critics_.size(), S(0));
  actor_adam_ = Adam<S>(actor_.size(), cfg_.lr);
  critic_adam_ = Adam<S>(critics_.size(), cfg_.lr);
  alpha_adam_ = Adam<S>(1, cfg_.lr);
  log_alpha_ = static_cast<S>(std::log(cfg_.init_alpha));
  lanes_ = std::make_unique<LanePair>(cfg_.resolvedThreads());
  lane_.push_back(std::make_unique<Lane>());
  lane_.push_back(std::make_unique<Lane>());
  resize(cfg_.batch_size);
}

template <class S>
SacCore<S>::~SacCore() = default;

template <class S>
void SacCore<S>::initParams(std::mt19937_64& rng) {
  actor_shape_.initParams(actor_.data(), rng);
  critic_shape_.initParams(critics_.data(), rng);
  critic_shape_.initParams(critics_.data() + criticSize(), rng);
  targets_ = critics_;
  log_alpha_ = static_cast<S>(std::log(cfg_.init_alpha));
  actor_adam_ = Adam<S>(actor_.size(), cfg_.lr);
  critic_adam_ = Adam<S>(critics_.size(), cfg_.lr);
  alpha_adam_ = Adam<S>(1, cfg_.lr);
}

template <class S>
S SacCore<S>::alpha() const {
  return std::exp(log_alpha_);
}

template <class S>
void SacCore<S>::resize(int n) {
  if (n == n_) return;
  n_ = n;
  xc_.resize(n, X_);
  xn_.resize(n, X_);
  xp_.resize(n, X_);
  act_next_.resize(actor_shape_, n);
  act_cur_.resize(actor_shape_, n);
  for (RowMat<S>* m :
       {&sigma_next_, &sigma_cur_, &a_next_, &a_cur_, &eps_cur_, &work_next_, &work_cur_, &dact_})
    m->resize(n, A_);
  logp_next_.resize(n);
  logp_cur_.resize(n);
  y_.resize(n);
  dlogp_.resize(n);
  actor_scratch_.resize(actor_shape_, n);
  int hmax = 0;
  for (int h : cfg_.hidden) hmax = std::max(hmax, h);
  for (auto& L : lane_) {
    L->cur.resize(critic_shape_, n);
    L->tgt.resize(critic_shape_, n);
    L->q.resize(n);
    L->qt.resize(n);
    L->qp.resize(n);
    L->dq.resize(n);
    L->scratch.resize(critic_shape_, n);
    L->idx.reserve(n);
    L->g0.resize(n, hmax);
    L->g1.resize(n, hmax);
    L->da.resize(n, A_);
  }
}

template <class S>
void SacCore<S>::loadBatch(const BatchRef<S>& b) {
  if (b.n < 1) throw std::invalid_argument("SacCore: empty batch");
  resize(b.n);
  for (int i = 0; i < b.n; ++i) {
    std::copy_n(b.obs + static_cast<std::ptrdiff_t>(i) * O_, O_, xc_.row(i).data());
    std::copy_n(b.act + static_cast<std::ptrdiff_t>(i) * A_, A_, xc_.row(i).data() + O_);
    std::copy_n(b.next_obs + static_cast<std::ptrdiff_t>(i) * O_, O_, xn_.row(i).data());
    std::copy_n(b.obs + static_cast<std::ptrdiff_t>(i) * O_, O_, xp_.row(i).data());
  }
}

template <class S>
void SacCore<S>::actorForward(bool next, const S* eps) {
  const S lo = static_cast<S>(cfg_.log_std_min), hi = static_cast<S>(cfg_.log_std_max);
  const int n = n_;
  RowMat<S>& x = next ? xn_ : xc_;  // obs columns of the critic input
  MlpActivations<S>& acts = next ? act_next_ : act_cur_;
  mlpForward(actor_shape_, actor_.data(), n, x.data(), X_, acts);
  RowMat<S>& a = next ? a_next_ : a_cur_;
  squashForward(n, A_, acts.act.back().data(), eps, lo, hi, a.data(),
                next ? logp_next_.data() : logp_cur_.data(),
                next ? sigma_next_.data() : sigma_cur_.data(),
                next ? work_next_.data() : work_cur_.data());
  RowMat<S>& dst = next ? xn_ : xp_;
  for (int i = 0; i < n; ++i) std::copy_n(a.row(i).data(), A_, dst.row(i).data() + O_);
}

// which: 0 = critic k on [obs | act], 1 = target k on [next_obs | a'], 2 = critic k on [obs | a~]
template <class S>
void SacCore<S>::criticForward(int k, int which) {
  Lane& L = *lane_[k];
  const S* p = (which == 1 ? targets_.data() : critics_.data()) + k * criticSize();
  const RowMat<S>& x = which == 0 ? xc_ : which == 1 ? xn_ : xp_;
  MlpActivations<S>& acts = which == 0 ? L.cur : L.tgt;
  mlpForward(critic_shape_, p, n_, x.data(), X_, acts);
  Vec<S>& q = which == 0 ? L.q : which == 1 ? L.qt : L.qp;
  q = Eigen::Map<const Vec<S>>(acts.act.back().data(), n_);
}

template <class S>
S SacCore<S>::criticTargetsAndLoss(const BatchRef<S>& b, S alpha) {
  const S gamma = static_cast<S>(cfg_.gamma);
  const int n = n_;
  Lane& L0 = *lane_[0];
  Lane& L1 = *lane_[1];
  double loss = 0;
  const S inv_n = S(1) / static_cast<S>(n);
  for (int i = 0; i < n; ++i) {
    const S qn = std::min(L0.qt[i], L1.qt[i]) - alpha * logp_next_[i];
    const S y = b.reward[i] + gamma * (S(1) - b.done[i]) * qn;
    y_[i] = y;
    const S e0 = L0.q[i] - y, e1 = L1.q[i] - y;
    loss += static_cast<double>(e0) * e0 + static_cast<double>(e1) * e1;
    L0.dq[i] = e0 * inv_n;
    L1.dq[i] = e1 * inv_n;
  }
  return static_cast<S>(0.5 * loss / n);
}

template <class S>
void SacCore<S>::criticBackward(int k) {
  Lane& L = *lane_[k];
  mlpBackward(critic_shape_, critics_.data() + k * criticSize(), n_, xc_.data(), X_, L.cur,
              L.dq.data(), 1, L.scratch, critic_grad_.data() + k * criticSize());
}

template <class S>
S SacCore<S>::actorLossAndSelect(S alpha) {
  Lane& L0 = *lane_[0];
  Lane& L1 = *lane_[1];
  L0.idx.clear();
  L1.idx.clear();
  double loss = 0;
  for (int i = 0; i < n_; ++i) {
    const bool first = L0.qp[i] <= L1.qp[i];
    (first ? L0 : L1).idx.push_back(i);
    loss += static_cast<double>(alpha * logp_cur_[i] - (first ? L0.qp[i] : L1.qp[i]));
  }
  return static_cast<S>(loss / n_);
}

// dLoss/da~ through critic k, only on the rows where critic k is the minimum; the rows are
// compacted so that the products run on those rows only (the others have zero gradient).
template <class S>
void SacCore<S>::criticBackwardPi(int k) {
  Lane& L = *lane_[k];
  const int m = static_cast<int>(L.idx.size());
  if (m == 0) return;
  const S* p = critics_.data() + k * criticSize();
  const int nl = critic_shape_.layers();
  const S c = S(-1) / static_cast<S>(n_);  // dLoss/dQ on a selected row
  // Output layer (width 1): g = c * w_out^T, masked by the ReLU of the last hidden layer.
  // (Eigen row expressions: branch-free and vectorised; all buffers are Eigen-allocated.)
  using RowArr = Eigen::Array<S, 1, Eigen::Dynamic>;
  {
    const int h = critic_shape_.in(nl - 1);
    const Eigen::Map<const RowArr> w(p + critic_shape_.weightOffset(nl - 1), h);  // h x 1
    const RowMat<S>& a = L.tgt.act[nl - 2];
    for (int r = 0; r < m; ++r)
      L.g0.row(r).head(h).array() = (a.row(L.idx[r]).array() > S(0)).select(c * w, S(0));
  }
  RowMat<S>* g = &L.g0;
  RowMat<S>* g2 = &L.g1;
  const int ldg = static_cast<int>(L.g0.cols());
  for (int l = nl - 2; l >= 1; --l) {  // hidden layers: g2 = g W_l^T, ReLU of layer l - 1
    const int in = critic_shape_.in(l), out = critic_shape_.out(l);
    gemm::matmul(m, in, out, g->data(), ldg, false, p + critic_shape_.weightOffset(l), out, true,
                 g2->data(), ldg, false);
    const RowMat<S>& a = L.tgt.act[l - 1];
    for (int r = 0; r < m; ++r)
      g2->row(r).head(in).array() =
          (a.row(L.idx[r]).array() > S(0)).select(g2->row(r).head(in).array(), S(0));
    std::swap(g, g2);
  }
  // First layer: only the action columns of the input.
  denseBackwardInput(m, X_, critic_shape_.out(0), g->data(), ldg, p + critic_shape_.weightOffset(0),
                     O_, A_, L.da.data(), A_);
  for (int r = 0; r < m; ++r) std::copy_n(L.da.row(r).data(), A_, dact_.row(L.idx[r]).data());
}

template <class S>
void SacCore<S>::squashBackwardCur(S alpha) {
  dlogp_.setConstant(alpha / static_cast<S>(n_));
  const S lo = static_cast<S>(cfg_.log_std_min), hi = static_cast<S>(cfg_.log_std_max);
  squashBackward(n_, A_, act_cur_.act.back().data(), eps_cur_.data(), a_cur_.data(),
                 sigma_cur_.data(), dact_.data(), dlogp_.data(), lo, hi,
                 actor_scratch_.grad.back().data());
}

template <class S>
void SacCore<S>::actorBackwardParams(int l) {
  const S* x = l > 0 ? act_cur_.act[l - 1].data() : xc_.data();
  const int ldx = l > 0 ? actor_shape_.in(l) : X_;
  denseBackwardParams(n_, actor_shape_.in(l), actor_shape_.out(l), x, ldx,
                      actor_scratch_.grad[l].data(), actor_shape_.out(l),
                      actor_grad_.data() + actor_shape_.weightOffset(l),
                      actor_grad_.data() + actor_shape_.biasOffset(l));
}

template <class S>
void SacCore<S>::actorBackwardInput(int l) {  // l >= 1
  const int in = actor_shape_.in(l), out = actor_shape_.out(l);
  S* g = actor_scratch_.grad[l - 1].data();
  denseBackwardInput(n_, in, out, actor_scratch_.grad[l].data(), out,
                     actor_.data() + actor_shape_.weightOffset(l), 0, in, g, in);
  reluBackward(n_, in, act_cur_.act[l - 1].data(), in, g, in);
}

template <class S>
void SacCore<S>::adamCriticRange(int k) {
  const std::size_t b = k * criticSize(), e = b + criticSize();
  critic_adam_.apply(critics_.data(), critic_grad_.data(), b, e);
}

template <class S>
void SacCore<S>::polyakRange(int k) {
  const S tau = static_cast<S>(cfg_.tau), keep = static_cast<S>(1.0 - cfg_.tau);
  S* t = targets_.data();
  const S* p = critics_.data();
  const std::size_t b = k * criticSize(), e = b + criticSize();
  for (std::size_t i = b; i < e; ++i) t[i] = t[i] * keep + tau * p[i];
}

template <class S>
UpdateStats SacCore<S>::update(const BatchRef<S>& b, const S* eps_next, const S* eps_cur) {
  // the update's products in the configured precision (the lanes' tasks take it too)
  const gemm::PrecisionScope precision(cfg_.precision);
  loadBatch(b);
  const int n = n_;
  std::copy_n(eps_cur, static_cast<std::size_t>(n) * A_, eps_cur_.data());
  const S alpha = this->alpha();
  UpdateStats st;
  st.alpha = static_cast<double>(alpha);
  LanePair& lanes = *lanes_;

  // Actor forward on s' (for the critic target) and on s (for the actor step): the actor does
  // not change before the actor step, so both are done up front.
  lanes.run([&] { actorForward(true, eps_next); }, [&] { actorForward(false, eps_cur_.data()); });
  // Critic step.
  lanes.run(
      [&] {
        criticForward(0, 1);
        criticForward(0, 0);
      },
      [&] {
        criticForward(1, 1);
        criticForward(1, 0);
      });
  st.critic_loss = static_cast<double>(criticTargetsAndLoss(b, alpha));
  st.q_mean = 0.5 * (mean(lane_[0]->q) + mean(lane_[1]->q));
  critic_adam_.beginStep();
  auto critic_lane = [&](int k) {
    criticBackward(k);
    adamCriticRange(k);
    polyakRange(k);       // the target is not needed again in this update
    criticForward(k, 2);  // Q_k(s, a~) with the updated critic, for the actor step
  };
  lanes.run([&] { critic_lane(0); }, [&] { critic_lane(1); });
  // Actor step.
  st.actor_loss = static_cast<double>(actorLossAndSelect(alpha));
  lanes.run([&] { criticBackwardPi(0); }, [&] { criticBackwardPi(1); });
  squashBackwardCur(alpha);
  const int nl = actor_shape_.layers();
  for (int l = nl - 1; l >= 1; --l)
    lanes.run([&] { actorBackwardParams(l); }, [&] { actorBackwardInput(l); });
  actor_adam_.beginStep();
  const std::size_t split = actor_shape_.layerEnd(0);
  lanes.run(
      [&] {
        actorBackwardParams(0);
        actor_adam_.apply(actor_.data(), actor_grad_.data(), 0, split);
      },
      [&] { actor_adam_.apply(actor_.data(), actor_grad_.data(), split, actor_.size()); });
  // Alpha step.
  const S mean_logp = static_cast<S>(mean(logp_cur_));
  st.entropy = -static_cast<double>(mean_logp);
  if (cfg_.auto_alpha) {
    S g = 0;
    st.alpha_loss = static_cast<double>(alphaLoss(mean_logp, &g));
    alpha_adam_.step(&log_alpha_, &g);
  }
  return st;
}

template <class S>
S SacCore<S>::criticLoss(const BatchRef<S>& b, const S* eps_next, S* grad) {
  loadBatch(b);
  actorForward(true, eps_next);
  for (int k = 0; k < 2; ++k) {
    criticForward(k, 1);
    criticForward(k, 0);
  }
  const S loss = criticTargetsAndLoss(b, alpha());
  if (grad != nullptr) {
    criticBackward(0);
    criticBackward(1);
    std::copy(critic_grad_.begin(), critic_grad_.end(), grad);
  }
  return loss;
}

template <class S>
S SacCore<S>::actorLoss(const BatchRef<S>& b, const S* eps_cur, S* grad, S* mean_logp) {
  loadBatch(b);
  std::copy_n(eps_cur, static_cast<std::size_t>(n_) * A_, eps_cur_.data());
  actorForward(false, eps_cur_.data());
  criticForward(0, 2);
  criticForward(1, 2);
  const S alpha = this->alpha();
  const S loss = actorLossAndSelect(alpha);
  if (mean_logp != nullptr) *mean_logp = static_cast<S>(mean(logp_cur_));
  if (grad != nullptr) {
    criticBackwardPi(0);
    criticBackwardPi(1);
    squashBackwardCur(alpha);
    for (int l = actor_shape_.layers() - 1; l >= 0; --l) {
      actorBackwardParams(l);
      if (l > 0) actorBackwardInput(l);
    }
    std::copy(actor_grad_.begin(), actor_grad_.end(), grad);
  }
  return loss;
}

template <class S>
S SacCore<S>::alphaLoss(S mean_logp, S* grad) const {
  const S c = mean_logp + static_cast<S>(cfg_.targetEntropy());
  if (grad != nullptr) *grad = -c;
  return -log_alpha_ * c;
}

template <class S>
void actorPolicy(const MlpShape& shape, const S* params, int n, const S* obs, int ldobs,
                 const S* eps, S log_std_min, S log_std_max, MlpActivations<S>& acts, S* a_norm,
                 S* logp, S* sigma, S* work) {
  mlpForward(shape, params, n, obs, ldobs, acts);
  squashForward(n, shape.outputDim() / 2, acts.act.back().data(), eps, log_std_min, log_std_max,
                a_norm, logp, sigma, work);
}

template <class S>
void SacCore<S>::policy(int n, const S* obs, const S* eps, S* a_norm, S* logp) {
  // Own workspaces, so that acting never disturbs the update's.
  // The outputs go through internal (Eigen-aligned) buffers: vectorised element-wise math
  // peels by address, so this keeps results independent of the caller's pointers.
  pol_sigma_.resize(n, A_);
  pol_work_.resize(n, A_);
  pol_a_.resize(n, A_);
  pol_logp_.resize(n);
  actorPolicy(actor_shape_, actor_.data(), n, obs, O_, eps, static_cast<S>(cfg_.log_std_min),
              static_cast<S>(cfg_.log_std_max), pol_acts_, pol_a_.data(), pol_logp_.data(),
              pol_sigma_.data(), pol_work_.data());
  std::copy_n(pol_a_.data(), static_cast<std::size_t>(n) * A_, a_norm);
  if (logp != nullptr && eps != nullptr) std::copy_n(pol_logp_.data(), n, logp);
}

template <class S>
double SacCore<S>::flopsPerUpdate(int batch) const {
  const double n = batch;
  auto fwd = [&](const MlpShape& s) {
    double f = 0;
    for (int l = 0; l < s.layers(); ++l) f += 2.0 * n * s.in(l)*s.out(l);
    return f;
  };
  auto inputGrads = [&](const MlpShape& s) {  // dX of layers 1.. (not of the input layer)
    double f = 0;
    for (int l = 1; l < s.layers(); ++l) f += 2.0 * n * s.in(l)*s.out(l);
    return f;
  };
  const double af = fwd(actor_shape_), cf = fwd(critic_shape_);
  double f = 2 * af + 6 * cf;                 // actor on s' and s; 2 targets + 2x2 critics
  f += 2 * (cf + inputGrads(critic_shape_));  // critic step backward (weights + inputs)
  // actor-step critic backward, compacted to n rows in total, to the action columns only
  f += inputGrads(critic_shape_) + 2.0 * n * A_ * critic_shape_.out(0);
  f += af + inputGrads(actor_shape_);  // actor backward
  return f;
}

template void squashForward<float>(int, int, const float*, const float*, float, float, float*,
                                   float*, float*, float*);
template void squashForward<double>(int, int, const double*, const double*, double, double, double*,
                                    double*, double*, double*);
template void squashBackward<float>(int, int, const float*, const float*, const float*,
                                    const float*, const float*, const float*, float, float, float*);
template void squashBackward<double>(int, int, const double*, const double*, const double*,
                                     const double*, const double*, const double*, double, double,
                                     double*);
template void actorPolicy<float>(const MlpShape&, const float*, int, const float*, int,
                                 const float*, float, float, MlpActivations<float>&, float*, float*,
                                 float*, float*);
template void actorPolicy<double>(const MlpShape&, const double*, int, const double*, int,
                                  const double*, double, double, MlpActivations<double>&, double*,
                                  double*, double*, double*);
template class SacCore<float>;
template class SacCore<double>;

}  // namespace treward::rl
