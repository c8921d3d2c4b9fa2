#!/usr/bin/env python3
"""treward sweep --backend slurm on a real single-node Slurm (test/python/local_slurm.py: munged,
slurmctld and slurmd started here, stopped after).

A sweep of half_cheetah (shipped bag) and hopper (bag recorded by the first array task that needs
it) x proposed x IRL seeds 0 and 1, two iterations of the tiny budget, one CPU per run on the
node's two:
1. submitted as one job array; submitted again at once, nothing is submitted twice;
2. one run is cancelled (`--cancel --run`) once it is part-way: its status.yaml says stopped;
3. the next submission sends only that run, which resumes its checkpoint, and `--wait` returns 0
   with every run done; a submission after that submits nothing;
4. `--report`'s table matches the run directories;
5. a run that fails (a bag that is not a bag) is reported with its job id, exit code and the
   tail of its log, and its status.yaml says failed.
Where Slurm cannot start here, the test says why and is skipped.
"""
import getpass
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
import unittest

import yaml

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from local_slurm import LocalSlurm, Unavailable  # noqa: E402
from unit_main import main  # noqa: E402

TINY_PROFILE = os.path.join(HERE, '..', 'fixtures', 'tiny_profile.yaml')

RUNS = ['%s/proposed/seed_%d' % (t, s) for t in ('half_cheetah', 'hopper') for s in (0, 1)]


