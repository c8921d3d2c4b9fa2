// bench_irl: the whole IRL iteration of `treward learn` (SAC training, the learner's rollouts,
// the reward step, the run directory's files and checkpoint), timed by phase.
//
//   bench_irl --task T --bag B --selection S [--profile standard] [--steps 5000]
//             [--iterations 3] [--utd 0.5,1] [--threads 1,2] [--precision fp32[,bf16]]
//
// For each updates-per-env-step value (--utd) and SAC thread count (--threads), one IRL learner
// is built exactly as `treward learn --selection S` builds it (the profile, the task file, the
// selection's model), with --steps env steps per iteration. Its first iteration is a warm-up
// (it fills the replay buffer to the learning start); the next --iterations are timed. Reported:
// env steps and SAC updates per wall second, each phase's share of the wall time (SAC updates;
// the rest of SAC training: acting, env steps, rewards, buffer; the rollouts for mu_a; the
// reward step; writing the run directory and checkpoint), and the updates' GFLOP/s as a
// fraction of this machine's measured fp32 GEMM peak (bench_util.h). The last line printed is
// one JSON object (bench/README.md).
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench_util.h"
#include "treward/io/package_paths.h"
#include "treward/io/selection_file.h"
#include "treward/io/selection_run.h"
#include "treward/io/task_file.h"
#include "treward/learn/irl.h"
#include "treward/learn/learning_job.h"
#include "treward/rl/sac.h"
#include "treward/ros/selection_pipeline.h"
#include "treward/sim/vec_env.h"

namespace fs = std::filesystem;
using namespace treward;         // NOLINT: a benchmark's main
using namespace treward::bench;  // NOLINT

namespace {

std::vector<double> numbers(const std::string& s) {
  std::vector<double> v;
  std::size_t i = 0;
  while (i < s.size()) {
    const std::size_t j = s.find(',', i);
    v.push_back(std::stod(s.substr(i, j == std::string::npos ? std::string::npos : j - i)));
    if (j == std::string::npos) break;
    i = j + 1;
  }
  return v;
}

struct Phases {
  double wall = 0, updates = 0, env = 0, rollouts = 0, learner = 0, write = 0;
  long env_steps = 0, updates_n = 0;
};

}  // namespace

