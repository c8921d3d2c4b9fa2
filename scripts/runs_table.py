#!/usr/bin/env python3
"""Every run under a results folder, one row each: docs/results/runs.csv, the table of every run
(docs/results_runs.md) and the pooled cells (docs/results_cells.md) are written from the run
directories alone, so no run can be left out by hand.

usage: /usr/bin/python3 scripts/runs_table.py [ROOT] [--csv FILE] [--runs-md FILE] [--cells-md FILE]
                                              [--results-md FILE] [--cells FILE]

  ROOT            folder searched for run directories (default docs/results)
  --csv FILE      where the CSV goes (default ROOT/runs.csv)
  --runs-md F     also replace the table of every run between the markers
                  <!-- runs-table:begin --> and <!-- runs-table:end --> in F
                  (docs/results_runs.md)
  --cells-md F    also replace the pooled cells between <!-- cells-table:begin --> and
                  <!-- cells-table:end --> in F (docs/results_cells.md; needs a cells file)
  --results-md F  both tables into the one file F (the same as --runs-md F --cells-md F, the
                  cells only when there is a cells file)
  --cells FILE    the pooled cells: a YAML list of {cell: name, runs: [run dirs under ROOT]}
                  (default ROOT/cells.yaml if it exists); each cell's mean +- std over its
                  runs' means, per protocol that every run has, its worst run and every run

The tables of docs/ are rewritten with
  /usr/bin/python3 scripts/runs_table.py --runs-md docs/results_runs.md --cells-md docs/results_cells.md
Every file named is checked for its markers before anything is written.

A run directory is a folder holding evaluation.yaml (`treward evaluate --out`); each
evaluation*.yaml in it is one row (e.g. evaluation_paper.yaml from `--protocol paper`). Read
(through scripts/treward_run_dir.py): evaluation.yaml (task, protocol, learner return),
demos.yaml (bag; a run from before it: the --bag of its evaluation file's command line),
metrics.csv (env steps of an IRL run, and the learner's rollouts over its last 10 iterations:
how steady the run ends), reward.yaml (terms), settings.yaml (the IRL settings, irl.seed among
them; written by `treward learn` / irl_learner since 2026-12-18; `learner` (`adversarial.kind` before 2026-12-25) gail or airl
is the mode of an adversarial baseline, whose size is discriminator.yaml's parameter count) and,
for older runs, checkpoint/state.yaml or a `seed` file. A value a directory does not record is left empty.

The mode of a run: `learner` (gail, airl), else the directory name irl_<mode> (the
layout of scripts/results, which runs `treward learn --mode <mode>` into OUT/irl_<mode>; a run fed
its selection by hand has `mode: manual` in selection.yaml although it is a run of that mode),
else selection.yaml's selection.mode, else selection_config_used.yaml's (the task file an older
run was learned with), else rl_on_reward / rl_on_ground_truth for a train-policy directory
(train_policy.yaml: RL from scratch on a recovered reward or on the task's own one), else the
mode of another run directory whose evaluation file is byte for byte the same (a copy of that
run, e.g. an ablation run copied in as OUT/irl_<mode>).

A directory with train_policy.yaml but no evaluation*.yaml (RL from scratch, `treward
train-policy`) is a row of the Markdown table only, with protocol "no evaluation file": its return
is train_policy.yaml's own evaluation (eval_return_mean +- eval_return_std over eval_episodes
deterministic episodes), its rollouts the last 10 training episodes of learning_curve.csv.

Means and stds are rounded once, from the evaluation files' values: the cells pool the unrounded
run means (return_mean_raw, not written to the CSV), and their std over the runs is the
population std (divided by the number of runs n, not n - 1).
"""
import csv
import hashlib
import math
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import treward_run_dir as rd  # noqa: E402

COLUMNS = ["task", "mode", "bag", "irl_seed", "env_steps", "protocol", "return_mean", "return_std",
           "x_velocity", "terms", "variant", "run_dir", "last10_rollouts_mean", "last10_rollouts_min",
           "last10_rollouts_max"]
LAST = 10  # iterations of metrics.csv summarised: how steady the learner is at the end of the run
BEGIN, END = "<!-- runs-table:begin -->", "<!-- runs-table:end -->"
CELLS_BEGIN, CELLS_END = "<!-- cells-table:begin -->", "<!-- cells-table:end -->"


def protocol(cfg):
    if cfg.get("protocol"):
        return cfg["protocol"]
    term = cfg.get("terminate_when_unhealthy")
    acts = cfg.get("actions")
    if term is True and acts == "deterministic":
        return "gymnasium"
    if term is False and acts == "stochastic":
        return "paper"
    return "termination %s, %s actions" % ("on" if term else "off", acts)


