#pragma once
/// @file replay_buffer.h
/// @brief Ring-buffer replay memory (float32) with optional reward relabelling.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <random>
#include <vector>

#include <Eigen/Core>

#include "treward/core/types.h"

namespace treward::rl {

class ReplayBuffer;
bool loadBufferFile(ReplayBuffer& b, const std::string& path);

/// @brief A sampled minibatch: one transition per row.
struct Batch {
  RowMatrixXf obs;       ///< batch x obs_dim
  RowMatrixXf act;       ///< batch x act_dim (as stored: environment scale)
  RowMatrixXf reward;    ///< batch x 1 (stored or relabelled reward)
  RowMatrixXf next_obs;  ///< batch x obs_dim
  RowMatrixXf done;      ///< batch x 1: 1 for a true termination, else 0
  int size() const { return static_cast<int>(obs.rows()); }
};

/// @brief Replay memory holding the last capacity() transitions (oldest overwritten first).
///
/// Each transition stores obs, act, reward, next_obs, a terminal flag and, when
/// featureDim() > 0, a feature vector phi(next_obs) used for relabelling: after
/// setRewardWeights(theta, bias) every sampled reward is theta . phi + bias (accumulated in
/// double, rounded to float) instead of the stored reward.
class ReplayBuffer {
 public:
  /// @throw std::invalid_argument if capacity == 0, obs_dim < 1, act_dim < 1 or feature_dim < 0.
  ReplayBuffer(std::size_t capacity, int obs_dim, int act_dim, int feature_dim = 0);

  /// @brief Append a transition (overwrites the oldest one when full).
  /// @param terminal true only for a real termination (the bootstrap is cut); a time-limit
  ///        truncation must be stored with terminal = false.
  /// @param next_phi featureDim() values (phi of next_obs); required when featureDim() > 0.
  /// @throw std::invalid_argument if next_phi is missing while featureDim() > 0.
  void add(const float* obs, const float* act, float reward, const float* next_obs, bool terminal,
           const double* next_phi = nullptr);

  std::size_t size() const { return size_; }
  std::size_t capacity() const { return capacity_; }
  int obsDim() const { return obs_dim_; }
  int actDim() const { return act_dim_; }
  int featureDim() const { return feature_dim_; }
  /// Total number of add() calls since construction (or since the state that was loaded).
  std::uint64_t added() const { return added_; }

  /// @brief Raise the capacity to @p capacity, keeping every stored transition: they move,
  ///        oldest first, to slots 0 .. size() - 1 and the next add() writes slot size() (a
  ///        resumed run given a larger `sac.buffer_capacity`). A buffer that never overwrote a
  ///        transition (added() == size()) keeps every slot where it was, so sampling draws the
  ///        same transitions as a buffer built with the larger capacity. Changes
  ///        layoutRevision() unless @p capacity == capacity() (then nothing changes).
  /// @throw std::invalid_argument if @p capacity < capacity() (it would drop transitions).
  void growCapacity(std::size_t capacity);

  /// @brief Append @p extra feature columns to every slot (feature induction: the reward gains
  ///        terms while the buffer keeps its transitions). @p fn(next_obs, terminal, out) writes
  ///        the @p extra new values of a stored transition; existing columns are kept as stored.
  ///        Relabelling stays on with the new columns at weight 0 until setRewardWeights().
  /// @throw std::invalid_argument if extra < 0, or the buffer was built without features.
  void appendFeatures(int extra, const std::function<void(const float* next_obs, bool terminal, double* out)>& fn);

  /// @brief Relabel rewards as theta . phi + bias from now on.
  /// @throw std::invalid_argument if theta.size() != featureDim() or featureDim() == 0.
  void setRewardWeights(const Eigen::VectorXd& theta, double bias = 0.0);
  /// Go back to the stored rewards.
  void clearRewardWeights();
  bool relabelling() const { return relabel_; }
  /// @brief Relabelled rewards also subtract @p c * |a|^2 (the transition's stored action);
  ///        0 = off. Applies only while relabelling. @throw std::invalid_argument if c < 0 or
  ///        not finite.
  void setActionPenalty(double c);

  /// @brief A reward computed from the transitions at sampling time: after sample() and
  ///        gather() have filled a batch (obs, act, next_obs, done; reward as stored or
  ///        relabelled), @p fn overwrites its reward column. The adversarial baselines use it
  ///        to pay the learner by the discriminator of the moment, for every transition already
  ///        stored. Empty = off. Not part of save()'s dump; load() keeps the function set;
  ///        rewardAt() does not apply it.
  void setRewardFunction(std::function<void(Batch&)> fn) { reward_fn_ = std::move(fn); }
  bool hasRewardFunction() const { return static_cast<bool>(reward_fn_); }
  double rewardBias() const { return bias_; }

