// Replay buffer: ring semantics, sampling, relabelling, save/load.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <limits>
#include <random>
#include <set>
#include <sstream>
#include <vector>

#include "treward/rl/replay_buffer.h"

using treward::rl::Batch;
using treward::rl::ReplayBuffer;

namespace {
// Transition number t has obs = (t, t + 0.5), act = (-t), reward = 10 t, next_obs = obs + 1,
// phi = (t, 1, t^2 / 100), terminal when t % 7 == 0.
void addNumbered(ReplayBuffer& b, int t) {
  const float o[2] = {static_cast<float>(t), t + 0.5f};
  const float a[1] = {-static_cast<float>(t)};
  const float o2[2] = {t + 1.0f, t + 1.5f};
  const double phi[3] = {static_cast<double>(t), 1.0, t * t / 100.0};
  b.add(o, a, 10.0f * t, o2, t % 7 == 0, b.featureDim() > 0 ? phi : nullptr);
}
}  // namespace

TEST(ReplayBuffer, RingOverwritesOldest) {
  ReplayBuffer b(5, 2, 1);
  EXPECT_EQ(b.size(), 0u);
  for (int t = 0; t < 3; ++t) addNumbered(b, t);
  EXPECT_EQ(b.size(), 3u);
  EXPECT_EQ(b.slotOfAge(0), 0u);
  for (int t = 3; t < 12; ++t) addNumbered(b, t);
  EXPECT_EQ(b.size(), 5u);
  EXPECT_EQ(b.capacity(), 5u);
  EXPECT_EQ(b.added(), 12u);
  // oldest kept is t = 7, newest t = 11
  for (std::size_t k = 0; k < 5; ++k) {
    const std::size_t s = b.slotOfAge(k);
    const int t = 7 + static_cast<int>(k);
    EXPECT_EQ(b.obsAt(s)[0], static_cast<float>(t));
    EXPECT_EQ(b.obsAt(s)[1], t + 0.5f);
    EXPECT_EQ(b.actAt(s)[0], -static_cast<float>(t));
    EXPECT_EQ(b.nextObsAt(s)[0], t + 1.0f);
    EXPECT_EQ(b.storedRewardAt(s), 10.0f * t);
    EXPECT_EQ(b.terminalAt(s), t % 7 == 0);
  }
  EXPECT_THROW(b.slotOfAge(5), std::out_of_range);
  EXPECT_THROW(b.rewardAt(5), std::out_of_range);
}

TEST(ReplayBuffer, SampleIsConsistentAndCoversTheBuffer) {
  ReplayBuffer b(50, 2, 1);
  for (int t = 0; t < 80; ++t) addNumbered(b, t);  // holds t = 30..79
  std::mt19937_64 rng(1);
  Batch batch;
  std::set<int> seen;
  for (int rep = 0; rep < 40; ++rep) {
    b.sample(64, rng, batch);
    ASSERT_EQ(batch.size(), 64);
    for (int r = 0; r < 64; ++r) {
      const int t = static_cast<int>(batch.obs(r, 0));
      ASSERT_GE(t, 30);
      ASSERT_LT(t, 80);
      EXPECT_EQ(batch.obs(r, 1), t + 0.5f);
      EXPECT_EQ(batch.act(r, 0), -static_cast<float>(t));
      EXPECT_EQ(batch.reward(r, 0), 10.0f * t);
      EXPECT_EQ(batch.next_obs(r, 0), t + 1.0f);
      EXPECT_EQ(batch.done(r, 0), t % 7 == 0 ? 1.0f : 0.0f);
      seen.insert(t);
    }
  }
  EXPECT_EQ(seen.size(), 50u);
  // same seed, same samples
  std::mt19937_64 r1(5), r2(5);
  Batch b1, b2;
  b.sample(32, r1, b1);
  b.sample(32, r2, b2);
  EXPECT_EQ(b1.obs, b2.obs);
  EXPECT_THROW(ReplayBuffer(4, 2, 1).sample(8, rng, batch), std::runtime_error);
}

