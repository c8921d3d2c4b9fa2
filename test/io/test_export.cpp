// Tests of `treward export` (core/export.h): the generated C++ header (compiled and run here
// with the build's C++ compiler) and Python module (run with /usr/bin/python3, without numpy and
// with it when installed) give core::RewardModel's rewards and term values on 10k random states,
// inside and outside the clip box; LaTeX and Markdown are checked structurally.
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "treward/core/factored.h"
#include "treward/core/reward_model.h"
#include "treward/io/export.h"
#include "../core/model_helpers.h"

#ifndef TREWARD_CXX_COMPILER
#define TREWARD_CXX_COMPILER "c++"
#endif

using namespace treward;
using namespace treward::core;
using namespace treward::io;

namespace {

using test::mono;
using test::vec;

// Bounded model (clip box), 5 dims, 7 terms of degree 1..3 with shared factors.
RewardModel clippedModel() {
  const Eigen::VectorXd lo = vec({-1.0, -2.5, 0.0, -0.3, -10.0});
  const Eigen::VectorXd hi = vec({1.0, 3.5, 2.0, 0.7, 10.0});
  const Normalizer n(vec({0.1, 0.5, 1.0, 0.2, -1.0}), vec({0.9, 3.0, 1.0 / 3.0, 0.5, 7.0}), lo, hi);
  return RewardModel("half_cheetah", {"rootz", "rootx_vel", "bthigh", "fshin_vel", "ffoot"}, n,
                     {mono({1}), mono({0, 1}), mono({1, 1, 2}), mono({3, 3}), mono({0, 3, 4}),
                      mono({2, 2, 2}), mono({4})},
                     vec({1.5912345678901234, -0.0312, 0.57, -1.2400000000000011, 0.21, 1e-7, -3.3}));
}

// Unbounded model with awkward state names (quote, backslash, '?', UTF-8, braces, newline) and
// an awkward task name.
RewardModel plainModel() {
  const Normalizer n(vec({0.0, -1.25, 3.0, 1e-3}), vec({1.0, 0.7, 2.2, 1e-2}));
  return RewardModel("my robot/v2 (test)", {"x_pos", "we\\ird\"?\?/", "v\xc3\xa9l_{a}%", "line\nbreak"}, n,
                     {mono({0}), mono({1, 2}), mono({0, 0, 3}), mono({1, 1}), mono({2, 3, 3})},
                     vec({2.0, -0.5, 1.5, 0.25, -0.125}));
}

std::string tempDir(const std::string& name) {
  const std::string d = ::testing::TempDir() + "treward_export_" + name + "_" + std::to_string(::getpid());
  ::mkdir(d.c_str(), 0700);
  return d;
}

void writeText(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

std::string readText(const std::string& path) {
  std::ifstream f(path);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// Shell-quoted.
std::string q(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// Random states: within the clip box (or +-3 scales about the offset) and, every third one,
// far outside it, so clipping on both sides is exercised.
RowMatrixXd randomStates(const RewardModel& m, int n, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const Normalizer& nz = m.normalizer();
  RowMatrixXd s(n, m.dim());
  for (int r = 0; r < n; ++r)
    for (int i = 0; i < m.dim(); ++i) {
      const double lo = nz.clipped() ? nz.low()[i] : nz.offset()[i] - 3 * nz.scale()[i];
      const double hi = nz.clipped() ? nz.high()[i] : nz.offset()[i] + 3 * nz.scale()[i];
      const double w = hi - lo;
      s(r, i) = r % 3 == 2 ? lo - 2 * w + 5 * w * u(rng) : lo + w * u(rng);
    }
  return s;
}

// "n d\n" then one state per line, %.17g.
void writeStates(const std::string& path, const RowMatrixXd& s) {
  FILE* f = std::fopen(path.c_str(), "w");
  ASSERT_NE(f, nullptr);
  std::fprintf(f, "%ld %ld\n", static_cast<long>(s.rows()), static_cast<long>(s.cols()));
  for (Eigen::Index r = 0; r < s.rows(); ++r) {
    for (Eigen::Index c = 0; c < s.cols(); ++c) std::fprintf(f, "%s%.17g", c ? " " : "", s(r, c));
    std::fprintf(f, "\n");
  }
  std::fclose(f);
}

// Lines of "reward t0 t1 ..." as numbers.
std::vector<std::vector<double>> readRows(const std::string& path) {
  std::vector<std::vector<double>> rows;
  std::ifstream f(path);
  for (std::string line; std::getline(f, line);) {
    std::istringstream is(line);
    std::vector<double> row;
    for (std::string tok; is >> tok;) row.push_back(std::strtod(tok.c_str(), nullptr));
    rows.push_back(row);
  }
  return rows;
}

std::string hex(const std::string& s) {
  std::string out;
  char buf[4];
  for (unsigned char c : s) {
    std::snprintf(buf, sizeof buf, "%02x", c);
    out += buf;
  }
  return out;
}

// Compare "reward t0 .. tK-1" rows with the model, |a - b| <= 1e-12 (1 + |b|).
void expectMatches(const RewardModel& m, const RowMatrixXd& states,
                   const std::vector<std::vector<double>>& rows, const std::string& what) {
  ASSERT_EQ(static_cast<Eigen::Index>(rows.size()), states.rows()) << what;
  std::vector<double> t(static_cast<std::size_t>(m.numTerms()));
  int bad = 0;
  for (Eigen::Index r = 0; r < states.rows(); ++r) {
    const double ref = m.evaluateTerms(states.row(r).data(), t.data());
    const auto& row = rows[static_cast<std::size_t>(r)];
    ASSERT_EQ(row.size(), t.size() + 1) << what << " row " << r;
    const auto close = [](double a, double b) { return std::abs(a - b) <= 1e-12 * (1.0 + std::abs(b)); };
    if (!close(row[0], ref) || !close(row[0], m.evaluate(states.row(r).data()))) {
      if (++bad < 5) ADD_FAILURE() << what << " row " << r << ": reward " << row[0] << " vs " << ref;
    }
    for (std::size_t k = 0; k < t.size(); ++k)
      if (!close(row[k + 1], t[k]) && ++bad < 5)
        ADD_FAILURE() << what << " row " << r << " term " << k << ": " << row[k + 1] << " vs " << t[k];
  }
  EXPECT_EQ(bad, 0) << what;
}

const char* kCppMain = R"(#include <cstdio>
#include "reward.h"
namespace R = NS;
int main(int argc, char** argv) {
  if (argc != 4) return 2;
  std::FILE* names = std::fopen(argv[3], "w");
  if (!names) return 2;
  for (std::size_t i = 0; i < R::kStateDim; ++i) {
    for (const char* c = R::kStateNames[i]; *c; ++c) std::fprintf(names, "%02x", static_cast<unsigned char>(*c));
    std::fprintf(names, "\n");
  }
  std::fclose(names);
  std::FILE* in = std::fopen(argv[1], "r");
  std::FILE* out = std::fopen(argv[2], "w");
  if (!in || !out) return 2;
  long n = 0, d = 0;
  if (std::fscanf(in, "%ld %ld", &n, &d) != 2 || d != static_cast<long>(R::kStateDim)) return 3;
  double s[R::kStateDim];
  double t[R::kNumTerms];
  for (long r = 0; r < n; ++r) {
    for (long i = 0; i < d; ++i)
      if (std::fscanf(in, "%lf", &s[i]) != 1) return 4;
    R::term_values(s, t);
    std::fprintf(out, "%.17g", R::reward(s));
    for (std::size_t k = 0; k < R::kNumTerms; ++k) std::fprintf(out, " %.17g", t[k]);
    std::fprintf(out, "\n");
  }
  std::fclose(out);
  return 0;
}
)";

const char* kPyDriver = R"(import sys
mode, moddir, states, out = sys.argv[1:5]
if mode == 'nonumpy':
    sys.modules['numpy'] = None  # makes `import numpy` raise ImportError
sys.path.insert(0, moddir)
import reward_module as m
assert m.HAVE_NUMPY == (mode == 'numpy'), (mode, m.HAVE_NUMPY)
with open(states) as f:
    n, d = map(int, f.readline().split())
    rows = [[float(x) for x in f.readline().split()] for _ in range(n)]
assert d == m.STATE_DIM
with open(out, 'w') as f:
    for s in rows:
        f.write(' '.join('%.17g' % x for x in [m.reward(s)] + m.term_values(s)) + '\n')
with open(out + '.names', 'w') as f:
    for name in m.STATE_NAMES:
        f.write(name.encode('utf-8', 'surrogateescape').hex() + '\n')
if mode == 'numpy':
    R = m.reward_batch(rows)
    T = m.term_values_batch(rows)
    assert T.shape == (n, m.NUM_TERMS)
    with open(out + '.batch', 'w') as f:
        for i in range(n):
            f.write(' '.join('%.17g' % x for x in [R[i]] + list(T[i])) + '\n')
)";

bool pythonHas(const std::string& module) {
  return std::system(("/usr/bin/python3 -c 'import " + module + "' >/dev/null 2>&1").c_str()) == 0;
}

void checkCpp(const RewardModel& m, const std::string& tag) {
  const std::string dir = tempDir("cpp_" + tag);
  const std::string header = exportCpp(m);
  // Self-contained: the only include is <cstddef>.
  std::istringstream hs(header);
  for (std::string line; std::getline(hs, line);)
    if (line.rfind("#include", 0) == 0) {
      EXPECT_EQ(line, "#include <cstddef>");
    }
  EXPECT_NE(header.find("namespace " + exportNamespace(m.task()) + " {"), std::string::npos);
  writeText(dir + "/reward.h", header);
  std::string main_src = kCppMain;
  main_src.replace(main_src.find("NS;"), 2, exportNamespace(m.task()));
  writeText(dir + "/main.cpp", main_src);
  const RowMatrixXd states = randomStates(m, 10000, 42);
  writeStates(dir + "/states.txt", states);
  const std::string compile = std::string(TREWARD_CXX_COMPILER) +
                              " -std=c++17 -O2 -Wall -Wextra -Werror -pedantic -o " + q(dir + "/run") + " " +
                              q(dir + "/main.cpp") + " > " + q(dir + "/compile.log") + " 2>&1";
  ASSERT_EQ(std::system(compile.c_str()), 0) << compile << "\n" << readText(dir + "/compile.log");
  const std::string run = q(dir + "/run") + " " + q(dir + "/states.txt") + " " + q(dir + "/out.txt") + " " +
                          q(dir + "/names.txt");
  ASSERT_EQ(std::system(run.c_str()), 0) << run;
  expectMatches(m, states, readRows(dir + "/out.txt"), "C++ " + tag);
  std::string names;
  for (const auto& n : m.stateNames()) names += hex(n) + "\n";
  EXPECT_EQ(readText(dir + "/names.txt"), names);
  if (!::testing::Test::HasFailure()) std::filesystem::remove_all(dir);  // kept for a look otherwise
}

void checkPython(const RewardModel& m, const std::string& tag, bool numpy) {
  const std::string dir = tempDir(std::string("py_") + (numpy ? "np_" : "") + tag);
  writeText(dir + "/reward_module.py", exportPython(m));
  writeText(dir + "/driver.py", kPyDriver);
  const RowMatrixXd states = randomStates(m, 10000, 43);
  writeStates(dir + "/states.txt", states);
  const std::string cmd = "/usr/bin/python3 " + q(dir + "/driver.py") + (numpy ? " numpy " : " nonumpy ") +
                          q(dir) + " " + q(dir + "/states.txt") + " " + q(dir + "/out.txt") + " > " +
                          q(dir + "/py.log") + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd << "\n" << readText(dir + "/py.log");
  expectMatches(m, states, readRows(dir + "/out.txt"), "python " + tag);
  if (numpy) expectMatches(m, states, readRows(dir + "/out.txt.batch"), "python numpy batch " + tag);
  std::string names;
  for (const auto& n : m.stateNames()) names += hex(n) + "\n";
  EXPECT_EQ(readText(dir + "/out.txt.names"), names);
  if (!::testing::Test::HasFailure()) std::filesystem::remove_all(dir);
}

// Braces balanced, ignoring escaped \{ \} (and comment lines).
bool balancedBraces(const std::string& tex) {
  int depth = 0;
  std::istringstream is(tex);
  for (std::string line; std::getline(is, line);) {
    if (!line.empty() && line[0] == '%') continue;
    for (std::size_t i = 0; i < line.size(); ++i) {
      if (line[i] == '\\') {
        ++i;  // skip the escaped character
        continue;
      }
      if (line[i] == '{') ++depth;
      if (line[i] == '}' && --depth < 0) return false;
    }
  }
  return depth == 0;
}

std::size_t count(const std::string& s, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + what.size())) ++n;
  return n;
}

