#!/usr/bin/env python3
"""Markdown summary of a scripts/results output directory (printed to stdout).

usage: /usr/bin/python3 scripts/results_summary.py OUT_DIR MODE [MODE ...]

Reads OUT_DIR/irl_<mode>/{evaluation.yaml,metrics.csv}, OUT_DIR/rl_*/train_policy.yaml and
OUT_DIR/amend_x{1,2,0.5}/evaluation.yaml as written by `treward learn`, `treward evaluate` and
`treward train-policy`.
"""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import treward_run_dir as rd  # noqa: E402


def fmt(x, nd=0):
    if x is None or (isinstance(x, float) and not math.isfinite(x)):
        return "n/a"
    return "%.*f" % (nd, x)


def main():
    if len(sys.argv) < 3:
        sys.stderr.write(__doc__)
        sys.exit(2)
    out, modes = sys.argv[1], sys.argv[2:]
    print("| mode | terms | learner return (gt), mean +- std | mean x-velocity | expert return | ratio "
          "| Pearson r (n) | r without learner rollouts | W1 / W2 (z units) | IRL env steps | IRL wall time |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for m in modes:
        run = os.path.join(out, "irl_" + m)
        ev = rd.read_evaluation(os.path.join(run, rd.EVALUATION))
        met = (rd.metrics(run) or [{}])[-1]
        lp = ev["learner"]["pooled"]
        corr = ev["correlation"]
        w = ev["wasserstein"]
        print("| %s | %d | %s +- %s | %s | %s (%s) | %s | %s (%d) | %s | %s / %s | %s | %s min |" % (
            m, ev["reward_parameters"], fmt(lp["return_mean"]), fmt(lp["return_std"]),
            fmt(lp.get("mean_x_velocity"), 2), fmt(ev["expert_return"]), ev["expert_reference"],
            fmt(ev["return_ratio"], 2), fmt(corr["pearson"], 3), corr["trajectories"],
            fmt(corr.get("pearson_without_learner"), 3),
            fmt(w["w1"], 2), fmt(w["w2"], 2), met.get("env_steps_total", "?"),
            fmt(float(met.get("wall_s_total", "nan")) / 60, 1)))
    print()
    print("Correlation set of the %s run: %s" % (
        modes[0], ", ".join("%s %d" % (k, v) for k, v in rd.read_evaluation(
            os.path.join(out, "irl_" + modes[0], rd.EVALUATION))["correlation"]["mix"].items())))
    print()
    for name in ("rl_recovered", "rl_ground_truth"):
        p = os.path.join(out, name, "train_policy.yaml")
        if os.path.isfile(p):
            t = rd.load_mapping(p)
            s = t.get("summary", {})
            print("- %s: %s" % (name, ", ".join("%s %s" % (k, v) for k, v in s.items()
                                                 if not isinstance(v, (list, dict)))))
    src = os.path.join(out, "amend_source")
    if os.path.isfile(src):
        with open(src) as f:
            source = f.read().strip()
        print()
        print("Amendability (reward of the %s run, x-velocity term scaled, SAC retrained from scratch):" % source)
        print()
        print("| x-velocity weight | mean x-velocity (m/s), mean +- std over episodes | ground-truth return |")
        print("|---|---|---|")
        for f in ("1", "2", "0.5"):
            p = os.path.join(out, "amend_x" + f, rd.EVALUATION)
            if not os.path.isfile(p):
                continue
            learner = rd.read_evaluation(p)["learner"]
            lp = learner["pooled"]
            xs = [x for ps in learner.get("per_seed", []) for x in ps["stats"].get("x_velocities", [])]
            sd = math.sqrt(sum((x - lp["mean_x_velocity"]) ** 2 for x in xs) / len(xs)) if xs else float("nan")
            print("| x%s | %s +- %s | %s +- %s |" % (f, fmt(lp["mean_x_velocity"], 2), fmt(sd, 2),
                                                  fmt(lp["return_mean"]), fmt(lp["return_std"])))


if __name__ == "__main__":
    main()
