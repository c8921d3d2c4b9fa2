// bench_selection: the whole feature selection on HalfCheetah-sized synthetic data
// (default 150 trajectories x 1000 steps x 17 dims: 1139 candidates, joint KDE over 34-dim
// state pairs), with the time of every phase, peak memory and KDE throughput. It also writes a
// subset of the data, the C++ log-densities of that subset, and X, Y and the C++ F-scores of the
// full run, for bench/sklearn_selection_reference.py (the authors' sklearn stack) to compare.
//
//   bench_selection [--trajectories N] [--steps T] [--dim D] [--k K] [--threads N]
//                   [--non-expert M] [--subset-trajectories S] [--subsample R]
//                   [--config task.yaml] [--out DIR] [--quick]
//
// The last line of the output is one JSON object.
#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <iostream>
#include <random>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "treward/core/f_test.h"
#include "treward/core/kde.h"
#include "treward/core/parallel.h"
#include "treward/core/pseudo_labels.h"
#include "treward/core/selection.h"
#include "treward/io/files.h"
#include "treward/io/task_file.h"

using namespace treward;
using namespace treward::core;
using namespace treward::io;

namespace {

struct Args {
  int trajectories = 150;
  int steps = 1000;
  int dim = 17;
  int k = 12;
  int threads = 0;
  int non_expert = 0;
  int subset_trajectories = 12;
  std::size_t subsample = 0;
  std::string config;
  std::string out = "/tmp/treward_bench_selection";
};

[[noreturn]] void usage(const std::string& problem) {
  std::cerr << "bench_selection: " << problem << "\n"
            << "usage: bench_selection [--trajectories N] [--steps T] [--dim D] [--k K]\n"
            << "       [--threads N] [--non-expert M] [--subset-trajectories S] [--subsample R]\n"
            << "       [--config task.yaml] [--out DIR] [--quick]\n";
  std::exit(2);
}

Args parseArgs(int argc, char** argv) {
  Args a;
  auto num = [&](int& i) -> long {
    if (i + 1 >= argc) usage(std::string(argv[i]) + " needs a value");
    char* end = nullptr;
    const long v = std::strtol(argv[++i], &end, 10);
    if (*end != '\0' || v < 0) usage(std::string("bad value '") + argv[i] + "' for " + argv[i - 1]);
    return v;
  };
  for (int i = 1; i < argc; ++i) {
    const std::string s = argv[i];
    if (s == "--trajectories")
      a.trajectories = static_cast<int>(num(i));
    else if (s == "--steps")
      a.steps = static_cast<int>(num(i));
    else if (s == "--dim")
      a.dim = static_cast<int>(num(i));
    else if (s == "--k")
      a.k = static_cast<int>(num(i));
    else if (s == "--threads")
      a.threads = static_cast<int>(num(i));
    else if (s == "--non-expert")
      a.non_expert = static_cast<int>(num(i));
    else if (s == "--subset-trajectories")
      a.subset_trajectories = static_cast<int>(num(i));
    else if (s == "--subsample")
      a.subsample = static_cast<std::size_t>(num(i));
    else if (s == "--config") {
      if (i + 1 >= argc) usage("--config needs a file");
      a.config = argv[++i];
    } else if (s == "--out") {
      if (i + 1 >= argc) usage("--out needs a directory");
      a.out = argv[++i];
    } else if (s == "--quick") {
      a.trajectories = 30;
      a.steps = 300;
      a.subset_trajectories = 6;
    } else if (s == "--help" || s == "-h") {
      usage("help");
    } else {
      usage("unknown argument '" + s + "'");
    }
  }
  if (a.trajectories < 3) usage("--trajectories must be >= 3");
  if (a.steps < 2 || a.dim < 1) usage("--steps must be >= 2 and --dim >= 1");
  a.subset_trajectories = std::min(a.subset_trajectories, a.trajectories);
  return a;
}

// A seeded gait-like smooth process: per trajectory a gait frequency and a forward speed;
// the first half of the dimensions are "angles" (sinusoid of the gait phase + AR(1) noise),
// the second half "velocities" (the phase derivative + AR(1) noise), one of them carrying the
// trajectory's speed.
std::vector<StateTrajectory> makeTrajectories(int n, int T, int d, uint64_t seed,
                                              double speed_mean) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> nd;
  std::uniform_real_distribution<double> ud(0.0, 2.0 * M_PI);
  const int n_angles = (d + 1) / 2;
  std::vector<double> amp(d), phase(d);
  for (int j = 0; j < d; ++j) {
    amp[j] = 0.2 + 0.6 * std::abs(nd(rng));
    phase[j] = ud(rng);
  }
  std::vector<StateTrajectory> out;
  out.reserve(n);
  for (int i = 0; i < n; ++i) {
    const double omega = 0.6 * (1.0 + 0.15 * nd(rng));
    const double speed = speed_mean + 0.8 * nd(rng);
    const double phi0 = ud(rng);
    StateTrajectory tr(T, d);
    std::vector<double> ar(d, 0.0);
    for (int t = 0; t < T; ++t) {
      const double ph = omega * t + phi0;
      for (int j = 0; j < d; ++j) {
        ar[j] = 0.95 * ar[j] + 0.3 * nd(rng);
        double v = j < n_angles ? amp[j] * std::sin(ph + phase[j])
                                : amp[j] * omega * 5.0 * std::cos(ph + phase[j]);
        if (j == n_angles) v += speed;  // the forward velocity
        tr(t, j) = v + ar[j];
      }
    }
    out.push_back(std::move(tr));
  }
  return out;
}

