#!/usr/bin/env python3
"""rostest: bags recorded with `rosbag record` from live publishers work end to end.

1. A rospy publisher sends sensor_msgs/JointState at 100 Hz, 5 episodes of 1 s with 1 s pauses,
   while `rosbag record` runs; `treward select` (offline) reads the bag, splits it on the time
   gaps and selects features. The dumped F-scores are checked against an independent numpy
   computation of the F-statistic on the dumped X and Y.
2. `rostopic pub -r 100` is run 4 times (a new process per episode, different values) while
   `rosbag record` runs; `treward select` reads that bag too.
3. The demo_replayer node reads the first bag and calls the feature_selector node started by
   the launch file; its result arrives on the latched feature_selection topic.
"""
import csv
import math
import os
import shutil
import signal
import subprocess
import tempfile
import threading
import time
import unittest

import numpy as np
import rospy
import rostest
import yaml
from sensor_msgs.msg import JointState
from treward.msg import FeatureSelection

JOINTS = ['j1', 'j2']


def wait_for(pred, timeout):
    end = time.time() + timeout
    while time.time() < end:
        if pred():
            return True
        time.sleep(0.05)
    return False


def f_regression(X, y):
    """F-statistic per column, as sklearn's f_regression (centered), and per column the
    relative centred norm |x - mean| / |x| (the core scores columns constant to rounding as 0)."""
    Xc = X - X.mean(axis=0)
    yc = y - y.mean()
    out, rel = [], []
    for j in range(X.shape[1]):
        norm = float(np.linalg.norm(X[:, j]))
        rel.append(float(np.linalg.norm(Xc[:, j])) / norm if norm > 0 else 0.0)
        den = math.sqrt(float(Xc[:, j] @ Xc[:, j]) * float(yc @ yc))
        if den == 0:
            out.append(0.0)
            continue
        r = float(Xc[:, j] @ yc) / den
        out.append(r * r / (1 - r * r) * (len(y) - 2) if r * r < 1 else float('inf'))
    return np.array(out), np.array(rel)