// Contents of every \mathrm{...} and \texttt{...} group.
std::vector<std::string> nameGroups(const std::string& tex) {
  std::vector<std::string> out;
  for (const std::string cmd : {"\\mathrm{", "\\texttt{"})
    for (std::size_t p = tex.find(cmd); p != std::string::npos; p = tex.find(cmd, p + 1)) {
      std::size_t i = p + cmd.size();
      int depth = 1;
      std::string body;
      for (; i < tex.size() && depth > 0; ++i) {
        if (tex[i] == '\\' && i + 1 < tex.size()) {
          body += tex.substr(i, 2);
          ++i;
          continue;
        }
        if (tex[i] == '{') ++depth;
        if (tex[i] == '}' && --depth == 0) break;
        body += tex[i];
      }
      out.push_back(body);
    }
  return out;
}

std::string stripComments(const std::string& tex) {
  std::istringstream is(tex);
  std::string out;
  for (std::string line; std::getline(is, line);)
    if (line.empty() || line[0] != '%') out += line + "\n";
  return out;
}

}  // namespace

TEST(Export, NamespaceFromTask) {
  EXPECT_EQ(exportNamespace("half_cheetah"), "treward_reward_half_cheetah");
  EXPECT_EQ(exportNamespace(""), "treward_reward");
  EXPECT_EQ(exportNamespace("__My Robot--v2__"), "treward_reward_My_Robot_v2");
  EXPECT_EQ(exportNamespace("v\xc3\xa9lo"), "treward_reward_v_lo");
  EXPECT_THROW(exportCpp(clippedModel(), "bad name"), std::invalid_argument);
  EXPECT_THROW(exportCpp(clippedModel(), "a__b"), std::invalid_argument);
  EXPECT_NO_THROW(exportCpp(clippedModel(), "robot::reward"));
  EXPECT_EQ(parseExportFormat("C++"), ExportFormat::Cpp);
  EXPECT_EQ(parseExportFormat("md"), ExportFormat::Markdown);
  EXPECT_THROW(parseExportFormat("html"), std::invalid_argument);
}

