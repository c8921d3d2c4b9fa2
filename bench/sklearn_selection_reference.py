#!/usr/bin/python3
"""The authors' feature-selection stack (sklearn KernelDensity.score_samples + f_regression) on
the data bench_selection wrote, for the throughput ratio and the F-score check.

    bench_selection --out DIR          # writes DIR/subset_states.csv, X.csv, Y.csv, ...
    /usr/bin/python3 bench/sklearn_selection_reference.py --dir DIR [--cpp-json FILE]

What it does:
  * marginal KDE: KernelDensity(kernel="gaussian", bandwidth=h) with the scalar Silverman
    h = (n (d+2) / 4)^(-1/(d+4)) on the (normalized) subset states, score_samples at every state
    (what the authors' code runs), timed -> state-pairs/s = n^2 / seconds;
  * joint KDE: the same on the consecutive pairs [s_t, s_t+1] of each subset trajectory (2d dims);
  * compares both with the C++ log-densities of the same subset in the same convention;
  * f_regression(X, Y) on the full-run X and Y written by bench_selection, compared with the
    C++ F-scores (max relative difference, identical top-k);
  * with --cpp-json (a file whose last line is bench_selection's JSON) also the ratios C++/sklearn:
    ratio_<kde> (wall clock, C++ on all its threads vs sklearn's single thread, the headline),
    ratio_<kde>_general (C++ computing every pair, no symmetry) and ratio_<kde>_per_cpu
    (state-pairs per CPU-second on both sides; robust when other jobs share the machine).

The subset size is chosen by bench_selection (--subset-trajectories); 12 x 1000 states takes
sklearn about 10-20 s per KDE on one core. The last line printed is one JSON object.
"""
import argparse
import json
import os
import sys
import time

import numpy as np
import sklearn
from sklearn.feature_selection import f_regression
from sklearn.neighbors import KernelDensity


def load_csv(path):
    return np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)


def silverman(n, d):
    return (n * (d + 2) / 4.0) ** (-1.0 / (d + 4))


def timed_score(points):
    n, d = points.shape
    h = silverman(n, d)
    kde = KernelDensity(kernel="gaussian", bandwidth=h).fit(points)
    t0 = time.perf_counter()
    c0 = time.process_time()
    logd = kde.score_samples(points)
    wall = time.perf_counter() - t0
    cpu = time.process_time() - c0
    return logd, h, wall, cpu