// A resumed run given a larger sac.buffer_capacity grows its buffer: every transition kept,
// oldest first; a buffer that never overwrote samples as one built with the larger capacity.
TEST(ReplayBuffer, GrowCapacityKeepsEveryTransitionOldestFirst) {
  ReplayBuffer filled(6, 2, 1, 3), built_large(20, 2, 1, 3);
  for (int t = 0; t < 6; ++t) {  // exactly full, nothing overwritten (a finished standard run)
    addNumbered(filled, t);
    addNumbered(built_large, t);
  }
  const auto revision = filled.layoutRevision();
  filled.growCapacity(20);
  EXPECT_EQ(filled.capacity(), 20u);
  EXPECT_EQ(filled.size(), 6u);
  EXPECT_EQ(filled.added(), 6u);
  EXPECT_NE(filled.layoutRevision(), revision);  // chunks saved before no longer extend it
  for (int t = 6; t < 9; ++t) {  // no longer overwrites: the next add() goes to slot 6
    addNumbered(filled, t);
    addNumbered(built_large, t);
  }
  EXPECT_EQ(filled.size(), 9u);
  for (std::size_t s = 0; s < 9; ++s) {
    EXPECT_EQ(filled.obsAt(s)[0], built_large.obsAt(s)[0]);
    EXPECT_EQ(filled.phiAt(s)[2], built_large.phiAt(s)[2]);
    EXPECT_EQ(filled.terminalAt(s), built_large.terminalAt(s));
  }
  std::mt19937_64 r1(3), r2(3);
  Batch b1, b2;
  filled.sample(64, r1, b1);
  built_large.sample(64, r2, b2);
  EXPECT_EQ(b1.obs, b2.obs);
  EXPECT_EQ(b1.reward, b2.reward);
  EXPECT_EQ(b1.done, b2.done);

  // A ring that wrapped: the kept transitions (t = 4..8) move to slots 0..4, oldest first.
  ReplayBuffer ring(5, 2, 1, 3);
  for (int t = 0; t < 9; ++t) addNumbered(ring, t);
  ring.growCapacity(8);
  EXPECT_EQ(ring.size(), 5u);
  EXPECT_EQ(ring.added(), 9u);
  for (std::size_t s = 0; s < 5; ++s) {
    const int t = 4 + static_cast<int>(s);
    EXPECT_EQ(ring.slotOfAge(s), s);
    EXPECT_EQ(ring.obsAt(s)[0], static_cast<float>(t));
    EXPECT_EQ(ring.actAt(s)[0], -static_cast<float>(t));
    EXPECT_EQ(ring.nextObsAt(s)[1], t + 1.5f);
    EXPECT_EQ(ring.storedRewardAt(s), 10.0f * t);
    EXPECT_EQ(ring.terminalAt(s), t % 7 == 0);
    EXPECT_FLOAT_EQ(ring.phiAt(s)[2], t * t / 100.0f);
  }
  for (int t = 9; t < 13; ++t) addNumbered(ring, t);  // fills slots 5..7, then overwrites t = 4
  EXPECT_EQ(ring.size(), 8u);
  EXPECT_EQ(ring.obsAt(ring.slotOfAge(0))[0], 5.0f);
  EXPECT_EQ(ring.obsAt(ring.slotOfAge(7))[0], 12.0f);

  // The same capacity changes nothing; a smaller one would drop transitions and is refused.
  const auto now = ring.layoutRevision();
  ring.growCapacity(8);
  EXPECT_EQ(ring.layoutRevision(), now);
  try {
    ring.growCapacity(7);
    FAIL() << "a smaller capacity was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("7 is below the capacity 8"), std::string::npos) << e.what();
  }
  EXPECT_EQ(ring.capacity(), 8u);
  EXPECT_EQ(ring.obsAt(ring.slotOfAge(7))[0], 12.0f);

  // Without feature columns (a ground-truth or adversarial run's buffer) as well.
  ReplayBuffer plain(3, 2, 1);
  for (int t = 0; t < 4; ++t) addNumbered(plain, t);  // holds t = 1..3
  plain.growCapacity(5);
  for (std::size_t s = 0; s < 3; ++s) EXPECT_EQ(plain.obsAt(s)[0], static_cast<float>(s + 1));
  addNumbered(plain, 4);
  EXPECT_EQ(plain.obsAt(3)[0], 4.0f);
  EXPECT_EQ(plain.size(), 4u);
}

