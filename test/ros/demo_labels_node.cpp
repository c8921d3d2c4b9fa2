// Pseudo-label direction on the shipped HalfCheetah demo bag (issue 11): the labels that the
// shipped task config gives the expert trajectories must correlate positively with an
// independent typicality (mean log-density of a trajectory's states under an isotropic KDE of
// the *other* trajectories, brute force here), and the label formula must rank the expert
// trajectories above the non-expert ones when both are scored on equal footing (experts
// leave-one-out, non-experts under the experts' KDE). Also: node path parameters resolve
// relative paths against the directory roslaunch was started from.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <numeric>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <ros/ros.h>

#include "treward/core/pseudo_labels.h"
#include "treward/core/selection.h"
#include "treward/io/task_file.h"
#include "treward/ros/paths.h"
#include "treward/ros/selection_pipeline.h"

namespace {

using namespace treward;

std::vector<double> ranks(const Eigen::VectorXd& v) {
  std::vector<int> idx(static_cast<std::size_t>(v.size()));
  std::iota(idx.begin(), idx.end(), 0);
  std::sort(idx.begin(), idx.end(), [&](int a, int b) { return v[a] < v[b]; });
  std::vector<double> r(idx.size());
  for (std::size_t i = 0; i < idx.size(); ++i) r[static_cast<std::size_t>(idx[i])] = static_cast<double>(i);
  return r;
}

double spearman(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  const std::vector<double> ra = ranks(a), rb = ranks(b);
  const Eigen::Map<const Eigen::VectorXd> x(ra.data(), a.size()), y(rb.data(), b.size());
  const Eigen::VectorXd cx = x.array() - x.mean(), cy = y.array() - y.mean();
  return cx.dot(cy) / (cx.norm() * cy.norm());
}

// Mean over every 10th state of trajectory i of log (1/m sum_j exp(-|x - x_j|^2 / 2h^2)) over
// every 10th state of the other trajectories (isotropic kernel, h = Silverman's rule).
Eigen::VectorXd typicality(const std::vector<StateTrajectory>& z) {
  std::vector<Eigen::VectorXd> pts;
  std::vector<int> owner;
  for (std::size_t i = 0; i < z.size(); ++i)
    for (Eigen::Index t = 0; t < z[i].rows(); t += 10) {
      pts.push_back(z[i].row(t).transpose());
      owner.push_back(static_cast<int>(i));
    }
  const double d = static_cast<double>(z[0].cols()), n = static_cast<double>(pts.size());
  const double h = std::pow(n * (d + 2) / 4.0, -1.0 / (d + 4));
  Eigen::VectorXd out = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(z.size()));
  std::vector<int> count(z.size(), 0);
  for (std::size_t a = 0; a < pts.size(); ++a) {
    double mx = -1e300;
    std::vector<double> e;
    for (std::size_t b = 0; b < pts.size(); ++b) {
      if (owner[b] == owner[a]) continue;
      e.push_back(-(pts[a] - pts[b]).squaredNorm() / (2 * h * h));
      mx = std::max(mx, e.back());
    }
    double s = 0;
    for (double v : e) s += std::exp(v - mx);
    out[owner[a]] += mx + std::log(s / static_cast<double>(e.size()));
    ++count[static_cast<std::size_t>(owner[a])];
  }
  for (std::size_t i = 0; i < z.size(); ++i) out[static_cast<Eigen::Index>(i)] /= count[i];
  return out;
}

TEST(DemoLabels, ShippedConfigLabelsPointTheRightWay) {
  const std::string root = TREWARD_SOURCE_DIR;
  rosio::DemoSource src;
  src.bag = root + "/data/half_cheetah_demo.bag";
  src.task = "half_cheetah";
  const rosio::Demos demos = rosio::loadDemos(src);
  const auto& expert = demos.expert.trajectories;
  const auto& non = demos.non_expert.trajectories;
  ASSERT_GE(expert.size(), 50u);
  ASSERT_GE(non.size(), 10u);
  const auto task = io::TaskFile::load(root + "/config/tasks/half_cheetah.yaml");
  const core::SelectionConfig& cfg = task->selection;
  const core::SelectionResult res = core::selectFeatures(expert, non, task->state_names, "half_cheetah", cfg);
  const core::Normalizer& norm = res.model.normalizer();
  std::vector<StateTrajectory> ze(expert.size()), zn(non.size());
  for (std::size_t i = 0; i < expert.size(); ++i) norm.applyRows(expert[i], ze[i]);
  for (std::size_t i = 0; i < non.size(); ++i) norm.applyRows(non[i], zn[i]);

  // 1. the selection's expert labels follow typicality
  const double rho = spearman(res.expert_log_p, typicality(ze));
  std::printf("[demo labels] Spearman rho(expert label, leave-one-out typicality) = %.3f\n", rho);
  EXPECT_GT(rho, 0.3) << "labels " << core::toString(cfg.label_mode)
                      << (cfg.leave_one_out ? " (leave-one-out)" : "") << " run against typicality";

  // 2. the formula ranks experts above non-experts on equal footing
  core::PseudoLabelOptions lo;
  lo.mode = cfg.label_mode;
  lo.kde = cfg.kde;
  lo.leave_one_out = true;
  const Eigen::VectorXd le = core::computePseudoLabels(ze, lo).log_p;
  const Eigen::VectorXd ln = core::labelTrajectories(ze, zn, lo);
  double above = 0;
  for (Eigen::Index i = 0; i < le.size(); ++i)
    for (Eigen::Index j = 0; j < ln.size(); ++j) above += le[i] > ln[j] ? 1.0 : 0.0;
  const double auc = above / static_cast<double>(le.size() * ln.size());
  std::printf("[demo labels] P(expert label > non-expert label) = %.3f\n", auc);
  EXPECT_GE(auc, 0.95);
}

// Path parameters: roslaunch runs nodes in ~/.ros, so `bag:=demo.bag` must mean the directory
// roslaunch was started from, which it passes on as PWD.
TEST(Paths, RelativeParametersMeanTheLaunchDirectory) {
  const char* old_pwd = std::getenv("PWD");
  const std::string keep = old_pwd ? old_pwd : "";
  ::setenv("PWD", "/tmp", 1);
  EXPECT_EQ(rosio::resolveUserPath("demo.bag"), "/tmp/demo.bag");
  EXPECT_EQ(rosio::resolveUserPath("runs/../data/demo.bag"), "/tmp/data/demo.bag");
  EXPECT_EQ(rosio::resolveUserPath("/abs/demo.bag"), "/abs/demo.bag");
  EXPECT_EQ(rosio::resolveUserPath(""), "");
  ::setenv("HOME", "/home/me", 1);
  EXPECT_EQ(rosio::resolveUserPath("~/demo.bag"), "/home/me/demo.bag");
  ::setenv("PWD", "relative/nonsense", 1);  // not an absolute directory: the working directory
  const std::string cwd = std::filesystem::current_path().string();
  EXPECT_EQ(rosio::resolveUserPath("demo.bag"), (std::filesystem::path(cwd) / "demo.bag").string());
  if (old_pwd) ::setenv("PWD", keep.c_str(), 1);
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "demo_labels_test");
  return RUN_ALL_TESTS();
}
