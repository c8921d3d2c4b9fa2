#!/usr/bin/env python3
"""joint_state_observer with a motion-capture base pose (robot.bag.base_pose, online).

The robot's /joint_states carry its four leg joints only; the torso's pose comes from a
geometry_msgs/PoseStamped on /mocap/torso. Before the first pose the observer publishes no state
(it drops each message with an error and stays up); once poses arrive, the base entries of
treward/State (rootz, rooty and their velocities) follow the pose it was given.
"""
import math
import shutil
import sys
import tempfile
import time
import unittest

import rospy
import rostest
from geometry_msgs.msg import PoseStamped
from sensor_msgs.msg import JointState
from treward.msg import State

from learn_launch_check import Proc, copy_task_file  # a subprocess in its own process group, output to a file

LEGS = ['back_hip', 'back_knee', 'front_hip', 'front_knee']
ROOTZ, ROOTY, ROOTX_VEL, ROOTZ_VEL, ROOTY_VEL = 0, 1, 6, 7, 8  # strider's state names


def pose(x, z, pitch):
    m = PoseStamped()
    m.header.frame_id = 'world'
    m.pose.position.x, m.pose.position.z = x, z
    m.pose.orientation.w, m.pose.orientation.y = math.cos(pitch / 2), math.sin(pitch / 2)
    return m


class BasePoseObserver(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp(prefix='treward_base_pose_')
        src = rospy.get_param('~robot_dir')
        self.config = copy_task_file(src, self.dir, 'strider.yaml', '    base_frames: {parent: world, child: torso}',
                                     '    base_pose: {topic: /mocap/torso, body: torso}', beside=['strider.urdf'])
        self.proc = Proc(['rosrun', 'treward', 'joint_state_observer', '_config:=' + self.config,
                          '_state_topic:=/observed_state', '__name:=mocap_observer'], self.dir)

    def tearDown(self):
        self.proc.stop()
        shutil.rmtree(self.dir, ignore_errors=True)

    def test_the_base_entries_follow_the_motion_capture_pose(self):
        states = []
        rospy.Subscriber('/observed_state', State, states.append, queue_size=1000)
        joints = rospy.Publisher('/joint_states', JointState, queue_size=10)
        mocap = None
        end = time.time() + 30
        while joints.get_num_connections() == 0 and time.time() < end and self.proc.p.poll() is None:
            time.sleep(0.1)
        self.assertGreater(joints.get_num_connections(), 0, self.proc.output())

        def play(seconds, target=None):
            rate = rospy.Rate(20)
            stop = time.time() + seconds
            while time.time() < stop:
                now = rospy.Time.now()
                if target is not None:
                    p = pose(*target)
                    p.header.stamp = now
                    mocap.publish(p)
                    time.sleep(0.005)  # the pose before the joint state it goes with
                joints.publish(JointState(header=rospy.Header(stamp=now), name=LEGS,
                                          position=[0.1, -0.2, 0.3, -0.4], velocity=[0.0] * 4))
                rate.sleep()

        # joint states alone: no base pose yet, so no state, and the observer stays up
        play(1.5)
        self.assertEqual(len(states), 0, 'a state without a base pose')
        self.assertIsNone(self.proc.p.poll(), self.proc.output())
        mocap = rospy.Publisher('/mocap/torso', PoseStamped, queue_size=10)
        a, b = (0.0, 1.0, 0.0), (0.3, 1.1, 0.2)
        play(3.0, a)  # the observer subscribes once it sees the topic advertised
        n_a = len(states)
        self.assertGreater(n_a, 10, self.proc.output())
        play(2.0, b)
        self.assertIsNone(self.proc.p.poll(), self.proc.output())
        at_a, at_b = states[n_a - 5:n_a], states[-5:]
        self.assertGreater(len(states) - n_a, 10)
        for s in at_a + at_b:
            self.assertEqual(len(s.data), 13)
            # the legs' positions from /joint_states, in the state's order after rootz, rooty
            for k, q in enumerate([0.1, -0.2, 0.3, -0.4]):
                self.assertAlmostEqual(s.data[2 + k], q, places=6)
            # a still base: no velocity
            for i in (ROOTX_VEL, ROOTZ_VEL, ROOTY_VEL):
                self.assertAlmostEqual(s.data[i], 0.0, places=6)
        # the base moved by the poses' difference: 0.1 m up, pitched by 0.2 rad
        dz = at_b[-1].data[ROOTZ] - at_a[-1].data[ROOTZ]
        dpitch = at_b[-1].data[ROOTY] - at_a[-1].data[ROOTY]
        self.assertAlmostEqual(dz, 0.1, places=6)
        self.assertAlmostEqual(abs(dpitch), 0.2, places=6)
        # one trajectory throughout: steps count on, no new episode
        self.assertEqual(len({s.episode for s in states}), 1)


if __name__ == '__main__':
    rospy.init_node('base_pose_observer_check')
    rostest.rosrun('treward', 'base_pose_observer', BasePoseObserver, sys.argv)