TEST(ReplayBuffer, RelabellingUsesThetaDotPhi) {
  ReplayBuffer b(20, 2, 1, 3);
  for (int t = 0; t < 25; ++t) addNumbered(b, t);
  EXPECT_FALSE(b.relabelling());
  for (std::size_t i = 0; i < b.size(); ++i) EXPECT_EQ(b.rewardAt(i), b.storedRewardAt(i));

  Eigen::VectorXd theta(3);
  theta << 0.5, -2.0, 3.0;
  b.setRewardWeights(theta, 0.25);
  EXPECT_TRUE(b.relabelling());
  for (std::size_t i = 0; i < b.size(); ++i) {
    const double t = b.obsAt(i)[0];
    const double phi[3] = {t, 1.0, static_cast<double>(static_cast<float>(t * t / 100.0))};
    const double expect = 0.25 + 0.5 * phi[0] - 2.0 * phi[1] + 3.0 * phi[2];
    EXPECT_EQ(b.rewardAt(i), static_cast<float>(expect)) << i;
    EXPECT_NE(b.rewardAt(i), b.storedRewardAt(i));
  }
  std::mt19937_64 rng(3);
  Batch batch;
  b.sample(100, rng, batch);
  for (int r = 0; r < 100; ++r) {
    const double t = batch.obs(r, 0);
    const double expect = 0.25 + 0.5 * t - 2.0 + 3.0 * static_cast<float>(t * t / 100.0);
    EXPECT_EQ(batch.reward(r, 0), static_cast<float>(expect));
  }
  // new theta: rewards of stored transitions change accordingly
  Eigen::VectorXd theta2(3);
  theta2 << -1.0, 0.0, 0.0;
  b.setRewardWeights(theta2);
  for (std::size_t i = 0; i < b.size(); ++i) EXPECT_EQ(b.rewardAt(i), -b.obsAt(i)[0]);
  b.clearRewardWeights();
  for (std::size_t i = 0; i < b.size(); ++i) EXPECT_EQ(b.rewardAt(i), b.storedRewardAt(i));

  EXPECT_THROW(b.setRewardWeights(Eigen::VectorXd::Zero(2)), std::invalid_argument);
  ReplayBuffer plain(4, 2, 1);
  EXPECT_THROW(plain.setRewardWeights(Eigen::VectorXd::Zero(0)), std::invalid_argument);
  const float o[2] = {0, 0}, a[1] = {0};
  EXPECT_THROW(b.add(o, a, 0.0f, o, false, nullptr), std::invalid_argument);
}

// sac.action_penalty: relabelled rewards subtract c * |a|^2 of the stored action (a prior on
// top of the learned state-only reward); the stored reward and plain buffers are unaffected.
TEST(ReplayBuffer, ActionPenaltySubtractsSquaredActionWhileRelabelling) {
  ReplayBuffer b(8, 1, 2, 1);
  const float o[1] = {0.0f};
  const double phi[1] = {2.0};
  const float a0[2] = {0.5f, -1.0f}, a1[2] = {0.0f, 0.0f};
  b.add(o, a0, 7.0f, o, false, phi);
  b.add(o, a1, 7.0f, o, false, phi);
  b.setActionPenalty(0.5);
  EXPECT_EQ(b.rewardAt(0), 7.0f);  // not relabelling: the stored reward
  Eigen::VectorXd theta(1);
  theta << 3.0;
  b.setRewardWeights(theta);
  EXPECT_FLOAT_EQ(b.rewardAt(0), static_cast<float>(6.0 - 0.5 * (0.25 + 1.0)));
  EXPECT_FLOAT_EQ(b.rewardAt(1), 6.0f);  // zero action: no penalty
  b.setActionPenalty(0.0);
  EXPECT_FLOAT_EQ(b.rewardAt(0), 6.0f);
  EXPECT_THROW(b.setActionPenalty(-1.0), std::invalid_argument);
  EXPECT_THROW(b.setActionPenalty(std::numeric_limits<double>::infinity()), std::invalid_argument);
}

TEST(ReplayBuffer, SaveLoadRoundTrip) {
  ReplayBuffer b(16, 2, 1, 3);
  for (int t = 0; t < 21; ++t) addNumbered(b, t);  // wrapped
  Eigen::VectorXd theta(3);
  theta << 1.0, 2.0, -0.5;
  b.setRewardWeights(theta, -1.0);
  std::stringstream ss;
  b.save(ss);
  ReplayBuffer c(1, 1, 1);
  c.load(ss);
  EXPECT_EQ(c.capacity(), 16u);
  EXPECT_EQ(c.size(), 16u);
  EXPECT_EQ(c.featureDim(), 3);
  EXPECT_EQ(c.added(), 21u);
  EXPECT_TRUE(c.relabelling());
  EXPECT_EQ(c.rewardBias(), -1.0);
  for (std::size_t i = 0; i < 16; ++i) {
    EXPECT_EQ(c.slotOfAge(i), b.slotOfAge(i));
    EXPECT_EQ(c.obsAt(i)[1], b.obsAt(i)[1]);
    EXPECT_EQ(c.rewardAt(i), b.rewardAt(i));
    EXPECT_EQ(c.storedRewardAt(i), b.storedRewardAt(i));
    EXPECT_EQ(c.terminalAt(i), b.terminalAt(i));
    EXPECT_EQ(c.phiAt(i)[2], b.phiAt(i)[2]);
  }
  // both continue identically
  addNumbered(b, 99);
  addNumbered(c, 99);
  std::mt19937_64 r1(8), r2(8);
  Batch x, y;
  b.sample(40, r1, x);
  c.sample(40, r2, y);
  EXPECT_EQ(x.obs, y.obs);
  EXPECT_EQ(x.reward, y.reward);

  std::stringstream bad("NOTABUFFxxxxxxxxxxxxxxxxxxxxxxxx");
  try {
    c.load(bad);
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("magic"), std::string::npos) << e.what();
  }
  std::string s = ss.str();
  std::stringstream trunc(s.substr(0, s.size() / 2));
  EXPECT_THROW(c.load(trunc), std::runtime_error);
}

