#include "treward/rl/sac.h"

#include <cmath>
#include <cstring>
#include <sstream>
#include <stdexcept>

#include "binary_io.h"
#include "treward/io/files.h"
#include "treward/rl/normal.h"
#include "treward/rl/sac_core.h"

namespace treward::rl {

namespace {
constexpr char kMagic[9] = "TRWSACK1";
constexpr std::uint32_t kVersion = 1;

void putAdam(std::ostream& os, const Adam<float>& a) {
  bin::put<std::int64_t>(os, a.steps());
  bin::putVector(os, a.m());
  bin::putVector(os, a.v());
}

void getAdam(bin::Reader& rd, Adam<float>& a, const char* name) {
  const auto t = rd.get<std::int64_t>(name);
  if (t < 0) rd.fail(std::string("negative step count for ") + name);
  std::vector<float> m, v;
  rd.getVector(m, a.size(), name);
  rd.getVector(v, a.size(), name);
  a.m() = std::move(m);
  a.v() = std::move(v);
  a.setSteps(t);
}
}  // namespace

Sac::Sac(const SacConfig& cfg) : cfg_(cfg) {
  cfg_.validate();
  cfg_.threads = cfg_.resolvedThreads();  // config() says what the agent runs with
  cfg_.precision = cfg_.resolvedPrecision();
  core_ = std::make_unique<SacCore<float>>(cfg_);
  rng_.seed(cfg_.seed);
  core_->initParams(rng_);
  low_ = cfg_.low();
  high_ = cfg_.high();
}

Sac::~Sac() = default;
Sac::Sac(Sac&&) noexcept = default;
Sac& Sac::operator=(Sac&&) noexcept = default;

double Sac::alpha() const { return static_cast<double>(core_->alpha()); }
int Sac::threads() const { return core_->threads(); }
double Sac::flopsPerUpdate() const { return core_->flopsPerUpdate(cfg_.batch_size); }

void Sac::act(const float* obs, int n, float* actions, bool deterministic) {
  if (n < 1) return;
  const int A = cfg_.act_dim;
  act_out_.resize(n, A);
  const float* eps = nullptr;
  if (!deterministic) {
    act_eps_.resize(n, A);
    fillNormal(rng_, act_eps_.data(), static_cast<std::size_t>(n) * A);
    eps = act_eps_.data();
  }
  core_->policy(n, obs, eps, act_out_.data());
  scaleActions(n, A, act_out_.data(), low_, high_, actions);
}

void Sac::randomActions(int n, float* actions) {
  const int A = cfg_.act_dim;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < A; ++j) {
      const float u = static_cast<float>(rng_() >> 40) * 0x1p-24f;  // [0, 1)
      actions[i * A + j] = low_[j] + u * (high_[j] - low_[j]);
    }
}

UpdateStats Sac::update(const ReplayBuffer& buffer) {
  if (buffer.obsDim() != cfg_.obs_dim || buffer.actDim() != cfg_.act_dim)
    throw std::invalid_argument("Sac::update: replay buffer has obs_dim " +
                                std::to_string(buffer.obsDim()) + ", act_dim " +
                                std::to_string(buffer.actDim()) + "; the agent has " +
                                std::to_string(cfg_.obs_dim) + ", " + std::to_string(cfg_.act_dim));
  const int n = cfg_.batch_size, A = cfg_.act_dim;
  buffer.sample(n, rng_, batch_);
  act_norm_.resize(n, A);
  unscaleActions(n, A, batch_.act.data(), low_, high_, act_norm_.data());
  eps_next_.resize(n, A);
  eps_cur_.resize(n, A);
  fillNormal(rng_, eps_next_.data(), static_cast<std::size_t>(n) * A);
  fillNormal(rng_, eps_cur_.data(), static_cast<std::size_t>(n) * A);
  BatchRef<float> b;
  b.n = n;
  b.obs = batch_.obs.data();
  b.act = act_norm_.data();
  b.reward = batch_.reward.data();
  b.next_obs = batch_.next_obs.data();
  b.done = batch_.done.data();
  const UpdateStats st = core_->update(b, eps_next_.data(), eps_cur_.data());
  ++updates_;
  return st;
}

Policy Sac::policy() const {
  return Policy(core_->actorShape().sizes(), core_->actorParams(), low_, high_, cfg_.log_std_min,
                cfg_.log_std_max);
}

void Sac::savePolicy(const std::string& path) const { policy().save(path); }

