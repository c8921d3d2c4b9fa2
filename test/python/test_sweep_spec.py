#!/usr/bin/env python3
"""scripts/sweep.py's spec reader: a task may be a shipped name or a task file (a robot of
one's own), whose run folders are named by its robot.name, whose bag (and non-expert bag) the
spec gives, and whose mistakes are named: no bag, `record` for it, a file without robot:."""
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from unit_main import main  # noqa: E402

SCRIPTS = os.path.join(HERE, '..', '..', 'scripts')
ROBOT = os.path.join(HERE, '..', '..', 'examples', 'robots', 'strider')


def load(spec_path):
    """load_spec in a child process (it exits with a message on a bad spec): (rc, runs, stderr)."""
    code = ('import sys, json; sys.path.insert(0, %r); import sweep; '
            'spec, runs = sweep.load_spec(%r); '
            'print(json.dumps([{k: r[k] for k in ("run", "task", "task_name", "bag", "non_expert_bag")} '
            'for r in runs]))') % (SCRIPTS, spec_path)
    p = subprocess.run([sys.executable, '-c', code], capture_output=True, text=True)
    import json
    return p.returncode, (json.loads(p.stdout) if p.returncode == 0 else None), p.stderr


class SweepSpec(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp(prefix='treward_sweep_spec_')
        os.makedirs(os.path.join(self.dir, 'robot'))
        for f in ('strider.urdf', 'strider.yaml'):
            shutil.copy(os.path.join(ROBOT, f), os.path.join(self.dir, 'robot', f))
        open(os.path.join(self.dir, 'strider.bag'), 'w').close()
        open(os.path.join(self.dir, 'strider_weak.bag'), 'w').close()

    def tearDown(self):
        shutil.rmtree(self.dir)

    def spec(self, text):
        path = os.path.join(self.dir, 'sweep.yaml')
        with open(path, 'w') as f:
            f.write(text)
        return path

    def test_a_task_file_is_a_task(self):
        rc, runs, err = load(self.spec(
            'tasks: [hopper, robot/strider.yaml]\nseeds: [0, 1]\nprofile: quick\n'
            'bags: {hopper: record, strider: strider.bag}\nnon_expert_bags: {strider: strider_weak.bag}\n'))
        self.assertEqual(rc, 0, err)
        self.assertEqual([r['run'] for r in runs],
                         ['hopper/proposed/seed_0', 'hopper/proposed/seed_1',
                          'strider/proposed/seed_0', 'strider/proposed/seed_1'])
        s = runs[2]
        self.assertEqual(s['task'], os.path.join(self.dir, 'robot', 'strider.yaml'))
        self.assertEqual(s['task_name'], 'strider')
        self.assertEqual(s['bag'], os.path.join(self.dir, 'strider.bag'))
        self.assertEqual(s['non_expert_bag'], os.path.join(self.dir, 'strider_weak.bag'))
        self.assertEqual(runs[0]['task'], 'hopper')
        self.assertEqual(runs[0]['non_expert_bag'], '')

    def test_mistakes_are_named(self):
        rc, _, err = load(self.spec('tasks: [robot/strider.yaml]\nprofile: quick\n'))
        self.assertNotEqual(rc, 0)
        self.assertIn('strider is a robot of your own: give its bag', err)
        rc, _, err = load(self.spec('tasks: [robot/strider.yaml]\nprofile: quick\nbags: {strider: record}\n'))
        self.assertIn('record needs a shipped task', err)
        rc, _, err = load(self.spec('tasks: [robot/nothere.yaml]\nprofile: quick\n'))
        self.assertIn('no task file', err)
        with open(os.path.join(self.dir, 'plain.yaml'), 'w') as f:
            f.write('selection: {num_features: 4}\n')
        rc, _, err = load(self.spec('tasks: [plain.yaml]\nprofile: quick\n'))
        self.assertIn('has no robot: section', err)
        rc, _, err = load(self.spec('tasks: [hoper]\nprofile: quick\n'))
        self.assertIn("unknown task 'hoper'", err)


if __name__ == '__main__':
    main('test_sweep_spec', SweepSpec)
