// Tests of core::validateRewardModelParts(), the one validation of a reward model (run by the
// RewardModel constructor, so by the YAML loader and rosio::fromMsg), one rule at a time.
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "treward/core/monomial.h"
#include "treward/core/normalizer.h"
#include "treward/core/reward_model.h"

using namespace treward::core;

namespace {

Monomial mono(std::vector<uint16_t> index, std::vector<uint16_t> power) {
  Monomial m;
  m.index = std::move(index);
  m.power = std::move(power);
  return m;
}

// A valid 3-dim model: 2*x - 0.5*vx*theta^2 + 1.5*x^2
struct Parts {
  std::vector<std::string> names = {"x", "vx", "theta"};
  Normalizer normalizer = Normalizer::identity(3);
  std::vector<Monomial> monomials = {mono({0}, {1}), mono({1, 2}, {1, 2}), mono({0}, {2})};
  Eigen::VectorXd weights = (Eigen::VectorXd(3) << 2.0, -0.5, 1.5).finished();
  std::vector<std::string> exprs = {"x", "vx*theta^2", "x^2"};

  void validate() const { validateRewardModelParts(names, normalizer, monomials, weights, exprs); }
};

// The parts fail with a ModelPartError whose message holds every needle and whose term/field
// are as given.
void expectRefused(const Parts& p, int term, const std::string& field,
                   const std::vector<std::string>& needles) {
  try {
    p.validate();
    ADD_FAILURE() << "accepted; expected an error with '" << needles.front() << "'";
  } catch (const ModelPartError& e) {
    const std::string msg = e.what();
    for (const auto& n : needles) EXPECT_NE(msg.find(n), std::string::npos) << msg;
    EXPECT_EQ(e.term(), term) << msg;
    EXPECT_EQ(e.field(), field) << msg;
  }
  // The constructor runs the same check.
  EXPECT_THROW(RewardModel("t", p.names, p.normalizer, p.monomials, p.weights, p.exprs),
               std::invalid_argument);
}

}  // namespace

TEST(ValidateRewardModel, AcceptsAValidModel) {
  Parts p;
  EXPECT_NO_THROW(p.validate());
  p.exprs = {"s0", " theta^2 * vx ", ""};  // s<i>, any factor order, "" = not given
  EXPECT_NO_THROW(p.validate());
  p.exprs.clear();  // no expressions at all
  EXPECT_NO_THROW(p.validate());
  p.names.clear();  // default names s0, s1, s2
  EXPECT_NO_THROW(p.validate());
  p.monomials.clear();  // no terms: R = 0
  p.weights.resize(0);
  EXPECT_NO_THROW(p.validate());
  const RewardModel m("t", {"x", "vx", "theta"}, Normalizer::identity(3), Parts().monomials,
                      Parts().weights, Parts().exprs);
  EXPECT_EQ(m.expression(3), "2*x - 0.5*vx*theta^2 + 1.5*x^2");
}

TEST(ValidateRewardModel, StateDimensionIsPositiveAndBounded) {
  Parts p;
  p.normalizer = Normalizer();
  p.names.clear();
  p.monomials.clear();
  p.weights.resize(0);
  p.exprs.clear();
  expectRefused(p, -1, "normalizer", {"state dimension 0", "1..10000"});
  p.normalizer = Normalizer::identity(kMaxRewardStateDim + 1);
  expectRefused(p, -1, "normalizer", {"state dimension 10001", "1..10000"});
  p.normalizer = Normalizer::identity(kMaxRewardStateDim);
  EXPECT_NO_THROW(p.validate());
}

TEST(ValidateRewardModel, StateNames) {
  Parts p;
  p.names = {"x", "vx"};
  expectRefused(p, -1, "state_names", {"2 state names for 3 state dimensions"});
  p.names = {"x", "", "theta"};
  expectRefused(p, -1, "state_names[1]", {"state_names[1] is empty"});
  p.names = {"x", "v*x", "theta"};
  expectRefused(p, -1, "state_names[1]", {"'v*x'"});
  p.names = {"x", "vx", "x"};
  expectRefused(p, -1, "state_names[2]", {"'x' is repeated"});
}

