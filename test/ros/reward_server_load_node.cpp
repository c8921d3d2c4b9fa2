// rostest: /reward under load. A 1 kHz /state stream for 30 s while a new model (a valid
// RewardModel on the followed topic, newer header stamp each time) arrives every second. Counts
// states sent, rewards received, dropped (no reward) and late (latency above kLateMs) ones,
// prints latency percentiles, and checks that no state is dropped and that every reward is the
// one of the model its revision names, each update being served and used within a loose bound.
//
// Latency = receive time of a reward - send time of its state (one steady clock, one process),
// matched by the header stamp, which carries the state's sequence number.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <ros/ros.h>
#include <treward/GetRewardModel.h>
#include <treward/RewardModel.h>
#include <treward/RewardStamped.h>
#include <treward/State.h>

#include "reward_test_util.h"

namespace {

using treward::test::msgReward;
using treward::test::rewardTolerance;
using treward::test::seqOfStamp;
using treward::test::seqStamp;

constexpr double kRateHz = 1000.0;
constexpr double kDurationS = 30.0;
constexpr uint32_t kStates = static_cast<uint32_t>(kRateHz * kDurationS);
constexpr int kUpdates = 30;         // one model per second, at 0.5 s, 1.5 s, ...
constexpr double kLateMs = 50.0;     // a reward later than this is "late"
constexpr double kMaxLateFraction = 0.05;  // loose: the machine is shared and noisy
constexpr double kSwitchBoundS = 1.0;  // states sent this long after an update use it (or later)

using Clock = std::chrono::steady_clock;

int64_t nowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now().time_since_epoch()).count();
}

// Update k: the fixture's state and normalizer with weights that change every time.
treward::RewardModel updateModel(const treward::RewardModel& base, int k) {
  treward::RewardModel m;
  m.task = "load";
  m.state_names = base.state_names;
  m.state_offset = base.state_offset;
  m.state_scale = base.state_scale;
  const auto term = [](std::vector<uint16_t> index, std::vector<uint16_t> power, double w) {
    treward::Monomial t;
    t.index = std::move(index);
    t.power = std::move(power);
    t.weight = w;
    return t;
  };
  m.terms = {term({0}, {1}, 1.0 + k), term({1, 2}, {1, 2}, -0.5 * (k + 1)), term({0}, {2}, 0.1 * k + 0.05)};
  if (k % 2 == 1) m.terms.push_back(term({2}, {1}, 0.25 * k));  // the term count changes too
  return m;
}

struct Received {
  int64_t recv_ns = 0;
  uint32_t count = 0;  // rewards received for the state (1 expected)
  uint32_t revision = 0;
  double reward = 0.0;
  std::vector<double> term_values;
};

class RewardServerLoadTest : public ::testing::Test {
 protected:
  void SetUp() override {
    received_.resize(kStates);
    send_ns_.assign(kStates, 0);
    states_.resize(kStates);
    // Queues hold the whole run: a drop can only be the server's.
    state_pub_ = nh_.advertise<treward::State>("state", kStates);
    model_pub_ = nh_.advertise<treward::RewardModel>("reward_model", 10, true);
    reward_sub_ = nh_.subscribe("reward", kStates, &RewardServerLoadTest::onReward, this,
                                ros::TransportHints().tcpNoDelay());
    ASSERT_TRUE(ros::service::waitForService("reward_server/get_reward_model", ros::Duration(30)));
    get_ = nh_.serviceClient<treward::GetRewardModel>("reward_server/get_reward_model", true);
    const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(20);
    while ((state_pub_.getNumSubscribers() == 0 || model_pub_.getNumSubscribers() == 0 ||
            reward_sub_.getNumPublishers() == 0) &&
           ros::WallTime::now() < end)
      ros::WallDuration(0.02).sleep();
    ASSERT_GT(state_pub_.getNumSubscribers(), 0u);
    ASSERT_GT(model_pub_.getNumSubscribers(), 0u);
    ASSERT_GT(reward_sub_.getNumPublishers(), 0u);
  }

  void onReward(const treward::RewardStamped::ConstPtr& m) {
    const int64_t t = nowNs();
    uint32_t seq;
    if (!seqOfStamp(m->header.stamp, seq) || seq >= kStates) return;
    std::lock_guard<std::mutex> l(mu_);
    Received& r = received_[seq];
    if (r.count++ == 0) {
      r.recv_ns = t;
      r.revision = m->model_revision;
      r.reward = m->reward;
      r.term_values = m->term_values;
    }
  }

