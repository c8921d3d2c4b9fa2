#!/usr/bin/env python3
"""treward sweep on two machine entries of the local host (slots 1 each) and one unreachable.

A sweep of half_cheetah (shipped bag) and hopper (bag recorded by each worker with
scripts/record_bag, tiny) x proposed and gail x IRL seeds 0 and 1, two iterations of the tiny
budget. The head is stopped (SIGINT) once a run has finished an iteration and another has been
delivered, then started again: the delivered runs are skipped, the interrupted one resumes its
checkpoint, the unreachable machine is taken out with its run handed to another, and every run
ends in <out>/<task>/<mode>/seed_<n>/ with the layout `treward learn` writes. `treward sweep
--report` is compared with the run directories.
"""
import math
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import unittest

import rospy
import rostest
import yaml

RUNS = ['%s/%s/seed_%d' % (t, m, s) for t in ('half_cheetah', 'hopper') for m in ('proposed', 'gail')
        for s in (0, 1)]


class Sweep(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = tempfile.mkdtemp(prefix='treward_sweep_')
        # the tiny budget with a longer second iteration, so that the stop lands inside one
        profile = os.path.join(cls.dir, 'profile.yaml')
        with open(profile, 'w') as f:
            yaml.safe_dump({'base': rospy.get_param('~profile'), 'irl': {'sac_steps_per_iteration': 4000}}, f)
        cls.spec = os.path.join(cls.dir, 'spec.yaml')
        with open(cls.spec, 'w') as f:
            yaml.safe_dump({
                'name': 'rostest', 'tasks': ['half_cheetah', 'hopper'], 'modes': ['proposed', 'gail'],
                'seeds': [0, 1], 'profile': profile, 'iterations': 2,
                'bags': {'hopper': 'record'}, 'record': {'expert_episodes': 3, 'non_expert_episodes': 2},
                'protocols': ['gymnasium', 'paper'],
                'evaluate': {'episodes': 2, 'seeds': 1, 'correlation-trajectories': 9, 'expert-policy': 'none'},
                'work_root': os.path.join(cls.dir, 'work')}, f)
        cls.machines = os.path.join(cls.dir, 'machines.yaml')
        with open(cls.machines, 'w') as f:
            yaml.safe_dump({'machines': [
                {'name': 'a', 'address': 'localhost', 'slots': 1},
                {'name': 'b', 'address': 'localhost', 'slots': 1},
                # TEST-NET-1 (RFC 5737): never answers; roslaunch's ssh gives up after 3 s
                {'name': 'gone', 'address': '192.0.2.1', 'user': 'nobody', 'slots': 1, 'timeout': 3}]}, f)
        cls.out = os.path.join(cls.dir, 'out')

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.dir, ignore_errors=True)

    def sweep(self, *extra):
        return ['rosrun', 'treward', 'treward', 'sweep', '--spec', self.spec, '--machines', self.machines,
                '--out', self.out, '--print-every', '1'] + list(extra)

    def test_sweep_stop_resume_and_report(self):
        env = dict(os.environ, ROS_MASTER_URI='http://localhost:11377')  # the sweep's own master
        p = subprocess.Popen(self.sweep(), stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                             universal_newlines=True, env=env)
        first, lines = [], []
        deadline = time.time() + 500
        delivered = 0
        for line in p.stdout:
            lines.append(line)
            delivered += 'delivered by' in line
            # a run part-way: learning, 1 of 2 iterations done
            if delivered >= 1 and re.search(r'^\S+\s+[ab]\s+learning\s+1/2', line):
                first = line.split()[0]
                p.send_signal(signal.SIGINT)
                break
            self.assertLess(time.time(), deadline, ''.join(lines[-50:]))
        rest, _ = p.communicate(timeout=120)
        log1 = ''.join(lines) + rest
        self.assertTrue(first, 'no run reached iteration 1 of 2 before the sweep ended:\n' + log1[-4000:])
        self.assertEqual(p.returncode, 130, log1[-4000:])
        self.assertIn('start the sweep again to resume', log1)
        self.assertIn('machine gone dropped off', log1)
        done1 = [r for r in RUNS if os.path.exists(os.path.join(self.out, r, 'sweep_done.yaml'))]
        self.assertGreaterEqual(len(done1), 1, log1[-4000:])
        self.assertNotIn(first, done1)
        state = os.path.join(self.dir, 'work', first, 'run', 'checkpoint', 'state.yaml')
        self.assertTrue(os.path.isfile(state), 'the interrupted run left no checkpoint')
        with open(state) as f:
            completed = yaml.safe_load(f)['completed_iterations']
        self.assertGreaterEqual(completed, 1)
        learned = os.path.exists(os.path.join(self.dir, 'work', first, 'learned'))  # RunSteps' marker

        p2 = subprocess.run(self.sweep(), stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                            universal_newlines=True, env=env, timeout=600)
        log2 = p2.stdout
        self.assertEqual(p2.returncode, 0, log2[-4000:])
        self.assertIn('skipping %d finished run(s)' % len(done1), log2)
        for r in done1:
            self.assertNotIn('%s -> ' % r, log2, 'a finished run was started again')
        if not learned:  # stopped while learning: the next attempt resumed the checkpoint
            with open(os.path.join(self.out, first, 'sweep', 'learn.log')) as f:
                self.assertIn('resume: %d of 2 iterations already done' % completed, f.read())
        for r in RUNS:
            d = os.path.join(self.out, r)
            for f in ('metrics.csv', 'policy.bin', 'settings.yaml', 'evaluation.yaml', 'evaluation_paper.yaml',
                      'sweep_done.yaml'):
                self.assertTrue(os.path.isfile(os.path.join(d, f)), '%s/%s' % (r, f))
            self.assertFalse(os.path.exists(os.path.join(d, 'checkpoint')), 'checkpoints stay on the machine')
            kind = 'discriminator.yaml' if '/gail/' in r else 'reward.yaml'
            self.assertTrue(os.path.isfile(os.path.join(d, kind)), '%s/%s' % (r, kind))
            with open(os.path.join(d, 'settings.yaml')) as f:
                s = yaml.safe_load(f)
            self.assertEqual(s['irl.seed'], int(r[-1]))
            self.assertEqual(s['irl.iterations'], 2)
            # the machine's CPUs over its slots (1 here), at most the update's two lanes
            self.assertEqual(s['sac.threads'], max(1, min(2, len(os.sched_getaffinity(0)))))
            with open(os.path.join(d, 'sweep_done.yaml')) as f:
                self.assertIn(yaml.safe_load(f)['machine'], ('a', 'b'))

        rep = subprocess.run(['rosrun', 'treward', 'treward', 'sweep', '--report', self.out],
                             stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True, timeout=120)
        self.assertEqual(rep.returncode, 0, rep.stdout)
        rows = {}
        for line in rep.stdout.splitlines():
            m = re.match(r'\| (\w+) \| (\w+) \| (\w+) \| (\d+) \| \d+ \| \*\*(-?\d+) \+- (\d+)\*\* \| (-?\d+) \| (.*) \|$',
                         line)
            if m:
                rows[(m.group(1), m.group(2), m.group(3))] = m
        self.assertEqual(len(rows), 8, rep.stdout)  # 2 tasks x 2 modes x 2 protocols
        for (task, mode, proto), m in rows.items():
            name = 'evaluation.yaml' if proto == 'gymnasium' else 'evaluation_paper.yaml'
            means = []
            for seed in (0, 1):
                with open(os.path.join(self.out, task, mode, 'seed_%d' % seed, name)) as f:
                    means.append(yaml.safe_load(f)['learner']['pooled']['return_mean'])
            self.assertEqual(int(m.group(4)), 2)
            # the report rounds the evaluations' figures (to 0.1, then to 1): within 1
            self.assertLessEqual(abs(int(m.group(5)) - sum(means) / 2), 1, m.group(0))
            self.assertLessEqual(abs(int(m.group(7)) - min(means)), 1, m.group(0))
            every = dict(re.findall(r'(\d): (-?\d+)', m.group(8)))
            self.assertEqual(sorted(every), ['0', '1'], m.group(0))
            for seed in (0, 1):
                self.assertLessEqual(abs(int(every[str(seed)]) - means[seed]), 1, m.group(0))
        self.assertTrue(os.path.isfile(os.path.join(self.out, 'report.md')))


if __name__ == '__main__':
    rospy.init_node('sweep_check')
    rostest.rosrun('treward', 'sweep', Sweep, sys.argv)