TEST(Export, CppHeaderMatchesRewardModel) {
  checkCpp(clippedModel(), "clipped");
  checkCpp(plainModel(), "plain");
  const std::string h = exportCpp(clippedModel());
  EXPECT_NE(h.find("inline constexpr double kLow[kStateDim]"), std::string::npos);
  EXPECT_EQ(exportCpp(plainModel()).find("double kLow"), std::string::npos);
  // No comment line can be spliced into the next (backslash, trigraph ??/) by a state name.
  const std::string p = exportCpp(plainModel());
  EXPECT_EQ(p.find("?\?/"), std::string::npos);
  EXPECT_NE(p.find("we\\x5Cird\"\\x3F\\x3F/"), std::string::npos);
}

TEST(Export, PythonModuleMatchesRewardModelWithoutNumpy) {
  // scripts/setup installs python3 (and python3-numpy): a missing one is a broken setup, not a skip
  ASSERT_EQ(::access("/usr/bin/python3", X_OK), 0) << "no /usr/bin/python3 (run ./scripts/setup)";
  checkPython(clippedModel(), "clipped", false);
  checkPython(plainModel(), "plain", false);
}

TEST(Export, PythonModuleMatchesRewardModelWithNumpy) {
  ASSERT_EQ(::access("/usr/bin/python3", X_OK), 0) << "no /usr/bin/python3 (run ./scripts/setup)";
  ASSERT_TRUE(pythonHas("numpy")) << "numpy not importable by /usr/bin/python3 (scripts/setup installs python3-numpy)";
  checkPython(clippedModel(), "clipped", true);
  checkPython(plainModel(), "plain", true);
}

