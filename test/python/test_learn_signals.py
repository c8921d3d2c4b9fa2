#!/usr/bin/env python3
"""`treward learn` stopped by a signal, as a user (Ctrl-C: SIGINT) or Slurm (scancel, its time
limit: SIGTERM) stops it: the real binary on the shipped HalfCheetah bag with a tiny budget.

1. SIGINT during iteration 1: the command ends within seconds with exit status 130, status.yaml
   says stopped (0 iterations done) and names the command that resumes it;
2. that command (--resume) learns iteration 1; SIGTERM during iteration 2: exit status 143,
   stopped after the checkpoint of iteration 1;
3. --resume again: it continues from iteration 1 (the first metrics row is kept) and ends done.
"""
import os
import shlex
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import unittest

import yaml

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from unit_main import main  # noqa: E402

ROOT = os.path.join(HERE, '..', '..')
BAG = os.path.join(ROOT, 'data', 'half_cheetah_demo.bag')
TINY_PROFILE = os.path.join(HERE, '..', 'fixtures', 'tiny_profile.yaml')


def treward():
    exe = shutil.which('treward')
    return [exe] if exe else ['rosrun', 'treward', 'treward']


def status(run):
    try:
        with open(os.path.join(run, 'status.yaml')) as f:
            return yaml.safe_load(f) or {}
    except (OSError, yaml.YAMLError):
        return {}


class LearnSignals(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp(prefix='treward_learn_signals_')
        self.run_dir = os.path.join(self.dir, 'run')
        self.log = os.path.join(self.dir, 'console.log')
        # the tiny budget with iterations long enough (a few seconds) to be stopped inside one
        with open(TINY_PROFILE) as f:
            prof = yaml.safe_load(f)
        prof['irl'].update(sac_steps_first=20000, sac_steps_per_iteration=20000)
        self.profile = os.path.join(self.dir, 'profile.yaml')
        with open(self.profile, 'w') as f:
            yaml.safe_dump(prof, f)
        self.procs = []

    def tearDown(self):
        for p in self.procs:
            if p.poll() is None:
                p.kill()
                p.wait()
        shutil.rmtree(self.dir, ignore_errors=True)

    def start(self, cmd):
        with open(self.log, 'a') as log:
            log.write('$ %s\n' % ' '.join(cmd))
            log.flush()
            p = subprocess.Popen(cmd, cwd=self.dir, stdout=log, stderr=subprocess.STDOUT)
        self.procs.append(p)
        return p

    def console(self):
        with open(self.log, errors='replace') as f:
            return f.read()[-4000:]

    def wait_running(self, p, completed, timeout):
        """Until status.yaml says running with @p completed iterations done (an iteration starts)."""
        end = time.time() + timeout
        while time.time() < end and p.poll() is None:
            s = status(self.run_dir)
            if s.get('state') == 'running' and s.get('completed_iterations') == completed:
                return
            time.sleep(0.05)
        self.fail('status.yaml never said running after %d iterations (now %s); console:\n%s' % (
            completed, status(self.run_dir), self.console()))

    def stop(self, p, sig):
        time.sleep(0.5)  # well inside the iteration
        t0 = time.time()
        p.send_signal(sig)
        try:
            rc = p.wait(timeout=60)
        except subprocess.TimeoutExpired:
            self.fail('treward learn did not end within 60 s of %s:\n%s' % (sig.name, self.console()))
        took = time.time() - t0
        self.assertLess(took, 10.0, 'treward learn took %.1f s to stop:\n%s' % (took, self.console()))
        return rc

    def test_sigint_and_sigterm_mid_iteration_leave_stopped_and_resume_continues(self):
        cmd = treward() + ['learn', '--bag', BAG, '--task', 'half_cheetah', '--profile', self.profile,
                           '--out', self.run_dir, '--max-trajectories', '6']
        # 1. Ctrl-C during iteration 1
        p = self.start(cmd)
        self.wait_running(p, 0, 300)
        rc = self.stop(p, signal.SIGINT)
        self.assertEqual(rc, 130, self.console())
        s = status(self.run_dir)
        self.assertEqual(s.get('state'), 'stopped', s)
        self.assertEqual(s.get('completed_iterations'), 0, s)
        self.assertIn('stopped during iteration 1', s['message'])
        self.assertFalse(os.path.exists(os.path.join(self.run_dir, 'checkpoint', 'state.yaml')))
        # the message names the command that continues the run: this one with --resume
        resume = s['message'].split('; ', 1)[1].split(' starts the run again')[0]
        self.assertEqual(shlex.split(resume), ['treward'] + cmd[cmd.index('learn'):] + ['--resume'], s['message'])
        self.assertIn('SIGINT', self.console())

        # 2. resumed; kill (SIGTERM) during iteration 2
        p = self.start(cmd + ['--resume'])
        self.wait_running(p, 1, 300)
        with open(os.path.join(self.run_dir, 'metrics.csv')) as f:
            first_row = f.read().splitlines()[1]
        rc = self.stop(p, signal.SIGTERM)
        self.assertEqual(rc, 143, self.console())
        s = status(self.run_dir)
        self.assertEqual(s.get('state'), 'stopped', s)
        self.assertEqual(s.get('completed_iterations'), 1, s)
        self.assertIn('stopped during iteration 2', s['message'])
        self.assertIn('the checkpoint of iteration 1 is complete', s['message'])
        self.assertIn('--resume continues from it', s['message'])
        self.assertFalse(os.path.exists(os.path.join(self.run_dir, 'reward_iter_002.yaml')))

        # 3. resumed again: iteration 2 from the checkpoint of iteration 1, then done
        p = self.start(cmd + ['--resume'])
        try:
            rc = p.wait(timeout=600)
        except subprocess.TimeoutExpired:
            self.fail('the resumed run did not finish:\n' + self.console())
        self.assertEqual(rc, 0, self.console())
        self.assertIn('resume: 1 of 2 iterations already done', self.console())
        s = status(self.run_dir)
        self.assertEqual((s.get('state'), s.get('completed_iterations'), s.get('iterations')), ('done', 2, 2), s)
        with open(os.path.join(self.run_dir, 'metrics.csv')) as f:
            rows = f.read().splitlines()
        self.assertEqual(len(rows), 3, rows)  # header + 2 iterations
        self.assertEqual(rows[1], first_row)


if __name__ == '__main__':
    main('learn_signals', LearnSignals)