void Sac::saveCheckpoint(const std::string& path, const ReplayBuffer* buffer) const {
  std::ostringstream os;
  bin::putHeader(os, kMagic, kVersion);
  bin::put<std::int32_t>(os, cfg_.obs_dim);
  bin::put<std::int32_t>(os, cfg_.act_dim);
  bin::put<std::int32_t>(os, static_cast<std::int32_t>(cfg_.hidden.size()));
  for (int h : cfg_.hidden) bin::put<std::int32_t>(os, h);
  for (double v : {cfg_.gamma, cfg_.tau, cfg_.lr, cfg_.init_alpha, cfg_.target_entropy,
                   cfg_.log_std_min, cfg_.log_std_max})
    bin::put<double>(os, v);
  bin::put<std::int32_t>(os, cfg_.batch_size);
  bin::put<std::uint8_t>(os, cfg_.auto_alpha ? 1 : 0);
  bin::put<std::uint64_t>(os, cfg_.seed);
  bin::putArray(os, low_.data(), static_cast<std::size_t>(low_.size()));
  bin::putArray(os, high_.data(), static_cast<std::size_t>(high_.size()));
  bin::put<std::int64_t>(os, updates_);
  std::ostringstream rs;
  rs << rng_;
  bin::putString(os, rs.str());
  bin::putVector(os, core_->actorParams());
  bin::putVector(os, core_->criticParams());
  bin::putVector(os, core_->targetParams());
  bin::put<float>(os, core_->logAlpha());
  putAdam(os, core_->actorAdam());
  putAdam(os, core_->criticAdam());
  putAdam(os, core_->alphaAdam());
  bin::put<std::uint8_t>(os, buffer != nullptr ? 1 : 0);
  if (buffer != nullptr) buffer->save(os);
  if (!os) throw std::runtime_error(path + ": could not serialise the checkpoint");
  bin::writeChecked(path, os.str());
}

void Sac::loadCheckpoint(const std::string& path, ReplayBuffer* buffer) {
  const std::string data = io::readFile(path);
  const std::string what = "SAC checkpoint " + path;
  std::istringstream is(data);
  bin::checkFraming(data, is, what, kMagic, kVersion);
  bin::Reader rd(is, what);

  auto expectDim = [&](const char* field, long file, long mine) {
    if (file != mine)
      rd.fail(std::string("size mismatch: ") + field + " is " + std::to_string(file) +
              " in the checkpoint but " + std::to_string(mine) + " in this agent");
  };
  expectDim("obs_dim", rd.get<std::int32_t>("obs_dim"), cfg_.obs_dim);
  expectDim("act_dim", rd.get<std::int32_t>("act_dim"), cfg_.act_dim);
  const auto nh = rd.get<std::int32_t>("number of hidden layers");
  expectDim("number of hidden layers", nh, static_cast<long>(cfg_.hidden.size()));
  for (std::size_t i = 0; i < cfg_.hidden.size(); ++i)
    expectDim(("hidden[" + std::to_string(i) + "]").c_str(), rd.get<std::int32_t>("hidden"),
              cfg_.hidden[i]);
  for (int i = 0; i < 7; ++i) rd.get<double>("hyper-parameters");  // informative only
  rd.get<std::int32_t>("batch_size");
  rd.get<std::uint8_t>("auto_alpha");
  rd.get<std::uint64_t>("seed");
  Eigen::VectorXf low(cfg_.act_dim), high(cfg_.act_dim);
  rd.getArray(low.data(), static_cast<std::size_t>(cfg_.act_dim), "action_low");
  rd.getArray(high.data(), static_cast<std::size_t>(cfg_.act_dim), "action_high");
  for (int j = 0; j < cfg_.act_dim; ++j)
    if (low[j] != low_[j] || high[j] != high_[j])
      rd.fail("action bounds differ from this agent's at index " + std::to_string(j) + " ([" +
              std::to_string(low[j]) + ", " + std::to_string(high[j]) + "] vs [" +
              std::to_string(low_[j]) + ", " + std::to_string(high_[j]) + "])");
  const auto updates = rd.get<std::int64_t>("update counter");
  if (updates < 0) rd.fail("negative update counter");
  const std::string rng_text = rd.getString("rng state");
  std::mt19937_64 rng;
  {
    std::istringstream rs(rng_text);
    rs >> rng;
    if (!rs) rd.fail("unreadable rng state");
  }
  // Read everything into a fresh core first, so a bad file leaves this agent untouched.
  auto core = std::make_unique<SacCore<float>>(cfg_);
  rd.getVector(core->actorParams(), core->actorParams().size(), "actor parameters");
  rd.getVector(core->criticParams(), core->criticParams().size(), "critic parameters");
  rd.getVector(core->targetParams(), core->targetParams().size(), "target parameters");
  core->logAlpha() = rd.get<float>("log_alpha");
  getAdam(rd, core->actorAdam(), "actor Adam state");
  getAdam(rd, core->criticAdam(), "critic Adam state");
  getAdam(rd, core->alphaAdam(), "alpha Adam state");
  const bool has_buffer = rd.get<std::uint8_t>("buffer flag") != 0;
  if (buffer != nullptr) {
    if (!has_buffer) rd.fail("the checkpoint holds no replay buffer");
    ReplayBuffer loaded(1, 1, 1);
    try {
      loaded.load(is);
    } catch (const std::runtime_error& e) {
      rd.fail(e.what());
    }
    if (loaded.obsDim() != cfg_.obs_dim || loaded.actDim() != cfg_.act_dim)
      rd.fail("size mismatch: stored replay buffer has obs_dim " + std::to_string(loaded.obsDim()) +
              ", act_dim " + std::to_string(loaded.actDim()));
    *buffer = std::move(loaded);
  }
  core_ = std::move(core);
  rng_ = rng;
  updates_ = static_cast<long>(updates);
}

}  // namespace treward::rl
