// rostest of the feature_selector node: select_features on synthetic trajectories, the latched
// feature_selection topic, request overrides, bad calls, and "busy" while a selection runs.
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <mutex>
#include <random>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <ros/ros.h>
#include <treward/FeatureSelection.h>
#include <treward/SelectFeatures.h>

namespace {

// n trajectories of T steps of a 3-d random walk with per-trajectory drift (seeded).
std::vector<treward::Trajectory> makeTrajectories(int n, int T, unsigned seed, int dim = 3) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<treward::Trajectory> out;
  for (int i = 0; i < n; ++i) {
    treward::Trajectory t;
    t.dim = static_cast<uint32_t>(dim);
    std::vector<double> s(dim), drift(dim);
    for (int j = 0; j < dim; ++j) {
      s[j] = g(rng);
      drift[j] = 0.1 * g(rng);
    }
    for (int k = 0; k < T; ++k) {
      for (int j = 0; j < dim; ++j) {
        s[j] += drift[j] + 0.2 * g(rng);
        t.data.push_back(s[j] * (j + 1));
      }
    }
    out.push_back(t);
  }
  return out;
}

// Independent mu_e: mean over trajectories of sum_t prod_j z_j^p_j with the model's normalizer.
std::vector<double> muE(const treward::RewardModel& m,
                        const std::vector<treward::Trajectory>& trajs) {
  std::vector<double> mu(m.terms.size(), 0.0);
  for (const auto& t : trajs) {
    const std::size_t T = t.data.size() / t.dim;
    for (std::size_t k = 0; k < m.terms.size(); ++k) {
      double sum = 0;
      for (std::size_t s = 0; s < T; ++s) {
        double v = 1;
        for (std::size_t f = 0; f < m.terms[k].index.size(); ++f) {
          const std::size_t i = m.terms[k].index[f];
          const double z = (t.data[s * t.dim + i] - m.state_offset[i]) / m.state_scale[i];
          v *= std::pow(z, m.terms[k].power[f]);
        }
        sum += v;
      }
      mu[k] += sum / trajs.size();
    }
  }
  return mu;
}

class FeatureSelectorTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(ros::service::waitForService("select_features", ros::Duration(30)));
    client_ = nh_.serviceClient<treward::SelectFeatures>("select_features");
  }

  treward::SelectFeatures call(const std::vector<treward::Trajectory>& expert,
                               const std::vector<treward::Trajectory>& non_expert = {},
                               uint32_t k = 0, uint32_t degree = 0,
                               const std::vector<std::string>& names = {}) {
    treward::SelectFeatures srv;
    srv.request.expert = expert;
    srv.request.non_expert = non_expert;
    srv.request.num_features = k;
    srv.request.max_degree = degree;
    srv.request.state_names = names;
    EXPECT_TRUE(ros::service::call("select_features", srv)) << "the service call itself failed";
    return srv;
  }

  /// Wait for a latched feature_selection on a fresh subscriber.
  bool latched(treward::FeatureSelection& out, double timeout = 10.0) {
    std::mutex mu;
    bool got = false;
    ros::Subscriber sub = nh_.subscribe<treward::FeatureSelection>(
        "feature_selection", 1, [&](const treward::FeatureSelection::ConstPtr& m) {
          std::lock_guard<std::mutex> l(mu);
          out = *m;
          got = true;
        });
    const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(timeout);
    while (ros::WallTime::now() < end) {
      {
        std::lock_guard<std::mutex> l(mu);
        if (got) return true;
      }
      ros::WallDuration(0.02).sleep();
    }
    return false;
  }

  ros::NodeHandle nh_;
  ros::ServiceClient client_;
};