  /// @brief The reward a sample of slot i gets now (stored, or relabelled).
  /// @throw std::out_of_range if i >= size().
  float rewardAt(std::size_t i) const;
  /// Stored reward of slot i (what add() was given). @throw std::out_of_range.
  float storedRewardAt(std::size_t i) const;
  /// Slot of the k-th oldest transition (0 = oldest).
  std::size_t slotOfAge(std::size_t k) const;
  /// Pointers into the storage of slot i (obs_dim, act_dim, obs_dim, feature_dim floats).
  const float* obsAt(std::size_t i) const { return &obs_[i * obs_dim_]; }
  const float* actAt(std::size_t i) const { return &act_[i * act_dim_]; }
  const float* nextObsAt(std::size_t i) const { return &next_obs_[i * obs_dim_]; }
  const float* phiAt(std::size_t i) const { return &phi_[i * feature_dim_]; }
  bool terminalAt(std::size_t i) const { return done_[i] != 0; }

  /// @brief Sample @p batch transitions uniformly with replacement into @p out (resized).
  ///        Consumes exactly @p batch draws of @p rng.
  /// @throw std::runtime_error if the buffer is empty.
  void sample(int batch, std::mt19937_64& rng, Batch& out) const;
  /// @brief Copy the given slots into @p out (resized).
  void gather(const std::vector<std::size_t>& slots, Batch& out) const;

  /// @brief Binary dump (dims, ring position, relabelling state and the filled slots).
  void save(std::ostream& os) const;
  /// @brief Replace this buffer's whole state (including capacity and dims) by a dump.
  /// @throw std::runtime_error on a wrong magic number, unsupported version or truncated data.
  void load(std::istream& is);

  /// @brief Binary dump of the transitions added since the @p from-th add() call, oldest first
  ///        (an incremental checkpoint: load() of a save() dump, then appendChunk() of the later
  ///        chunks in order, restores the slots and counters of this buffer).
  /// @throw std::invalid_argument if @p from > added(), or the oldest of them is no longer
  ///        stored (from < added() - size()).
  void saveChunk(std::ostream& os, std::uint64_t from) const;
  /// @brief Add the transitions of a saveChunk() dump, as add() did (the relabelling state is
  ///        left as it is).
  /// @throw std::runtime_error on a wrong magic number or version, truncated data, other
  ///        dimensions, or a chunk that does not start at added() (a gap or an overlap).
  void appendChunk(std::istream& is);
  /// Changes whenever stored transitions change other than by add() (appendFeatures(), load()):
  /// chunks saved before the change no longer extend a dump saved after it.
  std::uint64_t layoutRevision() const { return layout_revision_; }

 private:
  friend bool loadBufferFile(ReplayBuffer& b, const std::string& path);
  std::size_t capacity_;
  int obs_dim_, act_dim_, feature_dim_;
  std::size_t size_ = 0, head_ = 0;  // head_: next slot to write
  std::uint64_t added_ = 0;
  std::uint64_t layout_revision_ = 0;
  std::vector<float> obs_, act_, reward_, next_obs_, phi_;
  std::vector<std::uint8_t> done_;
  bool relabel_ = false;
  Eigen::VectorXd theta_;
  double bias_ = 0.0;
  double action_penalty_ = 0.0;
  std::function<void(Batch&)> reward_fn_;
};

/// @brief Write a file of the replay buffer @p b to @p path, atomically, with a checksum: its
///        whole state (save()) when @p chunk_from is empty, else its transitions since add()
///        call *chunk_from (saveChunk()).
/// @throw std::invalid_argument from saveChunk(); std::runtime_error naming @p path when the
///        write fails.
void saveBufferFile(const ReplayBuffer& b, const std::string& path, std::optional<std::uint64_t> chunk_from);
/// @brief Read a file of saveBufferFile(): a whole state replaces @p b's (load()), a chunk is
///        appended to it (appendChunk()). A bad file leaves @p b as it was.
/// @return true for a whole state, false for a chunk.
/// @throw std::runtime_error naming @p path: unreadable, corrupted or truncated, or a chunk that
///        does not continue @p b.
bool loadBufferFile(ReplayBuffer& b, const std::string& path);

}  // namespace treward::rl
