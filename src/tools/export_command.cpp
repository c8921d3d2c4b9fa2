// treward export: take a learned reward anywhere — a self-contained C++ header, a Python module,
// LaTeX, Markdown or the factored text form (io::exportReward(), docs/export.md). Offline, no
// roscore; the Markdown "mean contribution on the demo" column reads a bag
// (rosio::readTrajectories()).
#include <cstdio>

#include "cli.h"
#include "treward/io/export.h"
#include "treward/io/files.h"
#include "treward/io/reward_model_file.h"
#include "treward/ros/bag_reader.h"
#include "treward/ros/selection_pipeline.h"

namespace treward::cli {
namespace {

int run(int argc, char** argv) {
  const std::map<std::string, std::string> spec = {
      {"reward", "reward model YAML to read (required)"},
      {"format", "cpp | python | latex | markdown | text (required)"},
      {"out", "file to write (atomic; default: standard output)"},
      {"precision", "latex/markdown/text: significant digits of the weights (default 4)"},
      {"namespace", "cpp: namespace (default treward_reward_<task>)"},
      {"bag", "markdown: demo bag for the 'mean contribution on the demo' column"},
      {"topic", "markdown: state topic of --bag (default /<task>/state or the bag's only "
                "treward/State topic)"}};
  const std::vector<std::string> flags = {"symbols", "standalone"};
  for (int i = 0; i < argc; ++i)
    if (std::string(argv[i]) == "--help") {
      std::printf(
          "usage: treward export --reward R.yaml --format cpp|python|latex|markdown|text [--out FILE]\n"
          "                      [--symbols] [--precision N] [--standalone] [--namespace NS]\n"
          "                      [--bag B [--topic T]]\n");
      for (const auto& kv : spec) std::printf("  --%-11s %s\n", kv.first.c_str(), kv.second.c_str());
      std::printf(
          "  --%-11s %s\n  --%-11s %s\n"
          "Formats:\n"
          "  cpp       one header, only <cstddef>: reward(s), term_values(s, out), kStateDim, ...\n"
          "  python    one module, standard library (numpy optional: reward_batch): reward(s), term_values(s)\n"
          "  latex     the reward as an equation, the factored form and a legend of the symbols\n"
          "  markdown  table of the terms (with --bag: mean contribution on the demo) and the normalizer\n"
          "  text      the factored readable form, e.g. R = (1.59 - 0.03*rootz) * rootx_vel - 1.24*rootz_vel^2\n",
          "symbols", "latex: s_{i} instead of \\mathrm{name}; markdown/text: s<i> instead of names",
          "standalone", "latex: a whole document (article + amsmath) instead of a fragment");
      return 0;
    }
  Args a(argc, argv, 0, spec, flags);
  const std::string in = a.required("reward");
  const io::ExportFormat format = io::parseExportFormat(a.required("format"));
  const core::RewardModel model = io::loadRewardModelYaml(in);
  io::ExportOptions opt;
  opt.symbols = a.flag("symbols");
  opt.latex_document = a.flag("standalone");
  opt.precision = static_cast<int>(a.integer("precision", 4, 1, 17));
  opt.cpp_namespace = a.str("namespace", "");
  if (a.has("topic") && !a.has("bag")) throw std::invalid_argument("--topic needs --bag");
  RowMatrixXd demo;
  if (a.has("bag")) {
    if (format != io::ExportFormat::Markdown)
      throw std::invalid_argument("--bag is only used by --format markdown");
    const std::string bag = a.required("bag");
    std::string topic = a.str("topic", "");
    if (topic.empty()) {  // the selection's default topic (needs >= 3 trajectories)
      rosio::DemoSource src;
      src.bag = bag;
      src.task = model.task();
      src.non_expert_topic = "none";
      const rosio::Demos d = rosio::loadDemos(src);
      topic = d.expert.topic;
      demo = stackTrajectories(d.expert.trajectories);
    } else {
      rosio::BagReadOptions ro;
      ro.topic = topic;
      demo = stackTrajectories(rosio::readTrajectories(bag, ro).trajectories);
    }
    if (demo.cols() != model.dim())
      throw std::invalid_argument(bag + " " + topic + ": states have " + std::to_string(demo.cols()) +
                                  " dimensions but " + in + " has " + std::to_string(model.dim()));
    opt.demo_states = &demo;
    opt.demo_label = bag + " " + topic;
  }
  const std::string text = io::exportReward(model, format, opt);
  if (a.has("out")) {
    const std::string out = a.required("out");
    io::writeFileAtomic(out, text);
    std::fprintf(stderr, "[export] %s -> %s (%s, %d terms)\n", in.c_str(), out.c_str(),
                 io::toString(format).c_str(), model.numTerms());
  } else {
    std::fwrite(text.data(), 1, text.size(), stdout);
  }
  return 0;
}

const Register reg({"export", "reward YAML -> C++ header, Python module, LaTeX, Markdown or factored text",
                    run});

}  // namespace
}  // namespace treward::cli
