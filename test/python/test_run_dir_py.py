#!/usr/bin/env python3
"""scripts/treward_run_dir.py, the scripts' reader of run directories: its file names are
learn::run_files' (include/treward/learn/run_dir.h, src/learn/run_dir.cpp), it reads a run
directory, and a malformed file is an error naming the file and the field."""
import os
import re
import shutil
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, '..', '..')
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(ROOT, 'scripts'))
from unit_main import main  # noqa: E402
import treward_run_dir as rd  # noqa: E402

# the module's names that are not file names: rewardIter's and isEvaluation's patterns
PATTERNS = {'REWARD_ITER_FORMAT', 'EVALUATION_PATTERN'}


def source(path):
    with open(os.path.join(ROOT, path)) as f:
        return f.read()


def write(path, text):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, 'w') as f:
        f.write(text)


class RunDir(unittest.TestCase):
    def setUp(self):
        self.root = tempfile.mkdtemp(prefix='treward_run_dir_py_')
        self.run = os.path.join(self.root, 'hopper', 'irl_proposed')
        write(os.path.join(self.run, 'status.yaml'),
              '# treward run status (irl_learner, treward learn)\nstate: done\nmessage: "finished"\n'
              'completed_iterations: 75\niterations: 75\nverdict: does\nverdict_summary: "length 1.00"\n'
              'updated: 2026-01-01T00:00:00Z\n')
        write(os.path.join(self.run, 'metrics.csv'),
              'iteration,return_gt_mean,env_steps_total,verdict,induced\n1,100.5,30000,does_not,\n2,nan,35000,does,x\n')
        write(os.path.join(self.run, 'settings.yaml'), 'irl.seed: 2\nadversarial.kind: irl\n')
        write(os.path.join(self.run, 'selection.yaml'), 'selection:\n  mode: proposed\n')
        write(os.path.join(self.run, 'evaluation.yaml'),
              '# treward evaluate --run r --bag /data/hopper_demo.bag\ntask: hopper\n')
        write(os.path.join(self.run, 'evaluation_paper.yaml'), 'task: hopper\n')
        write(os.path.join(self.run, 'gap_rule_evaluation.yaml'), 'task: hopper\n')
        write(os.path.join(self.root, 'hopper', 'notes', 'evaluation_paper.yaml'), 'task: hopper\n')

    def tearDown(self):
        shutil.rmtree(self.root)

    def test_the_names_are_those_of_run_files(self):
        header = source('include/treward/learn/run_dir.h')
        block = header[header.index('namespace run_files {'):header.index('}  // namespace run_files')]
        cxx = dict(re.findall(r'inline constexpr const char\* k(\w+) = "([^"]+)";', block))
        self.assertIn('Reward', cxx)
        expected = {re.sub(r'(?<!^)(?=[A-Z])', '_', k).upper(): v for k, v in cxx.items()}
        ours = {n: getattr(rd, n) for n in dir(rd)
                if n.isupper() and isinstance(getattr(rd, n), str) and n not in PATTERNS}
        self.assertEqual(ours, expected)

    def test_the_patterns_are_those_of_run_dir_cpp(self):
        cpp = source('src/learn/run_dir.cpp')
        self.assertIn('"%s"' % rd.REWARD_ITER_FORMAT, cpp)
        self.assertIn('R"(%s)"' % rd.EVALUATION_PATTERN, cpp)
        self.assertEqual(rd.reward_iter(7), 'reward_iter_007.yaml')
        for name in ('evaluation.yaml', 'evaluation_paper.yaml'):
            self.assertTrue(rd.is_evaluation(name), name)
        for name in ('gap_rule_evaluation.yaml', 'evaluation.yaml.tmp', 'evaluation.csv'):
            self.assertFalse(rd.is_evaluation(name), name)


    def test_reads_a_run_directory(self):
        s = rd.status(self.run)
        self.assertEqual((s['state'], s['message'], s['completed_iterations'], s['iterations'], s['verdict']),
                         ('done', 'finished', 75, 75, 'does'))
        m = rd.metrics(self.run)
        self.assertEqual(len(m), 2)
        self.assertEqual(m[0], {'iteration': 1, 'return_gt_mean': 100.5, 'env_steps_total': 30000,
                                'verdict': 'does_not', 'induced': ''})
        self.assertNotEqual(m[1]['return_gt_mean'], m[1]['return_gt_mean'])  # nan
        self.assertEqual(rd.read(self.run, rd.SETTINGS), {'irl.seed': 2, 'adversarial.kind': 'irl'})
        self.assertEqual(rd.read(self.run, rd.SELECTION)['selection']['mode'], 'proposed')
        self.assertEqual(rd.read(self.run, rd.INDUCTION), {})  # the run has none
        self.assertEqual(rd.evaluation_files(self.run), ['evaluation.yaml', 'evaluation_paper.yaml'])
        self.assertEqual(rd.read_evaluation(os.path.join(self.run, rd.EVALUATION))['task'], 'hopper')
        self.assertEqual(rd.find_runs(self.root), [self.run])

    def test_demos_from_demos_yaml_else_the_evaluation_command_line(self):
        self.assertEqual(rd.demos(self.run), {'bag': '/data/hopper_demo.bag'})
        self.assertEqual(rd.demos(self.run, 'evaluation_paper.yaml'), {})
        write(os.path.join(self.run, 'demos.yaml'), '# treward learn: the demonstrations of this run\n'
              'bag: /bags/strider.bag\nnon_expert_bag: /bags/strider_weak.bag\n')
        self.assertEqual(rd.demos(self.run), {'bag': '/bags/strider.bag', 'non_expert_bag': '/bags/strider_weak.bag'})

    def test_a_run_without_the_files(self):
        empty = os.path.join(self.root, 'empty')
        os.makedirs(empty)
        self.assertEqual(rd.status(empty), {})
        self.assertEqual(rd.metrics(empty, missing_ok=True), [])
        self.assertEqual(rd.demos(empty), {})
        with self.assertRaises(rd.RunDirError) as e:
            rd.metrics(empty)
        self.assertIn(os.path.join(empty, 'metrics.csv'), str(e.exception))

    def test_a_malformed_status_names_the_file_and_the_field(self):
        path = os.path.join(self.run, 'status.yaml')
        for text, what in (('state: [done\n', 'not YAML'), ('- done\n', 'expected a mapping'),
                           ('message: "no state"\n', 'state: missing'),
                           ('state: done\ncompleted_iterations: many\n',
                            "completed_iterations: expected an integer, not 'many'")):
            write(path, text)
            with self.assertRaises(rd.RunDirError) as e:
                rd.status(self.run)
            self.assertTrue(str(e.exception).startswith(path + ': '), str(e.exception))
            self.assertIn(what, str(e.exception))

    def test_a_malformed_demos_yaml_names_the_field(self):
        write(os.path.join(self.run, 'demos.yaml'), 'non_expert_bag: /bags/weak.bag\n')
        with self.assertRaises(rd.RunDirError) as e:
            rd.demos(self.run)
        self.assertIn(os.path.join(self.run, 'demos.yaml') + ': bag: expected a path', str(e.exception))


if __name__ == '__main__':
    main('test_run_dir_py', RunDir)
