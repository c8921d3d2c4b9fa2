#!/usr/bin/env python3
"""A robot whose task file takes its URDF from the parameter server (robot.model:
param:/robot_description), as every ROS tool does.

- the sim node with the parameter unset stops with an error that names the parameter and the
  command to set it;
- with robot_description set (strider's URDF), the node writes it to
  $ROS_HOME/treward/robot_description/ and runs the robot: /state of 13 values, tf world -> torso;
- the offline `treward` without the parameter server refuses the task file naming
  --robot-description, and takes the URDF given by it;
- the example description package (examples/robots/bounder_description, on ROS_PACKAGE_PATH):
  its launch file loads robot_description and runs robot_state_publisher, and the sim node
  runs bounder from that parameter with the package's task file.
"""
import math
import os
import shutil
import subprocess
import tempfile
import threading
import time
import unittest

import rosbag
import rospy
import rostest
from std_msgs.msg import String
from tf2_msgs.msg import TFMessage
from treward.msg import State

from learn_launch_check import Proc, copy_task_file  # a subprocess in its own process group, output to a file


class RobotDescription(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp(prefix='treward_robot_description_')
        src = rospy.get_param('~robot_dir')
        with open(os.path.join(src, 'strider.urdf')) as f:
            self.urdf = f.read()
        self.config = copy_task_file(src, self.dir, 'strider.yaml', '  model: strider.urdf',
                                     '  model: param:/robot_description')
        self.lock = threading.Lock()
        self.states, self.frames = [], set()
        self.procs = []

    def tearDown(self):
        for p in self.procs:
            p.stop()
        shutil.rmtree(self.dir, ignore_errors=True)

    def sim(self, name):
        p = Proc(['rosrun', 'treward', 'sim', '__name:=' + name, '_config:=' + self.config, '_rate:=500',
                  '_action_mode:=random', '_viz_rate:=0'], self.dir)
        self.procs.append(p)
        return p

    def on_state(self, msg):
        with self.lock:
            self.states.append(msg)

    def on_tf(self, msg):
        with self.lock:
            for t in msg.transforms:
                if t.header.frame_id == 'world':
                    self.frames.add(t.child_frame_id)

    def test_robot_description_from_the_parameter_server(self):
        if rospy.has_param('/robot_description'):
            rospy.delete_param('/robot_description')
        p = self.sim('sim_without_description')
        self.assertEqual(p.wait(60), 1, p.output())
        out = p.output()
        self.assertIn("the parameter '/robot_description' is not set on the parameter server", out)
        self.assertIn('rosparam set /robot_description -t', out)

        rospy.set_param('/robot_description', self.urdf)
        subs = [rospy.Subscriber('state', State, self.on_state, queue_size=1000),
                rospy.Subscriber('tf', TFMessage, self.on_tf, queue_size=100)]
        p = self.sim('sim_with_description')
        end = time.time() + 60
        while time.time() < end and p.p.poll() is None:
            with self.lock:
                if len(self.states) >= 20 and 'torso' in self.frames:
                    break
            time.sleep(0.1)
        with self.lock:
            states, frames = list(self.states), set(self.frames)
        self.assertGreaterEqual(len(states), 20, p.output())
        self.assertIn('torso', frames)
        for s in states:
            self.assertEqual(len(s.data), 13)
            self.assertTrue(all(math.isfinite(v) for v in s.data))
        home = os.environ.get('ROS_HOME') or os.path.join(os.path.expanduser('~'), '.ros')
        kept = os.path.join(home, 'treward', 'robot_description', '_robot_description.urdf')
        with open(kept) as f:
            self.assertEqual(f.read(), self.urdf)
        for s in subs:
            s.unregister()

        # offline: no parameter server for the treward tool
        cli = subprocess.run(['rosrun', 'treward', 'treward', 'paths', '--task', self.config],
                             capture_output=True, text=True, cwd=self.dir)
        self.assertNotEqual(cli.returncode, 0)
        self.assertIn('--robot-description FILE', cli.stderr)
        cli = subprocess.run(['rosrun', 'treward', 'treward', 'paths', '--task', self.config,
                              '--robot-description', kept], capture_output=True, text=True, cwd=self.dir)
        self.assertEqual(cli.returncode, 0, cli.stderr)
        self.assertIn('model: ' + kept, cli.stdout)


    def test_demo_replayer_reads_it_as_the_other_nodes(self):
        # learn.launch's first node: with robot.model: param:/robot_description it loads the robot
        # from the parameter server and gets as far as the bag (one without /joint_states, the
        # topic the robot's bag mapping names), not stopped at robot.model
        rospy.set_param('/robot_description', self.urdf)
        bag = os.path.join(self.dir, 'other.bag')
        with rosbag.Bag(bag, 'w') as b:
            b.write('/chatter', String(data='not a robot'), rospy.Time(1.0))
        p = Proc(['rosrun', 'treward', 'demo_replayer', '__name:=replayer_with_description',
                  '_config:=' + self.config, '_bag:=' + bag, '_wait_timeout:=5'], self.dir)
        self.procs.append(p)
        self.assertEqual(p.wait(60), 1, p.output())
        out = p.output()
        self.assertNotIn('--robot-description FILE', out)
        self.assertIn('other.bag', out)
        self.assertIn('/joint_states', out)

    def test_the_example_description_package(self):
        pkg = rospy.get_param('~description_package')
        env = dict(os.environ, ROS_PACKAGE_PATH=os.path.dirname(pkg) + ':' + os.environ.get('ROS_PACKAGE_PATH', ''))
        if rospy.has_param('/robot_description'):
            rospy.delete_param('/robot_description')
        launch = subprocess.Popen(['roslaunch', '--wait', 'bounder_description', 'description.launch'], env=env,
                                  stdout=subprocess.PIPE, stderr=subprocess.STDOUT, start_new_session=True)
        try:
            end = time.time() + 60
            while time.time() < end and not rospy.has_param('/robot_description'):
                time.sleep(0.2)
            self.assertIn('<robot name="bounder">', rospy.get_param('/robot_description'))
            nodes = ''
            while time.time() < end and '/robot_state_publisher' not in nodes:
                nodes = subprocess.run(['rosnode', 'list'], capture_output=True, text=True).stdout
                time.sleep(0.2)
            self.assertIn('/robot_state_publisher', nodes)
            with open(os.path.join(pkg, 'config', 'bounder.yaml')) as f:
                text = f.read()
            line = '  model: ../urdf/bounder.urdf'
            self.assertIn(line, text)
            config = os.path.join(self.dir, 'bounder.yaml')
            with open(config, 'w') as f:
                f.write(text.replace(line, '  model: param:/robot_description'))
            sub = rospy.Subscriber('bounder_state', State, self.on_state, queue_size=1000)
            p = Proc(['rosrun', 'treward', 'sim', '__name:=sim_bounder', '_config:=' + config, '_rate:=500',
                      '_action_mode:=random', '_viz_rate:=0', 'state:=bounder_state'], self.dir)
            self.procs.append(p)
            while time.time() < end + 60 and p.p.poll() is None:
                with self.lock:
                    if len(self.states) >= 20:
                        break
                time.sleep(0.1)
            with self.lock:
                states = list(self.states)
            self.assertGreaterEqual(len(states), 20, p.output())
            self.assertEqual(len(states[0].data), 21)  # 10 positions (no rootx) + 11 velocities
            sub.unregister()
        finally:
            os.killpg(launch.pid, 2)
            launch.wait(30)


if __name__ == '__main__':
    rospy.init_node('robot_from_parameter_check')
    rostest.rosrun('treward', 'robot_description_check', RobotDescription)
