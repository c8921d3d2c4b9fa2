// treward amend: change one term's weight of a reward YAML offline, with the same all-or-nothing
// core::RewardModel::amend() that the reward_server's ~amend_weights service uses.
#include <cctype>
#include <cstdio>

#include "cli.h"
#include "treward/core/reward_model.h"
#include "treward/io/reward_model_file.h"

namespace treward::cli {
namespace {

bool isIndex(const std::string& s) {
  if (s.empty() || s.size() > 9) return false;
  for (char c : s)
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  return true;
}

int run(int argc, char** argv) {
  const std::map<std::string, std::string> spec = {
      {"reward", "reward model YAML to read (required)"},
      {"term", "the term: its expression as printed (e.g. rootx_vel, rooty*bthigh_vel) or its "
               "0-based index (required)"},
      {"scale", "multiply the term's weight by F"},
      {"weight", "set the term's weight to W"},
      {"out", "reward YAML to write (required; may equal --reward)"}};
  for (int i = 0; i < argc; ++i)
    if (std::string(argv[i]) == "--help") {
      std::printf(
          "usage: treward amend --reward R.yaml --term EXPR|INDEX (--scale F | --weight W) "
          "--out OUT.yaml\n");
      for (const auto& kv : spec) std::printf("  --%-8s %s\n", kv.first.c_str(), kv.second.c_str());
      std::printf(
          "The model's revision goes up by one. Online twin (reward_server node, same rules):\n"
          "  rosservice call /reward_server/amend_weights \"{index: [], expr: ['rootx_vel'], "
          "weight: [], scale: [2.0]}\"\n"
          "  rosservice call /reward_server/amend_weights \"{index: [3], expr: [], weight: [0.0], "
          "scale: []}\"\n");
      return 0;
    }
  Args a(argc, argv, 0, spec);
  const std::string in = a.required("reward"), out = a.required("out");
  const std::string term = a.required("term");
  if (a.has("scale") == a.has("weight"))
    throw std::invalid_argument("give --scale F or --weight W (exactly one)");
  core::RewardModel model = io::loadRewardModelYaml(in);
  core::Amendment req;
  if (isIndex(term)) {
    if (std::stoul(term) >= static_cast<unsigned long>(model.numTerms()))  // isIndex: <= 9 digits
      throw std::invalid_argument("--term " + term + ": the model has " + std::to_string(model.numTerms()) +
                                  " terms (give an index below that, or the term's monomial)");
    req.index = {static_cast<uint32_t>(std::stoul(term))};
  }
  else
    req.expr = {term};
  if (a.has("scale"))
    req.scale = {a.number("scale", 1.0)};
  else
    req.weight = {a.number("weight", 0.0)};
  const std::string before = model.expression(6);
  std::string what;
  try {
    what = model.amend(req);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(in + ": --term " + term + ": " + e.what());
  }
  model.setRevision(model.revision() + 1);
  io::saveRewardModelYaml(model, out);
  std::printf("[amend] %s\n[amend] old: R = %s\n[amend] new: R = %s\n[amend] wrote %s (revision %u)\n",
              what.c_str(), before.c_str(), model.expression(6).c_str(), out.c_str(),
              model.revision());
  return 0;
}

const Register reg({"amend", "change one term's weight of a reward YAML (offline amend_weights)",
                    run});

}  // namespace
}  // namespace treward::cli
