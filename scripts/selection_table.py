#!/usr/bin/env python3
"""A markdown table of selection files (treward select --out ...): per file the terms with
their bootstrap selection frequency, and whether a forward-velocity term and a height term
were selected.

    /usr/bin/python3 scripts/selection_table.py docs/results/selection_stability/*.yaml

The forward-velocity and height state names per task are those of config/tasks/*.yaml
(HalfCheetah, Hopper, Walker2d: rootx_vel and rootz; Ant: torso_vx and torso_z). A term
"contains" one when the name is one of its factors.
"""
import os
import re
import sys

import yaml

VELOCITY = {'half_cheetah': 'rootx_vel', 'hopper': 'rootx_vel', 'walker2d': 'rootx_vel', 'ant': 'torso_vx'}
HEIGHT = {'half_cheetah': 'rootz', 'hopper': 'rootz', 'walker2d': 'rootz', 'ant': 'torso_z'}


def factors(expr):
    return set(re.sub(r'\^\d+', '', f) for f in expr.split('*'))


def row(path):
    with open(path) as f:
        doc = yaml.safe_load(f)
    task = doc.get('task', '')
    terms = [t['expr'] for t in doc['terms']]
    freq = doc.get('selection', {}).get('selection_frequency') or [None] * len(terms)

    def best(name):
        hits = [(f if f is not None else -1, t) for t, f in zip(terms, freq) if name in factors(t)]
        if not hits:
            return 'no'
        f, t = max(hits)
        return '`%s` (%s)' % (t, '%.2f' % f if f >= 0 else '-')

    listed = ', '.join('%s %s' % (t, '%.2f' % f if f is not None and f >= 0 else '-') for t, f in zip(terms, freq))
    known = [f for f in freq if f is not None and f >= 0]
    low = sum(1 for f in known if f < 0.5)
    return '| %s | %d | %s | %s | %s | %s |' % (
        os.path.basename(path), len(terms), best(VELOCITY.get(task, 'rootx_vel')), best(HEIGHT.get(task, 'rootz')),
        '%d of %d' % (low, len(known)) if known else '-', listed)


def main(paths):
    if not paths:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    print('| selection file | terms | forward velocity (freq) | height (freq) | terms below 0.5 | terms (bootstrap frequency) |')
    print('|---|---|---|---|---|---|')
    for p in paths:
        try:
            print(row(p))
        except (OSError, KeyError, TypeError, yaml.YAMLError) as e:
            print('selection_table: %s: %s' % (p, e), file=sys.stderr)
            return 1
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv[1:]))