TEST(Export, LatexIsWellFormedAndHasEveryTerm) {
  const RewardModel m = clippedModel();
  ExportOptions o;
  o.precision = 3;
  const std::string tex = exportLatex(m, o);
  EXPECT_TRUE(balancedBraces(tex)) << tex;
  EXPECT_EQ(count(tex, "\\begin{"), count(tex, "\\end{"));
  EXPECT_EQ(count(tex, "\\begin{equation}"), 2u);  // flat + factored
  EXPECT_EQ(count(tex, "\\bigl("), factorReward(m).groups.size());
  const std::string body = stripComments(tex);
  // Every term, typeset; weights with 3 significant digits.
  EXPECT_NE(body.find("1.59\\,\\mathrm{rootx\\_vel}"), std::string::npos) << body;
  EXPECT_NE(body.find("- 0.0312\\,\\mathrm{rootz}\\,\\mathrm{rootx\\_vel}"), std::string::npos);
  EXPECT_NE(body.find("+ 0.57\\,\\mathrm{rootx\\_vel}^{2}\\,\\mathrm{bthigh}"), std::string::npos);
  EXPECT_NE(body.find("- 1.24\\,\\mathrm{fshin\\_vel}^{2}"), std::string::npos);
  EXPECT_NE(body.find("+ 0.21\\,\\mathrm{rootz}\\,\\mathrm{fshin\\_vel}\\,\\mathrm{ffoot}"), std::string::npos);
  EXPECT_NE(body.find("+ 1\\times 10^{-7}\\,\\mathrm{bthigh}^{3}"), std::string::npos);
  EXPECT_NE(body.find("- 3.3\\,\\mathrm{ffoot}"), std::string::npos);
  // Names: underscores escaped everywhere outside comments.
  for (const std::string& g : nameGroups(body))
    for (std::size_t i = 0; i < g.size(); ++i)
      if (g[i] == '_') {
        EXPECT_TRUE(i > 0 && g[i - 1] == '\\') << "unescaped _ in {" << g << "}";
      }
  EXPECT_EQ(body.find("rootx_vel"), std::string::npos);
  // Legend: one row per state dimension used (all 5 here).
  for (const char* n : {"\\texttt{rootz}", "\\texttt{rootx\\_vel}", "\\texttt{bthigh}",
                               "\\texttt{fshin\\_vel}", "\\texttt{ffoot}"})
    EXPECT_EQ(count(body, n), 1u) << n;

  // --symbols: s_{i}, the names only in the legend.
  o.symbols = true;
  const std::string sym = stripComments(exportLatex(m, o));
  EXPECT_TRUE(balancedBraces(sym));
  EXPECT_NE(sym.find("1.59\\,s_{1}"), std::string::npos) << sym;
  EXPECT_NE(sym.find("\\bigr)\\,s_{1}"), std::string::npos) << sym;  // factored by rootx_vel
  EXPECT_EQ(sym.find("\\mathrm{rootx"), std::string::npos);
  EXPECT_NE(sym.find("$s_{1}$ & \\texttt{rootx\\_vel}"), std::string::npos);

  // Awkward names are escaped too.
  const std::string odd = stripComments(exportLatex(plainModel(), {}));
  EXPECT_TRUE(balancedBraces(odd)) << odd;
  EXPECT_NE(odd.find("\\mathrm{x\\_pos}"), std::string::npos);
  EXPECT_NE(odd.find("l\\_\\{a\\}\\%}"), std::string::npos) << odd;

}