class SlurmSweep(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = tempfile.mkdtemp(prefix='treward_slurm_')
        cls.slurm, cls.why = None, ''
        try:
            cls.slurm = LocalSlurm(os.path.join(cls.dir, 'slurm'), cpus=2).start()
        except Unavailable as e:
            cls.why = str(e)
        profile = os.path.join(cls.dir, 'profile.yaml')
        with open(profile, 'w') as f:  # the tiny budget with a longer second iteration to cancel inside
            yaml.safe_dump({'base': TINY_PROFILE, 'irl': {'sac_steps_per_iteration': 150000}}, f)
        cls.spec = os.path.join(cls.dir, 'spec.yaml')
        base = {'name': 'slurm_rostest', 'modes': ['proposed'], 'seeds': [0, 1], 'profile': profile, 'iterations': 2,
                'protocols': ['gymnasium'],
                'evaluate': {'episodes': 2, 'seeds': 1, 'correlation-trajectories': 9, 'expert-policy': 'none'},
                'slurm': {'cpus_per_task': 1, 'mem': '1G', 'time': '20:00'}}
        with open(cls.spec, 'w') as f:
            yaml.safe_dump(dict(base, tasks=['half_cheetah', 'hopper'], bags={'hopper': 'record'},
                                record={'expert_episodes': 3, 'non_expert_episodes': 2}), f)
        cls.bad_spec = os.path.join(cls.dir, 'bad_spec.yaml')
        with open(os.path.join(cls.dir, 'not_a_bag.bag'), 'w') as f:
            f.write('this is not a rosbag\n')
        with open(cls.bad_spec, 'w') as f:
            yaml.safe_dump(dict(base, name='slurm_rostest_bad', tasks=['half_cheetah'], seeds=[0],
                                bags={'half_cheetah': 'not_a_bag.bag'}), f)
        cls.out = os.path.join(cls.dir, 'out')

    @classmethod
    def tearDownClass(cls):
        if cls.slurm:
            subprocess.run(['scancel', '-u', getpass.getuser()], env=cls.slurm.env,
                           stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
            cls.slurm.stop()
        shutil.rmtree(cls.dir, ignore_errors=True)

    def setUp(self):
        if not self.slurm:
            self.skipTest('no Slurm on this machine: ' + self.why)

    def tw(self, *args, timeout=120):
        p = subprocess.run(['rosrun', 'treward', 'treward', 'sweep'] + list(args), env=self.slurm.env,
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True, timeout=timeout)
        return p.returncode, p.stdout

    def submit(self, spec, out, *extra, timeout=120):
        return self.tw('--spec', spec, '--backend', 'slurm', '--out', out, '--print-every', '5', *extra,
                       timeout=timeout)

    def status(self, out):
        rc, text = self.tw('--status', out)
        self.assertEqual(rc, 0, text)
        rows = {}
        for line in text.splitlines():
            parts = line.split()
            if parts and parts[0] in RUNS and parts[0] not in rows:  # the table (the failures follow it)
                rows[parts[0]] = parts
        return rows, text

    def wait_for(self, what, ok, timeout, out):
        deadline = time.time() + timeout
        while time.time() < deadline:
            rows, text = self.status(out)
            found = ok(rows)
            if found:
                return found
            time.sleep(1)
        self.fail('%s within %d s; last status:\n%s\nslurmctld:\n%s' % (
            what, timeout, text, self.slurm.log_tail('slurmctld.log')))

    def test_slurm_sweep(self):
        rc, first = self.submit(self.spec, self.out)
        self.assertEqual(rc, 0, first)
        job = re.search(r'submitted 4 run\(s\) as Slurm array job (\d+)', first)
        self.assertTrue(job, first)
        script = os.path.join(self.out, '.sweep', 'slurm', 'submit_001', 'sweep.sbatch')
        with open(script) as f:
            text = f.read()
        for line in ('#SBATCH --array=0-3', '#SBATCH --cpus-per-task=1', '#SBATCH --mem=1G', '#SBATCH --time=20:00'):
            self.assertIn(line, text)

        # at once again: every run is queued or running, nothing is submitted
        rc, again = self.submit(self.spec, self.out)
        self.assertEqual(rc, 0, again)
        self.assertIn('nothing to submit', again)
        self.assertEqual(again.count('not submitted again'), 4, again)
        with open(os.path.join(self.out, '.sweep', 'slurm', 'submissions.yaml')) as f:
            self.assertEqual(len(yaml.safe_load(f)['submissions']), 1)

        # a run part-way (learning, 1 of 2 iterations done) is cancelled
        def part_way(rows):
            for run, r in rows.items():
                if r[1] == 'running' and '1/2' in r:
                    return run
        victim = self.wait_for('no run part-way', part_way, 400, self.out)
        with open(os.path.join(self.out, victim, 'metrics.csv')) as f:
            first_row = f.read().splitlines()[1]
        rc, text = self.tw('--cancel', self.out, '--run', victim)
        self.assertEqual(rc, 0, text)
        self.assertIn('cancelled 1 array task(s)', text)
        self.wait_for('the cancelled run not stopped', lambda rows: rows[victim][1] == 'stopped', 60, self.out)
        with open(os.path.join(self.out, victim, 'status.yaml')) as f:
            st = yaml.safe_load(f)
        self.assertEqual(st['state'], 'stopped', st)
        self.assertIn('submit the sweep again to resume', st['message'])
        with open(os.path.join(self.out, victim, 'checkpoint', 'state.yaml')) as f:
            completed = yaml.safe_load(f)['completed_iterations']
        self.assertGreaterEqual(completed, 1)
        learned = os.path.exists(os.path.join(self.out, victim, 'sweep', 'learned'))
        print('cancelled %s after %d of 2 iterations (%s)' % (victim, completed, 'in its evaluation' if learned
                                                              else 'while learning'), flush=True)

        # the others finish; then only the cancelled run is submitted, and resumes
        self.wait_for('the other runs not done', lambda rows: all(
            rows[r][1] == 'done' for r in RUNS if r != victim), 600, self.out)
        rc, resumed = self.submit(self.spec, self.out, '--wait', timeout=600)
        self.assertEqual(rc, 0, resumed)
        self.assertIn('skipping 3 finished run(s)', resumed)
        self.assertIn('submitted 1 run(s)', resumed)
        self.assertIn('%s resumes its checkpoint' % victim, resumed)
        self.assertIn('all 4 runs done', resumed)
        if not learned:  # stopped while learning (not in its evaluation): learn resumed the checkpoint
            with open(os.path.join(self.out, victim, 'sweep', 'learn.log')) as f:
                self.assertIn('resume: %d of 2 iterations already done' % completed, f.read())
        with open(os.path.join(self.out, victim, 'metrics.csv')) as f:
            rows = f.read().splitlines()
        self.assertEqual(len(rows), 3, rows)  # header + 2 iterations, the first one kept from before the cancel
        self.assertEqual(rows[1], first_row)
        for r in RUNS:
            d = os.path.join(self.out, r)
            for name in ('metrics.csv', 'reward.yaml', 'settings.yaml', 'evaluation.yaml', 'sweep_done.yaml',
                         'sweep/learn.log'):
                self.assertTrue(os.path.isfile(os.path.join(d, name)), '%s/%s' % (r, name))
            with open(os.path.join(d, 'settings.yaml')) as f:
                s = yaml.safe_load(f)
            self.assertEqual(s['irl.seed'], int(r[-1]))
            self.assertEqual(s['irl.iterations'], 2)
            self.assertEqual(s['sac.threads'], 1)  # one CPU per task
        rc, last = self.submit(self.spec, self.out)
        self.assertEqual(rc, 0, last)
        self.assertIn('nothing to submit: 4 of 4 runs done', last)

        rc, rep = self.tw('--report', self.out)
        self.assertEqual(rc, 0, rep)
        table = {}
        for line in rep.splitlines():
            m = re.match(r'\| (\w+) \| (\w+) \| (\w+) \| (\d+) \| \d+ \| \*\*(-?\d+) \+- (\d+)\*\* \| (-?\d+) \| (.*) \|$',
                         line)
            if m:
                table[(m.group(1), m.group(2), m.group(3))] = m
        self.assertEqual(sorted(table), [('half_cheetah', 'proposed', 'gymnasium'),
                                         ('hopper', 'proposed', 'gymnasium')], rep)
        for (task, mode, _), m in table.items():
            means = []
            for seed in (0, 1):
                with open(os.path.join(self.out, task, mode, 'seed_%d' % seed, 'evaluation.yaml')) as f:
                    means.append(yaml.safe_load(f)['learner']['pooled']['return_mean'])
            self.assertEqual(int(m.group(4)), 2)
            self.assertLessEqual(abs(int(m.group(5)) - sum(means) / 2), 1, m.group(0))
            self.assertLessEqual(abs(int(m.group(7)) - min(means)), 1, m.group(0))

        # a failing run: job id, exit code and the log's tail; status.yaml says failed
        bad = os.path.join(self.dir, 'bad')
        rc, text = self.submit(self.bad_spec, bad, '--wait', timeout=300)
        self.assertEqual(rc, 1, text)
        job = re.search(r'submitted 1 run\(s\) as Slurm array job (\d+)', text).group(1)
        run = 'half_cheetah/proposed/seed_0'
        self.assertIn('%s failed: Slurm job %s_0, exit code 1' % (run, job), text)
        self.assertIn('not_a_bag.bag', text)  # the error names the bag
        self.assertIn('--- the tail of', text)
        with open(os.path.join(bad, run, 'status.yaml')) as f:
            st = yaml.safe_load(f)
        self.assertEqual((st['state'], st['slurm_job'], st['exit_code']), ('failed', '%s_0' % job, 1), st)
        rows, text = self.status(bad)
        self.assertEqual(rows[run][1], 'failed', text)
        self.assertIn('exit code 1', text)


if __name__ == '__main__':
    main('slurm_sweep', SlurmSweep)