class BagRecordCheck(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = tempfile.mkdtemp(prefix='treward_bag_record_')
        cls.config = rospy.get_param('~config')

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.dir, ignore_errors=True)

    def record(self, name, topic, publish):
        """Run `rosbag record` on topic while publish() runs; return the bag path."""
        bag = os.path.join(self.dir, name)
        rec = subprocess.Popen(['rosbag', 'record', '-O', bag, topic, '__name:=record_' + name.replace('.', '_')])
        try:
            publish()
        finally:
            time.sleep(0.5)
            rec.send_signal(signal.SIGINT)
            rec.wait(timeout=30)
        # The `rosbag record` wrapper forwards SIGINT to the recorder and exits without waiting;
        # the recorder renames <bag>.active to <bag> once the bag is closed.
        self.assertTrue(wait_for(lambda: os.path.exists(bag) and not os.path.exists(bag + '.active'), 30),
                        'rosbag record wrote no ' + bag)
        return bag

    def select(self, bag, topic, extra=()):
        out = os.path.join(self.dir, os.path.basename(bag) + '.selection.yaml')
        scores = out + '.scores.csv'
        labels = out + '.labels.csv'
        feats = out + '.features.csv'
        cmd = ['rosrun', 'treward', 'treward', 'select', '--bag', bag, '--topic', topic, '--config',
               self.config, '--out', out, '--dump-scores', scores, '--dump-labels', labels,
               '--dump-features', feats] + list(extra)
        p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=120)
        text = p.stdout.decode()
        self.assertEqual(p.returncode, 0, text)
        with open(out) as f:
            sel = yaml.safe_load(f)
        with open(scores) as f:
            score_rows = list(csv.DictReader(f))
        with open(labels) as f:
            label_rows = list(csv.DictReader(f))
        with open(feats) as f:
            rows = list(csv.reader(f))
        return sel, score_rows, label_rows, rows

    def check_selection(self, sel, score_rows, label_rows, feat_rows, n_traj, names):
        self.assertEqual(sel['state_names'], names)
        self.assertEqual(len(sel['terms']), 4)  # fixture config: k = 4
        self.assertEqual(len(sel['selection']['scores']), 4)
        self.assertEqual(len(label_rows), n_traj)
        self.assertTrue(all(r['expert'] == '1' for r in label_rows))
        self.assertEqual(len(score_rows), 14)  # degree <= 2 on 4 dims
        self.assertEqual(feat_rows[0], [r['expr'] for r in score_rows])
        X = np.array([[float(v) for v in r] for r in feat_rows[1:]])
        y = np.array([float(r['log_p']) for r in label_rows])
        self.assertEqual(X.shape, (n_traj, 14))
        F = np.array([float(r['F']) for r in score_rows])
        ref, rel = f_regression(X, y)
        compared = 0
        for j in range(len(F)):
            if rel[j] <= 1e-12:  # constant column (to rounding): F = 0 by definition
                self.assertEqual(F[j], 0.0, score_rows[j]['expr'])
            elif rel[j] > 1e-8:  # well-conditioned: must match the reference
                self.assertAlmostEqual(F[j], ref[j], delta=1e-6 * (1 + abs(ref[j])), msg=score_rows[j]['expr'])
                compared += 1
        self.assertGreaterEqual(compared, 8, 'too few well-conditioned candidate columns to compare')
        selected = [r for r in score_rows if r['selected'] == '1']
        self.assertEqual(len(selected), 4)
        # The selected ones are the 4 highest F-scores, and the file's scores are theirs.
        self.assertGreaterEqual(min(float(r['F']) for r in selected),
                                max([float(r['F']) for r in score_rows if r['selected'] == '0'] + [-1]))
        self.assertEqual(sorted(sel['selection']['scores'], reverse=True), sel['selection']['scores'])

    def test_1_rospy_publisher_bag(self):
        pub = rospy.Publisher('/rec/joint_states', JointState, queue_size=200)

        def publish():
            self.assertTrue(wait_for(lambda: pub.get_num_connections() > 0, 30), 'recorder did not subscribe')
            rate = rospy.Rate(100)
            for e in range(5):
                for k in range(100):
                    m = JointState()
                    m.header.stamp = rospy.Time.now()
                    m.name = JOINTS
                    t = 0.01 * k
                    w1, w2 = 3 + 0.3 * e, 2 + 0.5 * e
                    m.position = [math.sin(w1 * t + e), 0.5 * math.cos(w2 * t) + 0.2 * e]
                    m.velocity = [w1 * math.cos(w1 * t + e), -0.5 * w2 * math.sin(w2 * t)]
                    pub.publish(m)
                    rate.sleep()
                time.sleep(1.0)  # time gap -> next episode

        bag = self.record('rospy.bag', '/rec/joint_states', publish)
        pub.unregister()
        sel, scores, labels, feats = self.select(bag, '/rec/joint_states')
        self.check_selection(sel, scores, labels, feats, 5, ['j1', 'j2', 'j1_vel', 'j2_vel'])
        self.__class__.rospy_bag = bag

    def test_2_rostopic_pub_bag(self):
        def publish():
            for e in range(4):
                msg = ('{header: auto, name: [j1, j2], position: [%g, %g], velocity: [%g, %g]}'
                       % (0.1 * e, 1.0 - 0.3 * e * e, 0.05 * e * e, -0.2 * e))
                p = subprocess.Popen(['rostopic', 'pub', '-r', '100', '/rec/pub_states', 'sensor_msgs/JointState',
                                      msg], stdout=subprocess.DEVNULL)
                time.sleep(3.0)  # rostopic starts, connects, publishes ~1-2 s
                p.send_signal(signal.SIGINT)
                try:
                    p.wait(timeout=20)
                except subprocess.TimeoutExpired:  # rostopic under load can miss its SIGINT: what it
                    p.kill()                       # published is what the bag is checked for
                    p.wait()
                time.sleep(1.0)

        bag = self.record('rostopic.bag', '/rec/pub_states', publish)
        sel, scores, labels, feats = self.select(bag, '/rec/pub_states')
        self.check_selection(sel, scores, labels, feats, 4, ['j1', 'j2', 'j1_vel', 'j2_vel'])

    def test_3_demo_replayer_node(self):
        bag = getattr(self.__class__, 'rospy_bag', None)
        self.assertIsNotNone(bag, 'test_1 did not record its bag')
        got = []
        lock = threading.Lock()

        def on_sel(m):
            with lock:
                got.append(m)

        sub = rospy.Subscriber('/feature_selection', FeatureSelection, on_sel)
        p = subprocess.run(['rosrun', 'treward', 'demo_replayer', '__name:=replayer_check', '_bag:=' + bag,
                            '_topic:=/rec/joint_states', '_wait_timeout:=60'],
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=120)
        self.assertEqual(p.returncode, 0, p.stdout.decode())

        def replayed():
            with lock:
                return any(m.model.state_names == ['j1', 'j2', 'j1_vel', 'j2_vel'] for m in got)

        self.assertTrue(wait_for(replayed, 10), 'no feature_selection from the replayed bag')
        with lock:
            m = [m for m in got if m.model.state_names == ['j1', 'j2', 'j1_vel', 'j2_vel']][-1]
        self.assertEqual(len(m.model.terms), 4)
        self.assertEqual(m.candidates_evaluated, 14)
        self.assertAlmostEqual(m.expert_mean_length, 100, delta=5)
        sub.unregister()


if __name__ == '__main__':
    rospy.init_node('bag_record_check')
    rostest.rosrun('treward', 'bag_record_check', BagRecordCheck)
