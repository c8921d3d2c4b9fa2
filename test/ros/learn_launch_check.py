#!/usr/bin/env python3
"""learn.launch and irl_learner as a user runs them, in subprocesses on the test's master.

Each case starts `roslaunch treward learn.launch ...` (or `rosrun treward irl_learner`) from
a temporary folder with relative paths, as typed in a shell (PWD set), and checks how it ends:
the exit status, the error on the console and the run's status.yaml.
"""
import hashlib
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import unittest

import rosbag
import rospkg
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


def copy_task_file(src_dir, dst_dir, name, old, new, beside=()):
    """Copy the task file src_dir/name to dst_dir with the line (or text) old replaced by new,
    and the files beside it that it names; returns the copy's path. Fails, naming the file, when
    old is not in it (the shipped file changed and the test would test nothing)."""
    with open(os.path.join(src_dir, name)) as f:
        text = f.read()
    if old not in text:
        raise AssertionError('%s: no %r to replace' % (os.path.join(src_dir, name), old))
    for b in beside:
        shutil.copy(os.path.join(src_dir, b), dst_dir)
    path = os.path.join(dst_dir, name)
    with open(path, 'w') as f:
        f.write(text.replace(old, new))
    return path


def status(run_dir):
    try:
        with open(os.path.join(run_dir, 'status.yaml')) as f:
            return yaml.safe_load(f)
    except (OSError, yaml.YAMLError):
        return None


