#!/usr/bin/env python3
"""learn.launch on Walker2d (17 state dimensions, 1139 candidates) and Ant (27, 4059).

For each task the test records a small bag with `scripts/record_bag` (the helper that
scripts/results calls to make the unshipped Walker2d and Ant bags: `treward record-demo` with the
shipped expert and 40k-step non-expert policies), here 4 expert and 2 non-expert episodes
(Walker2d's of the fixed 1000 steps record_bag gives it: termination off, as the authors' demos),
runs `roslaunch treward learn.launch bag:=T.bag task:=T keep_serving:=false` with a
one-iteration budget and checks that the launch ends with status 0 and a reward over the task's
state names, selected among all of the task's candidates, with a clip box of the task's size.
Also: `treward train-expert` in resumable chunks (--chunk-steps, --resume), as the Walker2d and
Ant experts are trained.
"""
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile
import unittest

import rospy
import rostest
import yaml

TASKS = {  # task -> (state dimensions, candidate monomials of degree 1..3, k of config/tasks,
           #          whether record_bag records it with termination off: fixed 1000-step episodes)
    'walker2d': (17, 1139, 16, True),
    'ant': (27, 4059, 20, False),
}


def run(cmd, cwd, timeout, **env):
    p = subprocess.run(cmd, cwd=cwd, env=dict(os.environ, PWD=cwd, **env), stdout=subprocess.PIPE,
                       stderr=subprocess.STDOUT, universal_newlines=True, timeout=timeout)
    return p.returncode, p.stdout


def episode_steps(record_log):
    """Steps of each episode that `treward record-demo` reports ('... return R, N steps')."""
    return [int(m) for m in re.findall(r'episode \d+/\d+ return [-0-9.]+, (\d+) steps', record_log)]


