#!/usr/bin/env python3
"""rostest: checks the sim node's output (Hopper).

/state carries treward/State with 11 finite values and a step counter that advances by one
within an episode (or restarts at 0 with the next episode number); /tf carries world -> torso
and a transform for every other Hopper body; /sim/markers draws the geoms.
"""
import math
import threading
import time
import unittest

import rospy
import rostest
from tf2_msgs.msg import TFMessage
from treward.msg import State
from visualization_msgs.msg import MarkerArray


class SimCheck(unittest.TestCase):
    def setUp(self):
        self.lock = threading.Lock()
        self.states = []
        self.frames = {}
        self.markers = None
        self.subs = [
            rospy.Subscriber('state', State, self.on_state, queue_size=1000),
            rospy.Subscriber('tf', TFMessage, self.on_tf, queue_size=100),
            rospy.Subscriber('sim/markers', MarkerArray, self.on_markers, queue_size=1),
        ]

    def on_state(self, msg):
        with self.lock:
            self.states.append(msg)

    def on_tf(self, msg):
        with self.lock:
            for t in msg.transforms:
                self.frames[t.child_frame_id] = t

    def on_markers(self, msg):
        with self.lock:
            self.markers = msg

    def wait_for(self, pred, timeout=60.0):
        end = time.time() + timeout
        while time.time() < end and not rospy.is_shutdown():
            with self.lock:
                if pred():
                    return True
            time.sleep(0.05)
        return False

    def test_state_tf_and_markers(self):
        dim = rospy.get_param('~state_dim', 11)
        self.assertTrue(self.wait_for(lambda: len(self.states) >= 50), 'fewer than 50 /state messages')
        self.assertTrue(self.wait_for(lambda: 'torso' in self.frames), 'no tf for child frame torso')
        self.assertTrue(self.wait_for(lambda: self.markers is not None), 'no /sim/markers')
        with self.lock:
            states = list(self.states)
            frames = dict(self.frames)
            markers = self.markers
        for s in states:
            self.assertEqual(len(s.data), dim)
            self.assertTrue(all(math.isfinite(v) for v in s.data), s.data)
            self.assertNotEqual(s.header.stamp.to_sec(), 0.0)
        # consecutive messages: step + 1 in the same episode, or step 0 of the next episode
        advanced = 0
        for a, b in zip(states, states[1:]):
            if b.episode == a.episode:
                self.assertEqual(b.step, a.step + 1, (a.episode, a.step, b.step))
                advanced += 1
            else:
                self.assertEqual(b.episode, a.episode + 1)
                self.assertEqual(b.step, 0)
        self.assertGreater(advanced, 0)
        # Hopper torso: rootz (obs 0) is the torso height; tf gives it in the world frame.
        torso = frames['torso']
        self.assertEqual(torso.header.frame_id, 'world')
        self.assertGreater(torso.transform.translation.z, 0.0)
        q = torso.transform.rotation
        self.assertAlmostEqual(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z, 1.0, places=6)
        for body in ('thigh', 'leg', 'foot'):
            self.assertIn(body, frames)
        # 5 geoms: the floor (1 marker) and 4 capsules (cylinder + 2 spheres each)
        self.assertEqual(len(markers.markers), 1 + 4 * 3)
        self.assertIn('world', {m.header.frame_id for m in markers.markers})


if __name__ == '__main__':
    rospy.init_node('sim_check')
    rostest.rosrun('treward', 'sim_check', SimCheck)
