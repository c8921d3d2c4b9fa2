#!/usr/bin/env python3
"""rostest: a rospy node playing "another controller" that consumes /reward.

It publishes treward/State messages, listens to /reward like any controller would, checks the
values against its own evaluation of the YAML model it reads, then amends a weight through
the service and sees the reward follow.
"""
import math
import sys
import threading
import time
import unittest

import rospy
import rostest
import yaml
from treward.msg import RewardStamped, State
from treward.srv import AmendWeights, GetRewardModel


def evaluate(model, s):
    """Independent evaluation of a RewardModel message at raw state s."""
    if model.state_low:  # bounded model: clip to [low, high] first
        s = [min(max(v, lo), hi) for v, lo, hi in zip(s, model.state_low, model.state_high)]
    z = [(v - o) / c for v, o, c in zip(s, model.state_offset, model.state_scale)]
    total = 0.0
    for t in model.terms:
        m = t.weight
        for i, p in zip(t.index, t.power):
            m *= z[i] ** p
        total += m
    return total


class RewardController(unittest.TestCase):
    def setUp(self):
        self.lock = threading.Lock()
        self.rewards = {}
        self.sub = rospy.Subscriber('reward', RewardStamped, self.on_reward, queue_size=1000)
        self.pub = rospy.Publisher('state', State, queue_size=100)
        rospy.wait_for_service('reward_server/get_reward_model', timeout=30)
        self.get = rospy.ServiceProxy('reward_server/get_reward_model', GetRewardModel)
        self.amend = rospy.ServiceProxy('reward_server/amend_weights', AmendWeights)
        deadline = time.time() + 10
        while self.pub.get_num_connections() == 0 and time.time() < deadline:
            time.sleep(0.05)

    def on_reward(self, msg):
        with self.lock:
            self.rewards[msg.header.stamp.to_sec()] = msg

    def reward_of(self, s, stamp, timeout=3.0):
        st = State()
        st.header.stamp = rospy.Time.from_sec(stamp)
        st.data = s
        self.pub.publish(st)
        deadline = time.time() + timeout
        while time.time() < deadline:
            with self.lock:
                if stamp in self.rewards:
                    return self.rewards[stamp]
            time.sleep(0.01)
        return None

    def test_reward_matches_model_and_follows_amendment(self):
        model = self.get().model
        self.assertEqual(len(model.state_names), 3)
        with open(rospy.get_param('~model_file')) as f:
            on_disk = yaml.safe_load(f)
        self.assertEqual(len(model.terms), len(on_disk['terms']))
        for k, s in enumerate([[0.0, 1.0, 2.0], [3.0, -1.0, 0.5], [-2.0, 0.3, -1.0]]):
            r = self.reward_of(s, 10.0 + k)
            self.assertIsNotNone(r, 'no /reward for state %s' % s)
            self.assertAlmostEqual(r.reward, evaluate(model, s), places=9)
            self.assertAlmostEqual(sum(r.term_values), r.reward, places=9)
        res = self.amend(index=[0], expr=[], weight=[], scale=[0.5])
        self.assertTrue(res.success, res.message)
        amended = self.get().model
        self.assertEqual(amended.revision, model.revision + 1)
        self.assertAlmostEqual(amended.terms[0].weight, 0.5 * model.terms[0].weight)
        s = [3.0, -1.0, 0.5]
        r = self.reward_of(s, 20.0)
        self.assertIsNotNone(r)
        self.assertAlmostEqual(r.reward, evaluate(amended, s), places=9)
        self.assertEqual(r.model_revision, amended.revision)


if __name__ == '__main__':
    rospy.init_node('reward_controller_test')
    rostest.rosrun('treward', 'reward_controller', RewardController, sys.argv)
