// The reward model's YAML form (io/reward_model_file.h) and atomic file writes (io/files.h).
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "treward/core/monomial.h"
#include "treward/core/normalizer.h"
#include "treward/core/reward_model.h"
#include "treward/io/files.h"
#include "treward/io/reward_model_file.h"
#include "../core/model_helpers.h"

using namespace treward;
using namespace treward::core;
using namespace treward::io;
using treward::test::smallModel;
using treward::test::vec;

namespace {

std::string tempPath(const std::string& name) {
  return ::testing::TempDir() + "treward_" + name + "_" + std::to_string(::getpid()) + ".yaml";
}

void writeText(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
}

}  // namespace

TEST(RewardModelYaml, RoundTripIsExact) {
  RewardModel m = smallModel();
  m.setRevision(7);
  const std::string path = tempPath("roundtrip");
  saveRewardModelYaml(m, path);
  const RewardModel r = loadRewardModelYaml(path);
  EXPECT_EQ(r.task(), "toy");
  EXPECT_EQ(r.revision(), 7u);
  EXPECT_EQ(r.stateNames(), m.stateNames());
  EXPECT_EQ(r.monomials(), m.monomials());
  EXPECT_EQ(r.weights(), m.weights());
  EXPECT_EQ(r.normalizer().offset(), m.normalizer().offset());
  EXPECT_EQ(r.normalizer().scale(), m.normalizer().scale());
  std::remove(path.c_str());
}

TEST(RewardModelYaml, MalformedFilesAreRejectedWithTheirPath) {
  const std::string good = rewardModelToYaml(smallModel());
  const std::string path = tempPath("bad");
  const auto expectError = [&](const std::string& text, const std::string& needle) {
    writeText(path, text);
    try {
      loadRewardModelYaml(path);
      ADD_FAILURE() << "accepted a bad file, expected '" << needle << "'";
    } catch (const std::runtime_error& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find(needle), std::string::npos) << msg;
      EXPECT_NE(msg.find(path), std::string::npos) << msg;
    }
  };
  const std::string base =
      "task: toy\nstate_names: [x, vx, theta]\nnormalizer: {offset: [1, 0, -1], scale: [2, 1, 0.5]}\n";
  expectError(base + "terms:\n  - {weight: 1, index: [0], power: [0]}\n", "terms[0].power[0]");
  expectError(base + "terms:\n  - {weight: 1, index: [3], power: [1]}\n", "terms[0].index[0]");
  expectError(base + "terms:\n  - {weight: .nan, index: [0], power: [1]}\n", "terms[0].weight");
  expectError(base + "terms:\n  - {weight: 1, index: [0, 1], power: [1]}\n", "terms[0]");
  expectError(base + "terms:\n  - {weight: 1, index: [1, 0], power: [1, 1]}\n", "strictly increasing");
  expectError(base + "terms:\n  - {weight: 1, expr: vy}\n", "terms[0].expr");
  expectError(base + "terms:\n  - {weight: 1, index: [0], power: [1], expr: vx}\n", "does not match");
  expectError(base + "terms:\n  - {weight: 1, index: [0], power: [1]}\n  - {weight: 2, expr: x}\n",
              "repeated");
  expectError("task: toy\nstate_names: [x, vx]\nnormalizer: {offset: [1, 0, -1], scale: [2, 1, 0.5]}\nterms: []\n",
              "state_names");
  expectError("task: toy\nnormalizer: {offset: [1, 0, -1], scale: [2, 0, 0.5]}\nterms: []\n",
              "normalizer.scale[1]");
  expectError("task: toy\nnormalizer: {offset: [1, 0], scale: [2, 1, 0.5]}\nterms: []\n",
              "normalizer.scale");
  expectError("task: toy\nterms: []\n", "normalizer");
  expectError(base, "terms: missing");
  expectError("[1, 2", "not valid YAML");
  expectError(good.substr(0, good.find("terms:")) + "terms:\n  - {weight: abc, index: [0], power: [1]}\n",
              "terms[0].weight: expects a number, got 'abc'");
  std::remove(path.c_str());
  EXPECT_THROW(loadRewardModelYaml(path), std::runtime_error);  // missing file
}

TEST(Io, AtomicWriteReplacesWholeFile) {
  const std::string path = tempPath("atomic");
  writeFileAtomic(path, "first");
  writeFileAtomic(path, "second");
  EXPECT_EQ(readFile(path), "second");
  EXPECT_THROW(writeFileAtomic("/nonexistent-dir/x.yaml", "x"), std::runtime_error);
  std::remove(path.c_str());
}

