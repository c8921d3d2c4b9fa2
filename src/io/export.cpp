#include "treward/io/export.h"

#include "treward/core/strings.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>
#include <stdexcept>

#include "treward/core/factored.h"

namespace treward::io {

// The math this layer reads and writes.
using namespace core;

namespace {

// ---------------------------------------------------------------------------------------------
// Numbers and escaping
// ---------------------------------------------------------------------------------------------

// Exact decimal of a finite double that reads back as the same value (17 significant digits),
// always a floating literal in C++ and Python ("1.0", "-0.0", "2.5e-07").
std::string exact(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  std::string s = buf;
  if (s.find_first_of(".en") == std::string::npos) s += ".0";
  return s;
}

// @p v with @p precision significant digits (%g).
std::string shortNumber(double v, int precision) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*g", precision, v);
  return buf;
}

// Text for a // or # comment: printable ASCII except '\' and '?' as is, everything else as \xNN
// (so no name can end a comment line, splice lines, even through a trigraph ??/ under older
// standards, or carry a control character).
std::string commentText(const std::string& s) {
  std::string out;
  for (unsigned char c : s) {
    if (c >= 0x20 && c < 0x7f && c != '\\' && c != '?') {
      out.push_back(static_cast<char>(c));
    } else {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02X", c);
      out += buf;
    }
  }
  return out;
}

// C++ string literal with the exact bytes of @p s (octal escapes outside printable ASCII; '?'
// escaped so no trigraph can form).
std::string cppString(const std::string& s) {
  std::string out = "\"";
  for (unsigned char c : s) {
    if (c == '\\' || c == '"' || c == '?') {
      out.push_back('\\');
      out.push_back(static_cast<char>(c));
    } else if (c >= 0x20 && c < 0x7f) {
      out.push_back(static_cast<char>(c));
    } else {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\%03o", c);
      out += buf;
    }
  }
  return out + "\"";
}

// Python 3 str literal (ASCII source) of the UTF-8 text @p s; bytes that are not valid UTF-8
// become lone surrogates U+DC80..U+DCFF (Python's "surrogateescape" convention).
std::string pyString(const std::string& s) {
  std::string out = "'";
  const auto code = [&out](unsigned long cp) {
    char buf[16];
    if (cp < 0x100)
      std::snprintf(buf, sizeof buf, "\\x%02lx", cp);
    else if (cp < 0x10000)
      std::snprintf(buf, sizeof buf, "\\u%04lx", cp);
    else
      std::snprintf(buf, sizeof buf, "\\U%08lx", cp);
    out += buf;
  };
  for (std::size_t i = 0; i < s.size();) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    if (c < 0x80) {
      if (c == '\\' || c == '\'') {
        out.push_back('\\');
        out.push_back(static_cast<char>(c));
      } else if (c >= 0x20 && c < 0x7f) {
        out.push_back(static_cast<char>(c));
      } else {
        code(c);
      }
      ++i;
      continue;
    }
    int len = c >= 0xf0 && c < 0xf5 ? 4 : c >= 0xe0 ? 3 : c >= 0xc2 && c < 0xe0 ? 2 : 0;
    if (c >= 0xf5) len = 0;
    unsigned long cp = len == 4 ? (c & 0x07u) : len == 3 ? (c & 0x0fu) : (c & 0x1fu);
    bool ok = len > 0 && i + static_cast<std::size_t>(len) <= s.size();
    for (int j = 1; ok && j < len; ++j) {
      const unsigned char cc = static_cast<unsigned char>(s[i + static_cast<std::size_t>(j)]);
      if ((cc & 0xc0u) != 0x80u) ok = false;
      cp = (cp << 6) | (cc & 0x3fu);
    }
    // overlong, surrogate or out-of-range sequences are invalid too
    if (ok && ((len == 3 && (cp < 0x800 || (cp >= 0xd800 && cp < 0xe000))) ||
               (len == 4 && (cp < 0x10000 || cp > 0x10ffff))))
      ok = false;
    if (ok) {
      code(cp);
      i += static_cast<std::size_t>(len);
    } else {
      code(0xdc00u + c);
      ++i;
    }
  }
  return out + "'";
}

