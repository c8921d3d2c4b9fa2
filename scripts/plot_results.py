#!/usr/bin/env python3
"""Plots of treward results (PNG), from files the treward commands write.

  scripts/plot_results.py --out docs/img \\
      --irl proposed=runs/hc_proposed --irl linear=runs/hc_linear ...   # IRL run directories
      --evaluation runs/hc_proposed/evaluation.yaml                     # treward evaluate output
      --curve recovered=runs/hc_rl_recovered --curve ground_truth=runs/hc_rl_gt   # train-policy dirs

Writes (only those whose inputs were given):
  irl_curves.png        ground-truth return and Wasserstein distance per IRL iteration, per run
                        (metrics.csv of each IRL run directory)
  reward_scatter.png    learned vs ground-truth return of the evaluation's correlation set, with r
  rl_curves.png         ground-truth return per episode while SAC trains from scratch on each
                        reward (learning_curve.csv of each train-policy directory)

Needs python3-matplotlib, python3-yaml, python3-numpy (Debian; ./scripts/setup installs them).
Run it with Debian's python: /usr/bin/python3 scripts/plot_results.py ...
"""
import argparse
import math
import os
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import treward_run_dir as rd  # noqa: E402


def fail(msg):
    sys.stderr.write("plot_results: " + msg + "\n")
    sys.exit(2)


def named(spec, what):
    if "=" not in spec:
        fail("%s '%s': expected NAME=PATH" % (what, spec))
    name, path = spec.split("=", 1)
    if not name or not path:
        fail("%s '%s': expected NAME=PATH" % (what, spec))
    return name, path


def read_csv(path, needed):
    if not os.path.isfile(path):
        fail("%s: no such file" % path)
    rows = rd.read_csv(path)
    if not rows:
        fail("%s: no rows" % path)
    for col in needed:
        if col not in rows[0]:
            fail("%s: column '%s' missing (has: %s)" % (path, col, ", ".join(rows[0].keys())))
    return rows


def num(v):
    try:
        x = float(v)
    except (TypeError, ValueError):
        return math.nan
    return x


def save(fig, out_dir, name):
    """Atomic PNG write: temp file in the target directory, then rename."""
    path = os.path.join(out_dir, name)
    fd, tmp = tempfile.mkstemp(prefix="." + name, suffix=".png", dir=out_dir)
    os.close(fd)
    try:
        fig.savefig(tmp, dpi=110, bbox_inches="tight", format="png")
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.remove(tmp)
    plt.close(fig)
    print("plot_results: wrote " + path)


def plot_irl(runs, out_dir, expert_return):
    fig, (ax_r, ax_w) = plt.subplots(1, 2, figsize=(11, 4))
    any_w = False
    for name, d in runs:
        rows = read_csv(os.path.join(d, rd.METRICS), ["iteration", "return_gt_mean"])
        it = [r["iteration"] for r in rows]
        ret = np.array([num(r["return_gt_mean"]) for r in rows])
        std = np.array([num(r.get("return_gt_std")) for r in rows])
        (line,) = ax_r.plot(it, ret, marker="o", ms=3, label=name)
        if np.all(np.isfinite(std)):
            ax_r.fill_between(it, ret - std, ret + std, color=line.get_color(), alpha=0.15)
        if "wasserstein" in rows[0]:
            w = np.array([num(r["wasserstein"]) for r in rows])
            if np.any(np.isfinite(w)):
                ax_w.plot(it, w, marker="o", ms=3, label=name, color=line.get_color())
                any_w = True
    if expert_return is not None:
        ax_r.axhline(expert_return, color="k", ls="--", lw=1, label="expert (demo)")
    ax_r.set_xlabel("IRL iteration")
    ax_r.set_ylabel("ground-truth return of learner rollouts")
    ax_r.legend(fontsize=8)
    ax_r.grid(alpha=0.3)
    ax_w.set_xlabel("IRL iteration")
    ax_w.set_ylabel("W1(expert, learner states) [normalizer units]")
    if any_w:
        ax_w.legend(fontsize=8)
    else:
        ax_w.text(0.5, 0.5, "no Wasserstein column in metrics.csv", ha="center", transform=ax_w.transAxes)
    ax_w.grid(alpha=0.3)
    save(fig, out_dir, "irl_curves.png")


def plot_scatter(path, out_dir):
    if not os.path.isfile(path):
        fail("%s: no such file" % path)
    try:
        ev = rd.read_evaluation(path)
    except rd.RunDirError as e:
        fail(str(e))
    try:
        corr = ev["correlation"]
        cols = corr["sample_columns"]
        samples = corr["samples"]
    except (KeyError, TypeError):
        fail("%s: no correlation.samples (is it a 'treward evaluate --out' file?)" % path)
    i_src, i_gt, i_lr = cols.index("source"), cols.index("ground_truth_return"), cols.index("learned_return")
    fig, ax = plt.subplots(figsize=(5.5, 4.5))
    for src in sorted({s[i_src] for s in samples}):
        gt = [s[i_gt] for s in samples if s[i_src] == src]
        lr = [s[i_lr] for s in samples if s[i_src] == src]
        ax.scatter(gt, lr, s=12, alpha=0.7, label="%s (%d)" % (src.replace("_", " "), len(gt)))
    r = corr.get("pearson")
    ax.set_title("%s: Pearson r = %s over %d trajectories" %
                 (ev.get("task", "?"), "%.3f" % r if isinstance(r, float) and math.isfinite(r) else "n/a",
                  len(samples)), fontsize=10)
    ax.set_xlabel("ground-truth return")
    ax.set_ylabel("learned return (sum of R over the trajectory)")
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3)
    save(fig, out_dir, "reward_scatter.png")


def plot_curves(curves, out_dir, window):
    fig, ax = plt.subplots(figsize=(6.5, 4.2))
    for name, d in curves:
        rows = read_csv(os.path.join(d, "learning_curve.csv"), ["env_steps", "return_gt"])
        x = np.array([num(r["env_steps"]) for r in rows])
        y = np.array([num(r["return_gt"]) for r in rows])
        if len(y) >= window > 1:
            y = np.convolve(y, np.ones(window) / window, mode="valid")
            x = x[window - 1:]
        ax.plot(x, y, label=name)
    ax.set_xlabel("env steps")
    ax.set_ylabel("ground-truth return (mean of %d episodes)" % window)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    save(fig, out_dir, "rl_curves.png")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", required=True, help="directory for the PNG files")
    ap.add_argument("--irl", action="append", default=[], metavar="NAME=DIR", help="IRL run directory")
    ap.add_argument("--evaluation", help="YAML written by 'treward evaluate --out'")
    ap.add_argument("--curve", action="append", default=[], metavar="NAME=DIR", help="train-policy directory")
    ap.add_argument("--expert-return", type=float, help="horizontal reference line of the IRL plot")
    ap.add_argument("--window", type=int, default=5, help="moving-average episodes of the RL curves")
    a = ap.parse_args()
    if not (a.irl or a.evaluation or a.curve):
        fail("nothing to plot: give --irl, --evaluation and/or --curve")
    os.makedirs(a.out, exist_ok=True)
    if a.irl:
        plot_irl([named(s, "--irl") for s in a.irl], a.out, a.expert_return)
    if a.evaluation:
        plot_scatter(a.evaluation, a.out)
    if a.curve:
        plot_curves([named(s, "--curve") for s in a.curve], a.out, max(1, a.window))


if __name__ == "__main__":
    main()