long peakRssKb() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return ru.ru_maxrss;
}

double cpuSeconds() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return ru.ru_utime.tv_sec + ru.ru_stime.tv_sec +
         1e-6 * (ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
}

std::string num(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string matrixCsv(const Eigen::Ref<const RowMatrixXd>& m,
                      const std::vector<std::string>& header) {
  std::ostringstream os;
  for (std::size_t j = 0; j < header.size(); ++j) os << (j ? "," : "") << header[j];
  os << "\n";
  char buf[40];
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    for (Eigen::Index j = 0; j < m.cols(); ++j) {
      std::snprintf(buf, sizeof buf, "%.17g", m(i, j));
      os << (j ? "," : "") << buf;
    }
    os << "\n";
  }
  return os.str();
}

}  // namespace

int main(int argc, char** argv) {
  const Args args = parseArgs(argc, argv);
  try {
    SelectionConfig cfg;
    if (!args.config.empty()) cfg = TaskFile::load(args.config)->selection;
    cfg.num_features = args.k;
    cfg.threads = args.threads;
    const int threads = resolveThreads(args.threads);
    std::cout << "bench_selection: " << args.trajectories << " trajectories x " << args.steps
              << " steps x " << args.dim << " dims, k = " << args.k << ", " << threads
              << " threads, labels " << toString(cfg.label_mode) << ", KDE "
              << toString(cfg.kde.convention) << "/" << toString(cfg.kde.rule) << std::endl;

    auto t0 = std::chrono::steady_clock::now();
    const auto experts = makeTrajectories(args.trajectories, args.steps, args.dim, 2024, 3.0);
    const auto others = makeTrajectories(args.non_expert, args.steps, args.dim, 7, 0.5);
    const double gen_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

    // ---- the whole selection ----
    const double cpu0 = cpuSeconds();
    t0 = std::chrono::steady_clock::now();
    const SelectionResult res =
        selectFeatures(experts, others, {}, "bench", cfg,
                       [](const std::string& m) { std::cout << "  " << m << std::endl; });
    const double total_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double cpu_s = cpuSeconds() - cpu0;
    const long rss_selection_kb = peakRssKb();
    const double n_states = static_cast<double>(res.labels.num_states);
    const double n_pairs = static_cast<double>(res.labels.num_pairs);
    const double marg_rate = n_states * n_states / res.labels.marginal_seconds;
    const double joint_rate =
        res.labels.joint_seconds > 0 ? n_pairs * n_pairs / res.labels.joint_seconds : 0.0;
    // per CPU-second (all threads): robust when other jobs share the cores
    const double marg_cpu_rate = n_states * n_states / res.labels.marginal_cpu_seconds;
    const double joint_cpu_rate =
        res.labels.joint_cpu_seconds > 0 ? n_pairs * n_pairs / res.labels.joint_cpu_seconds : 0.0;
    std::cout << "selection: " << total_s << " s wall, " << cpu_s << " s CPU, peak RSS "
              << rss_selection_kb / 1024.0 << " MB" << std::endl;
    for (const auto& p : res.phase_seconds)
      std::cout << "  phase " << p.first << ": " << p.second << " s\n";
    std::cout << "  KDE marginal: " << marg_rate / 1e6 << " M state-pairs/s, "
              << marg_cpu_rate / 1e6 << " M per CPU-s (" << n_states << " x " << n_states
              << ", exact, symmetric evaluation)\n";
    if (joint_rate > 0)
      std::cout << "  KDE joint:    " << joint_rate / 1e6 << " M state-pairs/s, "
                << joint_cpu_rate / 1e6 << " M per CPU-s (" << n_pairs << " x " << n_pairs << ", "
                << 2 * args.dim << " dims)\n";

    // ---- the general (every pair computed, no symmetry) path on a query subset ----
    Normalizer nz = res.model.normalizer();
    std::vector<StateTrajectory> zt(experts.size());
    for (std::size_t i = 0; i < experts.size(); ++i) nz.applyRows(experts[i], zt[i]);
    RowMatrixXd states(static_cast<Eigen::Index>(n_states), args.dim);
    RowMatrixXd pairs(static_cast<Eigen::Index>(experts.size()) * (args.steps - 1), 2 * args.dim);
    for (std::size_t i = 0; i < zt.size(); ++i) {
      states.middleRows(static_cast<Eigen::Index>(i) * args.steps, args.steps) = zt[i];
      pairs.block(static_cast<Eigen::Index>(i) * (args.steps - 1), 0, args.steps - 1, args.dim) =
          zt[i].topRows(args.steps - 1);
      pairs.block(static_cast<Eigen::Index>(i) * (args.steps - 1), args.dim, args.steps - 1,
                  args.dim) = zt[i].bottomRows(args.steps - 1);
    }
    KdeOptions ko = cfg.kde;
    ko.threads = args.threads;
    const Eigen::Index nq = std::min<Eigen::Index>(4096, states.rows());
    double gen_marg = 0.0, gen_joint = 0.0, gen_marg_cpu = 0.0, gen_joint_cpu = 0.0;
    {
      const GaussianKde km(states, ko);
      t0 = std::chrono::steady_clock::now();
      double c0 = cpuSeconds();
      const Eigen::VectorXd lm = km.logDensity(states.topRows(nq));
      gen_marg = double(nq) * n_states /
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      gen_marg_cpu = double(nq) * n_states / (cpuSeconds() - c0);
      const double dev = (lm - res.labels.state_log_density.head(nq)).cwiseAbs().maxCoeff();
      std::cout << "  KDE marginal, general path: " << gen_marg / 1e6
                << " M state-pairs/s; max |difference| to the symmetric path " << dev << "\n";
      const GaussianKde kj(pairs, ko);
      t0 = std::chrono::steady_clock::now();
      c0 = cpuSeconds();
      const Eigen::VectorXd lj = kj.logDensity(pairs.topRows(nq));
      gen_joint = double(nq) * double(pairs.rows()) /
                  std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      gen_joint_cpu = double(nq) * double(pairs.rows()) / (cpuSeconds() - c0);
      std::cout << "  KDE joint, general path:    " << gen_joint / 1e6 << " M state-pairs/s\n";
    }

    // ---- optional: effect of subsampling the reference points ----
    std::string subsample_json;
    if (args.subsample > 0 && cfg.label_mode == LabelMode::Joint) {
      PseudoLabelOptions po;
      po.mode = cfg.label_mode;
      po.kde = ko;
      po.kde.max_reference_points = args.subsample;
      t0 = std::chrono::steady_clock::now();
      const PseudoLabels sub = computePseudoLabels(zt, po);
      const double sub_s =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const Eigen::VectorXd ds = sub.state_log_density - res.labels.state_log_density;
      const Eigen::VectorXd dp = sub.pair_log_density - res.labels.pair_log_density;
      const Eigen::VectorXd dy = sub.log_p - res.labels.log_p;
      const double rms_s = std::sqrt(ds.array().square().mean());
      const double rms_p = std::sqrt(dp.array().square().mean());
      const double label_spread =
          std::sqrt((res.labels.log_p.array() - res.labels.log_p.mean()).square().mean());
      // ranking with the subsampled labels (no non-experts, no outliers: rows = experts)
      const Eigen::MatrixXd Xe = res.X.topRows(static_cast<Eigen::Index>(experts.size()));
      const FTestResult fs = fRegression(Xe, sub.log_p);
      const std::vector<int> top_sub = rankTopK(fs.f, Eigen::VectorXd(), res.selected.size());
      const std::set<int> a(res.selected.begin(), res.selected.end()),
          b(top_sub.begin(), top_sub.end());
      int overlap = 0;
      for (int c : a) overlap += b.count(c) ? 1 : 0;
      std::cout << "  subsampling " << args.subsample << " reference points: " << sub_s
                << " s; log-density error rms " << rms_s << " (marginal, predicted "
                << sub.marginal_subsample_error << ") / " << rms_p << " (joint, predicted "
                << sub.joint_subsample_error << "); label error rms "
                << std::sqrt(dy.array().square().mean()) << " (label spread " << label_spread
                << "); top-" << res.selected.size() << " overlap " << overlap << "\n";
      subsample_json = ",\"subsample\":{\"reference_points\":" + std::to_string(args.subsample) +
                       ",\"seconds\":" + num(sub_s) + ",\"marginal_rms_error\":" + num(rms_s) +
                       ",\"marginal_predicted_error\":" + num(sub.marginal_subsample_error) +
                       ",\"joint_rms_error\":" + num(rms_p) +
                       ",\"joint_predicted_error\":" + num(sub.joint_subsample_error) +
                       ",\"label_rms_error\":" + num(std::sqrt(dy.array().square().mean())) +
                       ",\"label_spread\":" + num(label_spread) +
                       ",\"topk_overlap\":" + std::to_string(overlap) + "}";
    }

    // ---- files for the python reference ----
    makeDirectories(args.out);
    const int S = args.subset_trajectories;
    {
      RowMatrixXd sub(static_cast<Eigen::Index>(S) * args.steps, args.dim + 2);
      for (int i = 0; i < S; ++i)
        for (int t = 0; t < args.steps; ++t) {
          const Eigen::Index r = static_cast<Eigen::Index>(i) * args.steps + t;
          sub(r, 0) = i;
          sub(r, 1) = t;
          sub.row(r).tail(args.dim) = zt[static_cast<std::size_t>(i)].row(t);
        }
      std::vector<std::string> h = {"trajectory", "step"};
      for (int j = 0; j < args.dim; ++j) h.push_back("z" + std::to_string(j));
      writeFileAtomic(args.out + "/subset_states.csv", matrixCsv(sub, h));
      // C++ log-densities of the subset in the authors' convention (sklearn, Silverman h)
      KdeOptions sk;
      sk.convention = KdeConvention::Sklearn;
      sk.rule = BandwidthRule::Silverman;
      sk.threads = args.threads;
      const RowMatrixXd ss = sub.rightCols(args.dim);
      const GaussianKde km(ss, sk);
      RowMatrixXd sp(static_cast<Eigen::Index>(S) * (args.steps - 1), 2 * args.dim);
      for (int i = 0; i < S; ++i) {
        sp.block(static_cast<Eigen::Index>(i) * (args.steps - 1), 0, args.steps - 1, args.dim) =
            zt[static_cast<std::size_t>(i)].topRows(args.steps - 1);
        sp.block(static_cast<Eigen::Index>(i) * (args.steps - 1), args.dim, args.steps - 1,
                 args.dim) = zt[static_cast<std::size_t>(i)].bottomRows(args.steps - 1);
      }
      const GaussianKde kj(sp, sk);
      const Eigen::VectorXd lm = km.logDensityAtData(), lj = kj.logDensityAtData();
      writeFileAtomic(args.out + "/subset_cpp_marginal_logdens.csv",
                      matrixCsv(lm, {"log_density"}));
      writeFileAtomic(args.out + "/subset_cpp_joint_logdens.csv", matrixCsv(lj, {"log_density"}));
      std::ostringstream meta;
      meta << "{\"marginal_h\":" << num(km.factor()) << ",\"joint_h\":" << num(kj.factor())
           << ",\"steps\":" << args.steps << ",\"trajectories\":" << S << ",\"dim\":" << args.dim
           << "}\n";
      writeFileAtomic(args.out + "/subset_meta.json", meta.str());
    }
    {
      std::vector<std::string> h;
      for (int c = 0; c < res.X.cols(); ++c) h.push_back("c" + std::to_string(c));
      writeFileAtomic(args.out + "/X.csv", matrixCsv(res.X, h));
      writeFileAtomic(args.out + "/Y.csv", matrixCsv(res.Y, {"Y"}));
      RowMatrixXd fp(res.all_scores.size(), 2);
      fp.col(0) = res.all_scores;
      fp.col(1) = res.all_pvalues;
      writeFileAtomic(args.out + "/cpp_scores.csv", matrixCsv(fp, {"F", "p_value"}));
      std::ostringstream sel;
      for (std::size_t i = 0; i < res.selected.size(); ++i)
        sel << (i ? "," : "") << res.selected[i];
      writeFileAtomic(args.out + "/cpp_selected.csv", "selected\n" + sel.str() + "\n");
    }
    std::cout << "wrote the subset (" << S << " trajectories), X, Y and the scores to " << args.out
              << std::endl;

    std::ostringstream js;
    js << "{\"bench\":\"selection\",\"trajectories\":" << args.trajectories
       << ",\"steps\":" << args.steps << ",\"dim\":" << args.dim
       << ",\"non_expert\":" << args.non_expert << ",\"candidates\":" << res.candidates_evaluated
       << ",\"k\":" << res.selected.size() << ",\"threads\":" << threads << ",\"labels\":\""
       << toString(cfg.label_mode) << "\",\"kde\":\"" << toString(cfg.kde.convention) << "/"
       << toString(cfg.kde.rule) << "\""
       << ",\"data_generation_s\":" << num(gen_s) << ",\"total_s\":" << num(total_s)
       << ",\"cpu_s\":" << num(cpu_s) << ",\"phases\":{";
    for (std::size_t i = 0; i < res.phase_seconds.size(); ++i)
      js << (i ? "," : "") << "\"" << res.phase_seconds[i].first
         << "\":" << num(res.phase_seconds[i].second);
    js << "},\"peak_rss_mb\":" << num(rss_selection_kb / 1024.0)
       << ",\"kde_marginal_pairs_per_s\":" << num(marg_rate)
       << ",\"kde_joint_pairs_per_s\":" << num(joint_rate)
       << ",\"kde_marginal_general_pairs_per_s\":" << num(gen_marg)
       << ",\"kde_joint_general_pairs_per_s\":" << num(gen_joint)
       << ",\"kde_marginal_pairs_per_cpu_s\":" << num(marg_cpu_rate)
       << ",\"kde_joint_pairs_per_cpu_s\":" << num(joint_cpu_rate)
       << ",\"kde_marginal_general_pairs_per_cpu_s\":" << num(gen_marg_cpu)
       << ",\"kde_joint_general_pairs_per_cpu_s\":" << num(gen_joint_cpu) << ",\"selected\":[";
    for (std::size_t i = 0; i < res.selected.size(); ++i) js << (i ? "," : "") << res.selected[i];
    js << "]" << subsample_json << ",\"out\":\"" << args.out << "\"}";
    std::cout << js.str() << std::endl;
  } catch (const std::exception& e) {
    std::cerr << "bench_selection: " << e.what() << std::endl;
    return 1;
  }
  return 0;
}
