// rostest: random and hostile RewardModel messages on the reward_server's followed model topic.
// Each message is refused (the served model is unchanged, as seen through ~get_reward_model)
// or, when valid, served exactly; the server never crashes or hangs, and /reward answers every
// state of a stream that runs through the whole fuzz with the model of the reward's revision.
//
// Protocol per case: publish the case, then a "sentinel" (a valid one-term model with a unique
// weight and a later stamp) on the same connection, so the server handles them in order. When
// the sentinel is served its revision tells what happened to the case: served revision + 1 =
// refused (or ignored), + 2 = accepted (and then the server's ~reward_model stream holds it).
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <limits>
#include <map>
#include <mutex>
#include <random>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include <boost/make_shared.hpp>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <treward/GetRewardModel.h>
#include <treward/RewardModel.h>
#include <treward/RewardStamped.h>
#include <treward/State.h>

#include "reward_test_util.h"

namespace {

using treward::test::modelDifference;
using treward::test::msgReward;
using treward::test::rewardTolerance;
using treward::test::seqOfStamp;
using treward::test::seqStamp;

constexpr uint32_t kSeed = 20241216;  // printed; change it to explore, keep it to reproduce
constexpr int kCases = 320;
constexpr double kStreamHz = 500.0;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

enum class Expect { Refused, Accepted, Either };

struct Case {
  std::string what;  // description for failure messages
  treward::RewardModel msg;
  Expect expect;
  bool stamp_given = false;  // the case's stamp is set by the generator (stale-stamp cases)
};

// The canonical readable monomial, written independently of core::Monomial::expr.
std::string exprOf(const treward::Monomial& t, const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t j = 0; j < t.index.size(); ++j) {
    if (j) out += "*";
    out += names[t.index[j]];
    if (t.power[j] > 1) out += "^" + std::to_string(t.power[j]);
  }
  return out;
}

treward::Monomial term(std::vector<uint16_t> index, std::vector<uint16_t> power, double weight) {
  treward::Monomial t;
  t.index = std::move(index);
  t.power = std::move(power);
  t.weight = weight;
  return t;
}

class Generator {
 public:
  explicit Generator(uint32_t seed) : rng_(seed) {}

