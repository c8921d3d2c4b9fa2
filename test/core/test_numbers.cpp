// Strict parsing of typed numbers (core/numbers.h): the CLI's options go through these.
#include <gtest/gtest.h>

#include <string>

#include "treward/core/numbers.h"

using treward::core::parseInteger;
using treward::core::parseNumber;

namespace {
std::string integerError(const std::string& text, long lo, long hi) {
  try {
    parseInteger(text, "--envs", lo, hi);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(Numbers, IntegersInRange) {
  EXPECT_EQ(parseInteger("42", "--n"), 42);
  EXPECT_EQ(parseInteger("-3", "--n"), -3);
  EXPECT_EQ(parseInteger("+7", "--n"), 7);
  EXPECT_EQ(parseInteger("3e5", "--steps"), 300000);  // exact integer in exponent form
  EXPECT_EQ(parseInteger("1", "--envs", 1, 64), 1);
  EXPECT_EQ(parseInteger("64", "--envs", 1, 64), 64);
  // a seed beyond 2^53 keeps every digit (not a round trip through double)
  EXPECT_EQ(parseInteger("9007199254740993", "--seed"), 9007199254740993LL);
}

TEST(Numbers, IntegersRefusedWithTheOptionAndText) {
  for (const std::string bad : {"1e10", "inf", "nan", "-inf", "12abc", "2.5", "", " 7", "7 ", "0x10", "1e400",
                                "99999999999999999999", "65"}) {
    const std::string e = integerError(bad, 1, 64);
    ASSERT_FALSE(e.empty()) << "accepted '" << bad << "'";
    EXPECT_NE(e.find("--envs"), std::string::npos) << e;
    EXPECT_NE(e.find("'" + bad + "'"), std::string::npos) << e;
    EXPECT_NE(e.find("[1, 64]"), std::string::npos) << e;
  }
  EXPECT_NE(integerError("0", 1, 64).find("out of range"), std::string::npos);
  EXPECT_NE(integerError("2.5", 1, 64).find("not a whole number"), std::string::npos);
}

TEST(Numbers, FiniteNumbers) {
  EXPECT_DOUBLE_EQ(parseNumber("0.5", "--margin"), 0.5);
  EXPECT_DOUBLE_EQ(parseNumber("3e-4", "--lr", 0, 1), 3e-4);
  EXPECT_DOUBLE_EQ(parseNumber("-2", "--weight"), -2.0);
  for (const std::string bad : {"inf", "nan", "NaN", "-inf", "1e400", "12abc", "", " 1", "0.5.1", "0x1p3"})
    EXPECT_THROW(parseNumber(bad, "--margin"), std::invalid_argument) << bad;
  try {
    parseNumber("2", "--lr", 0, 1);
    FAIL() << "2 accepted for [0, 1]";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("--lr expects a number in [0, 1], got '2'"), std::string::npos) << e.what();
  }
}
