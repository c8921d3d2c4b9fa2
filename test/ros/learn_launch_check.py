#!/usr/bin/env python3
"""learn.launch and irl_learner as a user runs them, in subprocesses on the test's master.

Each case starts `roslaunch treward learn.launch ...` (or `rosrun treward irl_learner`) from
a temporary folder with relative paths, as typed in a shell (PWD set), and checks how it ends:
the exit status, the error on the console and the run's status.yaml.
"""
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import unittest

import rosbag
import rospy
import rostest
import yaml
from std_msgs.msg import String
from treward.srv import GetRewardModel


class Proc:
    """A subprocess whose combined output is collected in a file."""

    def __init__(self, cmd, cwd):
        self.log_path = os.path.join(cwd, 'console_%d.log' % int(time.time() * 1000))
        self.log = open(self.log_path, 'w')
        env = dict(os.environ, PWD=cwd)  # what a shell in cwd would pass on
        self.p = subprocess.Popen(cmd, cwd=cwd, env=env, stdout=self.log, stderr=subprocess.STDOUT,
                                  start_new_session=True)

    def wait(self, timeout):
        try:
            return self.p.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            return None

    def stop(self):
        if self.p.poll() is None:
            os.killpg(self.p.pid, signal.SIGINT)
            if self.wait(60) is None:
                os.killpg(self.p.pid, signal.SIGKILL)
                self.p.wait()
        return self.p.returncode

    def output(self):
        self.log.flush()
        with open(self.log_path, errors='replace') as f:
            return f.read()


def status(run_dir):
    try:
        with open(os.path.join(run_dir, 'status.yaml')) as f:
            return yaml.safe_load(f)
    except (OSError, yaml.YAMLError):
        return None