// The YAML loader runs the same check and turns its term/field into the place in the file.
TEST(ValidateRewardModel, YamlLoaderUsesItWithFilePaths) {
  const std::string head =
      "task: toy\nstate_names: [x, vx, theta]\nnormalizer: {offset: [0, 0, 0], scale: [1, 1, 1]}\n";
  const auto yamlError = [&](const std::string& terms) {
    try {
      rewardModelFromYaml(head + terms, "r.yaml");
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("(accepted)");
  };
  std::string msg = yamlError("terms:\n  - {weight: 1, index: [0], power: [65535], expr: x^2}\n");
  EXPECT_NE(msg.find("r.yaml: terms[0].power[0]: "), std::string::npos) << msg;
  EXPECT_NE(msg.find("power[0] = 65535 is out of range 1..64"), std::string::npos) << msg;
  msg = yamlError("terms:\n  - {weight: 1, index: [0], power: [70000]}\n");  // beyond uint16
  EXPECT_NE(msg.find("r.yaml: terms[0].power[0]: 70000 is out of range 1..64"), std::string::npos) << msg;
  msg = yamlError("terms:\n  - {weight: 1, index: [0, 2], power: [1, 40]}\n  - {weight: 1, index: [1, 2], power: [30, 40]}\n");
  EXPECT_NE(msg.find("r.yaml: terms[1].power: "), std::string::npos) << msg;
  EXPECT_NE(msg.find("total degree 70"), std::string::npos) << msg;
  msg = yamlError("terms:\n  - {weight: 1, index: [1], power: [1], expr: theta}\n");
  EXPECT_NE(msg.find("r.yaml: terms[0].expr: "), std::string::npos) << msg;
  EXPECT_NE(msg.find("does not match index/power (vx)"), std::string::npos) << msg;
  msg = yamlError("terms:\n  - {weight: 1, index: [1, 1], power: [1, 1]}\n");
  EXPECT_NE(msg.find("r.yaml: terms[0].index[1]: "), std::string::npos) << msg;
  EXPECT_NE(msg.find("repeats index[0]"), std::string::npos) << msg;
}

TEST(BoxNormalizer, RewardModelEvaluatesAndRoundTripsTheBounds) {
  const Normalizer n = Normalizer::box(vec({-2, -1}), vec({2, 1}));
  std::vector<Monomial> m{Monomial::fromFactors({0}), Monomial::fromFactors({0, 0, 1})};
  const RewardModel model("toy", {"vx", "pitch"}, n, m, vec({1.5, -2.0}));
  // s = (10, 0.5): vx clipped to 2 -> z0 = 1; z1 = 0.5 -> R = 1.5 - 2 * 1 * 0.5 = 0.5
  const Eigen::VectorXd s = vec({10, 0.5});
  EXPECT_DOUBLE_EQ(model.evaluate(s), 0.5);
  const std::string text = rewardModelToYaml(model);
  EXPECT_NE(text.find("low:"), std::string::npos);
  const RewardModel back = rewardModelFromYaml(text, "mem.yaml");
  ASSERT_TRUE(back.normalizer().clipped());
  EXPECT_EQ(back.normalizer().low(), n.low());
  EXPECT_EQ(back.normalizer().high(), n.high());
  EXPECT_DOUBLE_EQ(back.evaluate(s), 0.5);
  // a model without bounds writes none (older files stay as they are)
  const RewardModel plain("toy", {"vx", "pitch"}, Normalizer::identity(2), m, vec({1, 1}));
  EXPECT_EQ(rewardModelToYaml(plain).find("low:"), std::string::npos);
}

TEST(BoxNormalizer, BadBoundsInYamlNameTheField) {
  const std::string head = "task: t\nstate_names: [a, b]\nnormalizer:\n  offset: [0, 0]\n  scale: [1, 1]\n";
  const std::string terms = "terms:\n  - {expr: a, weight: 1}\n";
  const auto error = [&](const std::string& bounds) {
    try {
      rewardModelFromYaml(head + bounds + terms, "r.yaml");
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error("  low: [0, 0]\n").find("r.yaml: normalizer: has low but not high"), std::string::npos);
  EXPECT_NE(error("  low: [0, 0]\n  high: [1]\n").find("normalizer.high"), std::string::npos);
  EXPECT_NE(error("  low: [0, 2]\n  high: [1, 1]\n").find("normalizer.low[1]"), std::string::npos);
  EXPECT_EQ(error("  low: [0, 0]\n  high: [1, 1]\n"), "no error");
}