class LearnTasks(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = tempfile.mkdtemp(prefix='treward_learn_tasks_')
        with open(rospy.get_param('~profile')) as f:
            profile = yaml.safe_load(f)
        profile['irl']['iterations'] = 1
        profile['description'] = 'one IRL iteration (learn_tasks rostest)'
        cls.profile = os.path.join(cls.dir, 'one_iteration.yaml')
        with open(cls.profile, 'w') as f:
            yaml.safe_dump(profile, f)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.dir, ignore_errors=True)

    def learn(self, task):
        dims, candidates, k, fixed_length = TASKS[task]
        bag = task + '.bag'
        rc, out = run([rospy.get_param('~record_bag'), task, bag, '--tf-episodes', '0', '--compression', 'none'],
                      self.dir, 300, EXPERT_EPISODES='4', NON_EXPERT_EPISODES='2')
        self.assertEqual(rc, 0, out)
        self.assertIn('4 expert episodes', out)
        self.assertIn('2 non-expert', out)
        steps = episode_steps(out)
        self.assertEqual(len(steps), 6, out)
        if fixed_length:
            # the authors' fixed-length demos (termination off): the 40k-step non-expert walker
            # falls after about 180 steps when termination is on
            self.assertEqual(steps, [1000] * 6, out)
        run_dir = 'run_' + task
        rc, out = run(['roslaunch', '--screen', 'treward', 'learn.launch', 'bag:=' + bag, 'task:=' + task,
                       'profile_file:=' + self.profile, 'out:=' + run_dir, 'keep_serving:=false',
                       'overwrite:=true'], self.dir, 600)
        self.assertEqual(rc, 0, out[-4000:])
        run_dir = os.path.join(self.dir, run_dir)
        with open(os.path.join(run_dir, 'status.yaml')) as f:
            status = yaml.safe_load(f)
        self.assertEqual(status.get('state'), 'done', '%s\n%s' % (status, out[-4000:]))
        with open(os.path.join(run_dir, 'reward.yaml')) as f:
            reward = yaml.safe_load(f)
        with open(os.path.join(run_dir, 'selection.yaml')) as f:
            selection = yaml.safe_load(f)
        self.assertEqual(reward['task'], task)
        self.assertEqual(len(reward['state_names']), dims)
        with open(os.path.join(run_dir, 'kept.yaml')) as f:  # irl.keep: verdict, the default
            kept = yaml.safe_load(f)
        self.assertEqual(kept['kept_iteration'], 1)  # the only iteration
        self.assertEqual(reward['revision'], 0)  # the reward its policy trained on: the selection's
        self.assertEqual(selection['selection']['candidates_evaluated'], candidates)
        self.assertEqual(selection['selection']['mode'], 'proposed')
        self.assertEqual(len(reward['terms']), k)
        for t in reward['terms']:
            self.assertTrue(math.isfinite(t['weight']), t)
        norm = reward['normalizer']
        for key in ('offset', 'scale', 'low', 'high'):
            self.assertEqual(len(norm[key]), dims, key)
        self.assertTrue(all(lo < hi for lo, hi in zip(norm['low'], norm['high'])))

    def test_train_expert_runs_in_resumable_chunks(self):
        out = os.path.join(self.dir, 'expert')
        base = ['rosrun', 'treward', 'treward', 'train-expert', '--task', 'hopper', '--steps', '1200',
                '--learning-starts', '300', '--checkpoint-every', '400', '--snapshot', '400',
                '--eval-episodes', '1', '--out', out]
        rc, log = run(base + ['--chunk-steps', '600'], self.dir, 300)
        self.assertEqual(rc, 0, log)
        self.assertIn('chunk done at 600 of 1200', log)
        self.assertFalse(os.path.exists(os.path.join(out, 'eval.yaml')), 'a chunk is not the end')
        snapshot = os.path.join(out, 'policy_400.bin')
        with open(snapshot, 'rb') as f:
            snap = f.read()
        # a used directory needs --resume; a resume with other settings is refused by name
        rc, log = run(base, self.dir, 60)
        self.assertNotEqual(rc, 0, log)
        self.assertIn('--resume', log)
        rc, log = run(base + ['--resume', '--seed', '3'], self.dir, 60)
        self.assertNotEqual(rc, 0, log)
        self.assertIn('seed', log)
        rc, log = run(base + ['--resume'], self.dir, 300)
        self.assertEqual(rc, 0, log)
        self.assertIn('resumed', log)
        with open(os.path.join(out, 'eval.yaml')) as f:
            ev = yaml.safe_load(f)
        self.assertEqual(ev['env_steps'], 1200)
        with open(os.path.join(out, 'learning_curve.csv')) as f:
            steps = [int(l.split(',')[0]) for l in f.read().strip().splitlines()[1:]]
        self.assertEqual(steps, sorted(steps))
        self.assertGreater(steps[-1], 600, 'the curve continues after the resume')
        with open(snapshot, 'rb') as f:
            self.assertEqual(f.read(), snap, 'the resumed run rewrote the 400-step snapshot')

    def test_record_bag_termination_rule(self):
        bag = os.path.join(self.dir, 'walker2d_terminating.bag')
        rc, out = run([rospy.get_param('~record_bag'), 'walker2d', bag, '--tf-episodes', '0',
                       '--compression', 'none'], self.dir, 300, EXPERT_EPISODES='0',
                      NON_EXPERT_EPISODES='2', TERMINATION='on')
        self.assertEqual(rc, 0, out)
        steps = episode_steps(out)
        self.assertEqual(len(steps), 2, out)
        self.assertLess(min(steps), 1000, 'with termination on the non-expert walker falls\n' + out)
        rc, out = run([rospy.get_param('~record_bag'), 'walker2d', bag], self.dir, 60,
                      TERMINATION='sometimes')
        self.assertEqual(rc, 2, out)
        self.assertIn('TERMINATION must be on or off', out)

    def test_walker2d(self):
        self.learn('walker2d')

    def test_ant(self):
        self.learn('ant')


if __name__ == '__main__':
    rospy.init_node('learn_tasks_check')
    rostest.rosrun('treward', 'learn_tasks', LearnTasks, sys.argv)