def last_json_line(path):
    with open(path) as f:
        lines = [line for line in f.read().splitlines() if line.strip()]
    for line in reversed(lines):
        if line.lstrip().startswith("{"):
            return json.loads(line)
    raise ValueError("%s: no JSON line" % path)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--dir", default="/tmp/treward_bench_selection", help="bench_selection --out directory")
    ap.add_argument("--cpp-json", help="file whose last JSON line is bench_selection's result")
    ap.add_argument("--max-states", type=int, default=0,
                    help="use at most this many subset states (0 = all that bench_selection wrote)")
    args = ap.parse_args()
    d = args.dir
    out = {"bench": "selection_sklearn_reference", "sklearn": sklearn.__version__}

    sub = load_csv(os.path.join(d, "subset_states.csv"))
    meta = json.load(open(os.path.join(d, "subset_meta.json")))
    traj, Z = sub[:, 0].astype(int), sub[:, 2:]
    cpp_marg = load_csv(os.path.join(d, "subset_cpp_marginal_logdens.csv"))[:, 0]
    cpp_joint = load_csv(os.path.join(d, "subset_cpp_joint_logdens.csv"))[:, 0]
    if args.max_states and args.max_states < len(Z):
        # keep whole trajectories
        keep_traj = max(1, args.max_states // meta["steps"])
        mask = traj < keep_traj
        traj, Z = traj[mask], Z[mask]
        out["note"] = "C++ log-densities were computed on the full subset; comparison skipped"
        cpp_marg = cpp_joint = None
    n, dim = Z.shape
    pairs = []
    for t in np.unique(traj):
        zt = Z[traj == t]
        pairs.append(np.hstack([zt[:-1], zt[1:]]))
    P = np.vstack(pairs)

    print("sklearn %s: marginal KDE on %d states x %d dims ..." % (sklearn.__version__, n, dim), flush=True)
    lm, hm, wm, cm = timed_score(Z)
    print("  %.2f s wall, %.2f s CPU: %.3g state-pairs/s" % (wm, cm, n * n / wm), flush=True)
    print("joint KDE on %d pairs x %d dims ..." % (len(P), 2 * dim), flush=True)
    lj, hj, wj, cj = timed_score(P)
    print("  %.2f s wall, %.2f s CPU: %.3g state-pairs/s" % (wj, cj, len(P) ** 2 / wj), flush=True)
    out.update({
        "subset_states": int(n), "subset_pairs": int(len(P)), "dim": int(dim),
        "marginal_h": hm, "joint_h": hj,
        "marginal_seconds": wm, "joint_seconds": wj,
        "marginal_pairs_per_s": n * n / wm, "joint_pairs_per_s": len(P) ** 2 / wj,
        "marginal_pairs_per_cpu_s": n * n / cm, "joint_pairs_per_cpu_s": len(P) ** 2 / cj,
    })
    if cpp_marg is not None:
        out["h_matches_cpp"] = bool(abs(hm - meta["marginal_h"]) < 1e-12 and abs(hj - meta["joint_h"]) < 1e-12)
        out["logdens_max_abs_diff_marginal"] = float(np.abs(lm - cpp_marg).max())
        out["logdens_max_abs_diff_joint"] = float(np.abs(lj - cpp_joint).max())
        print("  |sklearn - C++| log-density: marginal %.3g, joint %.3g (sklearn's tree itself is "
              "only approximately exact far from the data)" %
              (out["logdens_max_abs_diff_marginal"], out["logdens_max_abs_diff_joint"]))

    X = load_csv(os.path.join(d, "X.csv"))
    Y = load_csv(os.path.join(d, "Y.csv"))[:, 0]
    cpp = load_csv(os.path.join(d, "cpp_scores.csv"))
    sel = [int(v) for v in open(os.path.join(d, "cpp_selected.csv")).read().split()[1].split(",")]
    t0 = time.perf_counter()
    F, p = f_regression(X, Y)
    tf = time.perf_counter() - t0
    k = len(sel)
    rel = np.abs(F - cpp[:, 0]) / np.maximum(np.abs(F), 1e-300)
    rel[(F == 0) & (cpp[:, 0] == 0)] = 0.0
    # sklearn's own top k with the documented tie-break (higher F, then lower index)
    order = sorted(range(len(F)), key=lambda c: (-F[c], c))[:k]
    out.update({
        "f_regression_seconds": tf, "f_rows": int(X.shape[0]), "f_candidates": int(X.shape[1]),
        "f_max_rel_diff": float(rel.max()),
        "p_max_abs_diff": float(np.abs(p - cpp[:, 1]).max()),
        "topk_identical": order == sel,
    })
    print("f_regression on X %dx%d: max relative F difference to C++ %.3g, top-%d identical: %s" %
          (X.shape[0], X.shape[1], rel.max(), k, order == sel))

    if args.cpp_json:
        c = last_json_line(args.cpp_json)
        for key in ("marginal", "joint"):
            ref, ref_cpu = out["%s_pairs_per_s" % key], out["%s_pairs_per_cpu_s" % key]
            out["ratio_%s" % key] = c["kde_%s_pairs_per_s" % key] / ref
            out["ratio_%s_general" % key] = c["kde_%s_general_pairs_per_s" % key] / ref
            # per CPU-second on both sides: what one core of each does, robust to other load
            if "kde_%s_pairs_per_cpu_s" % key in c:
                out["ratio_%s_per_cpu" % key] = c["kde_%s_pairs_per_cpu_s" % key] / ref_cpu
        print("C++ / sklearn state-pairs/s: joint %.1fx (general path %.1fx), marginal %.1fx "
              "(general path %.1fx)" % (out["ratio_joint"], out["ratio_joint_general"],
                                         out["ratio_marginal"], out["ratio_marginal_general"]))
        if "ratio_joint_per_cpu" in out:
            print("per CPU-second: joint %.1fx, marginal %.1fx" %
                  (out["ratio_joint_per_cpu"], out["ratio_marginal_per_cpu"]))
    print(json.dumps(out))
    return 0


if __name__ == "__main__":
    sys.exit(main())
