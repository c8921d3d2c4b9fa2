// treward train-expert: SAC on a task's ground-truth reward (offline, no roscore).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numeric>
#include <sstream>

#include "cli.h"
#include "treward/core/random.h"
#include "treward/io/files.h"
#include "treward/learn/policy_training.h"
#include "treward/learn/sac_trainer.h"
#include "treward/sim/robot.h"
#include "treward/sim/task.h"

namespace treward::cli {
namespace {

int run(int argc, char** argv) {
  const std::map<std::string, std::string> spec = {
      {"task", "half_cheetah | hopper | walker2d | ant, or a task file"},
      {"config", "task file with a robot: section (a robot of your own; instead of --task)"},
      {"steps", "env transitions (default 300000)"},
      {"out", "output directory"},
      {"seed", "seed (default 0)"},
      {"envs", "parallel envs (default 4)"},
      {"utd", "gradient updates per transition (default 1)"},
      {"learning-starts", "random-action transitions first (default 10000)"},
      {"batch", "batch size (default 256)"},
      {"lr", "learning rate (default 3e-4)"},
      {"threads", "SAC threads (default 1)"},
      {"snapshot", "also save the policy at this many steps, e.g. 40000 (non-expert)"},
      {"eval-episodes", "deterministic evaluation episodes at the end (default 10)"},
      {"checkpoint-every", "env steps between checkpoints, with the replay buffer (default 50000; 0 = off)"},
      {"resume", "continue from OUT/checkpoint (same settings; --steps may grow)"},
      {"chunk-steps", "train at most this many env steps in this call, checkpoint, exit (0 = all)"}};
  for (int i = 0; i < argc; ++i)
    if (std::string(argv[i]) == "--help") {
      std::printf("usage: treward train-expert --task T --steps N --out DIR [options]\n");
      for (const auto& kv : spec) std::printf("  --%-18s %s\n", kv.first.c_str(), kv.second.c_str());
      return 0;
    }
  Args a(argc, argv, 0, spec, {"resume"});
  learn::TrainConfig cfg;
  const sim::ResolvedTask resolved = sim::resolveTask(a.str("task", sim::kDefaultTask), a.str("config", ""));
  cfg.task = resolved.name;
  if (!resolved.robot->has_ground_truth)
    throw std::invalid_argument(cfg.task + ": the task file gives no robot.ground_truth reward, so there is no expert to "
                                "train; record demonstrations of the robot instead (docs/robots.md)");
  const long steps = a.integer("steps", 300000, 1, 1000000000000L);
  const std::string out = a.required("out");
  cfg.seed = a.seed("seed", 0);
  cfg.num_envs = static_cast<int>(a.integer("envs", 4, 1, 1024));
  cfg.updates_per_transition = a.number("utd", 1.0, 1e-6, 1000.0);
  cfg.learning_starts = a.integer("learning-starts", 10000, 0, 1000000000000L);
  cfg.sac.batch_size = static_cast<int>(a.integer("batch", 256, 1, 1000000));
  cfg.sac.lr = a.number("lr", 3e-4, 1e-12, 1.0);
  cfg.sac.threads = static_cast<int>(a.integer("threads", 1, 1, 1024));
  const long snapshot = a.integer("snapshot", 0, 0, 1000000000000L);
  const int eval_eps = static_cast<int>(a.integer("eval-episodes", 10, 0, 1000000));
  const long ckpt_every = a.integer("checkpoint-every", 50000, 0, 1000000000000L);
  const bool resume = a.flag("resume");
  const long chunk = a.integer("chunk-steps", 0, 0, 1000000000000L);
  if (steps <= 0) throw std::invalid_argument("--steps must be > 0");
  if (chunk < 0) throw std::invalid_argument("--chunk-steps must be >= 0");
  if (chunk > 0 && ckpt_every <= 0)
    throw std::invalid_argument("--chunk-steps needs checkpoints (--checkpoint-every > 0) to resume from");
  io::makeDirectories(out);

  // What a resume must share with the run it continues (steps may grow, threads may change).
  std::ostringstream settings;
  settings.precision(17);
  settings << "task: " << cfg.task << "\nseed: " << cfg.seed << "\nenvs: " << cfg.num_envs
           << "\nutd: " << cfg.updates_per_transition << "\nlearning_starts: " << cfg.learning_starts
           << "\nbatch: " << cfg.sac.batch_size << "\nlr: " << cfg.sac.lr << "\nsnapshot: " << snapshot
           << "\ncheckpoint_every: " << ckpt_every << "\n";
  const std::string settings_path = out + "/train_expert_settings.yaml";
  const std::string ckpt = out + "/checkpoint";
  learn::SacTrainer trainer(cfg);
  if (resume && std::filesystem::exists(ckpt)) {
    const std::string saved = std::filesystem::exists(settings_path) ? io::readFile(settings_path) : "";
    if (saved != settings.str()) {
      std::istringstream want(settings.str()), have(saved);
      std::string w, h;
      while (std::getline(want, w)) {
        std::getline(have, h);
        if (w != h)
          throw std::runtime_error(out + ": --resume with other settings than the checkpoint's (" +
                                   (h.empty() ? "no " + settings_path : "'" + h + "'") + " vs now '" +
                                   w + "'); use the original options or a new --out");
      }
    }
    trainer.loadCheckpoint(ckpt, true);
    std::printf("[train-expert] resumed %s at %ld env steps\n", ckpt.c_str(), trainer.envSteps());
  } else {
    if (!resume && std::filesystem::exists(ckpt))
      throw std::runtime_error(out + " holds a checkpoint: pass --resume to continue it, or use a new --out");
    io::writeFileAtomic(settings_path, settings.str());
  }
  const long start = trainer.envSteps();
  const long stop_at = chunk > 0 ? std::min(steps, start + chunk) : steps;
  std::printf("[train-expert] task %s, %ld steps (this call to %ld), %d envs, batch %d, utd %.2f, out %s\n",
              cfg.task.c_str(), steps, stop_at, cfg.num_envs, cfg.sac.batch_size,
              cfg.updates_per_transition, out.c_str());
  std::fflush(stdout);
  const auto progress = [&](const learn::TrainProgress& p) {
    std::printf("%s\n", trainProgressLine("train-expert " + cfg.task, p, steps, false).c_str());
    std::fflush(stdout);
  };
  // Train in chunks so that snapshots and checkpoints land on the requested step counts; marks
  // a resumed run already passed are not redone.
  std::vector<long> marks;
  if (snapshot > 0) marks.push_back(snapshot);
  if (ckpt_every > 0)
    for (long s = ckpt_every; s < steps; s += ckpt_every) marks.push_back(s);
  if (stop_at < steps) marks.push_back(stop_at);
  marks.erase(std::remove_if(marks.begin(), marks.end(), [&](long m) { return m <= start || m > stop_at; }),
              marks.end());
  learn::trainToMarks(trainer, stop_at, marks, [&](long m) {
    if (m == snapshot) {
      trainer.sac().savePolicy(out + "/policy_" + std::to_string(snapshot) + ".bin");
      std::printf("[train-expert] saved snapshot policy at %ld steps\n", snapshot);
    }
    if (ckpt_every > 0 && (m % ckpt_every == 0 || m == stop_at)) {
      trainer.saveCheckpoint(ckpt, true);
      trainer.removeUnlistedBufferFiles();  // the trainer file, written last, names the buffer's files
      trainer.sac().savePolicy(out + "/policy.bin");  // latest policy, usable mid-run
    }
    io::writeFileAtomic(out + "/learning_curve.csv", learn::learningCurveCsv(trainer.episodes(), false));
  }, progress, 15.0);
  if (trainer.envSteps() < steps) {
    std::printf("[train-expert] chunk done at %ld of %ld env steps (checkpoint %s); continue with the "
                "same command and --resume\n", trainer.envSteps(), steps, ckpt.c_str());
    return 0;
  }
  trainer.sac().savePolicy(out + "/policy.bin");

  // Deterministic evaluation from random initial states.
  const learn::PolicyEvaluation ev = learn::evaluateDeterministic(trainer, eval_eps, core::streams::kPolicyEvaluation.derive(cfg.seed));
  std::ostringstream os;
  os << "task: " << cfg.task << "\nenv_steps: " << trainer.envSteps() << "\nupdates: "
     << trainer.sac().updates() << "\neval_episodes: " << ev.returns.size()
     << "\nreturn_mean: " << ev.mean << "\nreturn_std: " << ev.std << "\nreturns: [";
  for (std::size_t i = 0; i < ev.returns.size(); ++i) os << (i ? ", " : "") << ev.returns[i];
  os << "]\n";
  io::writeFileAtomic(out + "/eval.yaml", os.str());
  std::printf("[train-expert] done: %ld steps; deterministic return over %zu episodes: %.1f +- %.1f\n"
              "[train-expert] wrote %s/policy.bin, learning_curve.csv, eval.yaml\n",
              trainer.envSteps(), ev.returns.size(), ev.mean, ev.std, out.c_str());
  return 0;
}

const Register reg({"train-expert", "train SAC on a task's ground-truth reward", run});

}  // namespace
}  // namespace treward::cli