// Characters of a name in LaTeX: inside \mathrm{} (math mode) or in text mode (\texttt{}). The
// two modes differ only in how ~, \ and ^ are typeset.
std::string latexEscaped(const std::string& s, bool math) {
  std::string out;
  for (unsigned char c : s) {
    switch (c) {
      case '_': case '#': case '$': case '%': case '&': case '{': case '}':
        out.push_back('\\');
        out.push_back(static_cast<char>(c));
        break;
      case '~': out += math ? "{\\sim}" : "\\textasciitilde{}"; break;
      case '\\': out += math ? "{\\backslash}" : "\\textbackslash{}"; break;
      case '^': out += math ? "{\\wedge}" : "\\textasciicircum{}"; break;
      default:
        if (c < 0x20 || c == 0x7f)
          out += "?";
        else
          out.push_back(static_cast<char>(c));
    }
  }
  return out;
}
std::string latexMath(const std::string& s) { return latexEscaped(s, true); }
std::string latexText(const std::string& s) { return latexEscaped(s, false); }

// A number in LaTeX math: "1.59", "2.5\times 10^{-7}".
std::string latexNumber(double v, int precision) {
  std::string s = shortNumber(v, precision);
  const auto e = s.find('e');
  if (e == std::string::npos) return s;
  const std::string mant = s.substr(0, e);
  const int ex = std::stoi(s.substr(e + 1));
  return mant + "\\times 10^{" + std::to_string(ex) + "}";
}

// Markdown code span of @p s that survives inside a table cell.
std::string mdCode(const std::string& s) {
  std::string body;
  std::size_t run = 0, longest = 0;
  for (char c : s) {
    run = c == '`' ? run + 1 : 0;
    longest = std::max(longest, run);
    if (c == '|')
      body += "\\|";
    else if (c == '\n' || c == '\r')
      body += ' ';
    else
      body.push_back(c);
  }
  const std::string fence(longest + 1, '`');
  const bool pad = !body.empty() && (body.front() == '`' || body.back() == '`');
  return fence + (pad ? " " : "") + body + (pad ? " " : "") + fence;
}

// ---------------------------------------------------------------------------------------------
// Shared pieces
// ---------------------------------------------------------------------------------------------

std::vector<std::string> displayNames(const RewardModel& m, bool symbols) {
  return symbols ? defaultStateNames(m.dim()) : m.stateNames();
}

int checkedPrecision(int p) {
  if (p < 1 || p > 17)
    throw std::invalid_argument("export: precision " + std::to_string(p) + " must be in 1..17");
  return p;
}

// "z[0] * z[0] * z[11]": the monomial as the left-to-right product of its sorted factor list
// (the FeatureEvaluator's prefix-tree order).
std::string product(const Monomial& m) {
  std::string out;
  for (int f : m.factors()) out += (out.empty() ? "" : " * ") + ("z[" + std::to_string(f) + "]");
  return out;
}

std::string pad(const std::string& s, std::size_t w) {
  return s.size() >= w ? s : s + std::string(w - s.size(), ' ');
}

// The comment table of states and terms, each line prefixed by @p lead ("// " or "# ").
std::string stateTable(const RewardModel& m, const std::string& lead) {
  const Normalizer& n = m.normalizer();
  std::size_t w = 4;
  for (const auto& s : m.stateNames()) w = std::max(w, commentText(s).size());
  std::ostringstream os;
  os << lead << "state  " << pad("name", w) << "  offset        scale"
     << (n.clipped() ? "         low           high" : "") << "\n";
  for (int i = 0; i < m.dim(); ++i) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "%5d  %s  %-12.6g  %-12.6g", i,
                  pad(commentText(m.stateNames()[static_cast<std::size_t>(i)]), w).c_str(),
                  n.offset()[i], n.scale()[i]);
    std::string line = buf;
    if (n.clipped()) {
      std::snprintf(buf, sizeof buf, "  %-12.6g  %-12.6g", n.low()[i], n.high()[i]);
      line += buf;
    }
    while (!line.empty() && line.back() == ' ') line.pop_back();
    os << lead << line << "\n";
  }
  std::string blank = lead;
  while (!blank.empty() && blank.back() == ' ') blank.pop_back();
  os << blank << "\n" << lead << "term   weight                 monomial\n";
  for (int k = 0; k < m.numTerms(); ++k) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%4d   %-22s ", k, exact(m.weights()[k]).c_str());
    os << lead << buf << commentText(m.termExpr(k)) << "\n";
  }
  return os.str();
}