def env_steps(metrics):
    try:
        return int(metrics[-1]["env_steps_total"]) if metrics else ""
    except (KeyError, TypeError, ValueError):
        return ""


def last_rollouts(metrics, n=LAST):
    """Mean, min and max of metrics.csv's return_gt_mean (the learner's rollouts of an iteration)
    over the run's last n iterations; empty when the run has no such column."""
    try:
        vals = [float(r["return_gt_mean"]) for r in metrics][-n:]
    except (KeyError, TypeError, ValueError):
        return "", "", ""
    if not vals:
        return "", "", ""
    return fmt(sum(vals) / len(vals), 0), fmt(min(vals), 0), fmt(max(vals), 0)


def irl_seed(run):
    s = rd.read(run, rd.SETTINGS)
    if "irl.seed" in s:
        return str(s["irl.seed"])
    st = rd.read(run, rd.CHECKPOINT_STATE)
    if "irl.seed" in (st.get("config") or {}):
        return str(st["config"]["irl.seed"])
    try:
        with open(os.path.join(run, "seed")) as f:
            return f.read().strip()
    except OSError:
        return ""


def mode_of(run):
    settings = rd.read(run, rd.SETTINGS)
    kind = settings.get("learner", settings.get("adversarial.kind"))  # the key until 2026-12-25
    if kind and kind != "irl":
        return kind  # gail | airl: the adversarial baselines
    m = re.fullmatch(r"irl_(\w+)", os.path.basename(os.path.normpath(run)))
    if m:
        return m.group(1)  # scripts/results' OUT/irl_<mode>, whatever selection.yaml says
    for name in (rd.SELECTION, "selection_config_used.yaml"):
        sel = rd.read(run, name)
        if (sel.get("selection") or {}).get("mode"):
            return sel["selection"]["mode"]
    tp = rd.read(run, "train_policy.yaml")
    if tp:
        return "rl_on_ground_truth" if tp.get("reward") == "ground_truth" else "rl_on_reward"
    return ""


def fmt(x, nd):
    if x is None or x == "" or (isinstance(x, float) and not math.isfinite(x)):
        return ""
    return "%.*f" % (nd, x)


def check_current(run, evaluation, ev):
    """Refuse an evaluation of an earlier policy of its run: `treward evaluate --run` records the
    iterations the run held (evaluated_run.completed_iterations), and a resume that trained the run
    on since leaves status.yaml with more. (Older evaluation files have no such record.)"""
    was = (ev.get("evaluated_run") or {}).get("completed_iterations")
    now = rd.status(run).get("completed_iterations")
    if was is not None and now is not None and was != now:
        sys.exit("runs_table: %s evaluates the policy of iteration %s, but the run now holds %s "
                 "iterations (status.yaml): evaluate it again (treward evaluate --run %s --bag B.bag --out %s)"
                 % (os.path.join(run, evaluation), was, now, run, os.path.join(run, evaluation)))


def row(root, run, evaluation=rd.EVALUATION):
    ev = rd.read_evaluation(os.path.join(run, evaluation))
    check_current(run, evaluation, ev)
    pooled = (ev.get("learner") or {}).get("pooled") or {}
    reward = rd.read(run, rd.REWARD)
    rel = os.path.relpath(run, root)
    metrics = rd.metrics(run, missing_ok=True)
    last_mean, last_min, last_max = last_rollouts(metrics)
    return {
        "task": ev.get("task", ""),
        "mode": mode_of(run),
        "bag": os.path.basename(rd.demos(run, evaluation).get("bag", "")),
        "irl_seed": irl_seed(run),
        "env_steps": env_steps(metrics),
        "protocol": protocol(ev.get("config") or {}),
        "return_mean": fmt(pooled.get("return_mean"), 1),
        "return_std": fmt(pooled.get("return_std"), 1),
        "x_velocity": fmt(pooled.get("mean_x_velocity"), 2),
        # the reward's size: its terms, or an adversarial network's parameter count
        "terms": len(reward.get("terms") or []) or
                 rd.read(run, rd.DISCRIMINATOR_YAML).get("parameters", ""),
        "variant": rel.split(os.sep)[1] if len(rel.split(os.sep)) > 2 else "",
        "run_dir": rel,
        "last10_rollouts_mean": last_mean,
        "last10_rollouts_min": last_min,
        "last10_rollouts_max": last_max,
        # the unrounded mean, for the cells, and the evaluation file (not CSV columns: DictWriter
        # ignores them)
        "return_mean_raw": pooled.get("return_mean"),
        "evaluation_file": os.path.join(run, evaluation),
    }