TEST_F(FeatureSelectorTest, SelectsKTermsWithConfigNamesAndLatchesTheResult) {
  const auto expert = makeTrajectories(12, 40, 1);
  const auto non_expert = makeTrajectories(4, 40, 2);
  const treward::SelectFeatures srv = call(expert, non_expert);
  const auto& r = srv.response;
  ASSERT_TRUE(r.success) << r.message;
  // The fixture config: k = 4, degree <= 2 -> 9 candidates on 3 dims; names a, b, c.
  ASSERT_EQ(r.model.terms.size(), 4u);
  EXPECT_EQ(r.candidates_evaluated, 9u);
  EXPECT_EQ(r.model.state_names, (std::vector<std::string>{"a", "b", "c"}));
  ASSERT_EQ(r.scores.size(), 4u);
  ASSERT_EQ(r.expert_feature_expectations.size(), 4u);
  for (std::size_t k = 0; k < r.scores.size(); ++k) {
    EXPECT_TRUE(std::isfinite(r.scores[k]));
    EXPECT_GE(r.scores[k], 0.0);
    if (k > 0) {
      EXPECT_GE(r.scores[k - 1], r.scores[k]) << "scores not sorted at " << k;
    }
    int degree = 0;
    for (auto p : r.model.terms[k].power) degree += p;
    EXPECT_GE(degree, 1);
    EXPECT_LE(degree, 2);
    EXPECT_GE(r.model.terms[k].weight, -1.0);
    EXPECT_LE(r.model.terms[k].weight, 1.0);
  }
  // z-score normalizer fitted on all expert states (population std).
  ASSERT_EQ(r.model.state_offset.size(), 3u);
  for (int j = 0; j < 3; ++j) {
    double sum = 0, sq = 0, n = 0;
    for (const auto& t : expert)
      for (std::size_t s = 0; s < t.data.size() / 3; ++s) {
        sum += t.data[s * 3 + j];
        n += 1;
      }
    const double mean = sum / n;
    for (const auto& t : expert)
      for (std::size_t s = 0; s < t.data.size() / 3; ++s)
        sq += std::pow(t.data[s * 3 + j] - mean, 2);
    EXPECT_NEAR(r.model.state_offset[j], mean, 1e-9 * (1 + std::abs(mean)));
    EXPECT_NEAR(r.model.state_scale[j], std::sqrt(sq / n), 1e-9 * std::sqrt(sq / n));
  }
  // mu_e recomputed from the returned model (sum over each trajectory, mean over experts).
  const auto mu = muE(r.model, expert);
  for (std::size_t k = 0; k < mu.size(); ++k)
    EXPECT_NEAR(r.expert_feature_expectations[k], mu[k], 1e-8 * (1 + std::abs(mu[k])))
        << "term " << k;

  treward::FeatureSelection fs;
  ASSERT_TRUE(latched(fs)) << "no latched feature_selection";
  ASSERT_EQ(fs.model.terms.size(), 4u);
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_EQ(fs.model.terms[k].index, r.model.terms[k].index);
    EXPECT_EQ(fs.model.terms[k].power, r.model.terms[k].power);
    EXPECT_DOUBLE_EQ(fs.scores[k], r.scores[k]);
    EXPECT_DOUBLE_EQ(fs.expert_feature_expectations[k], r.expert_feature_expectations[k]);
  }
  EXPECT_DOUBLE_EQ(fs.expert_mean_length, 40.0);
  EXPECT_EQ(fs.expectation, "sum");
  EXPECT_EQ(fs.candidates_evaluated, 9u);

  // Same request again: same selection (everything is seeded).
  const treward::SelectFeatures again = call(expert, non_expert);
  ASSERT_TRUE(again.response.success);
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_EQ(again.response.model.terms[k].index, r.model.terms[k].index);
    EXPECT_DOUBLE_EQ(again.response.scores[k], r.scores[k]);
    EXPECT_DOUBLE_EQ(again.response.model.terms[k].weight, r.model.terms[k].weight);
  }
}

TEST_F(FeatureSelectorTest, RequestOverridesConfigAndNames) {
  const auto expert = makeTrajectories(10, 30, 3);
  const treward::SelectFeatures srv = call(expert, {}, 2, 3, {"x", "y", "z"});
  ASSERT_TRUE(srv.response.success) << srv.response.message;
  EXPECT_EQ(srv.response.model.terms.size(), 2u);
  EXPECT_EQ(srv.response.candidates_evaluated, 19u);  // degree 1..3 on 3 dims
  EXPECT_EQ(srv.response.model.state_names, (std::vector<std::string>{"x", "y", "z"}));
  ASSERT_EQ(srv.response.scores.size(), 2u);
  EXPECT_GE(srv.response.scores[0], srv.response.scores[1]);
  // The exprs use the request's names.
  for (const auto& t : srv.response.model.terms)
    EXPECT_NE(t.expr.find_first_of("xyz"), std::string::npos) << t.expr;
}