std::string vectorLiteral(const Eigen::VectorXd& v, const std::string& open, const std::string& close,
                          const std::string& indent) {
  std::string out = open;
  std::string line;
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    std::string item = exact(v[i]) + (i + 1 < v.size() ? "," : "");
    if (!line.empty() && line.size() + 1 + item.size() > 92) {
      out += "\n" + indent + line;
      line.clear();
    }
    line += (line.empty() ? "" : " ") + item;
  }
  if (!line.empty()) out += "\n" + indent + line;
  return out + (v.size() ? "\n" : "") + close;
}

bool validIdentifierPath(const std::string& ns) {
  if (ns.empty()) return false;
  std::size_t start = 0;
  for (;;) {
    const std::size_t end = std::min(ns.find("::", start), ns.size());
    const std::string part = ns.substr(start, end - start);
    if (part.empty() || std::isdigit(static_cast<unsigned char>(part[0])) ||
        part.find("__") != std::string::npos || (part.size() > 1 && part[0] == '_' && std::isupper(static_cast<unsigned char>(part[1]))))
      return false;
    for (char c : part)
      if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
    if (end == ns.size()) return true;
    start = end + 2;
  }
}

}  // namespace

// ---------------------------------------------------------------------------------------------

namespace {
const EnumNames<ExportFormat> kExportFormatNames{
    "export format",
    {{"cpp", ExportFormat::Cpp}, {"python", ExportFormat::Python}, {"latex", ExportFormat::Latex},
     {"markdown", ExportFormat::Markdown}, {"text", ExportFormat::Text}, {"c++", ExportFormat::Cpp},
     {"hpp", ExportFormat::Cpp}, {"cxx", ExportFormat::Cpp}, {"py", ExportFormat::Python},
     {"tex", ExportFormat::Latex}, {"md", ExportFormat::Markdown}, {"txt", ExportFormat::Text}}};
}  // namespace

ExportFormat parseExportFormat(const std::string& name) { return kExportFormatNames.parse(name); }

std::string toString(ExportFormat format) { return kExportFormatNames.name(format); }

std::string exportNamespace(const std::string& task) {
  std::string out = "treward_reward";
  bool sep = true;  // a '_' is pending before the next alphanumeric character
  for (unsigned char c : task) {
    if (std::isalnum(c) && c < 0x80) {
      if (sep) out.push_back('_');
      out.push_back(static_cast<char>(c));
      sep = false;
    } else {
      sep = true;
    }
  }
  return out;
}

