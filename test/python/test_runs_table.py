#!/usr/bin/env python3
"""scripts/runs_table.py on a made-up results folder: one row per evaluation*.yaml, the fields
read from the run directory (seed from settings.yaml or a seed file, env steps from metrics.csv,
mode from selection.yaml, protocol from evaluation.yaml), and the Markdown tables written between
their markers and nowhere else: every run (--runs-md, docs/results_runs.md) and the pooled cells
(--cells-md, docs/results_cells.md), or both into one file (--results-md)."""
import csv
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

SCRIPT = os.path.join(HERE, '..', '..', 'scripts', 'runs_table.py')


def write(path, text):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, 'w') as f:
        f.write(text)


def evaluation(bag, mean, std, vx, protocol=None, terminate=True, actions='deterministic'):
    cfg = {'episodes': 10, 'seeds': 3, 'terminate_when_unhealthy': terminate, 'actions': actions}
    if protocol:
        cfg['protocol'] = protocol
    body = {'task': 'hopper', 'config': cfg,
            'learner': {'pooled': {'episodes': 30, 'return_mean': mean, 'return_std': std,
                                   'mean_x_velocity': vx}}}
    return ('# treward evaluate --run /x/run --bag /data/%s\n' % bag) + yaml.safe_dump(body)


class RunsTable(unittest.TestCase):
    def setUp(self):
        self.root = tempfile.mkdtemp(prefix='treward_runs_table_')
        a = os.path.join(self.root, 'hopper', 'standard_seed2', 'irl_proposed')
        write(os.path.join(a, 'evaluation.yaml'), evaluation('hopper_demo.bag', 2454.06, 637.45, 1.6222, 'gymnasium'))
        write(os.path.join(a, 'evaluation_paper.yaml'),
              evaluation('hopper_demo.bag', 2716.9, 35.0, 1.718, terminate=False, actions='stochastic'))
        write(os.path.join(a, 'metrics.csv'), 'iteration,env_steps_total,return_gt_mean\n1,30000,100.4\n' +
              ''.join('%d,%d,%d\n' % (i, 30000 + 5000 * (i - 1), 1000 + 10 * i) for i in range(2, 76)))
        write(os.path.join(a, 'reward.yaml'), yaml.safe_dump({'terms': [{'expr': 'rootz'}, {'expr': 'rootx_vel'}]}))
        write(os.path.join(a, 'selection.yaml'), yaml.safe_dump({'selection': {'mode': 'proposed'}}))
        write(os.path.join(a, 'settings.yaml'), 'irl.seed: 2\nirl.iterations: 75\n')
        b = os.path.join(self.root, 'hopper', 'standard', 'irl_linear')
        write(os.path.join(b, 'evaluation.yaml'), evaluation('hopper_demo.bag', 2886.4, 50.1, 1.89))
        write(os.path.join(b, 'selection.yaml'), yaml.safe_dump({'selection': {'mode': 'linear'}}))
        write(os.path.join(b, 'seed'), '0\n')
        write(os.path.join(self.root, 'hopper', 'notes', 'readme.txt'), 'not a run')
        self.md = os.path.join(self.root, 'RESULTS.md')
        write(self.md, 'before\n<!-- runs-table:begin -->\nold table\n<!-- runs-table:end -->\nafter\n')

    def tearDown(self):
        shutil.rmtree(self.root, ignore_errors=True)

    def test_rows_come_from_the_run_directories(self):
        out = os.path.join(self.root, 'runs.csv')
        p = subprocess.run(['/usr/bin/python3', SCRIPT, self.root, '--csv', out, '--results-md', self.md],
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True)
        self.assertEqual(p.returncode, 0, p.stdout)
        with open(out) as f:
            rows = list(csv.DictReader(f))
        self.assertEqual(len(rows), 3, rows)  # two evaluations of one run, one of the other
        by = {(r['run_dir'], r['protocol']): r for r in rows}
        g = by[(os.path.join('hopper', 'standard_seed2', 'irl_proposed'), 'gymnasium')]
        self.assertEqual((g['task'], g['mode'], g['irl_seed'], g['env_steps'], g['terms'], g['bag'], g['variant']),
                         ('hopper', 'proposed', '2', '400000', '2', 'hopper_demo.bag', 'standard_seed2'))
        self.assertEqual((g['return_mean'], g['return_std'], g['x_velocity']), ('2454.1', '637.5', '1.62'))
        paper = by[(os.path.join('hopper', 'standard_seed2', 'irl_proposed'), 'paper')]
        self.assertEqual(paper['return_mean'], '2716.9')  # protocol read from the rollout rules
        lin = by[(os.path.join('hopper', 'standard', 'irl_linear'), 'gymnasium')]
        self.assertEqual((lin['mode'], lin['irl_seed'], lin['env_steps']), ('linear', '0', ''))
        # the learner's rollouts over the last 10 iterations (66..75: 1660..1750), empty without metrics
        self.assertEqual((g['last10_rollouts_mean'], g['last10_rollouts_min'], g['last10_rollouts_max']),
                         ('1705', '1660', '1750'))
        self.assertEqual(lin['last10_rollouts_mean'], '')
        with open(self.md) as f:
            text = f.read()
        self.assertTrue(text.startswith('before\n<!-- runs-table:begin -->\n'), text)
        self.assertTrue(text.endswith('<!-- runs-table:end -->\nafter\n'), text)
        self.assertNotIn('old table', text)
        self.assertEqual(text.count('| hopper |'), 3, text)
        self.assertIn('| 1705 (1660 to 1750) |', text)

    def test_cells_pool_the_listed_runs(self):
        c = os.path.join(self.root, 'hopper', 'standard', 'irl_proposed')
        write(os.path.join(c, 'evaluation.yaml'), evaluation('hopper_demo.bag', 2652.7, 72.0, 1.68, 'gymnasium'))
        write(os.path.join(c, 'metrics.csv'), 'iteration,env_steps_total\n75,400000\n')
        write(os.path.join(c, 'settings.yaml'), 'irl.seed: 1\n')
        cells = os.path.join(self.root, 'cells.yaml')
        write(cells, yaml.safe_dump([{'cell': 'Hopper proposed', 'runs': [
            'hopper/standard/irl_proposed', 'hopper/standard_seed2/irl_proposed']}]))
        write(self.md, 'a\n<!-- runs-table:begin -->\n<!-- runs-table:end -->\nb\n'
                       '<!-- cells-table:begin -->\nold\n<!-- cells-table:end -->\nc\n')
        p = subprocess.run(['/usr/bin/python3', SCRIPT, self.root, '--csv', os.path.join(self.root, 'r.csv'),
                            '--results-md', self.md],
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True)
        self.assertEqual(p.returncode, 0, p.stdout)
        with open(self.md) as f:
            text = f.read()
        # mean and population std of 2652.7 and 2454.06; only the protocol both runs have
        self.assertIn('| Hopper proposed | gymnasium | 2 | **2553 +- 99** | 2454 | 1: 2653, 2: 2454 |', text)
        self.assertNotIn('| Hopper proposed | paper', text)
        self.assertNotIn('old', text)
        self.assertTrue(text.endswith('<!-- cells-table:end -->\nc\n'), text)
        # runs of another budget cannot be pooled, and nothing is written then
        write(os.path.join(c, 'metrics.csv'), 'iteration,env_steps_total\n150,775000\n')
        before = text
        p = subprocess.run(['/usr/bin/python3', SCRIPT, self.root, '--csv', os.path.join(self.root, 'r2.csv'),
                            '--results-md', self.md],
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True)
        self.assertNotEqual(p.returncode, 0, p.stdout)
        self.assertIn('differ in env_steps', p.stdout)
        self.assertFalse(os.path.exists(os.path.join(self.root, 'r2.csv')))
        with open(self.md) as f:
            self.assertEqual(f.read(), before)

    def test_runs_and_cells_go_to_their_own_files(self):
        c = os.path.join(self.root, 'hopper', 'standard', 'irl_proposed')
        write(os.path.join(c, 'evaluation.yaml'), evaluation('hopper_demo.bag', 2652.7, 72.0, 1.68, 'gymnasium'))
        write(os.path.join(c, 'metrics.csv'), 'iteration,env_steps_total\n75,400000\n')
        write(os.path.join(c, 'settings.yaml'), 'irl.seed: 1\n')
        write(os.path.join(self.root, 'cells.yaml'), yaml.safe_dump([{'cell': 'Hopper proposed', 'runs': [
            'hopper/standard/irl_proposed', 'hopper/standard_seed2/irl_proposed']}]))
        runs_md = os.path.join(self.root, 'results_runs.md')
        cells_md = os.path.join(self.root, 'results_cells.md')
        write(runs_md, 'runs\n<!-- runs-table:begin -->\nold runs\n<!-- runs-table:end -->\nend\n')
        write(cells_md, 'cells\n<!-- cells-table:begin -->\nold cells\n<!-- cells-table:end -->\nend\n')
        results = os.path.join(self.root, 'RESULTS.md')
        write(results, 'the narrative, no tables\n')
        cmd = ['/usr/bin/python3', SCRIPT, self.root, '--csv', os.path.join(self.root, 'r.csv'),
               '--runs-md', runs_md, '--cells-md', cells_md]
        p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True)
        self.assertEqual(p.returncode, 0, p.stdout)
        with open(runs_md) as f:
            runs = f.read()
        with open(cells_md) as f:
            cells = f.read()
        self.assertTrue(runs.startswith('runs\n<!-- runs-table:begin -->\n| task |'), runs)
        self.assertTrue(runs.endswith('<!-- runs-table:end -->\nend\n'), runs)
        self.assertNotIn('old runs', runs)
        self.assertEqual(runs.count('| hopper |'), 4, runs)
        self.assertNotIn('Hopper proposed', runs)
        self.assertTrue(cells.startswith('cells\n<!-- cells-table:begin -->\n| cell |'), cells)
        self.assertIn('| Hopper proposed | gymnasium | 2 | **2553 +- 99** | 2454 | 1: 2653, 2: 2454 |', cells)
        self.assertTrue(cells.endswith('<!-- cells-table:end -->\nend\n'), cells)
        self.assertNotIn('| hopper |', cells)
        with open(results) as f:
            self.assertEqual(f.read(), 'the narrative, no tables\n')  # not named, not touched
        # a cells file without its markers: refused before either file is written
        write(cells_md, 'no markers\n')
        write(runs_md, 'runs\n<!-- runs-table:begin -->\nold runs\n<!-- runs-table:end -->\n')
        p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True)
        self.assertNotEqual(p.returncode, 0, p.stdout)
        self.assertIn('cells-table:begin', p.stdout)
        with open(runs_md) as f:
            self.assertIn('old runs', f.read())
        # --cells-md needs a cells file
        os.remove(os.path.join(self.root, 'cells.yaml'))
        write(cells_md, 'cells\n<!-- cells-table:begin -->\n<!-- cells-table:end -->\n')
        p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True)
        self.assertNotEqual(p.returncode, 0, p.stdout)
        self.assertIn('no cells file', p.stdout)

    def test_a_results_file_without_markers_is_refused_and_left_alone(self):
        write(self.md, 'no markers here\n')
        p = subprocess.run(['/usr/bin/python3', SCRIPT, self.root, '--csv', os.path.join(self.root, 'r.csv'),
                            '--results-md', self.md],
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True)
        self.assertNotEqual(p.returncode, 0, p.stdout)
        self.assertIn('markers', p.stdout)
        self.assertFalse(os.path.exists(os.path.join(self.root, 'r.csv')))  # nothing written
        with open(self.md) as f:
            self.assertEqual(f.read(), 'no markers here\n')

    def test_an_evaluation_of_an_earlier_policy_of_its_run_is_refused(self):
        a = os.path.join(self.root, 'hopper', 'standard_seed2', 'irl_proposed')
        with open(os.path.join(a, 'evaluation.yaml'), 'a') as f:
            f.write(yaml.safe_dump({'evaluated_run': {'directory': a, 'state': 'done', 'completed_iterations': 75}}))
        write(os.path.join(a, 'status.yaml'), 'state: done\ncompleted_iterations: 75\niterations: 75\n')
        run = lambda: subprocess.run(['/usr/bin/python3', SCRIPT, self.root], stdout=subprocess.PIPE,
                                     stderr=subprocess.STDOUT, universal_newlines=True)
        p = run()
        self.assertEqual(p.returncode, 0, p.stdout)  # the evaluated iteration is the run's
        # the run was resumed with a longer profile since: its evaluation.yaml is of iteration 75
        write(os.path.join(a, 'status.yaml'), 'state: done\ncompleted_iterations: 195\niterations: 195\n')
        p = run()
        self.assertNotEqual(p.returncode, 0, p.stdout)
        for want in ('irl_proposed/evaluation.yaml evaluates the policy of iteration 75', 'now holds 195',
                     'treward evaluate --run'):
            self.assertIn(want, p.stdout)

    def test_sweep_report_pools_only_the_sweep_layout_by_seed(self):
        # a sweep's run: DIR/<task>/<mode>/seed_<n>; the other runs only in the cells and every-run tables
        s = os.path.join(self.root, 'hopper', 'gail', 'seed_3')
        write(os.path.join(s, 'evaluation.yaml'), evaluation('hopper_demo.bag', 1234.5, 10.0, 0.9, 'gymnasium'))
        write(os.path.join(s, 'metrics.csv'), 'iteration,env_steps_total\n75,400000\n')
        cells = os.path.join(self.root, 'cells.yaml')
        write(cells, yaml.safe_dump([{'cell': 'Hopper pooled', 'runs': ['hopper/standard_seed2/irl_proposed',
                                                                          'hopper/gail/seed_3']}]))
        sweep = os.path.join(os.path.dirname(SCRIPT), 'sweep.py')
        p = subprocess.run(['/usr/bin/python3', sweep, '--report', self.root, '--cells', cells],
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True)
        self.assertEqual(p.returncode, 0, p.stdout)
        seeds_table = p.stdout.split('## Cells')[0]
        self.assertIn('| hopper | gail | gymnasium | 1 | 400000 | **1234 +- 0** | 1234 | 3: 1234 |', seeds_table)
        # hopper/standard/irl_linear and hopper/standard_seed2/irl_proposed are not seeds of a mode "standard"
        self.assertNotIn('| hopper | standard', seeds_table)
        self.assertEqual(seeds_table.count('| hopper |'), 1, seeds_table)
        # mean and population std of 2454.06 and 1234.5, in the cells part
        self.assertIn('| Hopper pooled | gymnasium | 2 | **1844 +- 610** | 1234 |', p.stdout.split('## Cells')[1])
        self.assertIn('`hopper/standard/irl_linear`', p.stdout.split('## Every run')[1])


if __name__ == '__main__':
    main('runs_table', RunsTable)