TEST(Export, LatexCompilesWithPdflatex) {
  // Only where a LaTeX installation is there (usually not on the build machine).
  if (std::system("command -v pdflatex >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "pdflatex not installed: LaTeX structure is checked by "
                    "Export.LatexIsWellFormedAndHasEveryTerm, compilation skipped";
  const RewardModel m = clippedModel();
  const std::string dir = tempDir("latex");
  ExportOptions doc;
  doc.latex_document = true;
  writeText(dir + "/reward.tex", exportLatex(m, doc));
  const std::string cmd = "cd " + q(dir) + " && pdflatex -interaction=nonstopmode -halt-on-error reward.tex > log.txt 2>&1";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << readText(dir + "/log.txt");
}

TEST(Export, MarkdownTableAndMeanContribution) {
  const RewardModel m = clippedModel();
  const RowMatrixXd demo = randomStates(m, 300, 5);
  ExportOptions o;
  o.demo_states = &demo;
  o.demo_label = "demo.bag /half_cheetah/state";
  const std::string md = exportMarkdown(m, o);
  EXPECT_NE(md.find("| term | weight | monomial | mean contribution on the demo |"), std::string::npos) << md;
  // term 0 (rootx_vel): weight * mean monomial over the demo states
  Eigen::MatrixXd phi;
  m.featuresBatch(demo, phi);
  char row[128];
  std::snprintf(row, sizeof row, "| 0 | 1.591 | `rootx_vel` | %.4g |", m.weights()[0] * phi.col(0).mean());
  EXPECT_NE(md.find(row), std::string::npos) << row << "\n" << md;
  EXPECT_NE(md.find("over the 300 states of `demo.bag /half_cheetah/state`"), std::string::npos);
  EXPECT_NE(md.find("Factored: R = `(1.591 - 0.0312*rootz + 0.57*rootx_vel*bthigh) * rootx_vel"), std::string::npos)
      << md;
  for (int k = 0; k < m.numTerms(); ++k)
    EXPECT_NE(md.find("| " + std::to_string(k) + " | "), std::string::npos);
  // No bag: no column.
  EXPECT_EQ(exportMarkdown(m).find("mean contribution"), std::string::npos);
  const RowMatrixXd wrong(3, 2);
  o.demo_states = &wrong;
  EXPECT_THROW(exportMarkdown(m, o), std::invalid_argument);
}

TEST(Export, TextIsTheFactoredForm) {
  const RewardModel m = clippedModel();
  ExportOptions o;
  o.precision = 3;
  EXPECT_EQ(exportText(m, o), "R = " + factoredExpression(factorReward(m), m.stateNames(), 3) + "\n");
  o.symbols = true;
  EXPECT_EQ(exportText(m, o).substr(0, 16), "R = (1.59 - 0.03");
  EXPECT_NE(exportText(m, o).find(") * s1"), std::string::npos);
  o.precision = 0;
  EXPECT_THROW(exportText(m, o), std::invalid_argument);
}