std::string exportCpp(const RewardModel& m, const std::string& ns_in) {
  const std::string ns = ns_in.empty() ? exportNamespace(m.task()) : ns_in;
  if (!validIdentifierPath(ns))
    throw std::invalid_argument("export: '" + ns + "' is not a valid C++ namespace");
  const Normalizer& n = m.normalizer();
  const int d = m.dim(), K = m.numTerms();
  const FactoredReward f = factorReward(m);
  std::ostringstream os;
  os << "// Transparent reward model exported by `treward export --format cpp`.\n"
     << "// task: " << commentText(m.task().empty() ? "(none)" : m.task()) << "   revision: " << m.revision()
     << "   state dimension: " << d << "   terms: " << K << "\n"
     << "//\n"
     << "//   R(s) = sum_k kWeights[k] * prod_j z[index_j]^power_j\n"
     << (n.clipped() ? "//   z[i] = (clip(s[i], kLow[i], kHigh[i]) - kOffset[i]) / kScale[i]\n"
                     : "//   z[i] = (s[i] - kOffset[i]) / kScale[i]\n")
     << "//   R = " << commentText(m.expression(4)) << "\n"
     << "//     = " << commentText(factoredExpression(f, m.stateNames(), 4)) << "   (factored)\n"
     << "//\n"
     << "// Self-contained (only <cstddef>; no treward, ROS or Eigen). The arithmetic is\n"
     << "// treward::core::RewardModel's step for step (bounded models: clip =\n"
     << "// std::min(std::max(s, low), high)), z = (s - offset) * (1 / scale), each monomial as\n"
     << "// the product of its factors in index order, the terms summed in order), and every\n"
     << "// constant has 17 significant digits, so the values are treward's up to floating-point\n"
     << "// contraction (FMA) by either compiler.\n"
     << "//\n"
     << stateTable(m, "// ") << "\n"
     << "#pragma once\n\n#include <cstddef>\n\n"
     << "namespace " << ns << " {\n\n"
     << "/// State dimension: reward() and term_values() read s[0] .. s[kStateDim - 1].\n"
     << "inline constexpr std::size_t kStateDim = " << d << ";\n"
     << "/// Number of terms: term_values() writes out[0] .. out[kNumTerms - 1].\n"
     << "inline constexpr std::size_t kNumTerms = " << K << ";\n"
     << "/// True if states are clipped to [kLow, kHigh] before normalising.\n"
     << "inline constexpr bool kClipped = " << (n.clipped() ? "true" : "false") << ";\n\n";
  os << "/// Name of each state dimension.\ninline constexpr const char* kStateNames[kStateDim] = {";
  for (int i = 0; i < d; ++i)
    os << (i ? "," : "") << "\n    " << cppString(m.stateNames()[static_cast<std::size_t>(i)]);
  os << "\n};\n";
  Eigen::VectorXd inv(d);
  for (int i = 0; i < d; ++i) inv[i] = 1.0 / n.scale()[i];  // as core::Normalizer's inv_scale_
  os << "/// Normalizer offset (state units).\ninline constexpr double kOffset[kStateDim] = "
     << vectorLiteral(n.offset(), "{", "};\n", "    ")
     << "/// Normalizer scale (state units, > 0).\ninline constexpr double kScale[kStateDim] = "
     << vectorLiteral(n.scale(), "{", "};\n", "    ")
     << "/// 1 / kScale (what the normalisation multiplies by).\n"
     << "inline constexpr double kInvScale[kStateDim] = " << vectorLiteral(inv, "{", "};\n", "    ");
  if (n.clipped())
    os << "/// Clip bounds (state units).\ninline constexpr double kLow[kStateDim] = "
       << vectorLiteral(n.low(), "{", "};\n", "    ")
       << "inline constexpr double kHigh[kStateDim] = " << vectorLiteral(n.high(), "{", "};\n", "    ");
  if (K > 0) {
    os << "/// Readable monomial of each term.\ninline constexpr const char* kTermExprs[kNumTerms] = {";
    for (int k = 0; k < K; ++k) os << (k ? "," : "") << "\n    " << cppString(m.termExpr(k));
    os << "\n};\n/// Weight of each term.\ninline constexpr double kWeights[kNumTerms] = "
       << vectorLiteral(m.weights(), "{", "};\n", "    ");
  }
  os << "\n/// Normalised state z (kStateDim values) of the raw state s (kStateDim values).\n"
     << "inline void normalize(const double* s, double* z) {\n"
     << "  for (std::size_t i = 0; i < kStateDim; ++i) {\n";
  if (n.clipped())
    os << "    const double lo = s[i] < kLow[i] ? kLow[i] : s[i];  // std::max(s, low)\n"
       << "    const double c = kHigh[i] < lo ? kHigh[i] : lo;      // std::min(., high)\n"
       << "    z[i] = (c - kOffset[i]) * kInvScale[i];\n";
  else
    os << "    z[i] = (s[i] - kOffset[i]) * kInvScale[i];\n";
  os << "  }\n}\n\n"
     << "/// Contribution weight_k * monomial_k(z(s)) of each term into out (kNumTerms values), as\n"
     << "/// treward's RewardModel::evaluateTerms() and the term_values of /reward; they sum to reward(s).\n"
     << "inline void term_values(const double* s, double* out) {\n";
  if (K == 0) {
    os << "  (void)s;\n  (void)out;\n}\n\n"
       << "/// R(s) of the raw state s (kStateDim values): no terms, always 0.\n"
       << "inline double reward(const double* s) {\n  (void)s;\n  return 0.0;\n}\n\n";
  } else {
    os << "  double z[kStateDim];\n  normalize(s, z);\n";
    for (int k = 0; k < K; ++k)
      os << "  out[" << k << "] = kWeights[" << k << "] * (" << product(m.monomials()[static_cast<std::size_t>(k)])
         << ");  // " << commentText(m.termExpr(k)) << "\n";
    os << "}\n\n"
       << "/// R(s) of the raw state s (kStateDim values): the term values summed in term order.\n"
       << "inline double reward(const double* s) {\n"
       << "  double t[kNumTerms];\n  term_values(s, t);\n  double r = 0.0;\n"
       << "  for (std::size_t k = 0; k < kNumTerms; ++k) r += t[k];\n  return r;\n}\n\n";
  }
  os << "}  // namespace " << ns << "\n";
  return os.str();
}

