#!/usr/bin/env python3
"""What the kept iteration changes: for each run, the last iteration's policy against the one
the run keeps (irl.keep: verdict), both scored by the ground truth.

    scripts/kept_table.py RUN_DIR [RUN_DIR ...] [--markdown OUT.md]

Each RUN_DIR is a finished run with kept.yaml, evaluation.yaml (`treward evaluate --run`: the
kept policy) and last_evaluation.yaml (the last iteration's policy, policy_last.bin, evaluated
the same way; scripts/untuned_bags writes it). A run learns the same whichever it keeps, so the
last iteration's figure is that of `irl.keep: last`. The table: the return of each (x the
expert demos' return) and its verdict, the kept iteration and what its policy check measured
(metrics.csv's check_* columns), and the spread of the check's ground-truth return over the
run's iterations (how far the policy swings from one iteration to the next). A run without
last_evaluation.yaml (its kept iteration is its last, or it was not evaluated) shows only what
it has. The mean over the runs closes the table.
"""
import argparse
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import treward_run_dir as rd  # noqa: E402


def number(cell):
    """A metrics.csv cell (rd.metrics: numbers as numbers) as a float; NaN where it is not one."""
    return float(cell) if isinstance(cell, (int, float)) else float('nan')


def scored(path):
    if not os.path.exists(path):
        return None
    ev = rd.read_evaluation(path)
    return {'return': ev['learner']['pooled']['return_mean'], 'ratio': ev.get('return_ratio', float('nan')),
            'verdict': (ev.get('verdict') or {}).get('verdict', 'not_measured')}


def read_run(d):
    kept_path = os.path.join(d, rd.KEPT)
    if not os.path.exists(kept_path):
        return None
    kept = rd.read(d, rd.KEPT)
    rows = rd.metrics(d)
    checks = [number(r.get('check_return_gt')) for r in rows]
    checks = [c for c in checks if math.isfinite(c)]
    k = int(kept['kept_iteration'])
    row = rows[k - 1] if 0 < k <= len(rows) else {}
    return {'name': os.path.basename(os.path.normpath(d)), 'kept': k, 'iterations': int(kept['iterations']),
            'check_verdict': row.get('check_verdict', ''), 'check_distance': number(row.get('check_progress_ratio')),
            'check_length': number(row.get('check_length_ratio')),
            'check_min': min(checks) if checks else float('nan'), 'check_max': max(checks) if checks else float('nan'),
            'kept_eval': scored(os.path.join(d, rd.EVALUATION)),
            'last_eval': scored(os.path.join(d, rd.LAST_EVALUATION))}


def cell(e):
    if e is None:
        return '-'
    return '%.0f (%.2f), %s' % (e['return'], e['ratio'], e['verdict'])


def table(runs):
    lines = ['| run | last iteration: return (x expert), verdict | **kept**: return (x expert), verdict | kept iteration | '
             'its check: verdict, distance, length | check return over the iterations (min - max) |',
             '|---|---|---|---|---|---|']
    for r in runs:
        lines.append('| %s | %s | **%s** | %d of %d | %s, %.2f, %.2f | %.0f - %.0f |' % (
            r['name'], cell(r['last_eval']), cell(r['kept_eval']), r['kept'], r['iterations'], r['check_verdict'],
            r['check_distance'], r['check_length'], r['check_min'], r['check_max']))
    both = [r for r in runs if r['last_eval'] and r['kept_eval']]
    if both:
        mean = lambda key, which: sum(r[which][key] for r in both) / len(both)  # noqa: E731
        lines.append('| mean of %d runs | %.0f (%.2f) | **%.0f (%.2f)** | | | |' % (
            len(both), mean('return', 'last_eval'), mean('ratio', 'last_eval'), mean('return', 'kept_eval'),
            mean('ratio', 'kept_eval')))
    return '\n'.join(lines) + '\n'


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    ap.add_argument('runs', nargs='+')
    ap.add_argument('--markdown', help='also write the table to this file')
    a = ap.parse_args(argv)
    runs = []
    for d in a.runs:
        r = read_run(d)
        if r is None:
            print('kept_table: %s: no kept.yaml (a run of irl.keep: last, or not finished): left out' % d,
                  file=sys.stderr)
        else:
            runs.append(r)
    if not runs:
        print('kept_table: no run with kept.yaml', file=sys.stderr)
        return 1
    text = table(runs)
    sys.stdout.write(text)
    if a.markdown:
        rd.write_text_atomic(a.markdown, text)
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv[1:]))