// The adversarial baselines' reward: computed from the sampled transitions, for everything
// stored, and kept across load() (the dump does not hold it).
TEST(ReplayBuffer, RewardFunctionRewritesSampledRewardsAndSurvivesLoad) {
  ReplayBuffer b(50, 2, 1);
  for (int t = 0; t < 30; ++t) addNumbered(b, t);
  b.setRewardFunction([](Batch& x) {
    for (int r = 0; r < x.size(); ++r) x.reward(r, 0) = x.next_obs(r, 0) * 2.0f + x.done(r, 0);
  });
  EXPECT_TRUE(b.hasRewardFunction());
  std::mt19937_64 rng(1);
  Batch s;
  b.sample(64, rng, s);
  for (int r = 0; r < s.size(); ++r) EXPECT_EQ(s.reward(r, 0), s.next_obs(r, 0) * 2.0f + s.done(r, 0));
  Batch g;
  b.gather({0, 7, 8}, g);
  EXPECT_EQ(g.reward(0, 0), 2.0f + 1.0f);   // t = 0: next_obs 1, terminal
  EXPECT_EQ(g.reward(1, 0), 16.0f + 1.0f);  // t = 7: terminal
  EXPECT_EQ(g.reward(2, 0), 18.0f);
  EXPECT_EQ(b.rewardAt(8), 80.0f);  // the stored reward is untouched
  std::stringstream dump;
  b.save(dump);
  b.load(dump);
  b.gather({8}, g);
  EXPECT_EQ(g.reward(0, 0), 18.0f);
  b.setRewardFunction({});
  b.gather({8}, g);
  EXPECT_EQ(g.reward(0, 0), 80.0f);
}

namespace {
// Every stored slot and counter of two buffers agrees, byte for byte.
void expectSameBuffer(const ReplayBuffer& a, const ReplayBuffer& b) {
  ASSERT_EQ(a.capacity(), b.capacity());
  ASSERT_EQ(a.size(), b.size());
  ASSERT_EQ(a.added(), b.added());
  ASSERT_EQ(a.featureDim(), b.featureDim());
  for (std::size_t k = 0; k < a.size(); ++k) {
    const std::size_t i = a.slotOfAge(k);
    ASSERT_EQ(i, b.slotOfAge(k)) << "age " << k;
    for (int j = 0; j < a.obsDim(); ++j) {
      EXPECT_EQ(a.obsAt(i)[j], b.obsAt(i)[j]);
      EXPECT_EQ(a.nextObsAt(i)[j], b.nextObsAt(i)[j]);
    }
    EXPECT_EQ(a.actAt(i)[0], b.actAt(i)[0]);
    EXPECT_EQ(a.storedRewardAt(i), b.storedRewardAt(i));
    EXPECT_EQ(a.terminalAt(i), b.terminalAt(i));
    for (int j = 0; j < a.featureDim(); ++j) EXPECT_EQ(a.phiAt(i)[j], b.phiAt(i)[j]) << "slot " << i << " phi " << j;
  }
}
}  // namespace