std::string exportPython(const RewardModel& m) {
  const Normalizer& n = m.normalizer();
  const int d = m.dim(), K = m.numTerms();
  const FactoredReward f = factorReward(m);
  std::ostringstream os;
  os << "# Transparent reward model exported by `treward export --format python`.\n"
     << "# task: " << commentText(m.task().empty() ? "(none)" : m.task()) << "   revision: " << m.revision()
     << "   state dimension: " << d << "   terms: " << K << "\n"
     << "#\n"
     << "#   R(s) = sum_k WEIGHTS[k] * prod_j z[index_j]^power_j\n"
     << (n.clipped() ? "#   z[i] = (clip(s[i], LOW[i], HIGH[i]) - OFFSET[i]) / SCALE[i]\n"
                     : "#   z[i] = (s[i] - OFFSET[i]) / SCALE[i]\n")
     << "#   R = " << commentText(m.expression(4)) << "\n"
     << "#     = " << commentText(factoredExpression(f, m.stateNames(), 4)) << "   (factored)\n"
     << "#\n"
     << stateTable(m, "# ") << "\n"
     << "\"\"\"Transparent reward model (treward export): reward(s), term_values(s) of a raw state s.\n\n"
     << "Standard library only; with numpy importable also reward_batch(states) and\n"
     << "term_values_batch(states) for an n x STATE_DIM array. The arithmetic is treward's\n"
     << "core::RewardModel step for step (clip, (s - offset) * (1 / scale), products in index\n"
     << "order, terms summed in order), with every constant exact to 17 digits.\n\"\"\"\n\n"
     << "TASK = " << pyString(m.task()) << "\n"
     << "REVISION = " << m.revision() << "\n"
     << "STATE_DIM = " << d << "\n"
     << "NUM_TERMS = " << K << "\n"
     << "STATE_NAMES = [";
  for (int i = 0; i < d; ++i)
    os << (i ? "," : "") << "\n    " << pyString(m.stateNames()[static_cast<std::size_t>(i)]);
  os << "\n]\nTERM_EXPRS = [";
  for (int k = 0; k < K; ++k) os << (k ? "," : "") << "\n    " << pyString(m.termExpr(k));
  os << (K ? "\n" : "") << "]\n";
  Eigen::VectorXd inv(d);
  for (int i = 0; i < d; ++i) inv[i] = 1.0 / n.scale()[i];
  os << "OFFSET = " << vectorLiteral(n.offset(), "[", "]\n", "    ")
     << "SCALE = " << vectorLiteral(n.scale(), "[", "]\n", "    ")
     << "INV_SCALE = " << vectorLiteral(inv, "[", "]\n", "    ");
  if (n.clipped())
    os << "LOW = " << vectorLiteral(n.low(), "[", "]\n", "    ")
       << "HIGH = " << vectorLiteral(n.high(), "[", "]\n", "    ");
  else
    os << "LOW = None  # no clipping\nHIGH = None\n";
  os << "WEIGHTS = " << vectorLiteral(m.weights(), "[", "]\n", "    ") << "\n\n";
  os << "def normalize(s):\n"
     << "    \"\"\"Normalised state z (list of STATE_DIM floats) of the raw state s.\"\"\"\n"
     << "    if len(s) != STATE_DIM:\n"
     << "        raise ValueError('state has %d values, expected %d' % (len(s), STATE_DIM))\n"
     << "    z = [0.0] * STATE_DIM\n"
     << "    for i in range(STATE_DIM):\n"
     << "        v = float(s[i])\n";
  if (n.clipped())
    os << "        if v < LOW[i]:  # std::max(s, low)\n"
       << "            v = LOW[i]\n"
       << "        if HIGH[i] < v:  # std::min(., high)\n"
       << "            v = HIGH[i]\n";
  os << "        z[i] = (v - OFFSET[i]) * INV_SCALE[i]\n"
     << "    return z\n\n\n"
     << "def term_values(s):\n"
     << "    \"\"\"Contribution WEIGHTS[k] * monomial_k(z(s)) of each term (list of NUM_TERMS floats).\"\"\"\n"
     << "    z = normalize(s)\n"
     << "    return [";
  for (int k = 0; k < K; ++k)
    os << "\n        WEIGHTS[" << k << "] * (" << product(m.monomials()[static_cast<std::size_t>(k)])
       << ")," << "  # " << commentText(m.termExpr(k));
  os << (K ? "\n    " : "") << "]\n\n\n"
     << "def reward(s):\n"
     << "    \"\"\"R(s) of the raw state s (STATE_DIM values): the term values summed in order.\"\"\"\n"
     << "    r = 0.0\n"
     << "    for t in term_values(s):\n"
     << "        r += t\n"
     << "    return r\n\n\n"
     << "try:\n"
     << "    import numpy as _np\n"
     << "except ImportError:\n"
     << "    _np = None\n"
     << "HAVE_NUMPY = _np is not None\n\n"
     << "if HAVE_NUMPY:\n"
     << "    def term_values_batch(states):\n"
     << "        \"\"\"Term values of many raw states: n x STATE_DIM in, n x NUM_TERMS array out.\"\"\"\n"
     << "        s = _np.array(states, dtype=float, ndmin=2)\n"
     << "        if s.ndim != 2 or s.shape[1] != STATE_DIM:\n"
     << "            raise ValueError('states have shape %s, expected (n, %d)' % (s.shape, STATE_DIM))\n";
  if (n.clipped())
    os << "        s = _np.where(s < _np.array(LOW), _np.array(LOW), s)\n"
       << "        s = _np.where(_np.array(HIGH) < s, _np.array(HIGH), s)\n";
  os << "        z = (s - _np.array(OFFSET)) * _np.array(INV_SCALE)\n"
     << "        out = _np.empty((s.shape[0], NUM_TERMS))\n";
  for (int k = 0; k < K; ++k) {
    std::string p;
    for (int fct : m.monomials()[static_cast<std::size_t>(k)].factors())
      p += (p.empty() ? "" : " * ") + ("z[:, " + std::to_string(fct) + "]");
    os << "        out[:, " << k << "] = WEIGHTS[" << k << "] * (" << p << ")\n";
  }
  os << "        return out\n\n"
     << "    def reward_batch(states):\n"
     << "        \"\"\"R of many raw states: n x STATE_DIM in, array of n out (terms summed in order).\"\"\"\n"
     << "        t = term_values_batch(states)\n"
     << "        r = _np.zeros(t.shape[0])\n"
     << "        for k in range(NUM_TERMS):\n"
     << "            r += t[:, k]\n"
     << "        return r\n";
  return os.str();
}