  double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng_); }
  int uniformInt(int a, int b) { return std::uniform_int_distribution<int>(a, b)(rng_); }
  bool coin(double p = 0.5) { return uniform(0.0, 1.0) < p; }
  template <typename T>
  const T& pick(const std::vector<T>& v) { return v[static_cast<std::size_t>(uniformInt(0, static_cast<int>(v.size()) - 1))]; }
  std::string randomBytes(std::size_t n) {
    std::string s(n, ' ');
    for (char& c : s) c = static_cast<char>(uniformInt(0, 255));
    return s;
  }

  /// A valid model on 3 dimensions (the dimension of the state stream): random names,
  /// normalizer (clipped or not), 0..12 distinct terms, expr given, as s<i> or not given.
  treward::RewardModel valid() {
    treward::RewardModel m;
    m.task = coin() ? "fuzz" : "";
    const std::vector<std::vector<std::string>> name_sets = {
        {"x", "vx", "theta"}, {"a", "b", "c"}, {"rootx_vel", "rooty", "s0"}, {"q_0", "q_1", "q_2"}};
    m.state_names = pick(name_sets);
    const bool clip = coin();
    for (int i = 0; i < 3; ++i) {
      m.state_offset.push_back(uniform(-2.0, 2.0));
      m.state_scale.push_back(uniform(0.1, 3.0));
      if (clip) {
        const double half = uniform(0.05, 3.0);
        m.state_low.push_back(m.state_offset[i] - half);
        m.state_high.push_back(m.state_offset[i] + uniform(0.05, 3.0));
      }
    }
    const int n = uniformInt(0, 12);
    std::set<std::pair<std::vector<uint16_t>, std::vector<uint16_t>>> seen;
    // Unclipped: z up to ~50 on the stream's states, so degree <= 4 keeps R(s) moderate; clipped
    // z is bounded (|z| < 60 at worst here), so high powers are tried with small weights.
    const int max_power = clip ? 16 : 4;
    while (static_cast<int>(m.terms.size()) < n) {
      treward::Monomial t;
      for (uint16_t i = 0; i < 3; ++i)
        if (coin(0.5)) {
          t.index.push_back(i);
          t.power.push_back(static_cast<uint16_t>(uniformInt(1, max_power)));
        }
      if (t.index.empty()) continue;
      if (!seen.insert({t.index, t.power}).second) continue;
      t.weight = clip ? uniform(-1e-3, 1e-3) : uniform(-5.0, 5.0);
      const double r = uniform(0.0, 1.0);
      if (r < 0.5) {
        t.expr = exprOf(t, m.state_names);
      } else if (r < 0.6 && std::find(m.state_names.begin(), m.state_names.end(), "s0") ==
                                m.state_names.end()) {  // s<i> form (a state named s0 would win)
        std::vector<std::string> s_names = {"s0", "s1", "s2"};
        t.expr = exprOf(t, s_names);
      }
      m.terms.push_back(t);
    }
    m.expression = coin() ? "" : randomBytes(static_cast<std::size_t>(uniformInt(0, 40)));
    return m;
  }

  /// 10000 distinct terms on 3 clipped dimensions (all monomials by degree up to 10000).
  treward::RewardModel tenThousandTerms() {
    treward::RewardModel m = valid();
    m.state_low = {-1.0, -1.0, -1.0};
    m.state_high = {1.0, 1.0, 1.0};
    m.state_offset = {0.0, 0.0, 0.0};
    m.state_scale = {1.0, 1.0, 1.0};
    m.terms.clear();
    for (int deg = 1; m.terms.size() < 10000; ++deg)
      for (int a = deg; a >= 0 && m.terms.size() < 10000; --a)
        for (int b = deg - a; b >= 0 && m.terms.size() < 10000; --b) {
          const int c = deg - a - b;
          treward::Monomial t;
          const int p[3] = {a, b, c};
          for (uint16_t i = 0; i < 3; ++i)
            if (p[i] > 0) {
              t.index.push_back(i);
              t.power.push_back(static_cast<uint16_t>(p[i]));
            }
          t.weight = uniform(-1e-3, 1e-3);
          m.terms.push_back(t);
        }
    return m;
  }

  /// A model that must be refused: a valid one with one definite defect (kind cycles).
  Case hostile(int kind, const ros::Time& last_accepted) {
    Case c;
    c.expect = Expect::Refused;
    treward::RewardModel m = valid();
    if (m.terms.empty()) m.terms.push_back(term({0}, {1}, 1.0));
    auto& t0 = m.terms[0];
    const std::size_t i = static_cast<std::size_t>(uniformInt(0, 2));
    switch (kind) {
      case 0: c.what = "power 0"; t0.power[0] = 0; break;
      case 1: c.what = "power 65"; t0.power[0] = 65; break;
      case 2: c.what = "power 65535"; t0.power.assign(t0.index.size(), 65535); break;
      case 3: c.what = "total degree 65"; t0 = term({0, 1}, {33, 32}, 1.0); break;
      case 4: c.what = "index 3 = dim"; t0 = term({3}, {1}, 1.0); break;
      case 5: c.what = "index 65535"; t0 = term({0, 65535}, {1, 1}, 1.0); break;
      case 6: c.what = "index not increasing"; t0 = term({2, 1}, {1, 1}, 1.0); break;
      case 7: c.what = "index repeated"; t0 = term({1, 1}, {1, 2}, 1.0); break;
      case 8: c.what = "index/power lengths differ"; t0 = term({0, 1}, {1}, 1.0); break;
      case 9: c.what = "empty index and power"; t0 = term({}, {}, 1.0); break;
      case 10: c.what = "weight NaN"; t0.weight = kNaN; break;
      case 11: c.what = "weight +Inf"; t0.weight = kInf; break;
      case 12: c.what = "weight -Inf"; m.terms.back().weight = -kInf; break;
      case 13:
        c.what = "expr of another monomial";
        t0 = term({0}, {1}, 1.0);
        t0.expr = m.state_names[1];
        break;
      case 14: {
        const std::vector<std::string> bad = {"x^", "*", "x**vx", "x^-1", "x^99999999999999999999999",
                                              "nope", "x^0", "s99999999", "s3", "^2", "x^2^3",
                                              std::string(100000, 'x'), randomBytes(64)};
        t0 = term({0}, {1}, 1.0);
        t0.expr = pick(bad);
        if (t0.expr == m.state_names[0]) t0.expr = "nope";
        c.what = "unparseable expr '" + t0.expr.substr(0, 30) + "'";
        break;
      }
      case 15: c.what = "empty state name"; m.state_names[i] = ""; break;
      case 16:
        m.state_names[i] = pick(std::vector<std::string>{"a*b", "a b", "a^2", "a-b", "a+b", "\t"});
        c.what = "state name '" + m.state_names[i] + "'";
        break;
      case 17: c.what = "repeated state names"; m.state_names[(i + 1) % 3] = m.state_names[i]; break;
      case 18: c.what = "state_names count != dim"; m.state_names.resize(coin() ? 2 : 4, "extra"); break;
      case 19: c.what = "offset/scale lengths differ"; m.state_scale.pop_back(); break;
      case 20: c.what = "negative scale"; m.state_scale[i] = -uniform(0.1, 2.0); break;
      case 21: c.what = "zero scale"; m.state_scale[i] = coin() ? 0.0 : -0.0; break;
      case 22: c.what = "non-finite scale"; m.state_scale[i] = coin() ? kNaN : kInf; break;
      case 23: c.what = "non-finite offset"; m.state_offset[i] = coin() ? kNaN : -kInf; break;
      case 24:
        c.what = "low without high";
        m.state_low = {-1, -1, -1};
        m.state_high.clear();
        break;
      case 25:
        c.what = "low/high lengths != dim";
        m.state_low = {-1, -1};
        m.state_high = {1, 1};
        break;
      case 26:
        c.what = "low >= high";
        m.state_low = {-1, -1, -1};
        m.state_high = {1, 1, 1};
        m.state_high[i] = coin() ? -1.0 : -2.0;
        break;
      case 27:
        c.what = "NaN clip bound";
        m.state_low = {-1, -1, -1};
        m.state_high = {1, 1, 1};
        m.state_low[i] = kNaN;
        break;
      case 28:
        c.what = "dimension 0";
        m.state_names.clear();
        m.state_offset.clear();
        m.state_scale.clear();
        m.state_low.clear();
        m.state_high.clear();
        m.terms.clear();
        break;
      case 29:
        c.what = "dimension 10001";
        m.state_names.clear();
        m.state_offset.assign(10001, 0.0);
        m.state_scale.assign(10001, 1.0);
        m.state_low.clear();
        m.state_high.clear();
        break;
      case 30: c.what = "repeated term"; m.terms.push_back(t0); break;
      case 31: {
        c.what = "10000 terms, the last with power 0";
        m = tenThousandTerms();
        m.terms.back().power[0] = 0;
        break;
      }
      case 32: {
        c.what = "10000 terms, the last repeating the first";
        m = tenThousandTerms();
        m.terms.back() = m.terms.front();
        break;
      }
      case 33:
        c.what = "stamp equal to the last accepted one (a re-delivery)";
        m.header.stamp = last_accepted;
        c.stamp_given = true;
        break;
      case 34:
        c.what = "stamp older than the last accepted one";
        m.header.stamp = last_accepted - ros::Duration(uniform(0.001, 100.0));
        c.stamp_given = true;
        break;
      case 35: c.what = "65535 state names for 3 dimensions"; m.state_names.assign(65535, "n"); break;
      case 36: c.what = "subnormal scale (no finite inverse)"; m.state_scale[i] = std::numeric_limits<double>::denorm_min(); break;
      default: c.what = "power 0 (default)"; t0.power[0] = 0; break;
    }
    c.msg = m;
    return c;
  }
  static constexpr int kHostileKinds = 37;

  /// A valid model with 1..3 random mutations from a hostile value pool; the outcome is not
  /// predicted, but if it is accepted it must be served exactly. The state dimension stays 3
  /// whenever the model could be valid (the stream's states keep their answers).
  Case garbage() {
    Case c;
    c.expect = Expect::Either;
    c.what = "garbage:";
    const std::vector<double> pool = {0.0, -0.0, 1.0, -1.0, 1e-300, std::numeric_limits<double>::denorm_min(),
                                      1e308, -1e308, kNaN, kInf, -kInf, 0.5, 3.0, -2.5, 65535.0};
    const std::vector<uint16_t> upool = {0, 1, 2, 3, 4, 9, 63, 64, 65, 255, 1000, 65534, 65535};
    const std::vector<std::string> names = {"", "x", "vx", "theta", "s0", "s3", "a*b", "y z", "q^2",
                                            "-", std::string(5000, 'n'), "\xff\xfe", "b"};
    while (true) {
      treward::RewardModel m = valid();
      std::string what;
      const int n = uniformInt(1, 3);
      for (int k = 0; k < n; ++k) {
        const int op = uniformInt(0, 15);
        const std::size_t i = static_cast<std::size_t>(uniformInt(0, 2));
        what += " op" + std::to_string(op);
        auto vecPick = [&](std::vector<double>& v) {
          if (!v.empty()) v[static_cast<std::size_t>(uniformInt(0, static_cast<int>(v.size()) - 1))] = pick(pool);
        };
        auto anyTerm = [&]() -> treward::Monomial* {
          if (m.terms.empty()) return nullptr;
          return &m.terms[static_cast<std::size_t>(uniformInt(0, static_cast<int>(m.terms.size()) - 1))];
        };
        switch (op) {
          case 0: if (auto* t = anyTerm()) t->weight = pick(pool); break;
          case 1: vecPick(m.state_offset); break;
          case 2: vecPick(m.state_scale); break;
          case 3: vecPick(m.state_low); vecPick(m.state_high); break;
          case 4: {
            const std::vector<std::size_t> lens = {0, 1, 2, 4, 7};
            std::vector<double>* vs[] = {&m.state_offset, &m.state_scale, &m.state_low, &m.state_high};
            vs[uniformInt(0, 3)]->resize(pick(lens), 1.0);
            break;
          }
          case 5: m.state_names.resize(static_cast<std::size_t>(pick(std::vector<int>{0, 2, 4})), "z9"); break;
          case 6: if (auto* t = anyTerm()) if (!t->index.empty()) t->index[0] = pick(upool); break;
          case 7: if (auto* t = anyTerm()) if (!t->power.empty()) t->power.back() = pick(upool); break;
          case 8: if (auto* t = anyTerm()) { t->index.push_back(pick(upool)); if (coin()) t->power.push_back(pick(upool)); } break;
          case 9: if (auto* t = anyTerm()) { if (!t->index.empty()) t->index.pop_back(); if (coin() && !t->power.empty()) t->power.pop_back(); } break;
          case 10: {
            const std::vector<std::string> exprs = {"x", "vx*theta^2", "s0*s1", "s2^64", "", "theta^65", "x*x*x",
                                                    randomBytes(8), "a", "b^3*c", "q_1"};
            if (auto* t = anyTerm()) t->expr = pick(exprs);
            break;
          }
          case 11: m.state_names[i % std::max<std::size_t>(m.state_names.size(), 1)] = pick(names); break;
          case 12: if (!m.terms.empty()) m.terms.push_back(m.terms[0]); break;
          case 13: m.terms.clear(); break;
          case 14: m.task = randomBytes(static_cast<std::size_t>(uniformInt(0, 2000))); break;
          case 15: m.terms.push_back(term({static_cast<uint16_t>(uniformInt(0, 3))}, {pick(upool)}, pick(pool))); break;
        }
      }
      // Keep a possibly valid model on 3 dimensions: re-roll when the sizes agree on another.
      const std::size_t d = m.state_offset.size();
      const bool other_dim = d != 3 && m.state_scale.size() == d && (m.state_names.empty() || m.state_names.size() == d);
      if (other_dim) continue;
      c.what += what;
      c.msg = m;
      return c;
    }
  }

  /// The next case: hostile (definite defect, kinds in turn), garbage, or valid.
  Case next(int index, const ros::Time& last_accepted) {
    const double r = uniform(0.0, 1.0);
    if (r < 0.45) return hostile(hostile_kind_++ % kHostileKinds, last_accepted);
    if (r < 0.75) return garbage();
    Case c;
    c.expect = Expect::Accepted;
    if (index % 60 == 7) {
      c.what = "valid, 10000 terms";
      c.msg = tenThousandTerms();
    } else if (index % 60 == 23) {
      c.what = "valid, no terms (R = 0)";
      c.msg = valid();
      c.msg.terms.clear();
    } else if (index % 60 == 41) {
      c.what = "valid, no state names, 1 MB task";
      c.msg = valid();
      c.msg.state_names.clear();
      for (auto& t : c.msg.terms) t.expr.clear();
      c.msg.task = std::string(1 << 20, 't');
    } else {
      c.what = "valid";
      c.msg = valid();
    }
    return c;
  }

 private:
  std::mt19937 rng_;
  int hostile_kind_ = 0;
};

