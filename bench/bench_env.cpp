/// @file bench_env.cpp
/// @brief Env step throughput: Task::step vs raw mj_step x frame_skip on the same model and the
///        same action sequence (identical physics), plus VecEnv scaling with 1 and 2 threads.
///
/// Usage: bench_env [--repeats N] [--steps N] [--vec-task NAME] [task ...]
/// Prints one line per measurement and, last, one JSON line:
///   {"bench":"env","tasks":{"<task>":{"wrapper_steps_per_s":..,"raw_steps_per_s":..,
///    "overhead_pct":..},..},"vec_task":..,"vec_1_thread_steps_per_s":..,
///    "vec_2_threads_steps_per_s":..,"vec_scaling_2_threads":..}
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include <sys/resource.h>

#include <mujoco/mujoco.h>

#include "treward/sim/task.h"
#include "treward/sim/vec_env.h"

using treward::RowMatrixXd;
using treward::sim::StepInfo;
using treward::sim::Task;
using treward::sim::EnvOptions;
using treward::sim::VecEnv;

namespace {

using Clock = std::chrono::steady_clock;

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

constexpr int kEpisode = 1000;  // steps between resets (same in both loops)

/// Steps/s of Task::step over @p steps steps (resets every kEpisode steps, not timed).
double runWrapper(Task& task, const std::vector<double>& actions, int steps, double& checksum) {
  const int na = task.actDim();
  std::vector<double> obs(task.obsDim());
  double sec = 0;
  for (int done = 0; done < steps; done += kEpisode) {
    task.reset(1 + done / kEpisode, obs.data());
    const int len = std::min(kEpisode, steps - done);
    const auto t0 = Clock::now();
    for (int k = 0; k < len; ++k) {
      const StepInfo info = task.step(actions.data() + static_cast<size_t>(k) * na, obs.data());
      checksum += info.reward;
    }
    sec += std::chrono::duration<double>(Clock::now() - t0).count();
  }
  checksum += task.data()->qpos[0];
  return steps / sec;
}

/// Steps/s of raw ctrl copy + mj_step x frame_skip from the very same reset states and actions
/// (resets not timed).
double runRaw(Task& task, mjData* d, const std::vector<double>& actions, int steps,
              double& checksum) {
  const mjModel* m = task.model();
  const int na = task.actDim(), fs = task.frameSkip();
  double sec = 0;
  for (int done = 0; done < steps; done += kEpisode) {
    task.reset(1 + done / kEpisode, nullptr);  // the wrapper's reset state
    mj_resetData(m, d);
    std::copy(task.data()->qpos, task.data()->qpos + m->nq, d->qpos);
    std::copy(task.data()->qvel, task.data()->qvel + m->nv, d->qvel);
    mj_forward(m, d);
    const int len = std::min(kEpisode, steps - done);
    const auto t0 = Clock::now();
    for (int k = 0; k < len; ++k) {
      const double* a = actions.data() + static_cast<size_t>(k) * na;
      for (int i = 0; i < na; ++i) d->ctrl[i] = a[i];
      for (int f = 0; f < fs; ++f) mj_step(m, d);
    }
    sec += std::chrono::duration<double>(Clock::now() - t0).count();
  }
  checksum += d->qpos[0];
  return steps / sec;
}

double cpuSeconds() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return ru.ru_utime.tv_sec + ru.ru_stime.tv_sec +
         1e-6 * (ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
}

/// Env-steps/s of a VecEnv; @p cpu_util receives process CPU time / wall time of the run
/// (about 2 when both threads really ran in parallel).
double runVec(const std::string& name, int n, int threads, int steps_per_env, double& cpu_util) {
  EnvOptions opts;
  opts.terminate_when_unhealthy = false;
  opts.max_episode_steps = 0;
  VecEnv vec(name, n, opts, threads);
  RowMatrixXd obs;
  std::vector<uint64_t> seeds(n);
  for (int i = 0; i < n; ++i) seeds[i] = 10 + i;
  vec.resetAll(seeds, obs);
  std::mt19937_64 g(7);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<RowMatrixXd> acts(64, RowMatrixXd(n, vec.actDim()));
  for (auto& a : acts)
    for (int i = 0; i < a.size(); ++i) a.data()[i] = u(g);
  std::vector<StepInfo> info;
  const auto t0 = Clock::now();
  const double c0 = cpuSeconds();
  for (int s = 0; s < steps_per_env; ++s) {
    if (s % kEpisode == 0 && s > 0) {
      for (int i = 0; i < n; ++i) vec.reset(i, 100 + s + i, nullptr);
    }
    vec.step(acts[s % acts.size()], obs, info);
  }
  const double sec = std::chrono::duration<double>(Clock::now() - t0).count();
  cpu_util = (cpuSeconds() - c0) / sec;
  return static_cast<double>(steps_per_env) * n / sec;
}

}  // namespace