namespace {

std::string latexSymbol(const std::vector<std::string>& names, int i, bool symbols) {
  if (symbols) return "s_{" + std::to_string(i) + "}";
  return "\\mathrm{" + latexMath(names[static_cast<std::size_t>(i)]) + "}";
}

std::string latexMonomial(const Monomial& mono, const std::vector<std::string>& names, bool symbols) {
  std::string out;
  for (std::size_t j = 0; j < mono.index.size(); ++j) {
    if (j) out += "\\,";
    out += latexSymbol(names, mono.index[j], symbols);
    if (mono.power[j] > 1) out += "^{" + std::to_string(mono.power[j]) + "}";
  }
  return out;
}

// "1.59\,\mathrm{x}" with its sign: leading "-" or nothing when first, else "+ " / "- ".
std::string latexTerm(double w, const Monomial& rest, const std::vector<std::string>& names, bool symbols,
                      int precision, bool first) {
  std::string out = first ? (w < 0 ? "-" : "") : (w < 0 ? "- " : "+ ");
  out += latexNumber(std::abs(w), precision);
  if (!rest.index.empty()) out += "\\," + latexMonomial(rest, names, symbols);
  return out;
}

}  // namespace

std::string exportLatex(const RewardModel& m, const ExportOptions& o) {
  const int p = checkedPrecision(o.precision);
  const std::vector<std::string>& names = m.stateNames();
  const Normalizer& n = m.normalizer();
  const FactoredReward f = factorReward(m);
  constexpr int kTermsPerLine = 4;
  std::ostringstream os;
  if (o.latex_document)
    os << "\\documentclass{article}\n\\usepackage{amsmath}\n\\begin{document}\n\n";
  os << "% Transparent reward model exported by `treward export --format latex`"
     << (o.latex_document ? "" : " (needs \\usepackage{amsmath})") << ".\n"
     << "% task: " << commentText(m.task().empty() ? "(none)" : m.task()) << ", revision " << m.revision()
     << ", " << m.numTerms() << " terms; R = " << commentText(m.expression(p)) << "\n";
  // Flat form, kTermsPerLine terms per line.
  os << "\\begin{equation}\n\\begin{split}\nR(s) ={}& ";
  if (m.numTerms() == 0) os << "0";
  for (int k = 0; k < m.numTerms(); ++k) {
    if (k && k % kTermsPerLine == 0) os << "\\\\\n&";
    else if (k) os << " ";
    os << latexTerm(m.weights()[k], m.monomials()[static_cast<std::size_t>(k)], names, o.symbols, p, k == 0);
  }
  os << "\n\\end{split}\n\\end{equation}\n";
  // Factored form: each group on its own line(s), then the standalone terms, kTermsPerLine per line.
  if (!f.groups.empty()) {
    os << "Grouped by shared factors:\n\\begin{equation}\n\\begin{split}\nR(s) ={}& ";
    bool first = true;
    for (const FactorGroup& g : f.groups) {
      if (!first) os << "\\\\\n&+ ";
      os << "\\bigl(";
      for (std::size_t j = 0; j < g.terms.size(); ++j)  // long groups go on over lines
        os << (j == 0 ? "" : j % kTermsPerLine == 0 ? "\\\\\n&\\qquad " : " ")
           << latexTerm(g.terms[j].weight, g.terms[j].rest, names, o.symbols, p, j == 0);
      os << "\\bigr)\\," << latexSymbol(names, g.factor, o.symbols);
      first = false;
    }
    for (std::size_t j = 0; j < f.standalone.size(); ++j) {
      if (j % kTermsPerLine == 0) os << "\\\\\n&";
      else os << " ";
      os << latexTerm(f.standalone[j].weight, f.standalone[j].rest, names, o.symbols, p, false);
    }
    os << "\n\\end{split}\n\\end{equation}\n";
  }
  // Legend of the symbols used.
  std::set<int> used;
  for (const Monomial& mono : m.monomials())
    for (uint16_t i : mono.index) used.insert(i);
  os << "where the symbol of state dimension $i$ stands for its normalised value\n"
     << (n.clipped() ? "$(\\min(\\max(x_i, l_i), h_i) - o_i) / c_i$" : "$(x_i - o_i) / c_i$")
     << ", $x_i$ the raw value:\n"
     << "\\begin{center}\n\\begin{tabular}{rll" << (n.clipped() ? "rrrr" : "rr") << "}\n"
     << "$i$ & symbol & name & offset $o_i$ & scale $c_i$" << (n.clipped() ? " & low $l_i$ & high $h_i$" : "")
     << " \\\\\n\\hline\n";
  for (int i : used) {
    os << i << " & $" << latexSymbol(names, i, o.symbols) << "$ & \\texttt{"
       << latexText(names[static_cast<std::size_t>(i)]) << "} & $" << latexNumber(n.offset()[i], p) << "$ & $"
       << latexNumber(n.scale()[i], p) << "$";
    if (n.clipped())
      os << " & $" << latexNumber(n.low()[i], p) << "$ & $" << latexNumber(n.high()[i], p) << "$";
    os << " \\\\\n";
  }
  os << "\\end{tabular}\n\\end{center}\n";
  if (o.latex_document) os << "\n\\end{document}\n";
  return os.str();
}

