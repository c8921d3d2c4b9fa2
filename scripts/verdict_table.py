#!/usr/bin/env python3
"""The verdict against the ground truth: a confusion table over run directories.

    scripts/verdict_table.py RUN_DIR [RUN_DIR ...] [--evaluation FILE] [--compare FILE] [--markdown OUT.md]

Each RUN_DIR is a finished run with `treward evaluate`'s evaluation.yaml (gymnasium protocol;
--evaluation names another file of the run, e.g. one written by an earlier treward) and its
metrics.csv. --compare names a second evaluation file of each run (e.g. gap_rule_evaluation.yaml,
an earlier treward's verdict on the same rollouts): its verdict becomes a column and gets its own
final-policy table. A run counts as a success when its learner returns >= 0.8 x the expert
demos' return (evaluation.yaml's return_ratio), as a failure below 0.5 x; in between it is
shown but not counted. The verdict (evaluation.yaml's `verdict`, computed without the ground
truth) is set against that class for the final policy, and for every iteration of metrics.csv
(the iteration's rollouts: its `verdict` column against its return_gt_mean over the same
expert return), and for the reference sets evaluation.yaml judged beside the learner (the bag's
non-expert demos, the expert policy's rollouts). Prints the tables (markdown) with the verdict's
inputs for each run.

Where the demos' base travels, the verdict is decided by the distance per episode (the
`progress_ratio` column of metrics.csv). A metrics.csv written before that column existed holds
the earlier gap verdict; its iterations are then judged again from the columns it has: the
distance ratio from x_velocity_mean (the simulator's forward velocity of the base, the same
quantity as the base's velocity state) over the demos' speed of evaluation.yaml, times
length_ratio. The table's title counts those iterations.
"""
import argparse
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import treward_run_dir as rd  # noqa: E402

SUCCESS, FAILURE = 0.8, 0.5


def klass(ratio):
    if ratio is None or not math.isfinite(ratio):
        return None
    return 'success' if ratio >= SUCCESS else 'failure' if ratio < FAILURE else 'between'


def read_run(d, evaluation=rd.EVALUATION):
    ev_path = os.path.join(d, evaluation)
    if not os.path.exists(ev_path):
        return None
    ev = rd.read_evaluation(ev_path)
    v = ev.get('verdict') or {}
    run = {
        'dir': d,
        'name': os.path.basename(os.path.normpath(d)),
        'task': ev.get('task', ''),
        'return': ev['learner']['pooled']['return_mean'],
        'expert': ev.get('expert_return', float('nan')),
        'ratio': ev.get('return_ratio', float('nan')),
        'verdict': v.get('verdict', 'not_measured'),
        'gap': v.get('largest_gap', float('nan')),
        'gap_state': v.get('largest_gap_state', ''),
        'holdout': v.get('demos_against_demos_gap', float('nan')),
        'limit': v.get('gap_limit', float('nan')),
        'length_ratio': v.get('length_ratio', float('nan')),
        'travels': bool(v.get('base_travels', False)),
        'progress_ratio': v.get('progress_ratio', float('nan')),
        'reconstructed': 0,
        'non_expert': (ev.get('non_expert_verdict') or {}).get('verdict', ''),
        'non_expert_gap': (ev.get('non_expert_verdict') or {}).get('largest_gap', float('nan')),
        'iterations': [],
        'references': [],
    }
    # The same verdict on the bag's non-expert demos and on the expert policy's rollouts: sets
    # whose class is known (their ground-truth returns), not learners.
    samples = (ev.get('correlation') or {}).get('samples') or []
    ne = [s[1] for s in samples if s and s[0] == 'non_expert_demos']
    if ev.get('non_expert_verdict') and ne and run['expert']:
        run['references'].append(('non-expert demos', ev['non_expert_verdict']['verdict'],
                                  sum(ne) / len(ne) / run['expert']))
    if ev.get('expert_policy_verdict') and ev.get('expert_policy') and run['expert']:
        run['references'].append(('expert policy', ev['expert_policy_verdict']['verdict'],
                                  ev['expert_policy']['pooled']['return_mean'] / run['expert']))
    min_len = v.get('min_length_ratio', 0.8)
    min_progress = v.get('min_progress_ratio', 0.8)
    for r in rd.metrics(d, missing_ok=True):
        verdict = r.get('verdict')
        if verdict not in ('does', 'does_not'):
            continue
        if run['travels'] and 'progress_ratio' not in r:
            # an earlier metrics.csv: the travel verdict from its own columns
            progress = r['x_velocity_mean'] / v['demo_speed'] * r['length_ratio']
            verdict = 'does' if r['length_ratio'] >= min_len and progress >= min_progress else 'does_not'
            run['reconstructed'] += 1
        ratio = r['return_gt_mean'] / run['expert'] if run['expert'] else float('nan')
        run['iterations'].append((r['iteration'], verdict, ratio))
    return run