int main(int argc, char** argv) {
  std::string task, bag, selection, profile = "standard";
  long steps = 5000;
  int iterations = 3;
  std::vector<double> utds = {0.5, 1.0}, threads = {1, 2};
  std::vector<std::string> precisions = {"fp32"};
  for (int i = 1; i < argc; ++i) {
    const std::string k = argv[i];
    const auto val = [&]() -> std::string {
      if (i + 1 >= argc) throw std::invalid_argument(k + " needs a value");
      return argv[++i];
    };
    if (k == "--task") task = val();
    else if (k == "--bag") bag = val();
    else if (k == "--selection") selection = val();
    else if (k == "--profile") profile = val();
    else if (k == "--steps") steps = std::stol(val());
    else if (k == "--iterations") iterations = std::stoi(val());
    else if (k == "--utd") utds = numbers(val());
    else if (k == "--threads") threads = numbers(val());
    else if (k == "--precision") {
      precisions.clear();
      std::string v = val() + ",";
      for (std::size_t p = 0, q; (q = v.find(',', p)) != std::string::npos; p = q + 1)
        if (q > p) precisions.push_back(v.substr(p, q - p));
    }
    else {
      std::fprintf(stderr, "usage: bench_irl --task T --bag B --selection S [--profile P] [--steps N] "
                           "[--iterations N] [--utd 0.5,1] [--threads 1,2] [--precision fp32,bf16]\n");
      return 2;
    }
  }
  if (task.empty() || bag.empty() || selection.empty()) {
    std::fprintf(stderr, "bench_irl: --task, --bag and --selection are required\n");
    return 2;
  }
  const std::string profile_file = io::findProfile(profile);
  const sim::ResolvedTask resolved = sim::resolveTask(task, "");
  const io::SelectionRecord sel = io::loadSelectionYaml(selection);
  rosio::DemoSource src;
  src.bag = bag;
  src.task = task;
  src.robot = resolved.robot;
  const std::vector<StateTrajectory> expert = rosio::loadExpertTrajectories(src);
  const learn::RunConfig base =
      learn::configForSelection(learn::RunConfig::fromFile(profile_file, task, resolved.settings.get()), sel);

  rl::SacConfig probe = base.train.sac;
  {
    sim::VecEnv env(task, 1, {}, 1);
    probe.obs_dim = env.obsDim();
    probe.act_dim = env.actDim();
  }
  const double flops = rl::Sac(probe).flopsPerUpdate();
  const double peak = gemmPeak(6);
  const double la = loadAverage();
  std::printf("bench_irl: %s, %ld env steps per iteration, %d timed iterations after a warm-up, profile %s; "
              "%.3f GFLOP per update; fp32 GEMM peak %.1f GFLOP/s (1 thread); load %.2f\n",
              task.c_str(), steps, iterations, profile.c_str(), flops * 1e-9, peak, la);
  std::string json = "{\"bench\":\"irl\",\"task\":\"" + task + "\",\"steps_per_iteration\":" + std::to_string(steps) +
                     ",\"gflop_per_update\":" + fmt(flops * 1e-9, 4) + ",\"gemm_peak_gflops\":" + fmt(peak, 1) +
                     ",\"load_avg_1min\":" + fmt(la, 2);
  for (const std::string& prec : precisions) {
  if (prec != "fp32" && prec != "bf16") throw std::invalid_argument("--precision: fp32 or bf16, not " + prec);
  for (double utd : utds) {
    for (double th : threads) {
      learn::RunConfig cfg = base;
      cfg.train.sac.precision = prec == "bf16" ? rl::gemm::Precision::Bf16 : rl::gemm::Precision::Fp32;
      cfg.iterations = 1 + iterations;
      cfg.sac_steps_first = steps;
      cfg.sac_steps_per_iteration = steps;
      cfg.train.learning_starts = std::min(cfg.train.learning_starts, steps);
      cfg.train.updates_per_transition = utd;
      cfg.train.sac.threads = static_cast<int>(th);
      const std::string dir = (fs::temp_directory_path() / ("treward_bench_irl_" + std::to_string(getpid()))).string();
      fs::remove_all(dir);
      Phases p;
      {
        learn::IrlLearner learner(cfg, learn::irlInputsFromSelection(sel, expert), dir);
        learner.runIteration(nullptr);  // warm-up: the replay buffer reaches the learning start
        for (int it = 0; it < iterations; ++it) {
          const auto t0 = Clock::now();
          const learn::IterationRecord r = learner.runIteration(nullptr);
          const double wall = seconds(t0, Clock::now());
          p.wall += wall;
          p.updates += r.wall_s_updates;
          p.env += r.wall_s_env;
          p.rollouts += r.wall_s_rollouts;
          p.learner += r.wall_s_learner;
          p.write += wall - r.wall_s_iteration;
          p.env_steps += r.env_steps_iteration;
          p.updates_n += r.updates_iteration;
        }
      }
      fs::remove_all(dir);
      const double ups = p.updates > 0 ? p.updates_n / p.updates : 0;
      // against the precision's peak: bf16's is twice fp32's (vdpbf16ps, bench/README.md)
      const double prec_peak = (prec == "bf16" ? 2.0 : 1.0) * peak;
      const double pct = 100.0 * ups * flops * 1e-9 / (prec_peak * std::min(th, 2.0));
      // the whole run: the updates' work over the wall time of the iterations (env steps,
      // rollouts, the reward step and the files included), against the machine's roof: bf16
      // on both cores (2 x the measured fp32 peak per core, bench/README.md)
      const double run_gflops = p.wall > 0 ? p.updates_n * flops * 1e-9 / p.wall : 0;
      const double roof = 2.0 * peak * 2.0;
      const std::string key = "utd" + fmt(utd, 2) + "_t" + std::to_string(static_cast<int>(th)) +
                              (prec == "fp32" ? "" : "_" + prec);
      const auto share = [&](double x) { return 100.0 * x / p.wall; };
      std::printf("[%s, utd %.2f, %d thread(s)] %.0f env steps/s, %.0f updates/s in the updates (%.0f%% of %s%.0f "
                  "GFLOP/s); wall %.1f s: updates %.0f%%, env steps %.0f%%, rollouts %.0f%%, reward step %.0f%%, "
                  "files %.0f%%\n",
                  prec.c_str(), utd, static_cast<int>(th), p.env_steps / p.wall, ups, pct, th > 1 ? "2 x " : "", prec_peak,
                  p.wall,
                  share(p.updates), share(p.env), share(p.rollouts), share(p.learner), share(p.write));
      std::fflush(stdout);
      std::printf("[%s, utd %.2f, %d thread(s)] whole run: %.1f GFLOP/s, %.1f%% of the two-core bf16 roof (%.0f GFLOP/s)\n",
                  prec.c_str(), utd, static_cast<int>(th), run_gflops, 100.0 * run_gflops / roof, roof);
      json += ",\"" + key + "_env_steps_per_s\":" + fmt(p.env_steps / p.wall, 1) + ",\"" + key +
              "_updates_per_s\":" + fmt(ups, 1) + ",\"" + key + "_pct_gemm_peak\":" + fmt(pct, 1) + ",\"" + key +
              "_run_gflops\":" + fmt(run_gflops, 2) + ",\"" + key + "_pct_bf16_roof_2t\":" + fmt(100.0 * run_gflops / roof, 1);
      for (const auto& [name, x] : std::vector<std::pair<std::string, double>>{
               {"updates", p.updates}, {"env", p.env}, {"rollouts", p.rollouts}, {"reward_step", p.learner},
               {"files", p.write}})
        json += ",\"" + key + "_share_" + name + "\":" + fmt(share(x) / 100.0, 3);
    }
  }
  }
  std::printf("%s}\n", json.c_str());
  return 0;
}
