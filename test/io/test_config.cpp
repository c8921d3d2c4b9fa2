// The configuration layer (io/config.h): FieldTable's reading with ranges, its settings
// text, the keys a resume may change, and merge().
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "treward/core/strings.h"
#include "treward/io/config.h"

using namespace treward;

namespace {

enum class Colour { Red, Blue };
const core::EnumNames<Colour> kColours{"colour", {{"red", Colour::Red}, {"blue", Colour::Blue}, {"navy", Colour::Blue}}};

struct Demo {
  int count = 3;
  double rate = 0.5;
  bool on = false;
  Colour colour = Colour::Red;
  std::vector<int> hidden{8, 8};
  uint64_t seed = 0;
};

const io::config::FieldTable<Demo>& table() {
  static const io::config::FieldTable<Demo> t = [] {
    io::config::FieldTable<Demo> f;
    f.integer<int>("run.count", [](Demo& d) -> int& { return d.count; }, 1, 10, io::config::OnResume::any)
        .number("run.rate", [](Demo& d) -> double& { return d.rate; }, 0.0, 1.0, io::config::OnResume::grow)
        .flag("run.on", [](Demo& d) -> bool& { return d.on; })
        .choice<Colour>("run.colour", [](Demo& d) -> Colour& { return d.colour; }, kColours)
        .integers("net.hidden", [](Demo& d) -> std::vector<int>& { return d.hidden; }, 1, 64)
        .seed("run.seed", [](Demo& d) -> uint64_t& { return d.seed; });
    return f;
  }();
  return t;
}

std::string errorOf(const std::string& yaml, const std::string& prefix = "run") {
  Demo d;
  try {
    table().read(YAML::Load(yaml), prefix, prefix, d);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(FieldTable, ReadsEveryKindAndKeepsAbsentKeys) {
  Demo d;
  table().read(YAML::Load("{count: 7, rate: 0.25, on: true, colour: navy, seed: 42}"), "run", "run", d);
  table().read(YAML::Load("{hidden: [16, 32]}"), "net", "net", d);
  EXPECT_EQ(d.count, 7);
  EXPECT_DOUBLE_EQ(d.rate, 0.25);
  EXPECT_TRUE(d.on);
  EXPECT_EQ(d.colour, Colour::Blue);  // an alias reads as its value
  EXPECT_EQ(d.hidden, (std::vector<int>{16, 32}));
  EXPECT_EQ(d.seed, 42u);
  Demo untouched;
  table().read(YAML::Load("{}"), "run", "run", untouched);
  table().read(YAML::Node(), "run", "run", untouched);  // an absent section changes nothing
  EXPECT_EQ(untouched.count, 3);
  EXPECT_DOUBLE_EQ(untouched.rate, 0.5);
}

TEST(FieldTable, RangesTypesAndUnknownKeysAreErrorsNamingTheKey) {
  const std::string over = errorOf("{count: 11}");
  EXPECT_NE(over.find("run.count"), std::string::npos) << over;
  EXPECT_NE(errorOf("{rate: 1.5}").find("run.rate"), std::string::npos);
  EXPECT_NE(errorOf("{rate: .nan}").find("run.rate"), std::string::npos);
  EXPECT_NE(errorOf("{on: maybe}").find("run.on"), std::string::npos);
  const std::string colour = errorOf("{colour: green}");
  EXPECT_NE(colour.find("green"), std::string::npos) << colour;
  EXPECT_NE(colour.find("red, blue"), std::string::npos) << colour;  // the canonical names
  const std::string unknown = errorOf("{cuont: 2}");
  EXPECT_NE(unknown.find("run.cuont"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("unknown key"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("count"), std::string::npos) << unknown;  // the known keys are listed
  EXPECT_NE(errorOf("{hidden: [0]}", "net").find("net.hidden"), std::string::npos);
  EXPECT_NE(errorOf("[1, 2]").find("run"), std::string::npos);  // not a mapping
  // a refused read names the problem and the struct keeps its values
  Demo d;
  EXPECT_THROW(table().read(YAML::Load("{count: 0}"), "run", "run", d), std::invalid_argument);
  EXPECT_EQ(d.count, 3);
}

TEST(FieldTable, SettingsTextAndResumeRules) {
  Demo d;
  d.rate = 0.1;
  d.hidden = {4, 5};
  const auto s = table().settings(d);
  ASSERT_EQ(s.size(), 6u);
  EXPECT_EQ(s[0], (std::pair<std::string, std::string>{"run.count", "3"}));
  EXPECT_EQ(s[1].second, "0.1");  // the shortest text that reads back as the same double
  EXPECT_EQ(s[2].second, "false");
  EXPECT_EQ(s[3].second, "red");
  EXPECT_EQ(s[4].second, "[4 5]");
  EXPECT_EQ(table().onResume("run.count"), io::config::OnResume::any);
  EXPECT_EQ(table().onResume("run.rate"), io::config::OnResume::grow);
  EXPECT_EQ(table().onResume("run.on"), io::config::OnResume::fixed);
  EXPECT_EQ(table().onResume("no.such"), io::config::OnResume::fixed);
  EXPECT_EQ(io::config::numberText(3e-5), "3e-05");
  // shortest: 4e+05 (5 characters) rather than 400000; every text reads back as the same double
  EXPECT_EQ(io::config::numberText(400000), "4e+05");
  for (double v : {0.1, 1.0 / 3.0, 3e-5, 400000.0, -2.5, 1e300})
    EXPECT_EQ(std::stod(io::config::numberText(v)), v) << io::config::numberText(v);
}

TEST(FieldTable, ResumeConflictFollowsEachKeysRule) {
  const auto& t = table();
  // any: a different value resumes
  EXPECT_EQ(t.resumeConflict("run.count", "3", "7"), "");
  // fixed: only the same text resumes, and the refusal says what to do
  EXPECT_EQ(t.resumeConflict("run.colour", "red", "red"), "");
  EXPECT_NE(t.resumeConflict("run.colour", "red", "blue").find("profile of the original run"), std::string::npos);
  EXPECT_NE(t.resumeConflict("no.such", "1", "2"), "");  // unknown: fixed
  // grow: the same or larger resumes, by value (not text), a smaller one is refused with the bound
  EXPECT_EQ(t.resumeConflict("run.rate", "0.25", "0.25"), "");
  EXPECT_EQ(t.resumeConflict("run.rate", "0.25", "0.5"), "");
  EXPECT_EQ(t.resumeConflict("run.rate", "4e+05", "1000000"), "");  // 4e5 < 1e6, though "4" > "1"
  const std::string lower = t.resumeConflict("run.rate", "0.5", "0.25");
  EXPECT_NE(lower.find("run.rate >= 0.5"), std::string::npos) << lower;
  EXPECT_NE(t.resumeConflict("run.rate", "(not recorded)", "0.5"), "");  // unreadable: refused unless equal
}

TEST(ConfigMerge, OverReplacesScalarsAndListsMappingByMapping) {
  const YAML::Node under = YAML::Load("{a: 1, m: {x: 1, y: 2}, l: [1, 2]}");
  const YAML::Node over = YAML::Load("{m: {y: 3}, l: [9], b: 2}");
  const YAML::Node m = io::config::merge(under, over);
  EXPECT_EQ(m["a"].as<int>(), 1);
  EXPECT_EQ(m["m"]["x"].as<int>(), 1);
  EXPECT_EQ(m["m"]["y"].as<int>(), 3);
  EXPECT_EQ(m["l"].size(), 1u);
  EXPECT_EQ(m["b"].as<int>(), 2);
  EXPECT_EQ(under["m"]["y"].as<int>(), 2);  // the inputs are unchanged
}