class RewardServerFuzzTest : public ::testing::Test {
 protected:
  void SetUp() override {
    state_pub_ = nh_.advertise<treward::State>("state", 5000);
    model_pub_ = nh_.advertise<treward::RewardModel>("reward_model", 10, true);
    reward_sub_ = nh_.subscribe("reward", 100000, &RewardServerFuzzTest::onReward, this,
                                ros::TransportHints().tcpNoDelay());
    served_sub_ = nh_.subscribe("reward_server/reward_model", 1000, &RewardServerFuzzTest::onServed, this,
                                ros::TransportHints().tcpNoDelay());
    ASSERT_TRUE(ros::service::waitForService("reward_server/get_reward_model", ros::Duration(30)));
    get_ = nh_.serviceClient<treward::GetRewardModel>("reward_server/get_reward_model", /*persistent=*/true);
    const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(20);
    while ((state_pub_.getNumSubscribers() == 0 || model_pub_.getNumSubscribers() == 0 ||
            reward_sub_.getNumPublishers() == 0 || served_sub_.getNumPublishers() == 0) &&
           ros::WallTime::now() < end)
      ros::WallDuration(0.02).sleep();
    ASSERT_GT(state_pub_.getNumSubscribers(), 0u);
    ASSERT_GT(model_pub_.getNumSubscribers(), 0u);
    ASSERT_GT(reward_sub_.getNumPublishers(), 0u);
    ASSERT_GT(served_sub_.getNumPublishers(), 0u);
  }

