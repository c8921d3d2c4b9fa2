#!/usr/bin/env python3
"""The adversarial baselines (GAIL, AIRL) through learn.launch and `treward learn`.

- `roslaunch treward learn.launch mode:=gail ... keep_serving:=false`: the launch starts only
  irl_learner, ends with status 0 and status.yaml `done`, and the run directory holds the
  policy, the network (discriminator.bin + discriminator.yaml with its parameter count),
  metrics.csv with IRL's columns (one row per iteration) and discriminator.csv; no reward.yaml.
- `treward learn --mode airl --iterations 1`, then `--resume` to the profile's 2 iterations
  (and a resume with another discriminator setting refused by name, the directory unchanged).
- `treward evaluate --run DIR` on both runs: the network's parameter count as the reward size,
  a finite correlation over the trajectories.
"""
import csv
import math
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

import rospy
import rostest
import yaml


def run(cmd, cwd, timeout):
    p = subprocess.run(cmd, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       universal_newlines=True, timeout=timeout)
    return p.returncode, p.stdout


class LearnAdversarial(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = tempfile.mkdtemp(prefix='treward_adversarial_')
        cls.profile = rospy.get_param('~profile')
        cls.bag = rospy.get_param('~bag')

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.dir, ignore_errors=True)

    def check_run_dir(self, run_dir, kind, iterations):
        with open(os.path.join(run_dir, 'discriminator.yaml')) as f:
            disc = yaml.safe_load(f)
        self.assertEqual(disc['kind'], kind)
        self.assertEqual(disc['task'], 'half_cheetah')
        self.assertGreater(disc['parameters'], 0)
        self.assertGreater(disc['discriminator_steps'], 0)
        self.assertTrue(os.path.exists(os.path.join(run_dir, 'policy.bin')))
        self.assertTrue(os.path.exists(os.path.join(run_dir, 'discriminator.bin')))
        self.assertFalse(os.path.exists(os.path.join(run_dir, 'reward.yaml')), 'a network is not a RewardModel')
        with open(os.path.join(run_dir, 'metrics.csv')) as f:
            rows = list(csv.DictReader(f))
        self.assertEqual(len(rows), iterations)
        self.assertIn('return_gt_mean', rows[0])
        self.assertTrue(all(math.isfinite(float(r['return_gt_mean'])) for r in rows))
        with open(os.path.join(run_dir, 'discriminator.csv')) as f:
            drows = list(csv.DictReader(f))
        self.assertEqual(len(drows), iterations)
        self.assertTrue(all(float(r['accuracy_expert']) >= 0 for r in drows))
        with open(os.path.join(run_dir, 'settings.yaml')) as f:
            self.assertEqual(yaml.safe_load(f)['learner'], kind)
        return disc

    def evaluate(self, run_dir, disc):
        out = os.path.join(run_dir, 'evaluation.yaml')
        rc, log = run(['rosrun', 'treward', 'treward', 'evaluate', '--run', run_dir, '--bag', self.bag,
                       '--episodes', '2', '--seeds', '1', '--correlation-trajectories', '12',
                       '--expert-policy', 'none', '--out', out], self.dir, 300)
        self.assertEqual(rc, 0, log)
        with open(out) as f:
            ev = yaml.safe_load(f)
        self.assertEqual(ev['reward_parameters'], disc['parameters'])
        self.assertIn(disc['kind'].upper(), ev['reward_expression'])
        self.assertTrue(math.isfinite(ev['correlation']['pearson']), ev['correlation'])

    def test_gail_through_learn_launch(self):
        run_dir = os.path.join(self.dir, 'gail')
        rc, out = run(['roslaunch', '--screen', 'treward', 'learn.launch', 'bag:=' + self.bag, 'mode:=gail',
                       'profile_file:=' + self.profile, 'out:=' + run_dir, 'keep_serving:=false'], self.dir, 400)
        self.assertEqual(rc, 0, out[-4000:])
        self.assertIn('process[irl_learner', out)
        for node in ('feature_selector', 'demo_replayer', 'reward_server'):
            self.assertNotIn('process[' + node, out, 'no selection and no /reward for a network')
        with open(os.path.join(run_dir, 'status.yaml')) as f:
            status = yaml.safe_load(f)
        self.assertEqual(status.get('state'), 'done', '%s\n%s' % (status, out[-4000:]))
        self.assertIn('/reward is not served', out)
        disc = self.check_run_dir(run_dir, 'gail', 2)
        self.evaluate(run_dir, disc)

    def test_airl_through_treward_learn_with_a_resume(self):
        run_dir = os.path.join(self.dir, 'airl')
        base = ['rosrun', 'treward', 'treward', 'learn', '--learner', 'airl', '--bag', self.bag, '--task',
                'half_cheetah', '--profile', self.profile, '--out', run_dir]
        rc, log = run(base + ['--iterations', '1'], self.dir, 300)
        self.assertEqual(rc, 0, log)
        self.check_run_dir(run_dir, 'airl', 1)
        other = os.path.join(self.dir, 'other.yaml')
        with open(other, 'w') as f:
            yaml.safe_dump({'base': self.profile, 'adversarial': {'lr': 0.01}}, f)
        before = sorted(os.listdir(run_dir))
        rc, log = run(base[:-4] + ['--profile', other, '--out', run_dir, '--resume'], self.dir, 120)
        self.assertNotEqual(rc, 0, log)
        self.assertIn('adversarial.lr', log)
        self.assertEqual(sorted(os.listdir(run_dir)), before)
        rc, log = run(base + ['--resume'], self.dir, 300)
        self.assertEqual(rc, 0, log)
        self.assertIn('resume: 1 of 2 iterations already done', log)
        disc = self.check_run_dir(run_dir, 'airl', 2)
        self.evaluate(run_dir, disc)


if __name__ == '__main__':
    rospy.init_node('learn_adversarial_check')
    rostest.rosrun('treward', 'learn_adversarial', LearnAdversarial, sys.argv)
