#!/usr/bin/env python3
"""scripts/verdict_table.py on made-up run directories: each run's class from its return ratio,
the verdict against it for the final policy and for every iteration of metrics.csv, and the
false alarms and missed failures counted."""
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

import yaml

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from unit_main import main  # noqa: E402

SCRIPT = os.path.join(HERE, '..', '..', 'scripts', 'verdict_table.py')


def run_dir(root, name, ret, expert, verdict, gap_state, gap, iterations):
    d = os.path.join(root, name)
    os.makedirs(d)
    ev = {'task': 'hopper', 'learner': {'pooled': {'return_mean': ret}}, 'expert_return': expert,
          'return_ratio': ret / expert,
          'verdict': {'verdict': verdict, 'largest_gap': gap, 'largest_gap_state': gap_state,
                      'demos_against_demos_gap': 0.1, 'gap_limit': 2.0, 'length_ratio': 1.0}}
    with open(os.path.join(d, 'evaluation.yaml'), 'w') as f:
        yaml.safe_dump(ev, f)
    with open(os.path.join(d, 'metrics.csv'), 'w') as f:
        f.write('iteration,return_gt_mean,verdict,largest_gap,largest_gap_state,length_ratio\n')
        for i, (r, v) in enumerate(iterations, 1):
            f.write(f'{i},{r},{v},1.0,rootx_vel,1.0\n')
    return d