  void onReward(const treward::RewardStamped::ConstPtr& m) {
    uint32_t seq;
    if (!seqOfStamp(m->header.stamp, seq)) return;
    std::lock_guard<std::mutex> l(mu_);
    if (seq >= rewards_.size()) rewards_.resize(seq + 1);
    rewards_[seq].push_back(m);
  }
  void onServed(const treward::RewardModel::ConstPtr& m) {
    {
      std::lock_guard<std::mutex> l(mu_);
      served_by_revision_[m->revision] = m;
    }
    cv_.notify_all();
  }

  treward::RewardModel served() {
    treward::GetRewardModel g;
    EXPECT_TRUE(get_.call(g));
    return g.response.model;
  }

  /// The revision under which a served model with one term of weight @p w appeared, waiting
  /// up to @p timeout; 0 on timeout.
  uint32_t waitSentinel(double w, double timeout) {
    std::unique_lock<std::mutex> l(mu_);
    uint32_t rev = 0;
    cv_.wait_for(l, std::chrono::duration<double>(timeout), [&] {
      for (auto it = served_by_revision_.rbegin(); it != served_by_revision_.rend(); ++it)
        if (it->second->terms.size() == 1 && it->second->terms[0].weight == w) {
          rev = it->first;
          return true;
        }
      return false;
    });
    return rev;
  }

