// treward record-demo: run a policy from random initial states and write a rosbag of
// treward/State (+ tf, + episode returns), for expert and non-expert policies.
#include <cstdio>
#include <memory>
#include <random>

#include <rosbag/bag.h>
#include <tf2_msgs/TFMessage.h>
#include <treward/EpisodeReturn.h>
#include <treward/State.h>

#include "cli.h"
#include "treward/core/random.h"
#include "treward/rl/policy.h"
#include "treward/ros/body_transforms.h"
#include "treward/sim/task.h"

namespace treward::cli {
namespace {

struct Recorder {
  rosbag::Bag& bag;
  sim::Task& task;
  std::string prefix;
  int tf_episodes;
  double t0;  // sim-time origin of the next episode
  std::vector<std::string> frames;
};

struct EpisodeResult {
  double ret;      // ground-truth return
  uint32_t steps;  // states written
};

// One episode of policy p.
EpisodeResult recordEpisode(Recorder& r, const rl::Policy& p, uint32_t episode, uint64_t seed,
                            const std::string& state_topic, const std::string& return_topic,
                            bool with_tf, std::mt19937_64* sampler) {
  const int od = r.task.obsDim(), ad = r.task.actDim();
  std::vector<double> obs(od), act(ad);
  r.task.reset(seed, obs.data());
  treward::State st;
  st.episode = episode;
  st.data.resize(od);
  tf2_msgs::TFMessage tfm;
  double ret = 0;
  bool terminated = false;
  uint32_t step = 0;
  const double dt = r.task.dt();
  while (true) {
    const ros::Time stamp(r.t0 + step * dt);
    st.header.stamp = stamp;
    st.header.seq = step;
    st.step = step;
    std::copy(obs.begin(), obs.end(), st.data.begin());
    r.bag.write(state_topic, stamp, st);
    if (with_tf) {
      rosio::bodyTransforms(r.task.model(), r.task.data(), r.frames, stamp, tfm.transforms);
      r.bag.write("/tf", stamp, tfm);
    }
    if (sampler)
      p.sample(obs.data(), act.data(), *sampler);  // stochastic policy (SB3 predict's default)
    else
      p.act(obs.data(), act.data());
    const sim::StepInfo inf = r.task.step(act.data(), obs.data());
    ret += inf.reward;
    ++step;
    if (inf.terminated || inf.truncated) {
      terminated = inf.terminated;
      break;
    }
  }
  treward::EpisodeReturn er;
  er.header.stamp = ros::Time(r.t0 + (step - 1) * dt);
  er.episode = episode;
  er.steps = step;
  er.ground_truth_return = ret;
  er.terminated = terminated;
  r.bag.write(return_topic, er.header.stamp, er);
  r.t0 += step * dt + 1.0;  // 1 s gap between episodes (lets time-gap splitting work too)
  return {ret, step};
}

int run(int argc, char** argv) {
  const std::map<std::string, std::string> spec = {
      {"task", "task name"},
      {"policy", "expert policy file"},
      {"episodes", "expert episodes (default 100)"},
      {"non-expert-policy", "non-expert policy file (optional)"},
      {"non-expert-episodes", "non-expert episodes (default 20)"},
      {"out", "bag to write"},
      {"seed", "seed of the first episode's reset (default 1000)"},
      {"tf-episodes", "expert episodes that also get /tf (default 2; tf is large)"},
      {"compression", "bz2 (default) | lz4 | none"},
      {"actions", "stochastic (default: sample the SAC policy, as SB3's predict does) | deterministic"}};
  const std::vector<std::string> flags = {"no-terminate-when-unhealthy"};
  for (int i = 0; i < argc; ++i)
    if (std::string(argv[i]) == "--help") {
      std::printf("usage: treward record-demo --task T --policy P --out B.bag [options]\n");
      for (const auto& kv : spec) std::printf("  --%-20s %s\n", kv.first.c_str(), kv.second.c_str());
      std::printf("  --%-20s %s\n", "no-terminate-when-unhealthy",
                  "every episode runs its full length (the authors' demos: fixed-length "
                  "trajectories); default: Gymnasium's health rule ends it");
      return 0;
    }
  Args a(argc, argv, 0, spec, flags);
  const std::string task_name = a.required("task"), out = a.required("out");
  const rl::Policy expert = rl::Policy::load(a.required("policy"));
  std::unique_ptr<rl::Policy> non_expert;
  if (a.has("non-expert-policy"))
    non_expert = std::make_unique<rl::Policy>(rl::Policy::load(a.required("non-expert-policy")));
  const long n_exp = a.integer("episodes", 100, 0, 10000000), n_non = a.integer("non-expert-episodes", 20, 0, 10000000);
  const uint64_t seed = a.seed("seed", 1000);
  auto task = sim::Task::make(task_name);
  if (a.flag("no-terminate-when-unhealthy")) task->setTerminateWhenUnhealthy(false);
  if (expert.obsDim() != task->obsDim() || expert.actDim() != task->actDim())
    throw std::invalid_argument("policy has obs/act " + std::to_string(expert.obsDim()) + "/" +
                                std::to_string(expert.actDim()) + ", task " + task_name + " has " +
                                std::to_string(task->obsDim()) + "/" + std::to_string(task->actDim()));
  const std::string tmp = out + ".partial";
  rosbag::Bag bag;
  bag.open(tmp, rosbag::bagmode::Write);
  const std::string comp = a.str("compression", "bz2");
  if (comp == "bz2")
    bag.setCompression(rosbag::compression::BZ2);
  else if (comp == "lz4")
    bag.setCompression(rosbag::compression::LZ4);
  else if (comp != "none")
    throw std::invalid_argument("--compression must be bz2, lz4 or none");
  const std::string actions = a.str("actions", "stochastic");
  if (actions != "stochastic" && actions != "deterministic")
    throw std::invalid_argument("--actions must be stochastic or deterministic");
  std::mt19937_64 sampler(core::streams::kDemoActions.derive(seed));
  std::mt19937_64* samp = actions == "stochastic" ? &sampler : nullptr;
  Recorder rec{bag, *task, "/" + task_name, static_cast<int>(a.integer("tf-episodes", 2, 0, 10000000)), 1.0,
               rosio::bodyFrameNames(task->model())};
  double sum = 0;
  for (long e = 0; e < n_exp; ++e) {
    const EpisodeResult r = recordEpisode(rec, expert, static_cast<uint32_t>(e), core::streams::kDemoExpertReset.derive(seed, static_cast<uint64_t>(e)),
                                          rec.prefix + "/state", rec.prefix + "/episode_return",
                                          e < rec.tf_episodes, samp);
    sum += r.ret;
    std::printf("[record-demo] expert episode %ld/%ld return %.1f, %u steps\n", e + 1, n_exp, r.ret,
                r.steps);
    std::fflush(stdout);
  }
  double sum_non = 0;
  if (non_expert) {
    for (long e = 0; e < n_non; ++e) {
      const EpisodeResult r = recordEpisode(rec, *non_expert, static_cast<uint32_t>(e),
                                            core::streams::kDemoNonExpertReset.derive(seed, static_cast<uint64_t>(e)), rec.prefix + "/non_expert_state",
                                            rec.prefix + "/non_expert_episode_return", false, samp);
      sum_non += r.ret;
      std::printf("[record-demo] non-expert episode %ld/%ld return %.1f, %u steps\n", e + 1, n_non,
                  r.ret, r.steps);
    }
  }
  bag.close();
  if (std::rename(tmp.c_str(), out.c_str()) != 0)
    throw std::runtime_error("cannot rename " + tmp + " to " + out);
  std::printf("[record-demo] wrote %s: %ld expert episodes (mean return %.1f)", out.c_str(), n_exp,
              n_exp ? sum / n_exp : 0.0);
  if (non_expert) std::printf(", %ld non-expert (mean return %.1f)", n_non, n_non ? sum_non / n_non : 0.0);
  std::printf("\n");
  return 0;
}

const Register reg({"record-demo", "record a policy's episodes into a rosbag of treward/State", run});

}  // namespace
}  // namespace treward::cli
