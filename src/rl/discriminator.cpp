#include "treward/rl/discriminator.h"

#include <cmath>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>

#include "binary_io.h"
#include "treward/core/random.h"
#include "treward/io/files.h"

namespace treward::rl {

double softplus(double x) { return x > 0 ? x + std::log1p(std::exp(-x)) : std::log1p(std::exp(x)); }

namespace {

double sigmoid(double x) { return x >= 0 ? 1.0 / (1.0 + std::exp(-x)) : std::exp(x) / (1.0 + std::exp(x)); }

MlpShape scalarNet(int in, const std::vector<int>& hidden, const char* what) {
  if (in < 1) throw std::invalid_argument(std::string(what) + ": input dimension must be >= 1, got " + std::to_string(in));
  if (hidden.empty()) throw std::invalid_argument(std::string(what) + ": needs at least one hidden layer");
  std::vector<int> sizes{in};
  for (int h : hidden) {
    if (h < 1) throw std::invalid_argument(std::string(what) + ": hidden layer widths must be >= 1, got " + std::to_string(h));
    sizes.push_back(h);
  }
  sizes.push_back(1);
  return MlpShape(sizes);
}

void checkOptimiser(double lr, double logit_penalty, const char* what) {
  if (!(lr > 0) || !std::isfinite(lr)) throw std::invalid_argument(std::string(what) + ": lr must be > 0");
  if (!(logit_penalty >= 0) || !std::isfinite(logit_penalty))
    throw std::invalid_argument(std::string(what) + ": logit_penalty must be >= 0");
}

// Outputs of a scalar network on the rows of x.
Eigen::VectorXd forward(const MlpShape& shape, const double* params, const RowMatrixXd& x) {
  if (x.cols() != shape.inputDim())
    throw std::invalid_argument("discriminator: rows have " + std::to_string(x.cols()) + " values, expected " +
                                std::to_string(shape.inputDim()));
  if (x.rows() == 0) return Eigen::VectorXd();
  MlpActivations<double> acts;
  mlpForward(shape, params, static_cast<int>(x.rows()), x.data(), static_cast<int>(x.cols()), acts);
  return Eigen::Map<const Eigen::VectorXd>(acts.act.back().data(), x.rows());
}

// grad += d(sum_i dout_i * net(x_i)) / dparams.
void accumulateBackward(const MlpShape& shape, const double* params, const RowMatrixXd& x, const Eigen::VectorXd& dout,
                        double* grad) {
  if (x.rows() == 0) return;
  const int rows = static_cast<int>(x.rows());
  MlpActivations<double> acts;
  mlpForward(shape, params, rows, x.data(), static_cast<int>(x.cols()), acts);
  MlpBackwardScratch<double> scratch;
  std::vector<double> g(shape.paramCount());
  mlpBackward(shape, params, rows, x.data(), static_cast<int>(x.cols()), acts, dout.data(), 1, scratch, g.data());
  for (std::size_t i = 0; i < g.size(); ++i) grad[i] += g[i];
}

std::vector<double> initialParams(const MlpShape& shape, std::mt19937_64& rng) {
  std::vector<double> p(shape.paramCount());
  shape.initParams(p.data(), rng);
  return p;
}

// One Adam step of a discriminator (GAIL's or AIRL's) on its classifier loss.
template <class Discriminator, class Batch>
ClassifierLoss adamStep(Discriminator& d, const Batch& expert, const Batch& learner) {
  std::vector<double> grad;
  const ClassifierLoss l = d.lossAndGradient(expert, learner, &grad);
  d.optimiser().step(d.params().data(), grad.data());
  return l;
}

}  // namespace

ClassifierLoss classifierLoss(const Eigen::VectorXd& le, const Eigen::VectorXd& la, double logit_penalty,
                              Eigen::VectorXd* dle, Eigen::VectorXd* dla) {
  if (le.size() == 0 || la.size() == 0) throw std::invalid_argument("discriminator: an empty expert or learner batch");
  const double ne = static_cast<double>(le.size()), na = static_cast<double>(la.size()), n = ne + na;
  ClassifierLoss out;
  double pen = 0;
  for (Eigen::Index i = 0; i < le.size(); ++i) {
    out.loss += 0.5 * softplus(-le[i]) / ne;  // -log D for the expert
    out.accuracy_expert += le[i] > 0 ? 1.0 / ne : 0.0;
    pen += le[i] * le[i];
  }
  for (Eigen::Index i = 0; i < la.size(); ++i) {
    out.loss += 0.5 * softplus(la[i]) / na;  // -log(1 - D) for the learner
    out.accuracy_learner += la[i] < 0 ? 1.0 / na : 0.0;
    pen += la[i] * la[i];
  }
  out.loss += logit_penalty * pen / n;
  if (dle) {
    dle->resize(le.size());
    for (Eigen::Index i = 0; i < le.size(); ++i) (*dle)[i] = -0.5 * sigmoid(-le[i]) / ne + 2 * logit_penalty * le[i] / n;
  }
  if (dla) {
    dla->resize(la.size());
    for (Eigen::Index i = 0; i < la.size(); ++i) (*dla)[i] = 0.5 * sigmoid(la[i]) / na + 2 * logit_penalty * la[i] / n;
  }
  return out;
}

// ---- GAIL --------------------------------------------------------------------------------------

GailDiscriminator::GailDiscriminator(int input_dim, const std::vector<int>& hidden, double lr, double logit_penalty,
                                     uint64_t seed)
    : shape_(scalarNet(input_dim, hidden, "GAIL discriminator")), logit_penalty_(logit_penalty) {
  checkOptimiser(lr, logit_penalty, "GAIL discriminator");
  std::mt19937_64 rng(core::mixedStream(seed, core::streams::mixed::kGailParameters));
  params_ = initialParams(shape_, rng);
  adam_ = Adam<double>(params_.size(), lr);
}

Eigen::VectorXd GailDiscriminator::logits(const RowMatrixXd& x) const { return forward(shape_, params_.data(), x); }

ClassifierLoss GailDiscriminator::lossAndGradient(const RowMatrixXd& expert, const RowMatrixXd& learner,
                                                  std::vector<double>* grad) const {
  Eigen::VectorXd de, da;
  const ClassifierLoss l = classifierLoss(logits(expert), logits(learner), logit_penalty_, grad ? &de : nullptr,
                                          grad ? &da : nullptr);
  if (grad) {
    grad->assign(params_.size(), 0.0);
    accumulateBackward(shape_, params_.data(), expert, de, grad->data());
    accumulateBackward(shape_, params_.data(), learner, da, grad->data());
  }
  return l;
}

ClassifierLoss GailDiscriminator::update(const RowMatrixXd& expert, const RowMatrixXd& learner) {
  return adamStep(*this, expert, learner);
}

Eigen::VectorXd GailDiscriminator::reward(const RowMatrixXd& x) const {
  Eigen::VectorXd r = logits(x);
  for (Eigen::Index i = 0; i < r.size(); ++i) r[i] = softplus(r[i]);
  return r;
}

// ---- AIRL --------------------------------------------------------------------------------------

AirlDiscriminator::AirlDiscriminator(int state_dim, const std::vector<int>& hidden, double gamma, double lr,
                                     double logit_penalty, uint64_t seed)
    : g_shape_(scalarNet(state_dim, hidden, "AIRL discriminator")),
      h_shape_(scalarNet(state_dim, hidden, "AIRL discriminator")),
      gamma_(gamma),
      logit_penalty_(logit_penalty) {
  checkOptimiser(lr, logit_penalty, "AIRL discriminator");
  if (!(gamma >= 0 && gamma <= 1)) throw std::invalid_argument("AIRL discriminator: gamma must be in [0, 1]");
  std::mt19937_64 rng(core::mixedStream(seed, core::streams::mixed::kAirlParameters));
  params_ = initialParams(g_shape_, rng);
  const std::vector<double> h = initialParams(h_shape_, rng);
  params_.insert(params_.end(), h.begin(), h.end());
  adam_ = Adam<double>(params_.size(), lr);
}

namespace {
void checkBatch(const AirlBatch& b, int dim) {
  const Eigen::Index n = b.s.rows();
  if (b.s.cols() != dim || b.s_next.cols() != dim)
    throw std::invalid_argument("AIRL batch: states have " + std::to_string(b.s.cols()) + " / " +
                                std::to_string(b.s_next.cols()) + " values, expected " + std::to_string(dim));
  if (b.s_next.rows() != n || b.terminal.size() != n || b.log_pi.size() != n)
    throw std::invalid_argument("AIRL batch: s, s_next, terminal and log_pi differ in length");
}
}  // namespace

Eigen::VectorXd AirlDiscriminator::g(const RowMatrixXd& s) const { return forward(g_shape_, params_.data(), s); }

Eigen::VectorXd AirlDiscriminator::f(const AirlBatch& b) const {
  checkBatch(b, g_shape_.inputDim());
  const double* h = params_.data() + g_shape_.paramCount();
  const Eigen::VectorXd hn = forward(h_shape_, h, b.s_next), h0 = forward(h_shape_, h, b.s);
  return g(b.s) + gamma_ * (Eigen::VectorXd::Ones(b.s.rows()) - b.terminal).cwiseProduct(hn) - h0;
}

Eigen::VectorXd AirlDiscriminator::logits(const AirlBatch& b) const { return f(b) - b.log_pi; }

ClassifierLoss AirlDiscriminator::lossAndGradient(const AirlBatch& expert, const AirlBatch& learner,
                                                  std::vector<double>* grad) const {
  Eigen::VectorXd de, da;
  const ClassifierLoss l = classifierLoss(logits(expert), logits(learner), logit_penalty_, grad ? &de : nullptr,
                                          grad ? &da : nullptr);
  if (grad) {
    grad->assign(params_.size(), 0.0);
    const double* h = params_.data() + g_shape_.paramCount();
    double* gh = grad->data() + g_shape_.paramCount();
    for (const auto& [b, d] : {std::pair<const AirlBatch&, const Eigen::VectorXd&>(expert, de),
                               std::pair<const AirlBatch&, const Eigen::VectorXd&>(learner, da)}) {
      // dlogit/dg(s) = 1, dlogit/dh(s') = gamma (1 - terminal), dlogit/dh(s) = -1
      accumulateBackward(g_shape_, params_.data(), b.s, d, grad->data());
      accumulateBackward(h_shape_, h, b.s_next,
                         (gamma_ * (Eigen::VectorXd::Ones(d.size()) - b.terminal)).cwiseProduct(d), gh);
      accumulateBackward(h_shape_, h, b.s, -d, gh);
    }
  }
  return l;
}

ClassifierLoss AirlDiscriminator::update(const AirlBatch& expert, const AirlBatch& learner) {
  return adamStep(*this, expert, learner);
}

Eigen::VectorXd AirlDiscriminator::reward(const AirlBatch& b) const { return logits(b); }

// ---- file --------------------------------------------------------------------------------------

std::string discriminatorKindName(DiscriminatorKind kind) { return kind == DiscriminatorKind::Gail ? "gail" : "airl"; }

namespace {
constexpr char kDiscMagic[9] = "TRWDSC01";
constexpr std::uint32_t kDiscVersion = 1;

std::size_t expectedParams(const DiscriminatorFile& f) {
  if (f.kind == DiscriminatorKind::Gail) return scalarNet(2 * f.state_dim, f.hidden, "GAIL discriminator").paramCount();
  return 2 * scalarNet(f.state_dim, f.hidden, "AIRL discriminator").paramCount();
}
}  // namespace

void DiscriminatorFile::save(const std::string& path) const {
  if (input_mean.size() != state_dim || input_scale.size() != state_dim)
    throw std::invalid_argument("discriminator file: input_mean / input_scale must have state_dim values");
  if (params.size() != expectedParams(*this))
    throw std::invalid_argument("discriminator file: " + std::to_string(params.size()) +
                                " parameters, the architecture has " + std::to_string(expectedParams(*this)));
  std::ostringstream os;
  bin::putHeader(os, kDiscMagic, kDiscVersion);
  bin::putString(os, discriminatorKindName(kind));
  bin::put<std::int32_t>(os, state_dim);
  bin::put<std::int32_t>(os, static_cast<std::int32_t>(hidden.size()));
  for (int h : hidden) bin::put<std::int32_t>(os, h);
  bin::put<double>(os, gamma);
  bin::putArray(os, input_mean.data(), static_cast<std::size_t>(state_dim));
  bin::putArray(os, input_scale.data(), static_cast<std::size_t>(state_dim));
  bin::putVector(os, params);
  bin::put<std::int64_t>(os, adam_steps);
  bin::putVector(os, adam_m);
  bin::putVector(os, adam_v);
  bin::writeChecked(path, os.str());
}

DiscriminatorFile DiscriminatorFile::load(const std::string& path) {
  const std::string data = io::readFile(path);
  const std::string what = "discriminator file " + path;
  std::istringstream is(data);
  bin::checkFraming(data, is, what, kDiscMagic, kDiscVersion);
  bin::Reader rd(is, what);
  DiscriminatorFile f;
  const std::string kind = rd.getString("kind", 16);
  if (kind != "gail" && kind != "airl") rd.fail("unknown kind '" + kind + "' (gail or airl)");
  f.kind = kind == "gail" ? DiscriminatorKind::Gail : DiscriminatorKind::Airl;
  f.state_dim = rd.get<std::int32_t>("state_dim");
  if (f.state_dim < 1 || f.state_dim > (1 << 20)) rd.fail("implausible state_dim " + std::to_string(f.state_dim));
  const auto nh = rd.get<std::int32_t>("number of hidden layers");
  if (nh < 1 || nh > 64) rd.fail("implausible number of hidden layers " + std::to_string(nh));
  for (int i = 0; i < nh; ++i) {
    const int h = rd.get<std::int32_t>("hidden size");
    if (h < 1 || h > (1 << 20)) rd.fail("implausible hidden size " + std::to_string(h));
    f.hidden.push_back(h);
  }
  f.gamma = rd.get<double>("gamma");
  f.input_mean.resize(f.state_dim);
  f.input_scale.resize(f.state_dim);
  rd.getArray(f.input_mean.data(), static_cast<std::size_t>(f.state_dim), "input_mean");
  rd.getArray(f.input_scale.data(), static_cast<std::size_t>(f.state_dim), "input_scale");
  rd.getVector(f.params, expectedParams(f), "parameters");
  f.adam_steps = rd.get<std::int64_t>("adam_steps");
  const auto nm = rd.get<std::uint64_t>("adam_m size");
  if (nm != 0 && nm != f.params.size()) rd.fail("adam_m has " + std::to_string(nm) + " values");
  f.adam_m.resize(nm);
  rd.getArray(f.adam_m.data(), nm, "adam_m");
  rd.getVector(f.adam_v, nm, "adam_v");
  return f;
}

}  // namespace treward::rl