  /// Publish states (3 dims, seq stamps) at kStreamHz until stop_ is set.
  void streamStates() {
    std::mt19937 rng(kSeed + 1);
    std::uniform_real_distribution<double> u(-3.0, 3.0);
    auto next = std::chrono::steady_clock::now();
    for (uint32_t seq = 0; !stop_; ++seq) {
      treward::State st;
      st.header.stamp = seqStamp(seq);
      st.step = seq;
      st.data = {u(rng), u(rng), u(rng)};
      {
        std::lock_guard<std::mutex> l(mu_);
        states_.push_back(st.data);
      }
      state_pub_.publish(st);
      next += std::chrono::microseconds(static_cast<int64_t>(1e6 / kStreamHz));
      std::this_thread::sleep_until(next);
    }
  }

  ros::NodeHandle nh_;
  ros::Publisher state_pub_, model_pub_;
  ros::Subscriber reward_sub_, served_sub_;
  ros::ServiceClient get_;
  std::mutex mu_;
  std::condition_variable cv_;
  std::vector<std::vector<treward::RewardStamped::ConstPtr>> rewards_;  // by seq
  std::vector<std::vector<double>> states_;                             // by seq
  std::map<uint32_t, treward::RewardModel::ConstPtr> served_by_revision_;
  std::atomic<bool> stop_{false};
};