// The incremental checkpoint: a whole dump, then chunks of what was added since, restore the
// buffer exactly, also when the ring wraps inside a chunk; a gap, an overlap, other dimensions
// and a truncated chunk are refused and leave the buffer as it was.
TEST(ReplayBuffer, ChunksAfterADumpRestoreTheBufferExactly) {
  ReplayBuffer b(16, 2, 1, 3);
  for (int t = 0; t < 5; ++t) addNumbered(b, t);
  std::stringstream whole;
  b.save(whole);
  for (int t = 5; t < 12; ++t) addNumbered(b, t);
  std::stringstream c1;
  b.saveChunk(c1, 5);
  for (int t = 12; t < 26; ++t) addNumbered(b, t);  // wraps inside the chunk: 26 added, 16 kept
  std::stringstream c2;
  b.saveChunk(c2, 12);
  ReplayBuffer r(1, 1, 1);
  r.load(whole);
  r.appendChunk(c1);
  EXPECT_EQ(r.added(), 12u);
  r.appendChunk(c2);
  expectSameBuffer(b, r);
  // An empty chunk (nothing new) is valid.
  std::stringstream none;
  b.saveChunk(none, 26);
  r.appendChunk(none);
  expectSameBuffer(b, r);

  // Transitions no longer stored cannot be chunked; nor can the future.
  std::stringstream x;
  EXPECT_THROW(b.saveChunk(x, 9), std::invalid_argument);  // 26 - 9 = 17 > 16 kept
  EXPECT_THROW(b.saveChunk(x, 27), std::invalid_argument);

  // A chunk that does not start at added(): refused by name, the buffer unchanged.
  auto expectRefused = [&](std::stringstream& chunk, ReplayBuffer& target, const std::string& what) {
    const std::uint64_t before = target.added();
    try {
      target.appendChunk(chunk);
      FAIL() << "expected an exception (" << what << ")";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
    EXPECT_EQ(target.added(), before);
  };
  ReplayBuffer gap(1, 1, 1);
  whole.clear();
  whole.seekg(0);
  gap.load(whole);
  c2.clear();
  c2.seekg(0);
  expectRefused(c2, gap, "starts at transition 12 but the buffer holds 5");
  ReplayBuffer other(16, 3, 1, 3);
  c1.clear();
  c1.seekg(0);
  expectRefused(c1, other, "dimensions");
  std::stringstream full_c1;
  b.saveChunk(full_c1, 20);  // transitions 20-25
  const std::string bytes = full_c1.str();
  std::stringstream truncated(bytes.substr(0, bytes.size() - 7));
  ReplayBuffer at20(16, 2, 1, 3);
  for (int t = 0; t < 20; ++t) addNumbered(at20, t);
  expectRefused(truncated, at20, "");
  for (std::size_t k = 0; k < at20.size(); ++k) EXPECT_EQ(at20.obsAt(at20.slotOfAge(k))[0], 4.0f + k);

  // Feature induction changes stored transitions: the layout revision says so.
  const std::uint64_t rev = b.layoutRevision();
  addNumbered(b, 26);
  EXPECT_EQ(b.layoutRevision(), rev);
  b.appendFeatures(1, [](const float* next_obs, bool, double* out) { out[0] = next_obs[0] * 2; });
  EXPECT_NE(b.layoutRevision(), rev);
}

// saveBufferFile / loadBufferFile: framed, checksummed files of a whole state or a chunk.
TEST(ReplayBuffer, BufferFilesRoundTripAndRefuseCorruption) {
  const std::string dir = ::testing::TempDir();
  ReplayBuffer b(16, 2, 1, 3);
  for (int t = 0; t < 9; ++t) addNumbered(b, t);
  treward::rl::saveBufferFile(b, dir + "/rb_whole", std::nullopt);
  for (int t = 9; t < 20; ++t) addNumbered(b, t);
  treward::rl::saveBufferFile(b, dir + "/rb_chunk", 9);
  ReplayBuffer r(16, 2, 1, 3);
  EXPECT_TRUE(treward::rl::loadBufferFile(r, dir + "/rb_whole"));
  EXPECT_FALSE(treward::rl::loadBufferFile(r, dir + "/rb_chunk"));
  expectSameBuffer(b, r);
  // a flipped byte: the checksum names it, the buffer is unchanged
  std::string bytes;
  {
    std::ifstream in(dir + "/rb_chunk", std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  bytes[bytes.size() / 2] ^= 0x5a;
  {
    std::ofstream out(dir + "/rb_bad", std::ios::binary);
    out << bytes;
  }
  ReplayBuffer s(16, 2, 1, 3);
  EXPECT_TRUE(treward::rl::loadBufferFile(s, dir + "/rb_whole"));
  try {
    treward::rl::loadBufferFile(s, dir + "/rb_bad");
    FAIL() << "a corrupted chunk was read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("rb_bad"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("checksum"), std::string::npos) << e.what();
  }
  EXPECT_EQ(s.added(), 9u);
  // a whole state of other dimensions is refused
  ReplayBuffer wide(16, 3, 1, 3);
  EXPECT_THROW(treward::rl::loadBufferFile(wide, dir + "/rb_whole"), std::runtime_error);
  EXPECT_EQ(wide.added(), 0u);
  EXPECT_THROW(treward::rl::loadBufferFile(wide, dir + "/rb_missing"), std::runtime_error);
}