class LearnLaunch(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp(prefix='treward_learn_launch_')
        self.bag = rospy.get_param('~bag')
        self.profile = rospy.get_param('~profile')
        self.procs = []

    def tearDown(self):
        for p in self.procs:
            p.stop()
        shutil.rmtree(self.dir, ignore_errors=True)

    def start(self, cmd):
        p = Proc(cmd, self.dir)
        self.procs.append(p)
        return p

    def launch(self, *args):
        return self.start(['roslaunch', '--screen', 'treward', 'learn.launch'] + list(args))

    def wait_status(self, run_dir, state, timeout, proc):
        deadline = time.time() + timeout
        while time.time() < deadline:
            s = status(run_dir)
            if s and s.get('state') == state:
                return s
            if proc.p.poll() is not None:
                break
            time.sleep(0.5)
        self.fail('run status never became %s (now %s); console:\n%s' % (state, status(run_dir),
                                                                         proc.output()[-4000:]))

    def test_bag_without_a_usable_topic_ends_the_launch_with_the_error(self):
        with rosbag.Bag(os.path.join(self.dir, 'chatter.bag'), 'w') as b:
            for i in range(5):
                b.write('/chatter', String(data='hello %d' % i), rospy.Time(1 + i))
        p = self.launch('bag:=chatter.bag', 'out:=run_bad', 'profile_file:=' + self.profile)
        rc = p.wait(120)
        out = p.output()
        self.assertIsNotNone(rc, 'learn.launch still running 120 s after a bag without a State topic:\n' + out[-3000:])
        self.assertIn(os.path.join(self.dir, 'chatter.bag'), out)  # the relative path, resolved
        self.assertIn('/chatter', out)  # the error lists what the bag holds
        self.assertIn('REQUIRED process [demo_replayer', out)

    def test_irl_learner_gives_up_waiting_for_a_selection(self):
        p = self.start(['rosrun', 'treward', 'irl_learner', '__ns:=/lonely', '_profile:=' + self.profile,
                        '_out:=run_wait', '_selection_timeout:=2.0'])
        rc = p.wait(60)
        out = p.output()
        self.assertEqual(rc, 1, out[-3000:])
        self.assertIn('/lonely/feature_selection', out)
        self.assertIn('selection_timeout', out)
        s = status(os.path.join(self.dir, 'run_wait'))
        self.assertIsNotNone(s, 'no status.yaml in the relative run directory')
        self.assertEqual(s['state'], 'failed')
        self.assertIn('feature_selection', s['message'])

    def test_a_wrong_parameter_type_is_an_error_naming_it(self):
        # `_resume:=1` is an int: it used to leave resume false and overwrite the run directory.
        p = self.start(['rosrun', 'treward', 'irl_learner', '__ns:=/typo', '_profile:=' + self.profile,
                        '_out:=run_type', '_resume:=1'])
        rc = p.wait(60)
        out = p.output()
        self.assertEqual(rc, 1, out[-3000:])
        self.assertIn('/typo/irl_learner/resume', out)
        self.assertIn('must be a bool', out)
        self.assertIn('the int 1', out)

    def test_ctrl_c_during_an_iteration_stops_within_seconds(self):
        # Item 7: the first iteration would take many minutes (1e6 SAC steps); Ctrl-C (SIGINT to
        # roslaunch) must end the launch within seconds, with the run marked stopped and no
        # half-written checkpoint.
        with open(self.profile) as f:
            prof = yaml.safe_load(f)
        prof['irl']['sac_steps_first'] = 1000000
        slow = os.path.join(self.dir, 'slow_profile.yaml')
        with open(slow, 'w') as f:
            yaml.safe_dump(prof, f)
        os.symlink(self.bag, os.path.join(self.dir, 'demo.bag'))
        run = os.path.join(self.dir, 'run_stop')
        p = self.launch('bag:=demo.bag', 'out:=run_stop', 'profile_file:=' + slow, 'max_trajectories:=6')
        deadline = time.time() + 240
        while time.time() < deadline and p.p.poll() is None:
            s = status(run)
            if s and s.get('message') == 'learning':
                break
            time.sleep(0.5)
        self.assertEqual((status(run) or {}).get('message'), 'learning', p.output()[-3000:])
        time.sleep(3)  # well inside iteration 1
        t0 = time.time()
        os.killpg(p.p.pid, signal.SIGINT)
        rc = p.wait(60)
        took = time.time() - t0
        out = p.output()
        self.assertIsNotNone(rc, out[-3000:])
        self.assertLess(took, 12.0, 'the launch took %.1f s to stop:\n%s' % (took, out[-3000:]))
        self.assertNotIn('escalating to SIGTERM', out)
        s = status(run)
        self.assertEqual(s['state'], 'stopped', s)
        self.assertIn('resume:=true', s['message'])
        self.assertFalse(os.path.exists(os.path.join(run, 'checkpoint', 'state.yaml')))
        self.assertFalse(os.path.exists(os.path.join(run, 'reward_iter_001.yaml')))

    def test_keeps_serving_after_learning_then_keep_serving_false_ends_cleanly(self):
        os.symlink(self.bag, os.path.join(self.dir, 'demo.bag'))
        run = os.path.join(self.dir, 'run')
        common = ['bag:=demo.bag', 'out:=run', 'profile_file:=' + self.profile, 'max_trajectories:=6']
        # 1. default: after the last iteration the launch stays up and /reward is served
        p = self.launch(*common)
        self.wait_status(run, 'done', 400, p)
        time.sleep(3)
        self.assertIsNone(p.p.poll(), 'the launch ended after learning:\n' + p.output()[-3000:])
        rospy.wait_for_service('/reward_server/get_reward_model', timeout=30)
        served = rospy.ServiceProxy('/reward_server/get_reward_model', GetRewardModel)().model
        with open(os.path.join(run, 'reward.yaml')) as f:
            learned = yaml.safe_load(f)
        self.assertEqual([t.expr for t in served.terms], [t['expr'] for t in learned['terms']])
        for t, lt in zip(served.terms, learned['terms']):
            self.assertAlmostEqual(t.weight, lt['weight'], places=9)
        self.assertNotIn('has died', p.output())
        self.assertIn('irl_learner: done: ' + os.path.join(run, 'reward.yaml'), p.output())
        p.stop()
        # 2. a second run into the used directory is refused, naming the options
        p = self.launch(*common)
        rc = p.wait(120)
        out = p.output()
        self.assertIsNotNone(rc, out[-3000:])
        self.assertIn('holds a previous run', out)
        self.assertIn('overwrite:=true', out)
        self.assertEqual(status(run)['state'], 'done')  # the old run's outputs are untouched
        # 3. keep_serving:=false (and overwrite:=true): the launch ends by itself, status 0
        p = self.launch(*(common + ['keep_serving:=false', 'overwrite:=true']))
        rc = p.wait(400)
        out = p.output()
        self.assertEqual(rc, 0, out[-3000:])
        self.assertEqual(status(run)['state'], 'done', out[-3000:])
        self.assertNotIn('ERROR', out)


if __name__ == '__main__':
    rospy.init_node('learn_launch_check')
    rostest.rosrun('treward', 'learn_launch', LearnLaunch, sys.argv)
