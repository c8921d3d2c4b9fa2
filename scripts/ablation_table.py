#!/usr/bin/env python3
"""Markdown table of an ablation directory written by scripts/ablation:
one row per variant with the learner's evaluated return, x-velocity, Pearson r (with and
without the learner's rollouts), W1, env steps, wall time and the selected terms."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import treward_run_dir as rd  # noqa: E402


def row(out, variant):
    d = os.path.join(out, variant)
    ev_path = os.path.join(d, rd.EVALUATION)
    if not os.path.exists(ev_path):
        return f'| {variant} | (not finished) | | | | | | |'
    ev = rd.read_evaluation(ev_path)
    last = rd.metrics(d)[-1]
    wall = ''
    if os.path.exists(os.path.join(d, 'wall_s')):
        with open(os.path.join(d, 'wall_s')) as f:
            wall = f.read().strip()
    pooled = ev['learner']['pooled']
    corr = ev.get('correlation', {})
    w1 = ev.get('wasserstein', {}).get('w1', float('nan'))
    rootx_terms = sum('rootx_vel' in t for t in ev['reward_expression'].split(' '))
    return ('| {v} | {r:.0f} +- {s:.0f} | {vx:.2f} | {p:.3f} / {pw:.3f} | {w1:.2f} | {steps} | {wall} | {rx} |'
            .format(v=variant, r=pooled['return_mean'], s=pooled['return_std'], vx=pooled['mean_x_velocity'],
                    p=corr.get('pearson', float('nan')), pw=corr.get('pearson_without_learner', float('nan')),
                    w1=w1, steps=last['env_steps_total'], wall=wall, rx=rootx_terms))


def main():
    out, variants = sys.argv[1], sys.argv[2:]
    print('| variant | learner return (3 x 10, det.) | vx (m/s) | Pearson r / without learner | W1 | env steps | wall (s) | terms with rootx_vel |')
    print('|---|---|---|---|---|---|---|---|')
    for v in variants:
        print(row(out, v))


if __name__ == '__main__':
    main()