def confusion(pairs):
    """pairs: (verdict, class) -> counts[verdict][class]."""
    c = {v: {'success': 0, 'between': 0, 'failure': 0} for v in ('does', 'does_not')}
    for verdict, k in pairs:
        if verdict in c and k in c[verdict]:
            c[verdict][k] += 1
    return c


def confusion_md(title, c):
    lines = [f'| {title} | learner >= {SUCCESS} x expert | between | learner < {FAILURE} x expert |',
             '|---|---|---|---|']
    for v, label in (('does', '"does what the demos do"'), ('does_not', '"does not"')):
        lines.append(f'| {label} | {c[v]["success"]} | {c[v]["between"]} | {c[v]["failure"]} |')
    succ = c['does']['success'] + c['does_not']['success']
    fail = c['does']['failure'] + c['does_not']['failure']
    lines.append('')
    lines.append(f'False alarms ("does not" at >= {SUCCESS} x expert): {c["does_not"]["success"]} of {succ}; '
                 f'missed failures ("does" below {FAILURE} x expert): {c["does"]["failure"]} of {fail}.')
    return '\n'.join(lines)


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('runs', nargs='+')
    ap.add_argument('--evaluation', default=rd.EVALUATION, help='the evaluation file of each run')
    ap.add_argument('--compare', help="a second evaluation file of each run: its verdict beside the first's")
    ap.add_argument('--markdown', help='also write the tables to this file')
    a = ap.parse_args(argv)
    runs = [r for r in (read_run(d, a.evaluation) for d in a.runs) if r]
    if not runs:
        print(f'verdict_table: no run directory with an {a.evaluation}', file=sys.stderr)
        return 1
    compared = {}
    if a.compare:
        for r in runs:
            c = read_run(r['dir'], a.compare)
            if c:
                compared[r['name']] = c['verdict']
    extra_h = f' {a.compare} |' if a.compare else ''
    out = ['| run | task | learner return | expert | ratio | class | verdict | distance ratio | length ratio | '
           'largest gap (spreads) | limit | demos vs demos | non-expert demos |' + extra_h,
           '|---|---|---|---|---|---|---|---|---|---|---|---|---|' + ('---|' if a.compare else '')]
    for r in sorted(runs, key=lambda r: (r['task'], r['name'])):
        ne = f'{r["non_expert"]} ({r["non_expert_gap"]:.2f})' if r['non_expert'] else ''
        dist = f'{r["progress_ratio"]:.3f}' if r['travels'] else '-'
        extra = f' {compared.get(r["name"], "")} |' if a.compare else ''
        out.append(f'| {r["name"]} | {r["task"]} | {r["return"]:.0f} | {r["expert"]:.0f} | {r["ratio"]:.2f} | '
                   f'{klass(r["ratio"])} | {r["verdict"]} | {dist} | {r["length_ratio"]:.2f} | '
                   f'{r["gap_state"]} {r["gap"]:.2f} | {r["limit"]:.2f} | {r["holdout"]:.2f} | {ne} |' + extra)
    out.append('')
    out.append(confusion_md(f'final policy ({len(runs)} runs)', confusion((r['verdict'], klass(r['ratio'])) for r in runs)))
    if compared:
        out.append('')
        out.append(confusion_md(f'final policy, {a.compare} ({len(compared)} runs)',
                                confusion((compared[r['name']], klass(r['ratio'])) for r in runs if r['name'] in compared)))
    its = [(v, klass(ratio)) for r in runs for (_, v, ratio) in r['iterations']]
    if its:
        out.append('')
        rec = sum(r['reconstructed'] for r in runs)
        note = f'; {rec} judged again from an earlier metrics.csv' if rec else ''
        out.append(confusion_md(f'per iteration ({len(its)} iterations of {sum(1 for r in runs if r["iterations"])} runs{note})',
                                confusion(its)))
    refs = [(r['name'], what, v, ratio) for r in runs for (what, v, ratio) in r['references']]
    if refs:
        out.append('')
        out.append('| reference set | of the run\'s bag | return / expert | class | verdict |')
        out.append('|---|---|---|---|---|')
        for name, what, v, ratio in refs:
            out.append(f'| {what} | {name} | {ratio:.2f} | {klass(ratio)} | {v} |')
        out.append('')
        out.append(confusion_md(f'reference sets ({len(refs)})', confusion((v, klass(ratio)) for _, _, v, ratio in refs)))
    text = '\n'.join(out) + '\n'
    print(text, end='')
    if a.markdown:
        rd.write_text_atomic(a.markdown, text)
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv[1:]))