int main(int argc, char** argv) {
  int repeats = 21;
  int steps_override = 0;
  std::string vec_task = "half_cheetah";
  std::vector<std::string> tasks;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--repeats" && i + 1 < argc) {
      repeats = std::max(1, std::atoi(argv[++i]));
    } else if (a == "--steps" && i + 1 < argc) {
      steps_override = std::max(1, std::atoi(argv[++i]));
    } else if (a == "--vec-task" && i + 1 < argc) {
      vec_task = argv[++i];
    } else if (a == "-h" || a == "--help") {
      std::printf("usage: bench_env [--repeats N] [--steps N] [--vec-task NAME] [task ...]\n");
      return 0;
    } else {
      tasks.push_back(a);
    }
  }
  if (tasks.empty()) tasks = Task::names();

  std::string json = "{\"bench\":\"env\",\"tasks\":{";
  try {
    bool first = true;
    for (const auto& name : tasks) {
      EnvOptions opts;
      opts.terminate_when_unhealthy = false;  // identical physics in both loops, no early ends
      opts.max_episode_steps = 0;
      auto task = Task::make(name, opts);
      mjData* d = mj_makeData(task->model());
      // Short chunks (about 0.05-0.1 s each), many repeats: wrapper and raw alternate finely, so
      // load changes on a shared machine hit both loops alike.
      const int steps = steps_override ? steps_override
                                       : (task->model()->opt.integrator == mjINT_RK4 ? 500 : 1500);
      std::mt19937_64 g(3);
      std::uniform_real_distribution<double> u(-1, 1);
      std::vector<double> actions(static_cast<size_t>(kEpisode) * task->actDim());
      for (auto& a : actions) a = u(g);
      std::vector<double> w, r;
      double checksum = 0;
      runWrapper(*task, actions, steps / 4, checksum);  // warm-up
      runRaw(*task, d, actions, steps / 4, checksum);
      for (int k = 0; k < repeats; ++k) {  // interleaved so machine noise hits both alike
        w.push_back(runWrapper(*task, actions, steps, checksum));
        r.push_back(runRaw(*task, d, actions, steps, checksum));
      }
      mj_deleteData(d);
      const double wm = median(w), rm = median(r);
      const double overhead = 100.0 * (rm / wm - 1.0);
      std::printf(
          "%-13s wrapper %9.0f steps/s  raw %9.0f steps/s  overhead %+5.1f%%  "
          "(median of %d x %d steps; checksum %.3g)\n",
          name.c_str(), wm, rm, overhead, repeats, steps, checksum);
      char buf[256];
      std::snprintf(buf, sizeof(buf),
                    "%s\"%s\":{\"wrapper_steps_per_s\":%.1f,\"raw_steps_per_s\":%.1f,"
                    "\"overhead_pct\":%.2f}",
                    first ? "" : ",", name.c_str(), wm, rm, overhead);
      json += buf;
      first = false;
    }
    json += "}";

    const int n = 4, vsteps = steps_override ? steps_override : 1000;
    std::vector<double> v1, v2, u2;
    double util = 0;
    runVec(vec_task, n, 1, vsteps / 4, util);
    for (int k = 0; k < std::max(3, repeats / 2); ++k) {
      v1.push_back(runVec(vec_task, n, 1, vsteps, util));
      v2.push_back(runVec(vec_task, n, 2, vsteps, util));
      u2.push_back(util);
    }
    const double m1 = median(v1), m2 = median(v2), mu = median(u2);
    std::printf(
        "VecEnv %s x%d: 1 thread %9.0f env-steps/s  2 threads %9.0f env-steps/s  "
        "scaling %.2fx  (2-thread run used %.2f cores)\n",
        vec_task.c_str(), n, m1, m2, m2 / m1, mu);
    char buf[256];
    std::snprintf(buf, sizeof(buf),
                  ",\"vec_task\":\"%s\",\"vec_envs\":%d,\"vec_1_thread_steps_per_s\":%.1f,"
                  "\"vec_2_threads_steps_per_s\":%.1f,\"vec_2_threads_cpu_cores\":%.2f,"
                  "\"vec_scaling_2_threads\":%.3f}",
                  vec_task.c_str(), n, m1, m2, mu, m2 / m1);
    json += buf;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_env: %s\n", e.what());
    return 1;
  }
  std::printf("%s\n", json.c_str());
  return 0;
}
