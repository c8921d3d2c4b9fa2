// Fuzz test of the reward YAML loader (io::loadRewardModelYaml): random and hostile files,
// seeded so every run sees the same ones. Each file is refused with a std::runtime_error that
// names the file, or, when valid, loaded as written (and the loaded model evaluates and
// round-trips); no other exception, no crash, no hang. The same defects as the reward_server's
// topic fuzz (test/ros/reward_server_fuzz_node.cpp), plus YAML-only ones: wrong types, deep
// nesting, recursive aliases, byte-level damage.
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "treward/core/reward_model.h"
#include "treward/io/files.h"
#include "treward/io/reward_model_file.h"

using namespace treward;
using namespace treward::core;
using namespace treward::io;

namespace {

constexpr uint32_t kSeed = 20241216;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// A model as it is written into a file; terms hold index/power (empty = expr only) and expr.
struct Spec {
  struct Term {
    std::vector<long> index, power;
    double weight = 1.0;
    std::string expr;  // "" = not written
  };
  std::string task = "fuzz";
  std::vector<std::string> names;  // empty = key not written
  std::vector<double> offset, scale, low, high;  // low/high empty = not written
  std::vector<Term> terms;
  long revision = -2;  // -2 = key not written
};

std::string number(double v) {
  if (std::isnan(v)) return ".nan";
  if (std::isinf(v)) return v > 0 ? ".inf" : "-.inf";
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

template <typename T, typename F>
std::string flow(const std::vector<T>& v, F f) {
  std::string out = "[";
  for (std::size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + f(v[i]);
  return out + "]";
}

// Quoted YAML scalar (double quotes, escapes for '"', '\' and control bytes).
std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (unsigned char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", c);
      out += buf;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out + "\"";
}

std::string toYaml(const Spec& s) {
  std::ostringstream y;
  y << "task: " << quoted(s.task) << "\n";
  if (s.revision != -2) y << "revision: " << s.revision << "\n";
  if (!s.names.empty()) y << "state_names: " << flow(s.names, quoted) << "\n";
  y << "normalizer:\n  offset: " << flow(s.offset, number) << "\n  scale: " << flow(s.scale, number) << "\n";
  if (!s.low.empty()) y << "  low: " << flow(s.low, number) << "\n";
  if (!s.high.empty()) y << "  high: " << flow(s.high, number) << "\n";
  y << "terms:" << (s.terms.empty() ? " []" : "") << "\n";
  const auto integer = [](long v) { return std::to_string(v); };
  for (const auto& t : s.terms) {
    y << "  - weight: " << number(t.weight) << "\n";
    if (!t.index.empty() || !t.power.empty())
      y << "    index: " << flow(t.index, integer) << "\n    power: " << flow(t.power, integer) << "\n";
    if (!t.expr.empty()) y << "    expr: " << quoted(t.expr) << "\n";
  }
  return y.str();
}

class Gen {
 public:
  explicit Gen(uint32_t seed) : rng_(seed) {}
  double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng_); }
  int uniformInt(int a, int b) { return std::uniform_int_distribution<int>(a, b)(rng_); }
  bool coin(double p = 0.5) { return uniform(0, 1) < p; }

  /// A valid 3..6-dimensional model with distinct terms; expr written, or instead of index/power.
  Spec valid() {
    Spec s;
    const int d = uniformInt(3, 6);
    if (coin(0.8))
      for (int i = 0; i < d; ++i) s.names.push_back("q" + std::to_string(i) + (coin() ? "_vel" : ""));
    const bool clip = coin();
    for (int i = 0; i < d; ++i) {
      s.offset.push_back(uniform(-2, 2));
      s.scale.push_back(uniform(0.1, 3));
      if (clip) {
        s.low.push_back(s.offset.back() - uniform(0.1, 2));
        s.high.push_back(s.offset.back() + uniform(0.1, 2));
      }
    }
    std::set<std::pair<std::vector<long>, std::vector<long>>> seen;
    const int n = uniformInt(0, 10);
    while (static_cast<int>(s.terms.size()) < n) {
      Spec::Term t;
      for (int i = 0; i < d; ++i)
        if (coin(0.35)) {
          t.index.push_back(i);
          t.power.push_back(uniformInt(1, 4));
        }
      if (t.index.empty() || !seen.insert({t.index, t.power}).second) continue;
      t.weight = uniform(-5, 5);
      const double r = uniform(0, 1);
      if (r < 0.4) {
        t.expr = exprOf(t, s);
      } else if (r < 0.6) {  // expr only
        t.expr = exprOf(t, s);
        t.index.clear();
        t.power.clear();
      }
      s.terms.push_back(t);
    }
    if (coin(0.3)) s.revision = uniformInt(0, 1000000);
    return s;
  }

  static std::vector<std::string> distinctNames(std::size_t d) {
    std::vector<std::string> n;
    for (std::size_t j = 0; j < d; ++j) n.push_back("n" + std::to_string(j));
    return n;
  }

  static std::string exprOf(const Spec::Term& t, const Spec& s) {
    std::string out;
    for (std::size_t j = 0; j < t.index.size(); ++j) {
      out += (j ? "*" : "") + (s.names.empty() ? "s" + std::to_string(t.index[j]) : s.names[t.index[j]]);
      if (t.power[j] > 1) out += "^" + std::to_string(t.power[j]);
    }
    return out;
  }

  /// All monomials by degree on 3 clipped dimensions, 10000 of them.
  Spec tenThousandTerms() {
    Spec s;
    s.names = {"a", "b", "c"};
    s.offset = {0, 0, 0};
    s.scale = {1, 1, 1};
    s.low = {-1, -1, -1};
    s.high = {1, 1, 1};
    for (int deg = 1; s.terms.size() < 10000; ++deg)
      for (int a = deg; a >= 0 && s.terms.size() < 10000; --a)
        for (int b = deg - a; b >= 0 && s.terms.size() < 10000; --b) {
          Spec::Term t;
          const long p[3] = {a, b, deg - a - b};
          for (long i = 0; i < 3; ++i)
            if (p[i] > 0) {
              t.index.push_back(i);
              t.power.push_back(p[i]);
            }
          t.weight = uniform(-1e-3, 1e-3);
          s.terms.push_back(t);
        }
    return s;
  }

  /// A file that must be refused: a valid model with one definite defect (kinds in turn).
  std::pair<std::string, std::string> hostile(int kind) {
    Spec s = valid();
    if (s.terms.empty()) s.terms.push_back({{0}, {1}, 1.0, ""});
    auto& t0 = s.terms[0];
    const std::size_t i = static_cast<std::size_t>(uniformInt(0, 2));
    const std::size_t d = s.offset.size();
    std::string what;
    std::string text;  // set directly for YAML-level defects
    switch (kind) {
      case 0: what = "power 0"; t0.index = {0}; t0.power = {0}; break;
      case 1: what = "power 65"; t0.index = {0}; t0.power = {65}; break;
      case 2: what = "power 65535"; t0.index = {0}; t0.power = {65535}; break;
      case 3: what = "power 70000 (beyond uint16)"; t0.index = {0}; t0.power = {70000}; break;
      case 4: what = "power -1"; t0.index = {0}; t0.power = {-1}; break;
      case 5: what = "total degree 65"; t0.index = {0, 1}; t0.power = {33, 32}; break;
      case 6: what = "index = dim"; t0.index = {static_cast<long>(d)}; t0.power = {1}; break;
      case 7: what = "index 65535"; t0.index = {65535}; t0.power = {1}; break;
      case 8: what = "index -1"; t0.index = {-1}; t0.power = {1}; break;
      case 9: what = "index 4294967296"; t0.index = {4294967296L}; t0.power = {1}; break;
      case 10: what = "index not increasing"; t0.index = {2, 1}; t0.power = {1, 1}; break;
      case 11: what = "index repeated"; t0.index = {1, 1}; t0.power = {1, 1}; break;
      case 12: what = "index/power lengths differ"; t0.index = {0, 1}; t0.power = {1}; break;
      case 13: what = "weight NaN"; t0.weight = kNaN; break;
      case 14: what = "weight Inf"; t0.weight = coin() ? kInf : -kInf; break;
      case 15: what = "expr of another monomial"; t0.index = {0}; t0.power = {1};
        t0.expr = s.names.empty() ? "s1" : s.names[1]; break;
      case 16: {
        const std::vector<std::string> bad = {"x^", "*", "a**b", "q0^-1", "q0^99999999999999999999",
                                              "nope", "q0^0", "s99999999", "s70000", "^2", "q0^2^3",
                                              std::string(100000, 'x')};
        t0.index.clear();
        t0.power.clear();
        t0.expr = bad[static_cast<std::size_t>(uniformInt(0, static_cast<int>(bad.size()) - 1))];
        what = "bad expr '" + t0.expr.substr(0, 20) + "'";
        break;
      }
      case 17: what = "empty state name"; s.names = distinctNames(d); s.names[i] = ""; break;
      case 18: what = "state name with '*'"; s.names = distinctNames(d); s.names[i] = "a*b"; break;
      case 19: what = "repeated state names"; s.names = distinctNames(d); s.names[(i + 1) % d] = s.names[i]; break;
      case 20: what = "state_names count != dim"; s.names = distinctNames(d + 1); break;
      case 21: what = "offset/scale lengths differ"; s.scale.pop_back(); break;
      case 22: what = "negative scale"; s.scale[i] = -0.5; break;
      case 23: what = "zero scale"; s.scale[i] = 0.0; break;
      case 24: what = "NaN/Inf scale"; s.scale[i] = coin() ? kNaN : kInf; break;
      case 25: what = "NaN/Inf offset"; s.offset[i] = coin() ? kNaN : -kInf; break;
      case 26: what = "subnormal scale"; s.scale[i] = std::numeric_limits<double>::denorm_min(); break;
      case 27: what = "low without high"; s.low.assign(d, -1.0); s.high.clear(); break;
      case 28: what = "low/high lengths != dim"; s.low.assign(d - 1, -1.0); s.high.assign(d - 1, 1.0); break;
      case 29: what = "low >= high"; s.low.assign(d, -1.0); s.high.assign(d, 1.0); s.high[i] = -1.0; break;
      case 30: what = "NaN clip bound"; s.low.assign(d, -1.0); s.high.assign(d, 1.0); s.low[i] = kNaN; break;
      case 31: what = "empty offset (dimension 0)"; s.names.clear(); s.offset.clear(); s.scale.clear(); s.low.clear(); s.high.clear(); s.terms.clear(); break;
      case 32: what = "dimension 10001"; s.names.clear(); s.offset.assign(10001, 0.0); s.scale.assign(10001, 1.0); s.low.clear(); s.high.clear(); break;
      case 33: what = "repeated term"; s.terms.push_back(t0); break;
      case 34: what = "10000 terms, the last with power 0"; s = tenThousandTerms(); s.terms.back().power[0] = 0; break;
      case 35: what = "10000 terms, the last repeating the first"; s = tenThousandTerms(); s.terms.back() = s.terms.front(); break;
      case 36: what = "revision -1"; s.revision = -1; break;
      case 37: what = "revision 2^32 (beyond uint32)"; s.revision = 4294967296L; break;
      case 38: what = "term without index/power or expr"; t0.index.clear(); t0.power.clear(); t0.expr.clear(); break;
      default: {
        // YAML-level defects on the text of a valid file.
        const std::string good = toYaml(valid());
        const std::vector<std::pair<std::string, std::string>> docs = {
            {"empty file", ""},
            {"a sequence", "[1, 2, 3]\n"},
            {"a scalar", "just text\n"},
            {"null", "~\n"},
            {"not YAML", "{[: -\n"},
            {"task is a list", "task: [a, b]\n" + good.substr(good.find('\n') + 1)},
            {"deeply nested terms", "task: t\nnormalizer: {offset: [0], scale: [1]}\nterms: " +
                                        std::string(100000, '[') + std::string(100000, ']') + "\n"},
            {"deeply nested maps", "task: t\nnormalizer: {offset: [0], scale: [1]}\nterms: " +
                                       [] { std::string s; for (int k = 0; k < 50000; ++k) s += "{a: "; return s + "1" + std::string(50000, '}'); }() + "\n"},
            {"recursive alias in terms", "task: t\nnormalizer: {offset: [0], scale: [1]}\nterms: &a [*a]\n"},
            {"recursive alias in names", "task: t\nstate_names: &n [*n]\nnormalizer: {offset: [0], scale: [1]}\nterms: []\n"},
            {"recursive alias in offset", "task: t\nnormalizer: &n {offset: *n, scale: [1]}\nterms: []\n"},
            {"billion laughs", [] {
               std::string s = "a0: &a0 [x, x, x, x, x, x, x, x, x, x]\n";
               for (int k = 1; k < 9; ++k) {
                 s += "a" + std::to_string(k) + ": &a" + std::to_string(k) + " [";
                 for (int j = 0; j < 10; ++j) s += (j ? ", *a" : "*a") + std::to_string(k - 1);
                 s += "]\n";
               }
               return s + "task: t\nstate_names: *a8\nnormalizer: {offset: *a8, scale: *a8}\nterms: *a8\n";
             }()},
            {"offset 1e999", "task: t\nnormalizer: {offset: [1e999], scale: [1]}\nterms: []\n"},
            {"scale is text", "task: t\nnormalizer: {offset: [0], scale: [abc]}\nterms: []\n"},
            {"index 1.5", "task: t\nnormalizer: {offset: [0, 0], scale: [1, 1]}\nterms:\n  - {weight: 1, index: [1.5], power: [1]}\n"},
            {"index is a list of lists", "task: t\nnormalizer: {offset: [0, 0], scale: [1, 1]}\nterms:\n  - {weight: 1, index: [[0]], power: [1]}\n"},
            {"power 1e3", "task: t\nnormalizer: {offset: [0, 0], scale: [1, 1]}\nterms:\n  - {weight: 1, index: [0], power: [1e3]}\n"},
            {"weight is a map", "task: t\nnormalizer: {offset: [0], scale: [1]}\nterms:\n  - {weight: {a: 1}, index: [0], power: [1]}\n"},
            {"expr is a list", "task: t\nnormalizer: {offset: [0], scale: [1]}\nterms:\n  - {weight: 1, expr: [s0]}\n"},
            {"terms is a map", "task: t\nnormalizer: {offset: [0], scale: [1]}\nterms: {weight: 1}\n"},
            {"term is a number", "task: t\nnormalizer: {offset: [0], scale: [1]}\nterms: [1]\n"},
            {"normalizer is a list", "task: t\nnormalizer: [0, 1]\nterms: []\n"},
            {"names not a list", "task: t\nstate_names: x\nnormalizer: {offset: [0], scale: [1]}\nterms: []\n"},
            {"a null state name", "task: t\nstate_names: [x, ~]\nnormalizer: {offset: [0, 0], scale: [1, 1]}\nterms: []\n"},
            {"revision 99999999999999999999", "task: t\nrevision: 99999999999999999999\nnormalizer: {offset: [0], scale: [1]}\nterms: []\n"},
            {"revision is text", "task: t\nrevision: abc\nnormalizer: {offset: [0], scale: [1]}\nterms: []\n"},
            {"NUL bytes", "task: t" + std::string(2, '\0') + "\nnormalizer: {offset: [0], scale: [1]}\nterms: [" +
                              std::string(1, '\0') + "]\n"},
            {"truncated", good.substr(0, good.size() / 2) + "\n  - {weight: [\n"},
        };
        const auto& doc = docs[static_cast<std::size_t>(kind - 39) % docs.size()];
        what = doc.first;
        text = doc.second;
        break;
      }
    }
    return {what, text.empty() && kind < 39 ? toYaml(s) : text};
  }
  static constexpr int kSpecKinds = 39;
  static constexpr int kDocKinds = 28;

  /// A valid file with random byte damage (flip, insert, delete, truncate); outcome unknown.
  std::string damaged(const std::string& text) {
    std::string t = text;
    const int n = uniformInt(1, 4);
    const std::string alphabet = "[]{}:,-*^&!|>'\"#%@`~0123456789.eE+\n\t azsq";
    for (int k = 0; k < n && !t.empty(); ++k) {
      const std::size_t pos = static_cast<std::size_t>(uniformInt(0, static_cast<int>(t.size()) - 1));
      switch (uniformInt(0, 3)) {
        case 0: t[pos] = alphabet[static_cast<std::size_t>(uniformInt(0, static_cast<int>(alphabet.size()) - 1))]; break;
        case 1: t.insert(pos, 1, alphabet[static_cast<std::size_t>(uniformInt(0, static_cast<int>(alphabet.size()) - 1))]); break;
        case 2: t.erase(pos, static_cast<std::size_t>(uniformInt(1, 8))); break;
        case 3: t[pos] = static_cast<char>(uniformInt(0, 255)); break;
      }
    }
    if (coin(0.1)) t.resize(static_cast<std::size_t>(uniformInt(0, static_cast<int>(t.size()))));
    return t;
  }

 private:
  std::mt19937 rng_;
};

std::string tempPath() { return "/tmp/treward_model_fuzz_" + std::to_string(::getpid()) + ".yaml"; }

// Load @p text from a file. Refusal = std::runtime_error naming the file (true returned in
// @p refused); any other exception fails the test.
bool load(const std::string& text, const std::string& what, RewardModel& out, std::string& error) {
  const std::string path = tempPath();
  {
    std::ofstream f(path, std::ios::binary | std::ios::trunc);
    f << text;
  }
  const auto t0 = std::chrono::steady_clock::now();
  struct Timer {
    std::chrono::steady_clock::time_point t0;
    const std::string& what;
    ~Timer() {
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (s > 0.25) std::printf("[yaml fuzz] slow: %s: %.3f s\n", what.c_str(), s);
    }
  } timer{t0, what};
  try {
    out = loadRewardModelYaml(path);
    return true;
  } catch (const std::runtime_error& e) {
    error = e.what();
    EXPECT_EQ(error.rfind(path, 0), 0u) << what << ": the message does not start with the file: " << error.substr(0, 300);
  } catch (const std::exception& e) {
    ADD_FAILURE() << what << ": threw something other than std::runtime_error: " << e.what();
  } catch (...) {
    ADD_FAILURE() << what << ": threw a non-std exception";
  }
  return false;
}

// The invariants of a loaded model: it evaluates (finite on bounded states of a model with
// finite parts), its term values sum to R, and it round-trips through YAML exactly.
void checkLoaded(const RewardModel& m, const std::string& what) {
  std::vector<double> s(static_cast<std::size_t>(m.dim()), 0.25), terms(static_cast<std::size_t>(m.numTerms()));
  const double r = m.evaluateTerms(s.data(), terms.data());
  double sum = 0.0;
  for (double v : terms) sum += v;
  if (std::isfinite(r)) {
    EXPECT_NEAR(sum, r, 1e-9 * (1.0 + std::abs(r))) << what;
  }
  RewardModel back;
  ASSERT_NO_THROW(back = rewardModelFromYaml(rewardModelToYaml(m), "roundtrip")) << what;
  EXPECT_EQ(back.monomials(), m.monomials()) << what;
  EXPECT_EQ(back.weights(), m.weights()) << what;
  EXPECT_EQ(back.stateNames(), m.stateNames()) << what;
  EXPECT_EQ(back.normalizer().offset(), m.normalizer().offset()) << what;
  EXPECT_EQ(back.normalizer().scale(), m.normalizer().scale()) << what;
  EXPECT_EQ(back.revision(), m.revision()) << what;
}

}  // namespace

