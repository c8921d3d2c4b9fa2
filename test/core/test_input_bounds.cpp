// Bounds on untrusted numbers: monomial parsing (no std::stoi exception escapes), the state
// dimension of candidate generation (feature selection), the candidate count.
#include <chrono>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "selection_test_util.h"
#include "treward/core/monomial.h"
#include "treward/core/reward_model.h"
#include "treward/core/selection.h"

using namespace treward;
using namespace treward::core;

namespace {

// The std::invalid_argument message of f(), or "" if it did not throw one (any other exception
// type, e.g. std::out_of_range from std::stoi, propagates and fails the test).
template <class F>
std::string invalidArgument(F f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(ParseBounds, HugeIndexIsAnInvalidArgumentNamingTheToken) {
  for (const std::vector<std::string>& names : {std::vector<std::string>{},
                                                std::vector<std::string>{"x", "vx", "theta"}}) {
    const std::string msg = invalidArgument([&] { parseMonomial("s99999999999", names); });
    EXPECT_NE(msg.find("index 99999999999 in 's99999999999' is too large"), std::string::npos) << msg;
    const std::string z = invalidArgument([&] { parseMonomial("s1*z123456789012345678901234567890", names); });
    EXPECT_NE(z.find("index 123456789012345678901234567890 in 'z123456789012345678901234567890' is too large"),
              std::string::npos) << z;
  }
  // The largest index a Monomial stores (uint16) still parses; one more does not.
  EXPECT_EQ(parseMonomial("s65535", {}).index, std::vector<uint16_t>{65535});
  EXPECT_NE(invalidArgument([] { parseMonomial("s65536", {}); }).find("index 65536 in 's65536' is too large"),
            std::string::npos);
}

TEST(ParseBounds, HugeExponentAndDegreeAreInvalidArguments) {
  const std::vector<std::string> names = {"x", "vx", "theta"};
  std::string msg = invalidArgument([&] { parseMonomial("x^99999999999", names); });
  EXPECT_NE(msg.find("exponent 99999999999 in 'x^99999999999' is too large (at most 64)"), std::string::npos) << msg;
  msg = invalidArgument([&] { parseMonomial("vx*theta^65", names); });
  EXPECT_NE(msg.find("exponent 65 in 'theta^65' is too large"), std::string::npos) << msg;
  EXPECT_EQ(parseMonomial("x^64", names).power, std::vector<uint16_t>{64});
  // Repeated factors cannot add up past the degree limit (nor wrap the uint16 power).
  msg = invalidArgument([&] { parseMonomial("x^64*x", names); });
  EXPECT_NE(msg.find("degree of 'x^64*x' is larger than 64"), std::string::npos) << msg;
  msg = invalidArgument([&] { parseMonomial("x^0", names); });
  EXPECT_NE(msg.find("between 1 and 64"), std::string::npos) << msg;
}

// Where the stoi exception used to escape: amendments and term look-ups by expression.
TEST(ParseBounds, AmendByHugeExpressionIsRefused) {
  Eigen::VectorXd w(1);
  w << 1.0;
  RewardModel m("t", {"x", "vx"}, Normalizer::identity(2), {Monomial::fromFactors({1})}, w);
  Amendment a;
  a.expr = {"s99999999999"};
  a.weight = {2.0};
  const std::string msg = invalidArgument([&] { m.amend(a); });
  EXPECT_NE(msg.find("expr[0]: index 99999999999 in 's99999999999' is too large"), std::string::npos) << msg;
  EXPECT_EQ(m.weights()[0], 1.0);
  EXPECT_NE(invalidArgument([&] { m.findTerm("vx^99999999999"); }).find("too large"), std::string::npos);
}

TEST(CandidateBounds, StateDimensionIsBounded) {
  // The case: degree 1 on 1e5 dimensions is "only" 1e5 candidates.
  std::string msg = invalidArgument([] { candidateMonomials(100000, 1); });
  EXPECT_NE(msg.find("at most 1000 state dimensions, got 100000"), std::string::npos) << msg;
  msg = invalidArgument([] { candidateMonomials(kMaxSelectionDim + 1, 1); });
  EXPECT_NE(msg.find("got 1001"), std::string::npos) << msg;
  EXPECT_EQ(candidateMonomials(kMaxSelectionDim, 1).size(), 1000u);
}

TEST(CandidateBounds, CountSaturatesInsteadOfOverflowing) {
  constexpr std::size_t kMax = std::numeric_limits<std::size_t>::max();
  EXPECT_EQ(candidateCount(1000, 8), kMax);  // C(1007, 8) ~ 2.6e19 > 2^64
  EXPECT_EQ(candidateCount(100000, 8), kMax);
  EXPECT_EQ(candidateCount(1000, 3), 1000u + 500500u + 167167000u);
}

// The whole selection refuses a too-wide state before its KDEs (which would hold a dense d x d
// covariance): quickly, with the dimension in the message.
TEST(CandidateBounds, SelectionRefusesTooManyStateDimensions) {
  std::mt19937_64 rng(3);
  const int d = kMaxSelectionDim + 1;
  std::vector<StateTrajectory> experts;
  for (int i = 0; i < 3; ++i) experts.push_back(test::smoothTrajectory(rng, 5, d));
  SelectionConfig cfg;
  cfg.max_degree = 1;
  cfg.num_features = 2;
  cfg.threads = 1;
  const auto t0 = std::chrono::steady_clock::now();
  const std::string msg = invalidArgument([&] { selectFeatures(experts, {}, {}, "wide", cfg); });
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_NE(msg.find("at most 1000 state dimensions, got 1001"), std::string::npos) << msg;
  EXPECT_LT(secs, 5.0);
}
