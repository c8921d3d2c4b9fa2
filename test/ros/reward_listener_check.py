#!/usr/bin/env python3
"""rostest: the example listener (examples/reward_listener.py) reports /reward and amendments.

With reward_server serving test/fixtures/toy_reward.yaml (R = 2*x - 0.5*vx*theta^2 + 1.5*x^2)
and the listener started by launch/reward_listener.launch, this node publishes states, waits for
the listener's periodic contribution line (~summary) naming every term with its mean
contribution, amends the weight of term 0 through /reward_server/amend_weights and checks that
the listener reported the revision change (~amendment, latched) with the old and new weight,
set ~last_revision, and that its next contribution lines carry the new revision.
"""
import sys
import threading
import time
import unittest

import rospy
import rostest
from std_msgs.msg import String
from treward.msg import State
from treward.srv import AmendWeights, GetRewardModel


class RewardListenerCheck(unittest.TestCase):
    def setUp(self):
        self.lock = threading.Lock()
        self.summaries = []
        self.amendments = []
        self.subs = [rospy.Subscriber('reward_listener/summary', String, self.on_summary, queue_size=100),
                     rospy.Subscriber('reward_listener/amendment', String, self.on_amendment, queue_size=10)]
        self.pub = rospy.Publisher('state', State, queue_size=100)
        rospy.wait_for_service('reward_server/get_reward_model', timeout=30)
        rospy.wait_for_service('reward_server/amend_weights', timeout=30)
        self.get = rospy.ServiceProxy('reward_server/get_reward_model', GetRewardModel)
        self.amend = rospy.ServiceProxy('reward_server/amend_weights', AmendWeights)
        deadline = time.time() + 20
        while self.pub.get_num_connections() == 0 and time.time() < deadline:
            time.sleep(0.05)

    def on_summary(self, msg):
        with self.lock:
            self.summaries.append(msg.data)

    def on_amendment(self, msg):
        with self.lock:
            self.amendments.append(msg.data)

    def publish_until(self, pred, timeout=20.0, state=(3.0, 2.0, -0.5)):
        """Publish states at ~50 Hz until pred() holds (under the lock); return pred()'s value."""
        deadline = time.time() + timeout
        step = 0
        while time.time() < deadline:
            st = State()
            st.header.stamp = rospy.Time.now()
            st.step = step
            st.data = list(state)
            self.pub.publish(st)
            step += 1
            with self.lock:
                got = pred()
            if got:
                return got
            time.sleep(0.02)
        return None

    def test_listener_reports_contributions_and_amendment(self):
        model = self.get().model
        rev = model.revision
        # s = (3, 2, -0.5) -> z = (1, 2, 1): term values 2, -1, 1.5, reward 2.5
        line = self.publish_until(lambda: next(
            (s for s in self.summaries if s.startswith('revision %d:' % rev)), None))
        self.assertIsNotNone(line, 'no contribution line from the listener; got %s' % self.summaries)
        self.assertIn('mean R 2.5 =', line)
        for part in ('x +2', 'vx*theta^2 -1', 'x^2 +1.5'):
            self.assertIn(part, line)
        self.assertEqual(rospy.get_param('reward_listener/last_revision'), rev)
        with self.lock:
            self.assertEqual(self.amendments, [], 'the first model is not an amendment')

        res = self.amend(index=[0], expr=[], weight=[], scale=[2.0])
        self.assertTrue(res.success, res.message)
        deadline = time.time() + 20
        while time.time() < deadline:
            with self.lock:
                if self.amendments:
                    break
            time.sleep(0.05)
        with self.lock:
            self.assertEqual(self.amendments, ['revision %d -> %d: x: 2 -> 4' % (rev, rev + 1)])
        deadline = time.time() + 10
        while rospy.get_param('reward_listener/last_revision') != rev + 1 and time.time() < deadline:
            time.sleep(0.05)
        self.assertEqual(rospy.get_param('reward_listener/last_revision'), rev + 1)
        # the contributions follow: term 0 now contributes 4, the reward is 4.5
        line = self.publish_until(lambda: next(
            (s for s in self.summaries if s.startswith('revision %d:' % (rev + 1))), None))
        self.assertIsNotNone(line, 'no contribution line at revision %d; got %s' % (rev + 1, self.summaries[-3:]))
        self.assertIn('mean R 4.5 =', line)
        self.assertIn('x +4', line)


if __name__ == '__main__':
    rospy.init_node('reward_listener_check')
    rostest.rosrun('treward', 'reward_listener_check', RewardListenerCheck, sys.argv)