TEST(RewardModelYamlFuzz, HostileFilesAreRefusedValidOnesLoadExactly) {
  const auto t0 = std::chrono::steady_clock::now();
  Gen gen(kSeed);
  int refused = 0, loaded = 0, damaged_refused = 0, damaged_loaded = 0;
  // Every defect kind twice (the 10000-term ones once: they are the slow ones), then random ones.
  constexpr int kKinds = Gen::kSpecKinds + Gen::kDocKinds;
  const auto tenThousand = [](int kind) { return kind == 34 || kind == 35; };
  std::vector<int> kinds;
  for (int pass = 0; pass < 2; ++pass)
    for (int kind = 0; kind < kKinds; ++kind)
      if (pass == 0 || !tenThousand(kind)) kinds.push_back(kind);
  while (kinds.size() < 2 * kKinds + 60) {
    const int kind = gen.uniformInt(0, kKinds - 1);
    if (!tenThousand(kind)) kinds.push_back(kind);
  }
  const int kHostile = static_cast<int>(kinds.size());
  for (int k = 0; k < kHostile; ++k) {
    const int kind = kinds[static_cast<std::size_t>(k)];
    const auto [what, text] = gen.hostile(kind);
    RewardModel m;
    std::string error;
    if (load(text, "hostile " + std::to_string(k) + " (" + what + ")", m, error)) {
      ADD_FAILURE() << "hostile file " << k << " (" << what << ") was accepted: " << m.expression(3).substr(0, 200);
    } else {
      ++refused;
      if (std::getenv("TREWARD_FUZZ_VERBOSE"))  // what each refusal said
        std::printf("[yaml fuzz] %d (%s): %s\n", k, what.c_str(), error.substr(0, 240).c_str());
    }
  }
  for (int k = 0; k < 150; ++k) {
    Spec s = k == 0 ? gen.tenThousandTerms() : gen.valid();
    const std::string what = "valid " + std::to_string(k);
    RewardModel m;
    std::string error;
    if (!load(toYaml(s), what, m, error)) {
      ADD_FAILURE() << what << " was refused: " << error.substr(0, 300);
      continue;
    }
    ++loaded;
    // Loaded as written.
    ASSERT_EQ(m.dim(), static_cast<int>(s.offset.size())) << what;
    ASSERT_EQ(m.numTerms(), static_cast<int>(s.terms.size())) << what;
    for (int i = 0; i < m.dim(); ++i) {
      EXPECT_EQ(m.normalizer().offset()[i], s.offset[static_cast<std::size_t>(i)]) << what;
      EXPECT_EQ(m.normalizer().scale()[i], s.scale[static_cast<std::size_t>(i)]) << what;
    }
    EXPECT_EQ(m.normalizer().clipped(), !s.low.empty()) << what;
    if (!s.names.empty()) {
      EXPECT_EQ(m.stateNames(), s.names) << what;
    }
    for (int t = 0; t < m.numTerms(); ++t) {
      const Spec::Term& st = s.terms[static_cast<std::size_t>(t)];
      EXPECT_EQ(m.weights()[t], st.weight) << what << " term " << t;
      // expr-only terms hold the canonical expr; the others' index/power give it.
      EXPECT_EQ(m.termExpr(t), st.index.empty() ? st.expr : Gen::exprOf(st, s)) << what << " term " << t;
    }
    EXPECT_EQ(m.revision(), s.revision >= 0 ? static_cast<uint32_t>(s.revision) : 0u) << what;
    checkLoaded(m, what);
    // The same file with byte damage: refused cleanly or loaded into a consistent model.
    for (int j = 0; j < (k == 0 ? 0 : 2); ++j) {
      const std::string dw = what + " damaged " + std::to_string(j);
      RewardModel dm;
      if (load(gen.damaged(toYaml(s)), dw, dm, error)) {
        ++damaged_loaded;
        checkLoaded(dm, dw);
      } else {
        ++damaged_refused;
      }
    }
  }
  std::remove(tempPath().c_str());
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("[yaml fuzz] seed %u, %.2f s: %d hostile refused, %d valid loaded; damaged: %d refused, %d loaded\n",
              kSeed, secs, refused, loaded, damaged_refused, damaged_loaded);
  EXPECT_EQ(refused, kHostile);
  EXPECT_EQ(loaded, 150);
}