def tree(run_dir):
    """Every file under run_dir (relative path -> sha256 of its bytes): 'byte-identical'."""
    out = {}
    for base, _, files in os.walk(run_dir):
        for name in files:
            path = os.path.join(base, name)
            with open(path, 'rb') as f:
                out[os.path.relpath(path, run_dir)] = hashlib.sha256(f.read()).hexdigest()
    return out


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

    def tiny_profile(self, name, section, key, value):
        """A copy of the tiny profile with one value changed; returns its path."""
        with open(self.profile) as f:
            prof = yaml.safe_load(f)
        prof[section][key] = value
        path = os.path.join(self.dir, name)
        with open(path, 'w') as f:
            yaml.safe_dump(prof, f)
        return path

    def wait_message(self, run_dir, message, timeout):
        deadline = time.time() + timeout
        while time.time() < deadline and (status(run_dir) or {}).get('message') != message:
            time.sleep(0.1)
        return (status(run_dir) or {}).get('message')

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

    def chatter_bag(self):
        with rosbag.Bag(os.path.join(self.dir, 'chatter.bag'), 'w') as b:
            for i in range(5):
                b.write('/chatter', String(data='hello %d' % i), rospy.Time(1 + i))
        return 'chatter.bag'

    def assert_ended(self, p, run_dir, state, within, *reasons):
        """The launch p ends within `within` s and run_dir/status.yaml says `state` with every
        one of `reasons` in its message."""
        t0 = time.time()
        rc = p.wait(within)
        out = p.output()
        self.assertIsNotNone(rc, 'launch still running %d s later:\n%s' % (within, out[-3000:]))
        s = status(run_dir)
        self.assertIsNotNone(s, 'no status.yaml in %s; console:\n%s' % (run_dir, out[-3000:]))
        self.assertEqual(s['state'], state, '%s\n%s' % (s, out[-3000:]))
        for r in reasons:
            self.assertIn(r, s['message'], s)
        return out, time.time() - t0

    def test_bag_without_a_usable_topic_ends_the_launch_with_the_error(self):
        p = self.launch('bag:=' + self.chatter_bag(), 'out:=run_bad', 'profile_file:=' + self.profile)
        # issue 28: status.yaml says failed with the replayer's reason (it said running before)
        out, _ = self.assert_ended(p, os.path.join(self.dir, 'run_bad'), 'failed', 30, 'demo_replayer', '/chatter')
        self.assertIn(os.path.join(self.dir, 'chatter.bag'), out)  # the relative path, resolved
        self.assertIn('/chatter', out)  # the error lists what the bag holds
        self.assertIn('REQUIRED process [demo_replayer', out)

    def bad_selection_config(self):
        """The shipped task file with a manual reward naming a state that does not exist:
        feature_selector starts, and the selection fails when it is called."""
        shipped = os.path.join(rospkg.RosPack().get_path('treward'), 'config', 'tasks', 'half_cheetah.yaml')
        with open(shipped) as f:
            cfg = yaml.safe_load(f)
        cfg['selection']['mode'] = 'manual'
        cfg['selection']['manual'] = ['no_such_feature']
        path = os.path.join(self.dir, 'bad_selection.yaml')
        with open(path, 'w') as f:
            yaml.safe_dump(cfg, f)
        return path

    def test_a_failed_selection_ends_the_launch_as_failed_with_the_reason(self):
        os.symlink(self.bag, os.path.join(self.dir, 'demo.bag'))
        p = self.launch('bag:=demo.bag', 'out:=run_sel', 'profile_file:=' + self.profile, 'max_trajectories:=5',
                        'config:=' + self.bad_selection_config())
        self.assert_ended(p, os.path.join(self.dir, 'run_sel'), 'failed', 30,
                          'demo_replayer', 'selection failed', "unknown state name 'no_such_feature'")

    def test_ctrl_c_before_the_selection_arrives_is_a_stop(self):
        os.symlink(self.bag, os.path.join(self.dir, 'demo.bag'))
        run = os.path.join(self.dir, 'run_early')
        p = self.launch('bag:=demo.bag', 'out:=run_early', 'profile_file:=' + self.profile)
        self.assertEqual(self.wait_message(run, 'waiting for the feature selection', 30),
                         'waiting for the feature selection', p.output()[-3000:])
        os.killpg(p.p.pid, signal.SIGINT)
        self.assert_ended(p, run, 'stopped', 30, 'before the feature selection arrived')
        self.assertFalse(os.path.exists(os.path.join(run, 'reward.yaml')))

    def demo(self, out, *args, bag=None, profile=None):
        """scripts/demo as a user runs it (on the built workspace), into `out`."""
        script = os.path.join(rospkg.RosPack().get_path('treward'), 'scripts', 'demo')
        env = dict(os.environ, TREWARD_SKIP_SETUP='1', TREWARD_DEMO_BAG=bag or self.bag,
                   TREWARD_DEMO_OUT=os.path.join(self.dir, out), TREWARD_DEMO_PROFILE=profile or self.profile,
                   PWD=self.dir)
        log = open(os.path.join(self.dir, out + '_demo.log'), 'w')
        p = subprocess.Popen([script] + list(args), cwd=self.dir, env=env, stdout=log, stderr=subprocess.STDOUT,
                             start_new_session=True)
        return p, log.name

    def test_demo_script_exits_non_zero_with_the_reason(self):
        cases = [('demo_bad', [], os.path.join(self.dir, self.chatter_bag()), 1, 'failed', 'demo_replayer'),
                 ('demo_sel', ['max_trajectories:=5', 'config:=' + self.bad_selection_config()], None, 1, 'failed',
                  "unknown state name 'no_such_feature'"),
                 ('demo_int', [], None, 130, 'stopped', 'before the feature selection arrived')]
        for out, args, bag, want_rc, word, reason in cases:
            p, log = self.demo(out, *args, bag=bag)
            if word == 'stopped':
                self.wait_message(os.path.join(self.dir, out), 'waiting for the feature selection', 30)
                os.killpg(p.pid, signal.SIGINT)
            try:
                rc = p.wait(60)
            except subprocess.TimeoutExpired:
                os.killpg(p.pid, signal.SIGKILL)
                rc = None
            with open(log) as f:
                text = f.read()
            self.assertEqual(rc, want_rc, '%s:\n%s' % (out, text[-3000:]))
            self.assertIn('treward demo: ' + word, text, text[-3000:])
            self.assertIn(reason, text, text[-3000:])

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

    def test_profile_takes_a_name_or_a_path(self):
        # profile:= is a name (config/profiles/<name>.yaml) or a path, resolved by irl_learner
        # (io::findProfile, the rule of treward learn --profile); the default run directory is
        # named after the profile's name or its file's stem; profile_file:= still works
        def params(*args):
            p = subprocess.run(['roslaunch', '--dump-params', 'treward', 'learn.launch', 'bag:=demo.bag'] + list(args),
                               cwd=self.dir, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=60)
            self.assertEqual(p.returncode, 0, p.stdout.decode(errors='replace'))
            return yaml.safe_load(p.stdout)
        home = os.path.join(os.environ['HOME'], '.ros', 'treward', 'runs')
        for args, profile, out in [((), 'quick', 'half_cheetah_quick'),
                                   (('profile:=standard', 'task:=hopper'), 'standard', 'hopper_standard'),
                                   (('profile:=/some/where/my_profile.yaml',), '/some/where/my_profile.yaml',
                                    'half_cheetah_my_profile'),
                                   (('profile_file:=rel/p2.yaml', 'mode:=gail'), 'rel/p2.yaml', 'half_cheetah_p2_gail')]:
            d = params(*args)
            self.assertEqual(d['/irl_learner/profile'], profile, args)
            self.assertEqual(d['/irl_learner/out'], os.path.join(home, out), args)
            self.assertIs(d['/irl_learner/end_launch'], True)

    def test_ctrl_c_during_an_iteration_stops_within_seconds(self):
        # Item 7: the first iteration would take many minutes (1e6 SAC steps); Ctrl-C (SIGINT to
        # roslaunch) must end the launch within seconds, with the run marked stopped and no
        # half-written checkpoint.
        slow = self.tiny_profile('slow_profile.yaml', 'irl', 'sac_steps_first', 1000000)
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
        # 3. keep_serving:=false (and overwrite:=true): the launch ends by itself, status 0, and
        # without roslaunch's "REQUIRED process [irl_learner-4] has died!" banner; profile:= takes
        # a path (relative: from the directory roslaunch starts in) as well as a name
        shutil.copy(self.profile, os.path.join(self.dir, 'my_profile.yaml'))
        p = self.launch('bag:=demo.bag', 'out:=run', 'profile:=my_profile.yaml', 'max_trajectories:=6',
                        'keep_serving:=false', 'overwrite:=true')
        rc = p.wait(400)
        out = p.output()
        self.assertEqual(rc, 0, out[-3000:])
        self.assertEqual(status(run)['state'], 'done', out[-3000:])
        self.assertNotIn('ERROR', out)
        self.assertNotIn('has died', out)
        self.assertIn('irl_learner: ending the launch (keep_serving:=false)', out)
        # 4. issue 28: a refused resume leaves every file of the finished run byte-identical,
        # status.yaml included (it used to turn 'done' into 'failed'); the refusal is on the
        # console. Through the launch (another profile; another selection) and the CLI.
        before = tree(run)
        changed = self.tiny_profile('changed_profile.yaml', 'irl', 'learning_rate', 0.07)
        p = self.launch('bag:=demo.bag', 'out:=run', 'profile_file:=' + changed, 'resume:=true')
        rc = p.wait(60)
        out = p.output()
        self.assertIsNotNone(rc, out[-3000:])
        self.assertIn('irl.learning_rate = 0.05 but this run has irl.learning_rate = 0.07', out)
        self.assertEqual(tree(run), before, 'a resume refused for its profile changed the run directory')
        p = self.launch('bag:=demo.bag', 'out:=run', 'profile_file:=' + self.profile, 'resume:=true',
                        'max_trajectories:=5', 'keep_serving:=false')
        rc = p.wait(120)
        out = p.output()
        self.assertIsNotNone(rc, out[-3000:])
        self.assertIn('belongs to another selection', out)
        self.assertEqual(tree(run), before, 'a resume refused for its selection changed the run directory')
        cli = subprocess.run(['rosrun', 'treward', 'treward', 'learn', '--task', 'half_cheetah', '--profile', changed,
                              '--out', run, '--resume', '--selection', os.path.join(run, 'selection.yaml')],
                             cwd=self.dir, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=120)
        text = cli.stdout.decode(errors='replace')
        self.assertEqual(cli.returncode, 1, text)
        self.assertIn('irl.learning_rate = 0.05 but this run has irl.learning_rate = 0.07', text)
        self.assertEqual(tree(run), before, 'treward learn --resume, refused, changed the run directory')


if __name__ == '__main__':
    rospy.init_node('learn_launch_check')
    rostest.rosrun('treward', 'learn_launch', LearnLaunch, sys.argv)