std::string exportMarkdown(const RewardModel& m, const ExportOptions& o) {
  const int p = checkedPrecision(o.precision);
  const std::vector<std::string> names = displayNames(m, o.symbols);
  const Normalizer& n = m.normalizer();
  const FactoredReward f = factorReward(m);
  Eigen::VectorXd mean;
  if (o.demo_states) {
    const RowMatrixXd& s = *o.demo_states;
    if (s.rows() == 0) throw std::invalid_argument("export: no demo states");
    if (s.cols() != m.dim())
      throw std::invalid_argument("export: demo states have " + std::to_string(s.cols()) +
                                  " dimensions, the model " + std::to_string(m.dim()));
    Eigen::MatrixXd phi;
    m.featuresBatch(s, phi);
    mean = (phi.colwise().mean().transpose().array() * m.weights().array()).matrix();
  }
  std::string flat = "0";
  if (m.numTerms() > 0) {
    std::ostringstream e;
    e.precision(p);
    for (int k = 0; k < m.numTerms(); ++k) {
      const double w = m.weights()[k];
      e << (k == 0 ? (w < 0 ? "-" : "") : (w < 0 ? " - " : " + ")) << std::abs(w) << "*"
        << m.monomials()[static_cast<std::size_t>(k)].expr(names);
    }
    flat = e.str();
  }
  std::ostringstream os;
  os << "## Reward model " << mdCode(m.task().empty() ? "(no task)" : m.task()) << " (revision " << m.revision()
     << ", " << m.numTerms() << " terms)\n\n"
     << "R = " << mdCode(flat) << "\n\n"
     << "Factored: R = " << mdCode(factoredExpression(f, names, p)) << "\n\n"
     << "| term | weight | monomial |" << (o.demo_states ? " mean contribution on the demo |" : "") << "\n"
     << "|---:|---:|:---|" << (o.demo_states ? "---:|" : "") << "\n";
  for (int k = 0; k < m.numTerms(); ++k) {
    os << "| " << k << " | " << shortNumber(m.weights()[k], p) << " | "
       << mdCode(m.monomials()[static_cast<std::size_t>(k)].expr(names)) << " |";
    if (o.demo_states) os << " " << shortNumber(mean[k], p) << " |";
    os << "\n";
  }
  if (o.demo_states)
    os << "\nMean contribution: mean of weight * monomial(z(s)) over the " << o.demo_states->rows()
       << " states of " << (o.demo_label.empty() ? std::string("the demo") : mdCode(o.demo_label))
       << "; their sum, the mean reward, is " << shortNumber(mean.sum(), p) << ".\n";
  os << "\nState normalisation: z = "
     << (n.clipped() ? "(clip(s, low, high) - offset) / scale" : "(s - offset) / scale") << ".\n\n"
     << "| i | name |" << (o.symbols ? " state |" : "") << " offset | scale |" << (n.clipped() ? " low | high |" : "")
     << "\n|---:|:---|" << (o.symbols ? ":---|" : "") << "---:|---:|" << (n.clipped() ? "---:|---:|" : "") << "\n";
  for (int i = 0; i < m.dim(); ++i) {
    os << "| " << i << " | " << mdCode(names[static_cast<std::size_t>(i)]) << " |";
    if (o.symbols) os << " " << mdCode(m.stateNames()[static_cast<std::size_t>(i)]) << " |";
    os << " " << shortNumber(n.offset()[i], 6) << " | " << shortNumber(n.scale()[i], 6) << " |";
    if (n.clipped()) os << " " << shortNumber(n.low()[i], 6) << " | " << shortNumber(n.high()[i], 6) << " |";
    os << "\n";
  }
  return os.str();
}

std::string exportText(const RewardModel& m, const ExportOptions& o) {
  const int p = checkedPrecision(o.precision);
  return "R = " + factoredExpression(factorReward(m), displayNames(m, o.symbols), p) + "\n";
}

std::string exportReward(const RewardModel& m, ExportFormat format, const ExportOptions& o) {
  switch (format) {
    case ExportFormat::Cpp: return exportCpp(m, o.cpp_namespace);
    case ExportFormat::Python: return exportPython(m);
    case ExportFormat::Latex: return exportLatex(m, o);
    case ExportFormat::Markdown: return exportMarkdown(m, o);
    case ExportFormat::Text: return exportText(m, o);
  }
  throw std::invalid_argument("export: unknown format");
}

}  // namespace treward::io
