#!/usr/bin/env python3
"""sweep_worker: one run of a sweep (`treward sweep`, docs/sweeps.md), on whichever machine
roslaunch started it.

Parameters (private): `run` (a mapping: run, task, mode, seed, profile_text, bag, record,
protocols, iterations, work_root), `machine` (the machine entry's name), `progress_topic` and
`deliver_service` (the head's, absolute names).

The worker learns in its own run directory on this machine (`<work_root>/<run>/run`; a
checkpoint left there by an interrupted attempt is resumed with `treward learn --resume`),
evaluates the run under each protocol, then sends every file of the run directory except the
checkpoint to the head over the `deliver_service` (treward/DeliverRun): no shared filesystem.
It publishes treward/SweepProgress on `progress_topic` as it goes, and exits 0 once the head has
accepted the run, 1 on any failure (with the reason in its last progress message and on stderr).
"""
import os
import subprocess
import sys
import threading

import rospy
from treward.msg import RunFile, SweepProgress
from treward.srv import DeliverRun

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from sweep_run import RunSteps, threads_extra  # noqa: E402  (the steps of a run, the same for every backend)


class Worker:
    def __init__(self):
        self.run = rospy.get_param('~run')
        self.machine = rospy.get_param('~machine', 'local')
        self.pub = rospy.Publisher(rospy.get_param('~progress_topic'), SweepProgress, queue_size=20, latch=True)
        self.deliver_name = rospy.get_param('~deliver_service')
        self.name = self.run['run']
        root = os.path.expanduser(self.run.get('work_root', '~/.ros/treward/sweep'))
        self.work = os.path.join(root, self.name)
        self.run_dir = os.path.join(self.work, 'run')
        self.iteration, self.iterations = 0, int(self.run.get('iterations') or 0)
        self.ret, self.eta = float('nan'), float('nan')
        self.lock = threading.Lock()
        # the machine's CPUs shared by the runs it holds at once (its slots)
        slots = max(1, int(rospy.get_param('~slots', 1)))
        cpus = len(os.sched_getaffinity(0)) // slots
        self.steps = RunSteps(self.run, self.work, self.run_dir, os.path.join(root, 'bags'),
                              'machine ' + self.machine, self.hear, threads_extra(self.run, cpus))
        rospy.on_shutdown(self.stop_child)

    def stop_child(self):
        """Shutdown (the head stopped the sweep): end the learning with Ctrl-C semantics, so that
        its last checkpoint is complete and the next attempt resumes it."""
        p = self.steps.child
        self.steps.stop()
        if p is not None:
            try:
                p.wait(timeout=20)
            except subprocess.TimeoutExpired:
                p.kill()

    def say(self, state, message=''):
        with self.lock:
            m = SweepProgress()
            m.header.stamp = rospy.Time.now()
            m.run, m.machine, m.state, m.message = self.name, self.machine, state, message[-400:]
            m.iteration, m.iterations = self.iteration, self.iterations
            m.return_gt_mean, m.eta_s = self.ret, self.eta
            self.pub.publish(m)

    def hear(self, state, message, progress):
        """RunSteps' callback: a command starts (progress None) or a new iteration is read."""
        if progress:
            self.iteration, self.iterations = progress['iteration'], progress['iterations']
            self.ret, self.eta = progress['return_gt_mean'], progress['eta_s']
        self.say(state, message)

    def files(self):
        out = []
        for base, dirs, names in os.walk(self.run_dir):
            dirs[:] = [d for d in dirs if d != 'checkpoint']
            for n in sorted(names):
                path = os.path.join(base, n)
                with open(path, 'rb') as f:
                    out.append(RunFile(path=os.path.relpath(path, self.run_dir), data=f.read()))
        for n in ('learn.log', 'evaluate.log', 'profile.yaml', 'base_profile.yaml'):
            path = os.path.join(self.work, n)
            if os.path.isfile(path):
                with open(path, 'rb') as f:
                    out.append(RunFile(path='sweep/' + n, data=f.read()))
        return out

    def main(self):
        os.makedirs(self.work, exist_ok=True)
        self.say('starting', 'on ' + self.machine)
        self.steps.execute()
        if rospy.is_shutdown():
            raise RuntimeError('stopped (the sweep was stopped); the next attempt resumes')
        self.say('delivering', 'to ' + self.deliver_name)
        rospy.wait_for_service(self.deliver_name, timeout=60)
        res = rospy.ServiceProxy(self.deliver_name, DeliverRun)(run=self.name, machine=self.machine,
                                                                files=self.files())
        if not res.accepted:
            raise RuntimeError('the head refused the run: ' + res.message)
        self.say('done', res.message)


def main():
    rospy.init_node('sweep_worker', disable_signals=False)
    w = Worker()
    try:
        w.main()
    except Exception as e:  # every failure ends the worker with its reason on the progress topic
        msg = str(e)
        rospy.logerr('sweep_worker %s: %s', w.name, msg)
        try:
            w.say('failed', msg)
            rospy.sleep(0.5)  # let the latched message go out
        except Exception:
            pass
        sys.exit(1)
    rospy.sleep(0.2)


if __name__ == '__main__':
    main()
