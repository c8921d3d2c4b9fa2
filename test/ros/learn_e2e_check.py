#!/usr/bin/env python3
"""End-to-end rostest of learn.launch's node graph on a tiny budget.

Checks that the learner publishes RewardModels with k finite terms (revision = iteration) and
last the reward of the iteration it keeps (kept.yaml, reward.yaml), that /reward answers a State
with the served model, that amend_weights works on the learned model, and
that the run directory holds reloadable per-iteration rewards and metrics (with the Wasserstein
column), that `treward evaluate` measures the run directory, `treward train-policy` trains on the
learned reward and scripts/plot_results.py renders its three plots.
"""
import csv
import math
import os
import subprocess
import sys
import threading
import time
import unittest

import rospy
import rostest
import yaml
from treward.msg import IrlProgress, RewardModel, RewardStamped, State
from treward.srv import AmendWeights, GetRewardModel


class LearnEndToEnd(unittest.TestCase):
    def setUp(self):
        self.lock = threading.Lock()
        self.models, self.progress, self.rewards = [], [], []
        rospy.Subscriber('reward_model', RewardModel, self.on(self.models), queue_size=10)
        rospy.Subscriber('irl_progress', IrlProgress, self.on(self.progress), queue_size=10)
        rospy.Subscriber('reward', RewardStamped, self.on(self.rewards), queue_size=100)
        self.state_pub = rospy.Publisher('state', State, queue_size=10)
        self.out = rospy.get_param('~out')
        self.iterations = rospy.get_param('~iterations')
        self.k = rospy.get_param('~k')
        self.bag = rospy.get_param('~bag')

    def on(self, store):
        def cb(msg):
            with self.lock:
                store.append(msg)
        return cb

    def wait_for(self, pred, timeout, what):
        deadline = time.time() + timeout
        while time.time() < deadline and not rospy.is_shutdown():
            with self.lock:
                if pred():
                    return
            time.sleep(0.1)
        self.fail('timed out waiting for ' + what)

    def test_learned_reward_is_published_served_and_amendable(self):
        self.wait_for(lambda: any(p.iteration == self.iterations for p in self.progress), 540,
                      'iteration %d of the IRL learner' % self.iterations)
        with self.lock:
            last = [m for m in self.models if m.revision == self.iterations]
        self.assertTrue(last, 'no RewardModel with revision %d' % self.iterations)
        model = last[-1]
        self.assertEqual(len(model.terms), self.k)
        self.assertEqual(len(model.state_names), 17)
        for t in model.terms:
            self.assertTrue(math.isfinite(t.weight))
            self.assertTrue(all(p >= 1 for p in t.power))

        # what the run leaves (irl.keep: verdict, the default): the reward SAC trained on in the
        # iteration whose policy check the verdict judged best (kept.yaml), in reward.yaml, and
        # published last
        kept_file = os.path.join(self.out, 'kept.yaml')
        self.wait_for(lambda: os.path.exists(kept_file), 60, 'kept.yaml')
        with open(kept_file) as f:
            kept = yaml.safe_load(f)
        k = kept['kept_iteration']
        self.assertTrue(1 <= k <= self.iterations, kept)
        self.assertEqual(kept['last_reward'], 'reward_iter_%03d.yaml' % self.iterations, kept)
        with open(os.path.join(self.out, 'reward.yaml')) as f:
            left = yaml.safe_load(f)
        self.assertEqual(left['revision'], k - 1, left)  # trained on in iteration k: the reward after k - 1
        if k > 1:
            with open(os.path.join(self.out, 'reward_iter_%03d.yaml' % (k - 1))) as f:
                self.assertEqual([t['weight'] for t in yaml.safe_load(f)['terms']], [t['weight'] for t in left['terms']])
        self.wait_for(lambda: self.models[-1].revision == k - 1, 30, 'the kept RewardModel published last')
        with self.lock:
            model = self.models[-1]
        self.assertEqual([t.weight for t in model.terms], [t['weight'] for t in left['terms']])

        rospy.wait_for_service('reward_server/get_reward_model', timeout=30)
        get = rospy.ServiceProxy('reward_server/get_reward_model', GetRewardModel)
        self.wait_for(lambda: len(get().model.terms) == self.k and
                      [t.weight for t in get().model.terms] == [t.weight for t in model.terms],
                      30, 'reward_server to serve the learned model')
        served = get().model
        # the shipped HalfCheetah config selects with the bounded (box) normalizer: the served
        # model carries its clip box, and every normalized value stays in [-1, 1]
        self.assertEqual(len(served.state_low), 17)
        self.assertEqual(len(served.state_high), 17)
        self.assertTrue(all(lo < hi for lo, hi in zip(served.state_low, served.state_high)))
        self.wait_for(lambda: self.state_pub.get_num_connections() > 0, 10, 'reward_server subscription')
        s = State()
        s.header.stamp = rospy.Time(123.0)
        s.data = [0.1 * i for i in range(17)]
        s.data[8] = 50.0  # rootx_vel far outside the box: /reward must clip it
        self.state_pub.publish(s)
        self.wait_for(lambda: any(r.header.stamp == s.header.stamp for r in self.rewards), 10, '/reward')
        with self.lock:
            r = [r for r in self.rewards if r.header.stamp == s.header.stamp][0]
        x = list(s.data)
        if served.state_low:  # bounded model: clip to [low, high] first
            x = [min(max(v, lo), hi) for v, lo, hi in zip(x, served.state_low, served.state_high)]
        z = [(v - o) / c for v, o, c in zip(x, served.state_offset, served.state_scale)]
        expect = 0.0
        for t in served.terms:
            m = t.weight
            for i, p in zip(t.index, t.power):
                m *= z[i] ** p
            expect += m
        self.assertAlmostEqual(r.reward, expect, places=6)

        amend = rospy.ServiceProxy('reward_server/amend_weights', AmendWeights)
        res = amend(index=[], expr=[served.terms[0].expr], weight=[], scale=[2.0])
        self.assertTrue(res.success, res.message)
        self.assertAlmostEqual(res.model.terms[0].weight, 2.0 * served.terms[0].weight)
        self.assertEqual(res.model.revision, served.revision + 1)

        for i in range(1, self.iterations + 1):
            path = os.path.join(self.out, 'reward_iter_%03d.yaml' % i)
            with open(path) as f:
                y = yaml.safe_load(f)
            self.assertEqual(len(y['terms']), self.k, path)
            self.assertEqual(y['revision'], i, path)
        with open(os.path.join(self.out, 'reward.yaml')) as f:
            final = yaml.safe_load(f)
        self.assertEqual([t['weight'] for t in final['terms']], [t.weight for t in model.terms])
        with self.lock:
            w = [p.wasserstein for p in self.progress]
        self.assertTrue(w and all(math.isfinite(x) and x > 0 for x in w), w)
        # the last progress message carries the verdict (no ground truth in it)
        with self.lock:
            last = self.progress[-1]
        self.assertIn(last.verdict, ('does', 'does_not'), last)
        self.assertTrue(last.verdict_summary.startswith('does'), last.verdict_summary)
        self.assertTrue(math.isfinite(last.largest_gap) and last.largest_gap > 0, last.largest_gap)
        self.assertTrue(last.largest_gap_state, last)
        self.assertIn(last.largest_gap_state, last.verdict_summary)
        self.assertGreater(last.length_ratio, 0)
        with open(os.path.join(self.out, 'metrics.csv')) as f:
            rows = list(csv.DictReader(f))
        self.assertEqual(len(rows), self.iterations)
        self.assertTrue(all(float(r['wasserstein']) > 0 for r in rows), rows)
        self.assertEqual(rows[-1]['verdict'], last.verdict)
        self.assertEqual(rows[-1]['largest_gap_state'], last.largest_gap_state)
        # every iteration's policy check (deterministic actions) and the iteration kept after it
        self.assertTrue(all(r['check_verdict'] in ('does', 'does_not') for r in rows), rows)
        self.assertEqual(int(rows[-1]['kept']), k)
        self.assertTrue(os.path.exists(os.path.join(self.out, 'policy_last.bin')))
        # HalfCheetah's demos travel: the distance the base covers is measured and decides
        self.assertTrue(math.isfinite(last.progress_ratio), last)
        self.assertAlmostEqual(float(rows[-1]['progress_ratio']), last.progress_ratio, places=4)
        self.assertIn("x the demos' distance per episode", last.verdict_summary)
        with open(os.path.join(self.out, 'status.yaml')) as f:
            status = yaml.safe_load(f)
        self.assertEqual(status.get('verdict'), kept['verdict'], status)  # on what the run leaves
        self.assertTrue(os.path.exists(os.path.join(self.out, 'policy.bin')))
        self.assertTrue(os.path.exists(os.path.join(self.out, 'selection.yaml')))

        # The evaluation tool on this run directory, with a tiny budget.
        ev_path = os.path.join(self.out, 'evaluation.yaml')
        # the run's demos.yaml names its bag: evaluate --run needs no --bag
        with open(os.path.join(self.out, 'demos.yaml')) as f:
            self.assertEqual(yaml.safe_load(f)['bag'], os.path.abspath(self.bag))
        cmd = ['rosrun', 'treward', 'treward', 'evaluate', '--run', self.out,
               '--episodes', '2', '--seeds', '2', '--correlation-trajectories', '9',
               '--max-episode-steps', '100', '--wasserstein-states', '150', '--out', ev_path]
        self.run_ok(cmd)
        with open(ev_path) as f:
            ev = yaml.safe_load(f)
        self.assertEqual(ev['reward_parameters'], self.k)
        self.assertEqual(ev['learner']['pooled']['episodes'], 4)
        self.assertEqual(len(ev['learner']['per_seed']), 2)
        self.assertEqual(ev['correlation']['trajectories'], 9)
        self.assertEqual(sum(ev['correlation']['mix'].values()), 9)
        self.assertTrue(-1.0 <= ev['correlation']['pearson'] <= 1.0, ev['correlation'])
        self.assertGreater(ev['wasserstein']['w1'], 0.0)
        self.assertLessEqual(ev['wasserstein']['w1'], ev['wasserstein']['w2'] + 1e-9)
        self.assertEqual(ev['wasserstein']['states_per_set'], 150)
        self.assertGreater(ev['expert_return'], 1000.0)  # the shipped expert's demos
        # the iteration evaluated, for a reader to tell an evaluation left behind by a resume
        self.assertEqual(ev['evaluated_run'], {'directory': self.out, 'state': 'done',
                                               'completed_iterations': self.iterations})

        # RL from scratch on the learned reward (tiny: 2 envs x 1000-step episodes = 2 episodes),
        # then the plots of all three kinds.
        rl_dir = os.path.join(self.out, 'rl')
        profile = os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'fixtures', 'tiny_profile.yaml')
        self.run_ok(['rosrun', 'treward', 'treward', 'train-policy', '--reward', os.path.join(self.out, 'reward.yaml'),
                     '--steps', '2400', '--profile', profile, '--eval-episodes', '1', '--out', rl_dir])
        with open(os.path.join(rl_dir, 'learning_curve.csv')) as f:
            self.assertTrue(f.readline().startswith('env_steps,'))
        plots = os.path.join(self.out, 'plots')
        script = os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..', 'scripts', 'plot_results.py')
        self.run_ok(['/usr/bin/python3', script, '--out', plots, '--irl', 'e2e=' + self.out,
                     '--evaluation', ev_path, '--curve', 'tiny=' + rl_dir, '--window', '1'])
        for name in ('irl_curves.png', 'reward_scatter.png', 'rl_curves.png'):
            with open(os.path.join(plots, name), 'rb') as f:
                self.assertEqual(f.read(8), b'\x89PNG\r\n\x1a\n', name)

    def run_ok(self, cmd):
        proc = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=300)
        self.assertEqual(proc.returncode, 0, ' '.join(cmd) + '\n' + proc.stdout.decode(errors='replace')[-2000:])


if __name__ == '__main__':
    rospy.init_node('learn_e2e_check')
    rostest.rosrun('treward', 'learn_e2e', LearnEndToEnd, sys.argv)