TEST_F(FeatureSelectorTest, BadCallsFailCleanlyAndTheNodeStaysUp) {
  const auto good = makeTrajectories(8, 25, 4);
  // Fewer than 3 expert trajectories.
  {
    const auto srv = call({good[0], good[1]});
    EXPECT_FALSE(srv.response.success);
    EXPECT_NE(srv.response.message.find("3"), std::string::npos) << srv.response.message;
    EXPECT_TRUE(srv.response.model.terms.empty());
  }
  // Ragged dimensions: one trajectory of dimension 2.
  {
    auto bad = good;
    bad[5] = makeTrajectories(1, 25, 9, 2)[0];
    const auto srv = call(bad);
    EXPECT_FALSE(srv.response.success);
    EXPECT_NE(srv.response.message.find("5"), std::string::npos) << srv.response.message;
  }
  // data not a multiple of dim.
  {
    auto bad = good;
    bad[2].data.pop_back();
    const auto srv = call(bad);
    EXPECT_FALSE(srv.response.success);
    EXPECT_NE(srv.response.message.find("expert[2]"), std::string::npos) << srv.response.message;
  }
  // NaN in expert trajectory 3, step 7, dimension 1 and Inf in a non-expert one.
  {
    auto bad = good;
    bad[3].data[7 * 3 + 1] = std::numeric_limits<double>::quiet_NaN();
    const auto srv = call(bad);
    EXPECT_FALSE(srv.response.success);
    EXPECT_NE(srv.response.message.find("3"), std::string::npos) << srv.response.message;
    EXPECT_NE(srv.response.message.find("7"), std::string::npos) << srv.response.message;
    auto non = makeTrajectories(2, 10, 5);
    non[1].data[0] = std::numeric_limits<double>::infinity();
    const auto srv2 = call(good, non);
    EXPECT_FALSE(srv2.response.success);
    EXPECT_NE(srv2.response.message.find("non"), std::string::npos) << srv2.response.message;
  }
  // Wrong number of state names; an invalid degree.
  {
    const auto srv = call(good, {}, 0, 0, {"only_one"});
    EXPECT_FALSE(srv.response.success);
    EXPECT_NE(srv.response.message.find("names"), std::string::npos) << srv.response.message;
    const auto srv2 = call(good, {}, 0, 9);
    EXPECT_FALSE(srv2.response.success);
    EXPECT_NE(srv2.response.message.find("max_degree"), std::string::npos) << srv2.response.message;
  }
  // Still serving.
  const auto ok = call(good);
  EXPECT_TRUE(ok.response.success) << ok.response.message;
  EXPECT_EQ(ok.response.model.terms.size(), 4u);
}

TEST_F(FeatureSelectorTest, ConcurrentCallIsBusyWhileTheNodeStaysResponsive) {
  // A request that takes a while (joint KDE over ~24000 pairs), started in the background.
  const auto big = makeTrajectories(80, 400, 6);
  std::atomic<bool> done{false};
  treward::SelectFeatures big_srv;
  big_srv.request.expert = big;
  std::thread t([&] {
    ros::service::call("select_features", big_srv);
    done = true;
  });
  ros::WallDuration(0.5).sleep();
  const auto small = call(makeTrajectories(5, 20, 7));
  // Another subscriber still gets the latched result of an earlier call while the work runs.
  treward::FeatureSelection fs;
  const bool got_latched = latched(fs, 5.0);
  const bool big_was_running = !done;
  t.join();
  ASSERT_TRUE(big_was_running) << "the background selection finished too early to test 'busy'";
  EXPECT_FALSE(small.response.success);
  EXPECT_EQ(small.response.message.rfind("busy", 0), 0u) << small.response.message;
  EXPECT_TRUE(got_latched);
  EXPECT_TRUE(big_srv.response.success) << big_srv.response.message;
  EXPECT_EQ(big_srv.response.model.terms.size(), 4u);
  // And free again afterwards.
  const auto after = call(makeTrajectories(5, 20, 7));
  EXPECT_TRUE(after.response.success) << after.response.message;
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "feature_selector_test");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  const int rc = RUN_ALL_TESTS();
  ros::shutdown();
  return rc;
}