def modes_of_copies(rows):
    """A row without a mode takes the mode of a row whose evaluation file has the same bytes: the
    same evaluated run, copied into two directories."""
    def digest(r):
        try:
            with open(r["evaluation_file"], "rb") as f:
                return hashlib.sha1(f.read()).hexdigest()
        except (KeyError, OSError):
            return None
    known = {}
    for r in rows:
        if r["mode"]:
            known.setdefault(digest(r), set()).add(r["mode"])
    for r in rows:
        if not r["mode"]:
            modes = known.get(digest(r)) or set()
            if len(modes) == 1:
                r["mode"] = next(iter(modes))


def unevaluated_row(root, run):
    """A train-policy directory without an evaluation file: train_policy.yaml's own evaluation and
    the last LAST training episodes of learning_curve.csv (Markdown table only)."""
    tp = rd.read(run, "train_policy.yaml")
    summary = tp.get("summary") or {}
    rel = os.path.relpath(run, root)
    curve = rd.read_csv(os.path.join(run, "learning_curve.csv"), missing_ok=True)
    try:
        vals = [float(r["return_gt"]) for r in curve][-LAST:]
    except (KeyError, TypeError, ValueError):
        vals = []
    n = summary.get("eval_episodes")
    return {
        "task": tp.get("task", ""),
        "mode": mode_of(run),
        "irl_seed": "",
        "env_steps": summary.get("env_steps", ""),
        "protocol": "no evaluation file (train-policy's own %s deterministic episodes)" % n if n
                    else "no evaluation file",
        "return_mean": fmt(summary.get("eval_return_mean"), 1),
        "return_std": fmt(summary.get("eval_return_std"), 1),
        "x_velocity": "",
        "terms": "",
        "variant": rel.split(os.sep)[1] if len(rel.split(os.sep)) > 2 else "",
        "run_dir": rel,
        "last10_rollouts_mean": fmt(sum(vals) / len(vals), 0) if vals else "",
        "last10_rollouts_min": fmt(min(vals), 0) if vals else "",
        "last10_rollouts_max": fmt(max(vals), 0) if vals else "",
    }


def find_unevaluated(root):
    """Train-policy directories (train_policy.yaml) that have no evaluation*.yaml."""
    out = []
    for base, dirs, files in os.walk(root):
        dirs.sort()
        if "train_policy.yaml" in files and not any(rd.is_evaluation(f) for f in files):
            out.append(base)
    return sorted(out)


def markdown(rows):
    head = ["task", "mode", "variant", "IRL seed", "env steps", "protocol", "return", "x-vel", "terms",
            "rollouts, last %d iterations: mean (min to max)" % LAST, "run directory"]
    out = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for r in rows:
        ret = "%s +- %s" % (r["return_mean"], r["return_std"]) if r["return_mean"] else ""
        last = ("%s (%s to %s)" % (r["last10_rollouts_mean"], r["last10_rollouts_min"], r["last10_rollouts_max"])
                if r.get("last10_rollouts_mean") else "")
        out.append("| " + " | ".join(str(v) for v in [
            r["task"], r["mode"], r["variant"], r["irl_seed"] or "not recorded", r["env_steps"], r["protocol"],
            ret, r["x_velocity"], r["terms"], last, "`%s`" % r["run_dir"]]) + " |")
    return "\n".join(out)


def cells_markdown(cells, rows):
    """The pooled cells as a Markdown table; a problem with a cell ends the script."""
    by_run = {}
    for r in rows:
        by_run.setdefault(r["run_dir"], {})[r["protocol"]] = r
    head = ["cell", "protocol", "runs", "mean +- population std over the runs", "worst run",
            "every run (IRL seed: return)"]
    out = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for c in cells:
        name, runs = c.get("cell"), c.get("runs") or []
        if not name or len(runs) < 2:
            sys.exit("runs_table: cells: each cell needs a name and at least two runs: %r" % (c,))
        for run in runs:
            if run not in by_run:
                sys.exit("runs_table: cells: %s: no evaluated run directory %s" % (name, run))
        firsts = [next(iter(by_run[run].values())) for run in runs]
        for key in ("task", "env_steps"):
            if len(set(str(f[key]) for f in firsts)) > 1:
                sys.exit("runs_table: cells: %s: the runs differ in %s (%s)" %
                         (name, key, ", ".join(str(f[key]) for f in firsts)))
        protocols = sorted(set.intersection(*(set(by_run[run]) for run in runs)))
        for proto in protocols:
            picked = [by_run[run][proto] for run in runs]
            # the unrounded means where the row has them (rounding once, from the evaluation file)
            means = [float(p["return_mean_raw"]) if p.get("return_mean_raw") is not None
                     else float(p["return_mean"]) for p in picked]
            mean = sum(means) / len(means)
            std = math.sqrt(sum((m - mean) ** 2 for m in means) / len(means))  # population std (n)
            every = ", ".join("%s: %.0f" % (p["irl_seed"] or "?", m) for p, m in zip(picked, means))
            out.append("| %s | %s | %d | **%.0f +- %.0f** | %.0f | %s |" % (name, proto, len(means), mean, std,
                                                                          min(means), every))
    return "\n".join(out)


