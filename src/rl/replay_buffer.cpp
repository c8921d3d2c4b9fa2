#include "treward/rl/replay_buffer.h"

#include <algorithm>
#include <cmath>
#include <istream>
#include <ostream>
#include <stdexcept>
#include <sstream>
#include <string>

#include "binary_io.h"
#include "treward/rl/normal.h"

namespace treward::rl {

namespace {
constexpr char kMagic[9] = "TRWRBUF1";
constexpr std::uint32_t kVersion = 1;
constexpr char kChunkMagic[9] = "TRWRCHK1";
constexpr std::uint32_t kChunkVersion = 1;
constexpr char kFileMagic[9] = "TRWRFIL1";  // saveBufferFile(): framing, kind, then the dump
constexpr std::uint32_t kFileVersion = 1;
}  // namespace

ReplayBuffer::ReplayBuffer(std::size_t capacity, int obs_dim, int act_dim, int feature_dim)
    : capacity_(capacity), obs_dim_(obs_dim), act_dim_(act_dim), feature_dim_(feature_dim) {
  if (capacity == 0) throw std::invalid_argument("ReplayBuffer: capacity must be > 0");
  if (obs_dim < 1 || act_dim < 1)
    throw std::invalid_argument("ReplayBuffer: obs_dim and act_dim must be >= 1 (got " +
                                std::to_string(obs_dim) + ", " + std::to_string(act_dim) + ")");
  if (feature_dim < 0)
    throw std::invalid_argument("ReplayBuffer: feature_dim must be >= 0, got " +
                                std::to_string(feature_dim));
  obs_.assign(capacity * obs_dim, 0.0f);
  next_obs_.assign(capacity * obs_dim, 0.0f);
  act_.assign(capacity * act_dim, 0.0f);
  reward_.assign(capacity, 0.0f);
  done_.assign(capacity, 0);
  phi_.assign(capacity * static_cast<std::size_t>(feature_dim), 0.0f);
}

void ReplayBuffer::add(const float* obs, const float* act, float reward, const float* next_obs,
                       bool terminal, const double* next_phi) {
  if (feature_dim_ > 0 && next_phi == nullptr)
    throw std::invalid_argument("ReplayBuffer::add: next_phi is required (feature_dim = " +
                                std::to_string(feature_dim_) + ")");
  const std::size_t i = head_;
  std::copy(obs, obs + obs_dim_, &obs_[i * obs_dim_]);
  std::copy(next_obs, next_obs + obs_dim_, &next_obs_[i * obs_dim_]);
  std::copy(act, act + act_dim_, &act_[i * act_dim_]);
  reward_[i] = reward;
  done_[i] = terminal ? 1 : 0;
  for (int j = 0; j < feature_dim_; ++j)
    phi_[i * feature_dim_ + j] = static_cast<float>(next_phi[j]);
  head_ = (head_ + 1) % capacity_;
  size_ = std::min(size_ + 1, capacity_);
  ++added_;
}

void ReplayBuffer::setRewardWeights(const Eigen::VectorXd& theta, double bias) {
  if (feature_dim_ == 0)
    throw std::invalid_argument(
        "ReplayBuffer::setRewardWeights: buffer was built without features (feature_dim = 0)");
  if (theta.size() != feature_dim_)
    throw std::invalid_argument("ReplayBuffer::setRewardWeights: theta has " +
                                std::to_string(theta.size()) + " values, feature_dim is " +
                                std::to_string(feature_dim_));
  theta_ = theta;
  bias_ = bias;
  relabel_ = true;
}

void ReplayBuffer::appendFeatures(int extra,
                                  const std::function<void(const float* next_obs, bool terminal, double* out)>& fn) {
  if (extra < 0) throw std::invalid_argument("ReplayBuffer::appendFeatures: extra must be >= 0, got " + std::to_string(extra));
  if (feature_dim_ == 0)
    throw std::invalid_argument("ReplayBuffer::appendFeatures: buffer was built without features (feature_dim = 0)");
  if (extra == 0) return;
  const int nd = feature_dim_ + extra;
  std::vector<float> phi(capacity_ * static_cast<std::size_t>(nd), 0.0f);
  std::vector<double> fresh(static_cast<std::size_t>(extra));
  for (std::size_t i = 0; i < size_; ++i) {
    std::copy(&phi_[i * feature_dim_], &phi_[i * feature_dim_] + feature_dim_, &phi[i * nd]);
    fn(&next_obs_[i * obs_dim_], done_[i] != 0, fresh.data());
    for (int j = 0; j < extra; ++j) phi[i * nd + feature_dim_ + j] = static_cast<float>(fresh[static_cast<std::size_t>(j)]);
  }
  phi_ = std::move(phi);
  feature_dim_ = nd;
  ++layout_revision_;
  if (relabel_) theta_.conservativeResizeLike(Eigen::VectorXd::Zero(nd));
}

void ReplayBuffer::growCapacity(std::size_t capacity) {
  if (capacity < capacity_)
    throw std::invalid_argument("ReplayBuffer::growCapacity: " + std::to_string(capacity) +
                                " is below the capacity " + std::to_string(capacity_) +
                                " (a smaller buffer would drop stored transitions)");
  if (capacity == capacity_) return;
  const std::size_t nd = static_cast<std::size_t>(feature_dim_);
  std::vector<float> obs(capacity * obs_dim_, 0.0f), next_obs(capacity * obs_dim_, 0.0f), act(capacity * act_dim_, 0.0f),
      reward(capacity, 0.0f), phi(capacity * nd, 0.0f);
  std::vector<std::uint8_t> done(capacity, 0);
  for (std::size_t k = 0; k < size_; ++k) {  // oldest first
    const std::size_t i = slotOfAge(k);
    std::copy_n(&obs_[i * obs_dim_], obs_dim_, &obs[k * obs_dim_]);
    std::copy_n(&next_obs_[i * obs_dim_], obs_dim_, &next_obs[k * obs_dim_]);
    std::copy_n(&act_[i * act_dim_], act_dim_, &act[k * act_dim_]);
    reward[k] = reward_[i];
    done[k] = done_[i];
    std::copy_n(phi_.data() + i * nd, nd, phi.data() + k * nd);  // nd may be 0: no features
  }
  obs_ = std::move(obs);
  next_obs_ = std::move(next_obs);
  act_ = std::move(act);
  reward_ = std::move(reward);
  done_ = std::move(done);
  phi_ = std::move(phi);
  capacity_ = capacity;
  head_ = size_;
  ++layout_revision_;
}

void ReplayBuffer::setActionPenalty(double c) {
  if (!(c >= 0) || !std::isfinite(c))
    throw std::invalid_argument("ReplayBuffer::setActionPenalty: must be finite and >= 0, got " + std::to_string(c));
  action_penalty_ = c;
}

void ReplayBuffer::clearRewardWeights() {
  relabel_ = false;
  theta_.resize(0);
  bias_ = 0.0;
}

float ReplayBuffer::storedRewardAt(std::size_t i) const {
  if (i >= size_)
    throw std::out_of_range("ReplayBuffer: slot " + std::to_string(i) + " >= size " +
                            std::to_string(size_));
  return reward_[i];
}

float ReplayBuffer::rewardAt(std::size_t i) const {
  if (i >= size_)
    throw std::out_of_range("ReplayBuffer: slot " + std::to_string(i) + " >= size " +
                            std::to_string(size_));
  if (!relabel_) return reward_[i];
  const float* phi = &phi_[i * feature_dim_];
  double r = bias_;
  for (int j = 0; j < feature_dim_; ++j) r += theta_[j] * static_cast<double>(phi[j]);
  if (action_penalty_ > 0) {
    const float* a = &act_[i * act_dim_];
    double a2 = 0;
    for (int j = 0; j < act_dim_; ++j) a2 += static_cast<double>(a[j]) * a[j];
    r -= action_penalty_ * a2;
  }
  return static_cast<float>(r);
}

std::size_t ReplayBuffer::slotOfAge(std::size_t k) const {
  if (k >= size_)
    throw std::out_of_range("ReplayBuffer: age " + std::to_string(k) + " >= size " +
                            std::to_string(size_));
  return size_ < capacity_ ? k : (head_ + k) % capacity_;
}

void ReplayBuffer::gather(const std::vector<std::size_t>& slots, Batch& out) const {
  const int n = static_cast<int>(slots.size());
  out.obs.resize(n, obs_dim_);
  out.next_obs.resize(n, obs_dim_);
  out.act.resize(n, act_dim_);
  out.reward.resize(n, 1);
  out.done.resize(n, 1);
  for (int r = 0; r < n; ++r) {
    const std::size_t i = slots[r];
    if (i >= size_)
      throw std::out_of_range("ReplayBuffer::gather: slot " + std::to_string(i) + " >= size " +
                              std::to_string(size_));
    std::copy_n(&obs_[i * obs_dim_], obs_dim_, out.obs.row(r).data());
    std::copy_n(&next_obs_[i * obs_dim_], obs_dim_, out.next_obs.row(r).data());
    std::copy_n(&act_[i * act_dim_], act_dim_, out.act.row(r).data());
    out.reward(r, 0) = rewardAt(i);
    out.done(r, 0) = done_[i] ? 1.0f : 0.0f;
  }
  if (reward_fn_) reward_fn_(out);
}

void ReplayBuffer::sample(int batch, std::mt19937_64& rng, Batch& out) const {
  if (size_ == 0) throw std::runtime_error("ReplayBuffer::sample: buffer is empty");
  if (batch < 1)
    throw std::invalid_argument("ReplayBuffer::sample: batch must be >= 1, got " +
                                std::to_string(batch));
  out.obs.resize(batch, obs_dim_);
  out.next_obs.resize(batch, obs_dim_);
  out.act.resize(batch, act_dim_);
  out.reward.resize(batch, 1);
  out.done.resize(batch, 1);
  for (int r = 0; r < batch; ++r) {
    const std::size_t i = fastIndex(rng, size_);
    std::copy_n(&obs_[i * obs_dim_], obs_dim_, out.obs.row(r).data());
    std::copy_n(&next_obs_[i * obs_dim_], obs_dim_, out.next_obs.row(r).data());
    std::copy_n(&act_[i * act_dim_], act_dim_, out.act.row(r).data());
    out.reward(r, 0) = relabel_ ? rewardAt(i) : reward_[i];
    out.done(r, 0) = done_[i] ? 1.0f : 0.0f;
  }
  if (reward_fn_) reward_fn_(out);
}

void ReplayBuffer::save(std::ostream& os) const {
  os.write(kMagic, 8);
  bin::put<std::uint32_t>(os, kVersion);
  bin::put<std::uint64_t>(os, capacity_);
  bin::put<std::int32_t>(os, obs_dim_);
  bin::put<std::int32_t>(os, act_dim_);
  bin::put<std::int32_t>(os, feature_dim_);
  bin::put<std::uint64_t>(os, size_);
  bin::put<std::uint64_t>(os, head_);
  bin::put<std::uint64_t>(os, added_);
  bin::put<std::uint8_t>(os, relabel_ ? 1 : 0);
  bin::put<double>(os, bias_);
  bin::put<std::uint64_t>(os, static_cast<std::uint64_t>(theta_.size()));
  bin::putArray(os, theta_.data(), static_cast<std::size_t>(theta_.size()));
  // Slots [0, size) are the filled ones (the ring fills from slot 0 and only wraps when full).
  bin::putArray(os, obs_.data(), size_ * obs_dim_);
  bin::putArray(os, act_.data(), size_ * act_dim_);
  bin::putArray(os, reward_.data(), size_);
  bin::putArray(os, next_obs_.data(), size_ * obs_dim_);
  bin::putArray(os, done_.data(), size_);
  bin::putArray(os, phi_.data(), size_ * feature_dim_);
  if (!os) throw std::runtime_error("ReplayBuffer::save: write failed");
}

void ReplayBuffer::load(std::istream& is) {
  bin::Reader rd(is, "replay buffer");
  rd.expectHeader(kMagic, kVersion);
  const auto capacity = rd.get<std::uint64_t>("capacity");
  const auto obs_dim = rd.get<std::int32_t>("obs_dim");
  const auto act_dim = rd.get<std::int32_t>("act_dim");
  const auto feature_dim = rd.get<std::int32_t>("feature_dim");
  const auto size = rd.get<std::uint64_t>("size");
  const auto head = rd.get<std::uint64_t>("head");
  const auto added = rd.get<std::uint64_t>("added");
  if (capacity == 0 || obs_dim < 1 || act_dim < 1 || feature_dim < 0 || size > capacity ||
      head >= capacity || (size < capacity && head != size) || added < size)
    rd.fail("inconsistent header (capacity " + std::to_string(capacity) + ", size " +
            std::to_string(size) + ", head " + std::to_string(head) + ")");
  const bool relabel = rd.get<std::uint8_t>("relabel flag") != 0;
  const double bias = rd.get<double>("reward bias");
  const auto ntheta = rd.get<std::uint64_t>("theta size");
  if (ntheta != (relabel ? static_cast<std::uint64_t>(feature_dim) : 0u))
    rd.fail("size mismatch for theta: " + std::to_string(ntheta) + " values, feature_dim " +
            std::to_string(feature_dim));
  Eigen::VectorXd theta(static_cast<Eigen::Index>(ntheta));
  rd.getArray(theta.data(), ntheta, "theta");

  ReplayBuffer b(capacity, obs_dim, act_dim, feature_dim);
  rd.getArray(b.obs_.data(), size * obs_dim, "obs");
  rd.getArray(b.act_.data(), size * act_dim, "act");
  rd.getArray(b.reward_.data(), size, "reward");
  rd.getArray(b.next_obs_.data(), size * obs_dim, "next_obs");
  rd.getArray(b.done_.data(), size, "terminal flags");
  rd.getArray(b.phi_.data(), size * feature_dim, "phi");
  b.size_ = size;
  b.head_ = head;
  b.added_ = added;
  b.relabel_ = relabel;
  b.bias_ = relabel ? bias : 0.0;
  b.theta_ = theta;
  b.reward_fn_ = std::move(reward_fn_);  // the owner's, not part of the dump
  b.layout_revision_ = layout_revision_ + 1;
  *this = std::move(b);
}

void ReplayBuffer::saveChunk(std::ostream& os, std::uint64_t from) const {
  if (from > added_ || added_ - from > size_)
    throw std::invalid_argument("ReplayBuffer::saveChunk: transitions from add() call " + std::to_string(from) +
                                " are not all stored (" + std::to_string(added_) + " added, " +
                                std::to_string(size_) + " kept)");
  const std::uint64_t n = added_ - from;
  os.write(kChunkMagic, 8);
  bin::put<std::uint32_t>(os, kChunkVersion);
  bin::put<std::int32_t>(os, obs_dim_);
  bin::put<std::int32_t>(os, act_dim_);
  bin::put<std::int32_t>(os, feature_dim_);
  bin::put<std::uint64_t>(os, from);
  bin::put<std::uint64_t>(os, n);
  // Transition from + k is the (size - n + k)-th oldest; the ring may wrap inside the chunk.
  for (std::uint64_t k = 0; k < n; ++k) {
    const std::size_t i = slotOfAge(static_cast<std::size_t>(size_ - n + k));
    bin::putArray(os, &obs_[i * obs_dim_], obs_dim_);
    bin::putArray(os, &act_[i * act_dim_], act_dim_);
    bin::put<float>(os, reward_[i]);
    bin::putArray(os, &next_obs_[i * obs_dim_], obs_dim_);
    bin::put<std::uint8_t>(os, done_[i]);
    bin::putArray(os, &phi_[i * feature_dim_], static_cast<std::size_t>(feature_dim_));
  }
  if (!os) throw std::runtime_error("ReplayBuffer::saveChunk: write failed");
}

void ReplayBuffer::appendChunk(std::istream& is) {
  bin::Reader rd(is, "replay buffer chunk");
  rd.expectHeader(kChunkMagic, kChunkVersion);
  const auto obs_dim = rd.get<std::int32_t>("obs_dim");
  const auto act_dim = rd.get<std::int32_t>("act_dim");
  const auto feature_dim = rd.get<std::int32_t>("feature_dim");
  if (obs_dim != obs_dim_ || act_dim != act_dim_ || feature_dim != feature_dim_)
    rd.fail("dimensions (obs " + std::to_string(obs_dim) + ", act " + std::to_string(act_dim) + ", features " +
            std::to_string(feature_dim) + ") differ from the buffer's (" + std::to_string(obs_dim_) + ", " +
            std::to_string(act_dim_) + ", " + std::to_string(feature_dim_) + ")");
  const auto from = rd.get<std::uint64_t>("first transition");
  const auto n = rd.get<std::uint64_t>("transition count");
  if (n > capacity_)
    rd.fail(std::to_string(n) + " transitions, more than the capacity " + std::to_string(capacity_));
  if (from != added_)
    rd.fail("starts at transition " + std::to_string(from) + " but the buffer holds " + std::to_string(added_) +
            " (a chunk is missing or repeated)");
  // Read the whole chunk before changing anything: a truncated one leaves the buffer as it was.
  std::vector<float> obs(n * obs_dim_), act(n * act_dim_), reward(n), next_obs(n * obs_dim_),
      phi(n * static_cast<std::size_t>(feature_dim_));
  std::vector<std::uint8_t> done(n);
  for (std::uint64_t k = 0; k < n; ++k) {
    rd.getArray(&obs[k * obs_dim_], obs_dim_, "obs");
    rd.getArray(&act[k * act_dim_], act_dim_, "act");
    reward[k] = rd.get<float>("reward");
    rd.getArray(&next_obs[k * obs_dim_], obs_dim_, "next_obs");
    done[k] = rd.get<std::uint8_t>("terminal flag");
    rd.getArray(&phi[k * feature_dim_], static_cast<std::size_t>(feature_dim_), "phi");
  }
  for (std::uint64_t k = 0; k < n; ++k) {
    const std::size_t i = head_;
    std::copy(&obs[k * obs_dim_], &obs[k * obs_dim_] + obs_dim_, &obs_[i * obs_dim_]);
    std::copy(&next_obs[k * obs_dim_], &next_obs[k * obs_dim_] + obs_dim_, &next_obs_[i * obs_dim_]);
    std::copy(&act[k * act_dim_], &act[k * act_dim_] + act_dim_, &act_[i * act_dim_]);
    reward_[i] = reward[k];
    done_[i] = done[k];
    std::copy(&phi[k * feature_dim_], &phi[k * feature_dim_] + feature_dim_, &phi_[i * feature_dim_]);
    head_ = (head_ + 1) % capacity_;
    size_ = std::min(size_ + 1, capacity_);
    ++added_;
  }
}

void saveBufferFile(const ReplayBuffer& b, const std::string& path, std::optional<std::uint64_t> chunk_from) {
  std::ostringstream os;
  bin::putHeader(os, kFileMagic, kFileVersion);
  bin::put<std::uint8_t>(os, chunk_from ? 1 : 0);
  if (chunk_from)
    b.saveChunk(os, *chunk_from);
  else
    b.save(os);
  if (!os) throw std::runtime_error(path + ": could not serialise the replay buffer");
  bin::writeChecked(path, os.str());
}

bool loadBufferFile(ReplayBuffer& b, const std::string& path) {
  const std::string data = io::readFile(path);
  const std::string what = "replay buffer file " + path;
  std::istringstream is(data);
  bin::checkFraming(data, is, what, kFileMagic, kFileVersion);
  bin::Reader rd(is, what);
  const bool chunk = rd.get<std::uint8_t>("kind") != 0;
  ReplayBuffer loaded(1, 1, 1);
  try {
    if (chunk)
      b.appendChunk(is);  // reads the whole chunk before it changes b
    else
      loaded.load(is);
  } catch (const std::runtime_error& e) {
    rd.fail(e.what());
  }
  if (chunk) return false;
  if (loaded.obsDim() != b.obsDim() || loaded.actDim() != b.actDim())
    rd.fail("size mismatch: the stored buffer has obs_dim " + std::to_string(loaded.obsDim()) + ", act_dim " +
            std::to_string(loaded.actDim()) + ", this one " + std::to_string(b.obsDim()) + ", " +
            std::to_string(b.actDim()));
  loaded.layout_revision_ = b.layout_revision_ + 1;
  b = std::move(loaded);  // as Sac::loadCheckpoint(): the owner sets relabelling and penalty again
  return true;
}

}  // namespace treward::rl