// The normalizer's values are checked where it is built (its constructors); a model cannot hold
// a bad one.
TEST(ValidateRewardModel, NormalizerValuesAreCheckedByItsConstructor) {
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(2), one = Eigen::VectorXd::Ones(2);
  EXPECT_THROW(Normalizer(zero, Eigen::VectorXd::Ones(3)), std::invalid_argument);  // sizes
  EXPECT_THROW(Normalizer(zero, -one), std::invalid_argument);                      // scale <= 0
  EXPECT_THROW(Normalizer(Eigen::VectorXd::Constant(2, NAN), one), std::invalid_argument);
  EXPECT_THROW(Normalizer(zero, one, one, one), std::invalid_argument);         // low == high
  EXPECT_THROW(Normalizer(zero, one, one, zero), std::invalid_argument);        // low > high
  EXPECT_THROW(Normalizer(zero, one, zero, Eigen::VectorXd::Ones(3)), std::invalid_argument);
  EXPECT_NO_THROW(Normalizer(zero, one, -one, one));
}

TEST(ValidateRewardModel, WeightsOnePerTermAndFinite) {
  Parts p;
  p.weights = Eigen::VectorXd::Ones(2);
  expectRefused(p, -1, "weights", {"2 weights for 3 terms"});
  p = Parts();
  p.weights[1] = std::numeric_limits<double>::quiet_NaN();
  expectRefused(p, 1, "weight", {"term 1 (vx*theta^2)", "weight is not finite"});
  p.weights[1] = std::numeric_limits<double>::infinity();
  expectRefused(p, 1, "weight", {"term 1", "not finite"});
}

TEST(ValidateRewardModel, TermIndexInRangeIncreasingNotRepeated) {
  Parts p;
  p.monomials[2] = mono({3}, {1});
  p.exprs[2] = "";
  expectRefused(p, 2, "index[0]", {"term 2 (s3)", "index[0] = 3 is out of range for 3 state dimensions"});
  p.monomials[2] = mono({1, 1}, {1, 1});
  expectRefused(p, 2, "index[1]", {"term 2", "index[1] = 1 repeats index[0]"});
  p.monomials[2] = mono({2, 0}, {1, 1});
  expectRefused(p, 2, "index[1]", {"term 2", "strictly increasing"});
  p.monomials[2] = mono({}, {});
  expectRefused(p, 2, "index", {"term 2", "index[] is empty"});
  p.monomials[2] = mono({0, 1}, {1});
  expectRefused(p, 2, "power", {"term 2", "index[] has 2 entries but power[] has 1"});
}

TEST(ValidateRewardModel, PowerInOneToSixtyFour) {
  Parts p;
  p.monomials[1] = mono({1, 2}, {1, 0});
  p.exprs[1] = "";
  expectRefused(p, 1, "power[1]", {"term 1", "power[1] = 0 is out of range 1..64"});
  p.monomials[1] = mono({1, 2}, {1, 65});
  expectRefused(p, 1, "power[1]", {"power[1] = 65 is out of range 1..64"});
  p.monomials[1] = mono({1, 2}, {1, 63});  // power 63 (degree 64) is fine
  EXPECT_NO_THROW(p.validate());
  p.monomials[1] = mono({2}, {64});
  EXPECT_NO_THROW(p.validate());
  // The case: power 65535 on a term whose expr says ^2; the message names the term as
  // its sender wrote it.
  p = Parts();
  p.monomials[2] = mono({0}, {65535});
  expectRefused(p, 2, "power[0]", {"term 2 (x^2): power[0] = 65535 is out of range 1..64"});
}

TEST(ValidateRewardModel, TotalDegreeBounded) {
  Parts p;
  p.monomials[1] = mono({1, 2}, {32, 32});  // degree 64: the limit
  p.exprs[1] = "";
  EXPECT_NO_THROW(p.validate());
  p.monomials[1] = mono({0, 1, 2}, {1, 32, 32});
  expectRefused(p, 1, "power", {"term 1", "total degree 65 is larger than 64"});
}

TEST(ValidateRewardModel, ExprMustMatchIndexAndPower) {
  Parts p;
  p.exprs[1] = "vx*theta";  // index/power say vx*theta^2
  expectRefused(p, 1, "expr", {"term 1 (vx*theta)", "expr 'vx*theta' does not match index/power (vx*theta^2)"});
  p.exprs[1] = "x*theta^2";  // right powers, wrong index
  expectRefused(p, 1, "expr", {"does not match index/power (vx*theta^2)"});
  p.exprs[1] = "vy*theta^2";
  expectRefused(p, 1, "expr", {"term 1", "expr does not parse", "unknown state name 'vy'"});
  p.exprs[1] = "vx*theta^2";
  p.exprs.pop_back();
  expectRefused(p, -1, "expr", {"2 expressions for 3 terms"});
}

TEST(ValidateRewardModel, TermsAreNotRepeated) {
  Parts p;
  p.monomials[2] = mono({0}, {1});
  p.exprs[2] = "x";
  expectRefused(p, 2, "", {"term 2 (x) is repeated (same monomial as term 0)"});
}