TEST_F(RewardServerFuzzTest, HostileModelsRefusedValidServedRewardKeepsAnswering) {
  std::printf("[fuzz] seed %u, %d cases, state stream at %.0f Hz\n", kSeed, kCases, kStreamHz);
  const treward::RewardModel base = served();
  ASSERT_EQ(base.state_offset.size(), 3u) << "the fixture model must have 3 dimensions";
  {
    std::lock_guard<std::mutex> l(mu_);
    served_by_revision_[base.revision] = boost::make_shared<treward::RewardModel>(base);
  }
  uint32_t revision = base.revision;
  std::thread stream([this] { streamStates(); });
  const auto t0 = std::chrono::steady_clock::now();

  Generator gen(kSeed);
  ros::Time stamp = ros::Time::now();  // synthetic, strictly increasing by 1 ms per message
  ros::Time last_accepted = stamp;
  int refused = 0, accepted = 0, either_refused = 0, either_accepted = 0, failures = 0;
  for (int k = 0; k < kCases && failures < 5; ++k) {
    Case c = gen.next(k, last_accepted);
    if (!c.stamp_given) c.msg.header.stamp = (stamp += ros::Duration(0.001));
    c.msg.revision = static_cast<uint32_t>(k);
    model_pub_.publish(c.msg);
    treward::RewardModel sentinel;
    sentinel.task = "sentinel";
    sentinel.state_names = {"x", "vx", "theta"};
    sentinel.state_offset = {0.0, 0.0, 0.0};
    sentinel.state_scale = {1.0, 1.0, 1.0};
    const double w = 1000.0 + k;
    sentinel.terms = {term({1}, {1}, w)};
    sentinel.header.stamp = (stamp += ros::Duration(0.001));
    model_pub_.publish(sentinel);

    const uint32_t rev = waitSentinel(w, 20.0);
    if (rev == 0) {
      ADD_FAILURE() << "case " << k << " (" << c.what << "): the sentinel after it was not served "
                    << "within 20 s: the server hangs or died";
      ++failures;
      break;
    }
    const bool was_accepted = rev == revision + 2;
    if (rev != revision + 1 && rev != revision + 2) {
      ADD_FAILURE() << "case " << k << " (" << c.what << "): sentinel served as revision " << rev
                    << " after revision " << revision;
      ++failures;
    }
    // As seen through ~get_reward_model: the sentinel, nothing else.
    const treward::RewardModel now = served();
    if (now.revision != rev || now.terms.size() != 1 || now.terms[0].weight != w) {
      ADD_FAILURE() << "case " << k << ": get_reward_model serves revision " << now.revision << " ("
                    << now.expression << "), expected the sentinel as revision " << rev;
      ++failures;
    }
    if (was_accepted) {
      treward::RewardModel::ConstPtr got;
      {
        std::lock_guard<std::mutex> l(mu_);
        auto it = served_by_revision_.find(revision + 1);
        if (it != served_by_revision_.end()) got = it->second;
      }
      if (!got) {
        ADD_FAILURE() << "case " << k << " (" << c.what << "): revision " << revision + 1
                      << " was served but never published on ~reward_model";
        ++failures;
      } else {
        const std::string diff = modelDifference(c.msg, *got);
        if (!diff.empty()) {
          ADD_FAILURE() << "case " << k << " (" << c.what << ") was served differently: " << diff;
          ++failures;
        }
      }
    }
    if (c.expect == Expect::Refused && was_accepted) {
      ADD_FAILURE() << "case " << k << " (" << c.what << ") must be refused but was served";
      ++failures;
    }
    if (c.expect == Expect::Accepted && !was_accepted) {
      ADD_FAILURE() << "case " << k << " (" << c.what << ") is valid but was refused";
      ++failures;
    }
    if (c.expect == Expect::Either) (was_accepted ? either_accepted : either_refused)++;
    else (was_accepted ? accepted : refused)++;
    revision = rev;
    last_accepted = sentinel.header.stamp;
  }
  const double fuzz_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  stop_ = true;
  stream.join();
  std::printf("[fuzz] %.1f s: %d refused, %d served as predicted; garbage: %d refused, %d served\n",
              fuzz_s, refused, accepted, either_refused, either_accepted);
  EXPECT_GT(refused, 100);
  EXPECT_GT(accepted, 30);

  // Every state of the stream was answered once, with the model of the reward's revision.
  std::size_t sent;
  {
    std::lock_guard<std::mutex> l(mu_);
    sent = states_.size();
  }
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  std::size_t answered = 0;
  while (std::chrono::steady_clock::now() < end) {
    answered = 0;
    {
      std::lock_guard<std::mutex> l(mu_);
      for (std::size_t s = 0; s < std::min(sent, rewards_.size()); ++s) answered += rewards_[s].empty() ? 0 : 1;
    }
    if (answered == sent) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  std::lock_guard<std::mutex> l(mu_);
  std::size_t missing = 0, duplicated = 0, wrong = 0, unknown_revision = 0;
  for (std::size_t s = 0; s < sent; ++s) {
    if (s >= rewards_.size() || rewards_[s].empty()) {
      if (missing++ < 3) ADD_FAILURE() << "state " << s << " got no reward";
      continue;
    }
    if (rewards_[s].size() > 1) ++duplicated;
    const auto& r = *rewards_[s].front();
    const auto it = served_by_revision_.find(r.model_revision);
    if (it == served_by_revision_.end()) {
      ++unknown_revision;
      continue;
    }
    std::vector<double> terms;
    const double expected = msgReward(*it->second, states_[s], &terms);
    double sum = 0.0;
    for (double v : r.term_values) sum += v;
    // A garbage model may overflow (weights and scales near the double range): then both sides
    // must be non-finite, whichever Inf or NaN their order of multiplication gives.
    const double tol = rewardTolerance(terms);
    const bool finite = std::isfinite(expected) && std::isfinite(r.reward);
    const bool same = finite ? std::abs(r.reward - expected) <= tol && std::abs(sum - r.reward) <= tol
                             : !std::isfinite(expected) && !std::isfinite(r.reward);
    if (!same || r.term_values.size() != terms.size()) {
      if (wrong++ < 3)
        ADD_FAILURE() << "state " << s << ": reward " << r.reward << " (revision " << r.model_revision
                      << ", " << r.term_values.size() << " terms), expected " << expected << " ("
                      << terms.size() << " terms)";
    }
  }
  std::printf("[fuzz] state stream: %zu sent, %zu answered, %zu missing, %zu duplicated, %zu wrong, "
              "%zu with an unknown revision; %zu revisions served\n",
              sent, answered, missing, duplicated, wrong, unknown_revision, served_by_revision_.size());
  EXPECT_GT(sent, 100u);
  EXPECT_EQ(missing, 0u);
  EXPECT_EQ(duplicated, 0u);
  EXPECT_EQ(wrong, 0u);
  EXPECT_EQ(unknown_revision, 0u);
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "reward_server_fuzz_test");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  const int rc = RUN_ALL_TESTS();
  ros::shutdown();
  return rc;
}
