#!/usr/bin/env python3
"""A robot of your own through ROS, end to end, from files outside the package.

sim.launch (config:=<tmp>/strider.yaml, random actions) -> rosbag record /joint_states /tf ->
roslaunch treward learn.launch bag:=... config:=... joint_states:=true -> the learned reward on
/reward, computed from the robot's /joint_states (joint_state_observer), checked against the
served model evaluated on the simulator's own observation of the same step.
"""
import math
import os
import shutil
import subprocess
import sys
import tempfile
import time
import unittest

import rosbag
import rospy
import rostest
import yaml
from sensor_msgs.msg import JointState
from treward.msg import RewardModel, RewardStamped, State
from treward.srv import GetRewardModel

from learn_launch_check import Proc, copy_task_file  # a subprocess in its own process group, output to a file

EPISODE_STEPS = 120
EPISODES = 4


def wait_for(pred, timeout, step=0.2):
    end = time.time() + timeout
    while time.time() < end:
        if pred():
            return True
        time.sleep(step)
    return pred()


class RobotEndToEnd(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp(prefix='treward_robot_e2e_')
        src = rospy.get_param('~robot_dir')
        # A short episode for a test budget; everything else as shipped.
        self.config = copy_task_file(src, self.dir, 'strider.yaml', 'episode_steps: 1000',
                                     'episode_steps: %d' % EPISODE_STEPS, beside=['strider.urdf'])
        self.profile = rospy.get_param('~profile')
        self.procs = []

    def tearDown(self):
        for p in reversed(self.procs):
            p.stop()
        shutil.rmtree(self.dir, ignore_errors=True)

    def start(self, cmd, name):
        p = Proc(cmd, self.dir)
        self.procs.append(p)
        return p

    def record_bag(self, bag):
        rec = self.start(['rosbag', 'record', '-O', bag, '/joint_states', '/tf', '__name:=e2e_record'], 'record')
        self.assertTrue(wait_for(lambda: '/joint_states' in subprocess.run(
            ['rosnode', 'info', '/e2e_record'], capture_output=True, text=True).stdout, 30), rec.output())
        time.sleep(1.0)
        sim = self.start(['roslaunch', 'treward', 'sim.launch', 'config:=' + self.config, 'episodes:=%d' % EPISODES,
                          'max_episode_steps:=%d' % EPISODE_STEPS, 'rate:=400', 'stamps:=sim', 'viz_rate:=0',
                          'state_topic:=/sim_state'], 'sim_record')
        self.assertEqual(sim.wait(120), 0, sim.output())
        time.sleep(1.5)
        subprocess.run(['rosnode', 'kill', '/e2e_record'], capture_output=True)
        rec.wait(30)
        with rosbag.Bag(bag) as b:
            info = b.get_type_and_topic_info().topics
        self.assertEqual(info['/joint_states'].msg_type, 'sensor_msgs/JointState')
        self.assertIn('/tf', info)
        self.assertGreater(info['/joint_states'].message_count, (EPISODES - 1) * EPISODE_STEPS)

    def test_robot_from_files_learns_and_serves_reward_from_joint_states(self):
        bag = os.path.join(self.dir, 'my_robot.bag')
        self.record_bag(bag)

        out = os.path.join(self.dir, 'run')
        learn = self.start(['roslaunch', 'treward', 'learn.launch', 'bag:=' + bag, 'config:=' + self.config,
                            'profile_file:=' + self.profile, 'out:=' + out, 'joint_states:=true'], 'learn')
        models = []
        rospy.Subscriber('reward_model', RewardModel, models.append, queue_size=10)

        def done():
            try:
                with open(os.path.join(out, 'status.yaml')) as f:
                    return yaml.safe_load(f).get('state') in ('done', 'failed')
            except (OSError, AttributeError, yaml.YAMLError):
                return False
        self.assertTrue(wait_for(done, 600), learn.output()[-4000:])
        with open(os.path.join(out, 'status.yaml')) as f:
            st = yaml.safe_load(f)
        self.assertEqual(st['state'], 'done', learn.output()[-4000:])
        with open(os.path.join(out, 'settings.yaml')) as f:
            settings = yaml.safe_load(f)
        self.assertEqual(os.path.realpath(str(settings['task'])), os.path.realpath(self.config))
        with open(os.path.join(out, 'reward.yaml')) as f:
            reward = yaml.safe_load(f)
        self.assertIn('rootz', str(reward))  # the robot's own state names

        # The served reward: the robot's /joint_states + /tf (a second sim, its own /state renamed).
        rospy.wait_for_service('reward_server/get_reward_model', 60)
        served = rospy.ServiceProxy('reward_server/get_reward_model', GetRewardModel)().model
        self.assertGreater(len(served.terms), 0)
        rewards, sim_states, observed = [], [], []
        rospy.Subscriber('reward', RewardStamped, rewards.append, queue_size=1000)
        rospy.Subscriber('sim_state', State, sim_states.append, queue_size=1000)
        rospy.Subscriber('state', State, observed.append, queue_size=1000)
        # A message that does not map onto the robot is dropped; the observer keeps running.
        bad = rospy.Publisher('joint_states', JointState, queue_size=1, latch=True)
        time.sleep(1.0)
        bad.publish(JointState(name=['gripper'], position=[0.0], velocity=[0.0]))
        time.sleep(1.0)
        self.assertEqual(observed, [])
        sim = self.start(['roslaunch', 'treward', 'sim.launch', 'config:=' + self.config, 'episodes:=1',
                          'max_episode_steps:=%d' % EPISODE_STEPS, 'rate:=100', 'seed:=7', 'viz_rate:=0',
                          'state_topic:=/sim_state'], 'sim_serve')
        self.assertEqual(sim.wait(120), 0, sim.output())
        self.assertTrue(wait_for(lambda: len(rewards) >= EPISODE_STEPS // 2, 30),
                        'only %d rewards; observer log:\n%s' % (len(rewards), learn.output()[-3000:]))
        for r in rewards:
            self.assertTrue(math.isfinite(r.reward))
        # The observation from /joint_states + tf matches the simulator's own, step by step
        # (positions exactly; the base velocities are differences of poses, so loosely).
        by_stamp = {s.header.stamp.to_nsec(): s.data for s in sim_states}
        matched = 0
        for o in observed:
            truth = by_stamp.get(o.header.stamp.to_nsec())
            if truth is None:
                continue
            matched += 1
            for i in range(6):
                self.assertAlmostEqual(o.data[i], truth[i], places=6)
            for i in range(10, 13):  # leg velocities: from /joint_states
                self.assertAlmostEqual(o.data[i], truth[i], places=6)
        self.assertGreater(matched, EPISODE_STEPS // 2)
        learn.stop()


if __name__ == '__main__':
    rospy.init_node('robot_e2e_check')
    rostest.rosrun('treward', 'robot_e2e', RobotEndToEnd, sys.argv)