  treward::RewardModel served() {
    treward::GetRewardModel g;
    EXPECT_TRUE(get_.call(g));
    return g.response.model;
  }

  ros::NodeHandle nh_;
  ros::Publisher state_pub_, model_pub_;
  ros::Subscriber reward_sub_;
  ros::ServiceClient get_;
  std::mutex mu_;
  std::vector<Received> received_;
  std::vector<int64_t> send_ns_;
  std::vector<std::vector<double>> states_;
};

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const std::size_t i = static_cast<std::size_t>(std::ceil(p / 100.0 * v.size())) - (p > 0 ? 1 : 0);
  return v[std::min(i, v.size() - 1)];
}

TEST_F(RewardServerLoadTest, ThousandHertzForThirtySecondsWithAModelUpdateEverySecond) {
  const treward::RewardModel base = served();
  ASSERT_EQ(base.state_offset.size(), 3u);
  const uint32_t rev0 = base.revision;
  std::vector<treward::RewardModel> models;  // by revision - rev0: 0 = the loaded one
  models.push_back(base);
  for (int k = 0; k < kUpdates; ++k) models.push_back(updateModel(base, k));

  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (auto& s : states_) s = {u(rng), u(rng), u(rng)};

  // The stream: absolute 1 ms schedule (a late wake-up sends the missed states at once).
  std::vector<int64_t> update_ns(kUpdates, 0);
  const int64_t start_ns = nowNs();
  std::thread stream([&] {
    auto next = Clock::now();
    for (uint32_t seq = 0; seq < kStates; ++seq) {
      treward::State st;
      st.header.stamp = seqStamp(seq);
      st.step = seq;
      st.data = states_[seq];
      send_ns_[seq] = nowNs();
      state_pub_.publish(st);
      next += std::chrono::microseconds(1000);
      std::this_thread::sleep_until(next);
    }
  });
  ros::Time last_stamp = ros::Time::now();
  for (int k = 0; k < kUpdates; ++k) {
    std::this_thread::sleep_until(Clock::time_point(std::chrono::nanoseconds(start_ns)) +
                                  std::chrono::milliseconds(500 + 1000 * k));
    treward::RewardModel m = models[static_cast<std::size_t>(k) + 1];
    m.header.stamp = std::max(ros::Time::now(), last_stamp + ros::Duration(0.001));
    last_stamp = m.header.stamp;
    m.revision = static_cast<uint32_t>(k);
    update_ns[static_cast<std::size_t>(k)] = nowNs();
    model_pub_.publish(m);
  }
  stream.join();
  const double stream_s = (nowNs() - start_ns) * 1e-9;
  // The tail: wait until every state is answered (or 5 s).
  const int64_t wait_end = nowNs() + 5'000'000'000LL;
  while (nowNs() < wait_end) {
    std::size_t got = 0;
    {
      std::lock_guard<std::mutex> l(mu_);
      for (const auto& r : received_) got += r.count > 0;
    }
    if (got == kStates) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }

  std::lock_guard<std::mutex> l(mu_);
  std::size_t received = 0, dropped = 0, duplicated = 0, late = 0, wrong = 0, bad_revision = 0,
              out_of_order = 0, stale = 0;
  std::vector<double> latency_ms;
  latency_ms.reserve(kStates);
  std::vector<int64_t> first_use_ns(kUpdates, 0);  // send time of the first state using update k
  uint32_t prev_rev = rev0;
  for (uint32_t seq = 0; seq < kStates; ++seq) {
    const Received& r = received_[seq];
    if (r.count == 0) {
      if (dropped++ < 5) ADD_FAILURE() << "state " << seq << " (sent at " << (send_ns_[seq] - start_ns) * 1e-6
                                       << " ms) got no reward";
      continue;
    }
    ++received;
    if (r.count > 1) ++duplicated;
    const double lat = (r.recv_ns - send_ns_[seq]) * 1e-6;
    latency_ms.push_back(lat);
    if (lat > kLateMs) ++late;
    if (r.revision < rev0 || r.revision > rev0 + kUpdates) {
      if (bad_revision++ < 3) ADD_FAILURE() << "state " << seq << ": unknown revision " << r.revision;
      continue;
    }
    if (r.revision < prev_rev) ++out_of_order;
    prev_rev = std::max(prev_rev, r.revision);
    const int k = static_cast<int>(r.revision - rev0) - 1;  // -1 = the loaded model
    if (k >= 0 && first_use_ns[static_cast<std::size_t>(k)] == 0) first_use_ns[static_cast<std::size_t>(k)] = send_ns_[seq];
    // The reward is the one of the model its revision names.
    std::vector<double> terms;
    const double expected = msgReward(models[r.revision - rev0], states_[seq], &terms);
    if (!(std::abs(r.reward - expected) <= rewardTolerance(terms)) || r.term_values.size() != terms.size()) {
      if (wrong++ < 3)
        ADD_FAILURE() << "state " << seq << ": reward " << r.reward << " (revision " << r.revision << ", "
                      << r.term_values.size() << " terms), expected " << expected << " (" << terms.size()
                      << " terms)";
    }
    // Updates take effect: a state sent kSwitchBoundS after update k uses k or a later one.
    int newest = -1;  // the newest update published kSwitchBoundS before this state was sent
    for (int j = 0; j < kUpdates; ++j)
      if (update_ns[static_cast<std::size_t>(j)] + static_cast<int64_t>(kSwitchBoundS * 1e9) <= send_ns_[seq]) newest = j;
    if (k < newest) {
      if (stale++ < 3)
        ADD_FAILURE() << "state " << seq << " sent " << (send_ns_[seq] - update_ns[static_cast<std::size_t>(newest)]) * 1e-6
                      << " ms after update " << newest << " was answered with "
                      << (k < 0 ? std::string("the loaded model") : "update " + std::to_string(k));
    }
  }
  double switch_max_ms = 0.0;
  int unused_updates = 0;
  for (int k = 0; k < kUpdates; ++k) {
    if (first_use_ns[static_cast<std::size_t>(k)] == 0) {
      ++unused_updates;
      ADD_FAILURE() << "update " << k << " (revision " << rev0 + 1 + k << ") was never used for a reward";
      continue;
    }
    switch_max_ms = std::max(switch_max_ms, (first_use_ns[static_cast<std::size_t>(k)] - update_ns[static_cast<std::size_t>(k)]) * 1e-6);
  }

  const double p50 = percentile(latency_ms, 50), p90 = percentile(latency_ms, 90),
               p99 = percentile(latency_ms, 99), pmax = percentile(latency_ms, 100);
  std::printf("[load] %u states in %.2f s (%.0f Hz), %d model updates\n", kStates, stream_s,
              kStates / stream_s, kUpdates);
  std::printf("[load] sent %u, received %zu, dropped %zu, duplicated %zu, late (> %.0f ms) %zu (%.2f %%)\n",
              kStates, received, dropped, duplicated, kLateMs, late, 100.0 * late / std::max<std::size_t>(received, 1));
  std::printf("[load] latency ms: p50 %.3f, p90 %.3f, p99 %.3f, max %.3f\n", p50, p90, p99, pmax);
  std::printf("[load] rewards not of their revision's model %zu, revision going back %zu, stale after an "
              "update %zu; longest update -> first use %.1f ms\n",
              wrong, out_of_order, stale, switch_max_ms);
  RecordProperty("sent", static_cast<int>(kStates));
  RecordProperty("received", static_cast<int>(received));
  RecordProperty("dropped", static_cast<int>(dropped));
  RecordProperty("late", static_cast<int>(late));
  RecordProperty("latency_ms", "p50 " + std::to_string(p50) + " p90 " + std::to_string(p90) + " p99 " +
                                   std::to_string(p99) + " max " + std::to_string(pmax));

  EXPECT_EQ(dropped, 0u);
  EXPECT_EQ(duplicated, 0u);
  EXPECT_EQ(wrong, 0u);
  EXPECT_EQ(bad_revision, 0u);
  EXPECT_EQ(out_of_order, 0u);
  EXPECT_EQ(stale, 0u);
  EXPECT_EQ(unused_updates, 0);
  EXPECT_LE(static_cast<double>(late), kMaxLateFraction * kStates)
      << late << " rewards later than " << kLateMs << " ms";
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "reward_server_load_test");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  const int rc = RUN_ALL_TESTS();
  ros::shutdown();
  return rc;
}
