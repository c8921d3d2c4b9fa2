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
import fcntl
import os
import signal
import subprocess
import sys
import threading

import rospy
import yaml
from treward.msg import RunFile, SweepProgress
from treward.srv import DeliverRun

# What `treward learn` writes after each iteration (learn::run_files::kProgress): read instead
# of parsing the log's progress lines.
PROGRESS_FILE = 'progress.yaml'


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
        self.bag_root = os.path.join(root, 'bags')
        self.iteration, self.iterations = 0, int(self.run.get('iterations') or 0)
        self.ret, self.eta = float('nan'), float('nan')
        self.lock = threading.Lock()
        self.child = None
        rospy.on_shutdown(self.stop_child)

    def stop_child(self):
        """Shutdown (the head stopped the sweep): end the learning with Ctrl-C semantics, so that
        its last checkpoint is complete and the next attempt resumes it."""
        p = self.child
        if p is not None and p.poll() is None:
            p.send_signal(signal.SIGINT)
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

    def read_progress(self):
        """The run directory's progress.yaml, when it has changed: True if a new iteration was read."""
        path = os.path.join(self.run_dir, PROGRESS_FILE)
        try:
            mtime = os.stat(path).st_mtime_ns
        except OSError:
            return False
        if mtime == getattr(self, 'progress_mtime', None):
            return False
        self.progress_mtime = mtime
        try:
            with open(path) as f:
                p = yaml.safe_load(f) or {}
            self.iteration, self.iterations = int(p['iteration']), int(p['iterations'])
            self.ret, self.eta = float(p['return_gt_mean']), float(p['eta_s'])
        except (OSError, KeyError, TypeError, ValueError, yaml.YAMLError):
            return False  # written atomically, so only a file of another version gets here
        return True

    def treward(self):
        ws = os.environ.get('TREWARD_BIN')
        return [os.path.join(ws, 'treward')] if ws else ['rosrun', 'treward', 'treward']

    def call(self, cmd, state, log_name):
        """Run cmd, its output appended to work/<log_name>; progress lines are published."""
        self.say(state, ' '.join(cmd))
        with open(os.path.join(self.work, log_name), 'a') as log:
            p = subprocess.Popen(cmd, cwd=self.work, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                 universal_newlines=True)
            self.child = p
            last = ''
            for line in p.stdout:
                log.write(line)
                log.flush()
                last = line.strip() or last
                if self.read_progress():
                    self.say(state, last)
            rc = p.wait()
            self.child = None
        if rospy.is_shutdown():
            raise RuntimeError('stopped (the sweep was stopped); the next attempt resumes')
        if rc != 0:
            raise RuntimeError('%s failed (exit %d): %s (log: %s on %s)' % (
                cmd[1] if cmd[0] != 'rosrun' else cmd[3], rc, last, os.path.join(self.work, log_name), self.machine))

    def bag(self):
        if not self.run.get('record'):
            bag = os.path.expanduser(self.run['bag'])
            if not os.path.isfile(bag):
                raise RuntimeError('no bag %s on machine %s (a sweep bag must exist at that path on every '
                                   'machine, or use record)' % (bag, self.machine))
            return bag
        # scripts/record_bag is seeded: every machine records the same bag; one recording per
        # machine and task, the other slots wait for it (a lock file)
        os.makedirs(self.bag_root, exist_ok=True)
        rec = self.run['record'] if isinstance(self.run['record'], dict) else {}
        bag = os.path.join(self.bag_root, '%s_%s.bag' % (self.run['task'], rec.get('tag', 'demo')))
        with open(bag + '.lock', 'w') as lock:
            fcntl.flock(lock, fcntl.LOCK_EX)
            if not os.path.isfile(bag):
                env = dict(os.environ)
                for key in ('expert_episodes', 'non_expert_episodes'):
                    if key in rec:
                        env[key.upper()] = str(rec[key])
                script = subprocess.check_output(['rospack', 'find', 'treward'], universal_newlines=True).strip()
                self.say('recording', 'scripts/record_bag ' + self.run['task'])
                tmp = bag + '.tmp.bag'
                with open(os.path.join(self.work, 'record.log'), 'a') as log:
                    rc = subprocess.call([os.path.join(script, 'scripts', 'record_bag'), self.run['task'], tmp,
                                          '--tf-episodes', '0'], env=env, stdout=log, stderr=subprocess.STDOUT)
                if rc != 0:
                    raise RuntimeError('record_bag %s failed on %s (log: %s)' % (
                        self.run['task'], self.machine, os.path.join(self.work, 'record.log')))
                os.replace(tmp, bag)
        return bag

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
        bag = self.bag()
        # the sweep's profile with this run's IRL seed on top (its base: names resolve in this
        # machine's config/profiles)
        with open(os.path.join(self.work, 'base_profile.yaml'), 'w') as f:
            f.write(self.run['profile_text'])
        with open(os.path.join(self.work, 'profile.yaml'), 'w') as f:
            yaml.safe_dump({'description': 'sweep run %s' % self.name, 'base': 'base_profile.yaml',
                            'irl': {'seed': int(self.run['seed'])}}, f)
        done = os.path.join(self.run_dir, 'sweep_learned')
        if not os.path.exists(done):
            resume = os.path.isfile(os.path.join(self.run_dir, 'checkpoint', 'state.yaml'))
            cmd = self.treward() + ['learn', '--bag', bag, '--task', self.run['task'], '--profile', 'profile.yaml',
                                    '--mode', self.run['mode'], '--out', self.run_dir,
                                    '--resume' if resume else '--overwrite']
            if self.run.get('iterations'):
                cmd += ['--iterations', str(self.run['iterations'])]
            if resume:
                self.say('learning', 'resuming the checkpoint in ' + self.run_dir)
            self.call(cmd, 'learning', 'learn.log')
            open(done, 'w').close()
        for protocol in self.run.get('protocols') or ['gymnasium']:
            name = 'evaluation.yaml' if protocol == 'gymnasium' else 'evaluation_%s.yaml' % protocol
            if not os.path.isfile(os.path.join(self.run_dir, name)):
                cmd = self.treward() + ['evaluate', '--run', self.run_dir, '--bag', bag, '--protocol', protocol,
                                        '--out', os.path.join(self.run_dir, name)]
                for k, v in (self.run.get('evaluate') or {}).items():
                    cmd += ['--' + k, str(v)]
                self.call(cmd, 'evaluating', 'evaluate.log')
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
