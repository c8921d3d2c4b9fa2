#!/usr/bin/env python3
"""scripts/kept_table.py on made-up run directories: the last iteration's evaluation against the
kept one's, the kept iteration's check from metrics.csv, the spread of the check's return, the
mean over the runs that have both, and a run without kept.yaml left out by name."""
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

SCRIPT = os.path.join(HERE, '..', '..', 'scripts', 'kept_table.py')


def evaluation(path, ret, expert, verdict):
    with open(path, 'w') as f:
        yaml.safe_dump({'task': 'hopper', 'learner': {'pooled': {'return_mean': ret}}, 'expert_return': expert,
                        'return_ratio': ret / expert, 'verdict': {'verdict': verdict}}, f)


def run_dir(root, name, kept, checks, last=None, kept_return=None):
    """checks: per iteration (check_verdict, distance, length, check return)."""
    d = os.path.join(root, name)
    os.makedirs(d)
    with open(os.path.join(d, 'metrics.csv'), 'w') as f:
        f.write('iteration,return_gt_mean,check_verdict,check_length_ratio,check_progress_ratio,check_wasserstein,'
                'check_return_gt,kept\n')
        best = 0
        for i, (v, dist, length, ret) in enumerate(checks, 1):
            best = kept if i >= kept else i
            f.write('%d,100,%s,%s,%s,0.3,%s,%d\n' % (i, v, length, dist, ret, best))
    with open(os.path.join(d, 'kept.yaml'), 'w') as f:
        yaml.safe_dump({'kept_iteration': kept, 'iterations': len(checks), 'last_reward': 'reward_iter_%03d.yaml'
                        % len(checks)}, f)
    if kept_return is not None:
        evaluation(os.path.join(d, 'evaluation.yaml'), kept_return, 3000.0, 'does')
    if last is not None:
        evaluation(os.path.join(d, 'last_evaluation.yaml'), last, 3000.0, 'does_not')
    return d


class KeptTable(unittest.TestCase):
    def setUp(self):
        self.root = tempfile.mkdtemp(prefix='treward_kept_table_')

    def tearDown(self):
        shutil.rmtree(self.root, ignore_errors=True)

    def run_script(self, *args):
        p = subprocess.run([sys.executable, SCRIPT] + list(args), stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                           universal_newlines=True)
        return p.returncode, p.stdout, p.stderr

    def test_last_against_kept(self):
        a = run_dir(self.root, 'hopper_a', 2, [('does_not', 0.3, 0.4, 900), ('does', 1.1, 1.0, 3300),
                                              ('does_not', 0.3, 0.3, 850)], last=600.0, kept_return=3000.0)
        b = run_dir(self.root, 'hopper_b', 3, [('does', 0.9, 0.9, 2500), ('does', 1.0, 1.0, 2600),
                                              ('does', 0.95, 1.0, 2700)], last=2400.0, kept_return=2700.0)
        c = os.path.join(self.root, 'no_keep')
        os.makedirs(c)
        md = os.path.join(self.root, 'table.md')
        rc, out, err = self.run_script(a, b, c, '--markdown', md)
        self.assertEqual(rc, 0, err)
        self.assertIn('| hopper_a | 600 (0.20), does_not | **3000 (1.00), does** | 2 of 3 | does, 1.10, 1.00 | 850 - 3300 |',
                      out)
        self.assertIn('| hopper_b | 2400 (0.80), does_not | **2700 (0.90), does** | 3 of 3 | does, 0.95, 1.00 | '
                      '2500 - 2700 |', out)
        self.assertIn('| mean of 2 runs | 1500 (0.50) | **2850 (0.95)** |', out)
        self.assertIn('no_keep: no kept.yaml', err)
        with open(md) as f:
            self.assertEqual(f.read(), out)

    def test_a_run_without_its_last_evaluation_shows_what_it_has_and_no_mean(self):
        a = run_dir(self.root, 'ant', 1, [('does_not', 0.0, 1.0, 900)], kept_return=950.0)
        rc, out, err = self.run_script(a)
        self.assertEqual(rc, 0, err)
        self.assertIn('| ant | - | **950 (0.32), does** | 1 of 1 |', out)
        self.assertNotIn('mean of', out)

    def test_nothing_to_show_is_an_error(self):
        rc, out, err = self.run_script(self.root)
        self.assertEqual(rc, 1)
        self.assertIn('no run with kept.yaml', err)


if __name__ == '__main__':
    main('test_kept_table', KeptTable)