class VerdictTable(unittest.TestCase):
    def setUp(self):
        self.root = tempfile.mkdtemp(prefix='treward_verdict_table_')

    def tearDown(self):
        shutil.rmtree(self.root)

    def test_counts_each_run_and_iteration_in_its_cell(self):
        runs = [
            run_dir(self.root, 'walks', 2900, 3000, 'does', 'rootx_vel', 0.5, [(100, 'does_not'), (2800, 'does')]),
            run_dir(self.root, 'stands', 900, 3000, 'does_not', 'rootx_vel', 4.0, [(900, 'does_not')]),
            run_dir(self.root, 'false_alarm', 2700, 3000, 'does_not', 'thigh', 2.5, [(2700, 'does_not')]),
            run_dir(self.root, 'between', 2000, 3000, 'does', 'rootx_vel', 1.5, [(2000, 'does')]),
        ]
        md = os.path.join(self.root, 'table.md')
        out = subprocess.run([sys.executable, SCRIPT] + runs + ['--markdown', md], capture_output=True, text=True)
        self.assertEqual(out.returncode, 0, out.stderr)
        text = out.stdout
        with open(md) as f:
            self.assertEqual(f.read(), text)
        self.assertIn('| stands | hopper | 900 | 3000 | 0.30 | failure | does_not | - | 1.00 | rootx_vel 4.00 |', text)
        self.assertIn('| walks | hopper | 2900 | 3000 | 0.97 | success | does |', text)
        # final policies: does = walks (success) + between; does not = false_alarm (success) + stands
        self.assertIn('| "does what the demos do" | 1 | 1 | 0 |', text)
        self.assertIn('| "does not" | 1 | 0 | 1 |', text)
        self.assertIn('False alarms ("does not" at >= 0.8 x expert): 1 of 2; '
                      'missed failures ("does" below 0.5 x expert): 0 of 1.', text)
        # per iteration: 5 iterations; walks' first (100 / 3000, does_not) is a caught failure
        self.assertIn('per iteration (5 iterations of 4 runs)', text)
        per_iteration = text.split('per iteration')[1]
        self.assertIn('| "does not" | 1 | 0 | 2 |', per_iteration)

    def test_travel_verdict_and_an_earlier_metrics_csv_judged_again(self):
        d = os.path.join(self.root, 'travels')
        os.makedirs(d)
        ev = {'task': 'hopper', 'learner': {'pooled': {'return_mean': 2700}}, 'expert_return': 3000,
              'return_ratio': 0.9,
              'verdict': {'verdict': 'does', 'largest_gap': 2.5, 'largest_gap_state': 'thigh',
                          'demos_against_demos_gap': 0.1, 'gap_limit': 2.0, 'length_ratio': 1.0,
                          'min_length_ratio': 0.8, 'base_travels': True, 'travel_state': 'rootx_vel',
                          'demo_speed': 2.0, 'speed': 1.9, 'progress_ratio': 0.95, 'min_progress_ratio': 0.8}}
        with open(os.path.join(d, 'evaluation.yaml'), 'w') as f:
            yaml.safe_dump(ev, f)
        with open(os.path.join(d, 'metrics.csv'), 'w') as f:  # no progress_ratio column: an earlier file
            f.write('iteration,return_gt_mean,x_velocity_mean,verdict,largest_gap,largest_gap_state,length_ratio\n')
            f.write('1,300,0.5,does_not,3.0,rootx_vel,1.0\n')    # 0.25 of the distance: does not
            f.write('2,2700,1.9,does_not,2.5,thigh,1.0\n')       # the gap rule's false alarm: does
            f.write('3,2000,2.0,does,1.0,thigh,0.5\n')           # half the length: does not
        out = subprocess.run([sys.executable, SCRIPT, d], capture_output=True, text=True)
        self.assertEqual(out.returncode, 0, out.stderr)
        self.assertIn('| travels | hopper | 2700 | 3000 | 0.90 | success | does | 0.950 | 1.00 | thigh 2.50 |', out.stdout)
        # --compare: an earlier verdict of the same rollouts beside it (here the gap rule's false alarm)
        ev['verdict'] = dict(ev['verdict'], verdict='does_not', base_travels=False)
        with open(os.path.join(d, 'gap_rule_evaluation.yaml'), 'w') as f:
            yaml.safe_dump(ev, f)
        cmp = subprocess.run([sys.executable, SCRIPT, d, '--compare', 'gap_rule_evaluation.yaml'],
                             capture_output=True, text=True)
        self.assertEqual(cmp.returncode, 0, cmp.stderr)
        self.assertIn('| thigh 2.50 | 2.00 | 0.10 |  | does_not |', cmp.stdout)
        self.assertIn('final policy, gap_rule_evaluation.yaml (1 runs)', cmp.stdout)
        self.assertIn('False alarms ("does not" at >= 0.8 x expert): 1 of 1', cmp.stdout)
        per_iteration = out.stdout.split('per iteration')[1]
        self.assertIn('(3 iterations of 1 runs; 3 judged again from an earlier metrics.csv)', per_iteration)
        self.assertIn('| "does what the demos do" | 1 | 0 | 0 |', per_iteration)
        self.assertIn('| "does not" | 0 | 1 | 1 |', per_iteration)
        # a metrics.csv with the column keeps its recorded verdict
        with open(os.path.join(d, 'metrics.csv'), 'w') as f:
            f.write('iteration,return_gt_mean,x_velocity_mean,verdict,largest_gap,largest_gap_state,length_ratio,progress_ratio\n')
            f.write('1,300,1.9,does_not,3.0,rootx_vel,1.0,0.2\n')
        out = subprocess.run([sys.executable, SCRIPT, d], capture_output=True, text=True)
        self.assertIn('(1 iterations of 1 runs)', out.stdout)
        self.assertIn('| "does not" | 0 | 0 | 1 |', out.stdout.split('per iteration')[1])

    def test_no_evaluated_run_is_an_error(self):
        os.makedirs(os.path.join(self.root, 'empty'))
        out = subprocess.run([sys.executable, SCRIPT, os.path.join(self.root, 'empty')], capture_output=True, text=True)
        self.assertEqual(out.returncode, 1)
        self.assertIn('no run directory with an evaluation.yaml', out.stderr)


if __name__ == '__main__':
    main('test_verdict_table', VerdictTable)
