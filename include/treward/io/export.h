#pragma once
/// @file export.h
/// @brief Take a learned reward anywhere: generate a self-contained C++ header, a Python
///        module, LaTeX, Markdown or the factored text form of a RewardModel
///        (`treward export`, docs/export.md).
///
/// The C++ and Python code repeat core::RewardModel's arithmetic operation for operation: clip
/// as std::min(std::max(s, low), high) (bounded models only), z = (s - offset) * inv_scale
/// with inv_scale = 1 / scale (what core::Normalizer multiplies by), each monomial as the
/// left-to-right product of its sorted factor list (z0*z0*z11), term value = weight * monomial,
/// reward = the term values summed in term order from 0. Every constant is printed with 17
/// significant digits, so it reads back as the same double. Results therefore agree with
/// RewardModel::evaluate()/evaluateTerms() up to the floating-point contraction (FMA) a compiler
/// may apply on either side (a few ulp).
#include <string>

#include "treward/core/reward_model.h"
#include "treward/core/types.h"

namespace treward::io {

/// Output formats of exportReward().
enum class ExportFormat { Cpp, Python, Latex, Markdown, Text };

/// @brief Parse "cpp" (also "c++", "hpp") / "python" ("py") / "latex" ("tex") / "markdown"
///        ("md") / "text" ("txt"), case-insensitive.
/// @throw std::invalid_argument listing the accepted names.
ExportFormat parseExportFormat(const std::string& name);
/// Name as accepted by parseExportFormat() ("cpp", "python", ...).
std::string toString(ExportFormat format);

/// Options of exportReward(); each format reads the fields it documents.
struct ExportOptions {
  /// latex: s_{i} instead of \mathrm{name}; markdown/text: s<i> instead of the state names.
  bool symbols = false;
  /// latex/markdown/text: significant digits of the printed weights (1..17).
  int precision = 4;
  /// latex: a whole document (article + amsmath) instead of a fragment for \input.
  bool latex_document = false;
  /// cpp: the namespace; "" = exportNamespace(model.task()).
  std::string cpp_namespace;
  /// markdown: raw states (one per row, model.dim() columns) for the "mean contribution on the
  /// demo" column (mean over the rows of weight_k * monomial_k(z(s))); nullptr = no column.
  const RowMatrixXd* demo_states = nullptr;
  /// markdown: where demo_states came from, e.g. "demo.bag /half_cheetah/state".
  std::string demo_label;
};

/// @brief C++ namespace of the exported header: "treward_reward_" + @p task with every run of
///        characters other than [A-Za-z0-9] replaced by one '_' (no "__", no trailing '_'),
///        e.g. "half_cheetah" -> "treward_reward_half_cheetah"; "treward_reward" for an empty
///        task.
std::string exportNamespace(const std::string& task);

/// @brief One self-contained C++17 header (includes only <cstddef>): in namespace
///        @p ns ("" = exportNamespace(task)) constexpr kStateDim, kNumTerms, kClipped,
///        kStateNames, kOffset, kScale, kInvScale, (kLow, kHigh when clipped), kTermExprs,
///        kWeights; `void normalize(const double* s, double* z)`,
///        `void term_values(const double* s, double* out)` (out[k] = weight_k * monomial_k,
///        as RewardModel::evaluateTerms() and /reward's term_values) and
///        `double reward(const double* s)`; the state names as a comment table. Compiles with
///        -std=c++17 -Wall -Wextra -Werror -pedantic.
/// @throw std::invalid_argument if @p ns is not a valid identifier path (a::b).
std::string exportCpp(const core::RewardModel& model, const std::string& ns = "");

/// @brief One Python 3 module using only the standard library: STATE_NAMES, TERM_EXPRS,
///        OFFSET, SCALE, INV_SCALE, LOW/HIGH (None when not clipped), WEIGHTS, STATE_DIM,
///        NUM_TERMS, `normalize(s)`, `term_values(s)` (list), `reward(s)` (float); if numpy can
///        be imported also `term_values_batch(states)` (n x NUM_TERMS array) and
///        `reward_batch(states)` (n array). HAVE_NUMPY tells which.
std::string exportPython(const core::RewardModel& model);

/// @brief LaTeX: the reward as an equation (weights with options.precision significant
///        digits, names as \mathrm{name} with _ # $ % & { } ~ \ escaped, or s_{i} with
///        options.symbols), the factored form as a second equation, and a legend of the
///        symbols used (index, symbol, name, offset, scale, clip bounds). Needs amsmath
///        (equation + split); options.latex_document wraps it in a whole document.
std::string exportLatex(const core::RewardModel& model, const ExportOptions& options = {});

/// @brief Markdown: flat and factored expression, a table of the terms (index, weight,
///        monomial, and the mean contribution over options.demo_states when given) and a
///        table of the normalizer.
/// @throw std::invalid_argument if demo_states has another column count than model.dim() or
///        no rows.
std::string exportMarkdown(const core::RewardModel& model, const ExportOptions& options = {});

/// "R = <factored expression>\n" (factoredExpression() with options.precision digits).
std::string exportText(const core::RewardModel& model, const ExportOptions& options = {});

/// The export of @p model in @p format (one of the functions above).
std::string exportReward(const core::RewardModel& model, ExportFormat format,
                         const ExportOptions& options = {});

}  // namespace treward::io