def replace_block(text, begin, end, body):
    a, b = text.index(begin) + len(begin), text.index(end)
    return text[:a] + "\n" + body + "\n" + text[b:]


def main(argv):
    args = list(argv)
    opts = {}
    for key in ("--csv", "--runs-md", "--cells-md", "--results-md", "--cells"):
        if key in args:
            i = args.index(key)
            if i + 1 >= len(args):
                sys.exit("runs_table: %s needs a value" % key)
            opts[key] = args[i + 1]
            del args[i:i + 2]
    if any(a.startswith("--") for a in args) or len(args) > 1:
        sys.exit(__doc__)
    root = args[0] if args else "docs/results"
    if not os.path.isdir(root):
        sys.exit("runs_table: no folder %s" % root)
    cells_file = opts.get("--cells", os.path.join(root, "cells.yaml"))
    cells = None
    if "--cells" in opts or os.path.exists(cells_file):
        cells = rd.load_yaml(cells_file) or []
        if not isinstance(cells, list):
            sys.exit("runs_table: %s: expected a list of cells" % cells_file)
    runs_md = opts.get("--runs-md", opts.get("--results-md"))
    cells_md_file = opts.get("--cells-md")
    if cells_md_file is None and cells is not None:
        cells_md_file = opts.get("--results-md")
    if "--cells-md" in opts and cells is None:
        sys.exit("runs_table: --cells-md %s: no cells file (%s)" % (cells_md_file, cells_file))
    texts = {}  # every Markdown file to rewrite, read and checked before anything is written
    for path, begin, end in ((runs_md, BEGIN, END), (cells_md_file, CELLS_BEGIN, CELLS_END)):
        if not path:
            continue
        if path not in texts:
            try:
                with open(path) as f:
                    texts[path] = f.read()
            except OSError as e:
                sys.exit("runs_table: %s: %s" % (path, e))
        if begin not in texts[path] or end not in texts[path]:
            sys.exit("runs_table: %s has no %s ... %s markers" % (path, begin, end))
    rows = [row(root, r, e) for r in rd.find_runs(root) for e in rd.evaluation_files(r)]
    modes_of_copies(rows)
    rows.sort(key=lambda r: (r["task"], r["mode"], r["variant"], r["irl_seed"], r["run_dir"]))
    cells_md = cells_markdown(cells, rows) if cells is not None else None  # checked before writing
    out_csv = opts.get("--csv", os.path.join(root, "runs.csv"))
    tmp = out_csv + ".tmp"
    with open(tmp, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=COLUMNS, extrasaction="ignore")
        w.writeheader()
        w.writerows(rows)
    os.replace(tmp, out_csv)
    print("runs_table: %d runs -> %s" % (len(rows), out_csv))
    if runs_md:
        every = rows + [unevaluated_row(root, r) for r in find_unevaluated(root)]
        every.sort(key=lambda r: (r["task"], r["mode"], r["variant"], r["irl_seed"], r["run_dir"]))
        texts[runs_md] = replace_block(texts[runs_md], BEGIN, END, markdown(every))
    if cells_md_file:
        texts[cells_md_file] = replace_block(texts[cells_md_file], CELLS_BEGIN, CELLS_END, cells_md)
    for path, text in texts.items():
        with open(path + ".tmp", "w") as f:
            f.write(text)
        os.replace(path + ".tmp", path)
    if runs_md:
        print("runs_table: table of %d runs -> %s" % (len(rows), runs_md))
    if cells_md_file:
        print("runs_table: %d cells -> %s" % (len(cells), cells_md_file))


if __name__ == "__main__":
    try:
        main(sys.argv[1:])
    except rd.RunDirError as e:  # a malformed file of a run directory (or the cells file), named
        sys.exit("runs_table: %s" % e)
