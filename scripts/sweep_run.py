#!/usr/bin/env python3
"""One run of a sweep (`treward sweep`, docs/sweeps.md), without ROS: the steps every backend
runs, so that a run on a ROS machine and a Slurm array task run the same commands.

  sweep_run.py --runs RUNS.yaml --index N     # one Slurm array task (the batch script's line)

The steps (RunSteps): the bag (the spec's path, or recorded once with scripts/record_bag under a
lock file), the profile (the sweep's resolved profile, with the run's IRL seed on top), `treward
learn` (resuming the checkpoint it finds in the run directory), and `treward evaluate` under each
protocol. Each command's output goes to a log in the run's work folder (learn.log,
evaluate.log); a callback hears each step's start and each new progress.yaml.

As a Slurm array task, the run directory is `<out>/<task>/<mode>/seed_<n>/` on the shared
filesystem and its work folder is `sweep/` inside it. The task writes `sweep_done.yaml` there
when the run is learned and evaluated. A failure (exit 1) and a stop by Slurm (scancel, the time
limit: exit 143) are written into the run directory's status.yaml with the job id, the exit code
and the log to read; the next submission resumes a stopped run from its checkpoint.
"""
import argparse
import datetime
import fcntl
import functools
import os
import signal
import subprocess
import sys
import tempfile

import yaml

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import treward_run_dir as rd  # noqa: E402

DONE_FILE = 'sweep_done.yaml'


def now():
    return datetime.datetime.utcnow().strftime('%Y-%m-%dT%H:%M:%SZ')


def write_atomic(path, data):
    """Write @p data (bytes or str) to @p path through a temporary file and a rename."""
    if isinstance(data, str):
        data = data.encode()
    os.makedirs(os.path.dirname(path) or '.', exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=os.path.dirname(path) or '.', prefix='.' + os.path.basename(path) + '.')
    with os.fdopen(fd, 'wb') as f:
        f.write(data)
    os.replace(tmp, path)


def package_root():
    """The treward source tree this script belongs to (scripts/record_bag is in it)."""
    return os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


@functools.lru_cache(maxsize=None)
def learner_kinds():
    """The learners without a selection (gail, airl, ground_truth), from treward's own table
    (`treward settings --learners`): a sweep's mode naming one goes to `treward learn --learner`,
    any other (a selection mode) to `--mode`."""
    r = subprocess.run(treward_command() + ['settings', '--learners'], stdout=subprocess.PIPE,
                       stderr=subprocess.PIPE, universal_newlines=True)
    if r.returncode != 0:
        raise RuntimeError('treward settings --learners failed: %s' % (r.stderr or r.stdout).strip())
    return frozenset(r.stdout.split())


def treward_command():
    """The treward executable: TREWARD_BIN's (a Slurm batch script sets it to the submitter's),
    else the one that started this process (TREWARD_EXECUTABLE, set by `treward sweep`), else
    the one on PATH, else rosrun's."""
    if os.environ.get('TREWARD_BIN'):
        return [os.path.join(os.environ['TREWARD_BIN'], 'treward')]
    exe = os.environ.get('TREWARD_EXECUTABLE')
    if exe and os.access(exe, os.X_OK):
        return [exe]
    import shutil
    return [shutil.which('treward')] if shutil.which('treward') else ['rosrun', 'treward', 'treward']


class Stopped(RuntimeError):
    """The run was stopped from outside (a signal); its checkpoint is complete."""


class RunSteps:
    """The steps of one run of a sweep.

    @param run       the run's mapping (load_spec's: run, task, mode, seed, profile_text, bag,
                     record, protocols, iterations, evaluate)
    @param work      the run's work folder (logs, profile.yaml, the learned marker)
    @param run_dir   the `treward learn --out` directory
    @param bag_root  where recorded bags are kept (shared by the runs of a machine or a sweep)
    @param where     names the machine or job in error messages
    @param hear      hear(state, message, progress): at each step's start (progress None; the
                     message is the command) and at each new progress.yaml (the command's last
                     output line and the file's mapping)
    @param profile_extra  keys merged over the run's profile (e.g. sac.threads for its CPUs)
    """

    def __init__(self, run, work, run_dir, bag_root, where, hear=None, profile_extra=None):
        self.run, self.work, self.run_dir, self.bag_root = run, work, run_dir, bag_root
        self.where = where
        self.hear = hear or (lambda state, message, progress: None)
        self.profile_extra = profile_extra or {}
        self.child = None
        self.stopped = False
        self.progress_mtime = None

    def stop(self):
        """End the running command with Ctrl-C semantics: `treward learn` writes its checkpoints
        atomically, so the last one is complete and the next attempt resumes it."""
        self.stopped = True
        p = self.child
        if p is not None and p.poll() is None:
            p.send_signal(signal.SIGINT)

    def read_progress(self):
        """progress.yaml of the run directory when it has changed since the last call, else None."""
        path = os.path.join(self.run_dir, rd.PROGRESS)
        try:
            mtime = os.stat(path).st_mtime_ns
        except OSError:
            return None
        if mtime == self.progress_mtime:
            return None
        self.progress_mtime = mtime
        try:
            p = rd.read(self.run_dir, rd.PROGRESS)
            return {'iteration': int(p['iteration']), 'iterations': int(p['iterations']),
                    'return_gt_mean': float(p['return_gt_mean']), 'eta_s': float(p['eta_s'])}
        except (rd.RunDirError, KeyError, TypeError, ValueError):
            return None  # written atomically, so only a file of another version gets here

    def call(self, cmd, state, log_name):
        """Run @p cmd, its output appended to work/@p log_name; raise on a non-zero exit."""
        self.hear(state, ' '.join(cmd), None)
        log_path = os.path.join(self.work, log_name)
        with open(log_path, 'a') as log:
            log.write('# %s %s\n' % (now(), ' '.join(cmd)))
            log.flush()
            p = subprocess.Popen(cmd, cwd=self.work, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                 universal_newlines=True, start_new_session=True)
            self.child = p
            last = ''
            for line in p.stdout:
                log.write(line)
                log.flush()
                last = line.strip() or last
                progress = self.read_progress()
                if progress:
                    self.hear(state, last, progress)
            rc = p.wait()
            self.child = None
        if self.stopped:
            raise Stopped('stopped during %s; its checkpoint is complete and the next attempt resumes it' % state)
        if rc != 0:
            name = cmd[1] if cmd[0] != 'rosrun' else cmd[3]
            err = RuntimeError('treward %s failed (exit %d): %s (log: %s on %s)' % (name, rc, last, log_path,
                                                                                   self.where))
            err.exit_code, err.log = rc, log_path
            raise err

    def bag(self):
        """The run's bag: the spec's path, or one recorded by scripts/record_bag (seeded: every
        machine records the same bag), once per bag_root and task; other runs wait for it."""
        if not self.run.get('record'):
            bag = os.path.expanduser(self.run['bag'])
            if not os.path.isfile(bag):
                raise RuntimeError('no bag %s on %s (a sweep bag must exist at that path where the run '
                                   'runs, or use record)' % (bag, self.where))
            return bag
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
                self.hear('recording', 'scripts/record_bag ' + self.run['task'], None)
                tmp = bag + '.tmp.bag'
                log_path = os.path.join(self.work, 'record.log')
                with open(log_path, 'a') as log:
                    rc = subprocess.call([os.path.join(package_root(), 'scripts', 'record_bag'), self.run['task'],
                                          tmp, '--tf-episodes', '0'], env=env, stdout=log, stderr=subprocess.STDOUT)
                if rc != 0:
                    err = RuntimeError('record_bag %s failed on %s (exit %d; log: %s)' % (
                        self.run['task'], self.where, rc, log_path))
                    err.exit_code, err.log = rc, log_path
                    raise err
                os.replace(tmp, bag)
        return bag

    def write_profile(self):
        """work/profile.yaml: the sweep's profile (base_profile.yaml, every base: resolved by the
        head) with the run's IRL seed and profile_extra on top."""
        write_atomic(os.path.join(self.work, 'base_profile.yaml'), self.run['profile_text'])
        top = {'description': 'sweep run %s' % self.run['run'], 'base': 'base_profile.yaml',
               'irl': {'seed': int(self.run['seed'])}}
        for k, v in self.profile_extra.items():
            top[k] = dict(top.get(k, {}), **v) if isinstance(v, dict) else v
        write_atomic(os.path.join(self.work, 'profile.yaml'), yaml.safe_dump(top, sort_keys=False))

    def execute(self):
        """Bag, profile, learn (resumed when a checkpoint is there), evaluate each protocol."""
        os.makedirs(self.work, exist_ok=True)
        bag = self.bag()
        self.write_profile()
        learned = os.path.join(self.work, 'learned')
        if not os.path.exists(learned):
            resume = os.path.isfile(os.path.join(self.run_dir, rd.CHECKPOINT_STATE))
            cmd = treward_command() + ['learn', '--bag', bag, '--task', self.run['task'], '--profile',
                                    os.path.join(self.work, 'profile.yaml'),
                                    '--learner' if self.run['mode'] in learner_kinds() else '--mode', self.run['mode'],
                                    '--out', self.run_dir, '--resume' if resume else '--overwrite']
            if self.run.get('iterations'):
                cmd += ['--iterations', str(self.run['iterations'])]
            if self.run.get('non_expert_bag'):  # a robot of one's own: its second bag
                cmd += ['--non-expert-bag', os.path.expanduser(self.run['non_expert_bag'])]
            if resume:
                self.hear('learning', 'resuming the checkpoint in ' + self.run_dir, None)
            self.call(cmd, 'learning', 'learn.log')
            open(learned, 'w').close()
        for protocol in self.run.get('protocols') or ['gymnasium']:
            name = rd.EVALUATION if protocol == 'gymnasium' else 'evaluation_%s.yaml' % protocol
            if not os.path.isfile(os.path.join(self.run_dir, name)):
                cmd = treward_command() + ['evaluate', '--run', self.run_dir, '--bag', bag, '--protocol', protocol,
                                        '--out', os.path.join(self.run_dir, name)]
                for k, v in (self.run.get('evaluate') or {}).items():
                    cmd += ['--' + k, str(v)]
                self.call(cmd, 'evaluating', 'evaluate.log')


# ---- a Slurm array task -----------------------------------------------------------------------

def write_status(run_dir, state, message, job):
    """status.yaml of @p run_dir with @p state and @p message (and the Slurm job), keeping what
    `treward learn` wrote there (iterations, run id).

    `treward learn` owns the file while it learns (learn::runLearning: running, done, failed, and
    stopped at SIGINT or SIGTERM), so this writer is only for what it cannot know: a step outside
    it (recording the bag, a bag it refuses before its run starts, evaluating, a signal between
    steps), the Slurm job's record that `treward sweep --status` reads (job id, exit code, log),
    and that a Slurm run continues by submitting the sweep again."""
    try:
        old = rd.status(run_dir)
    except rd.RunDirError:
        old = {}  # this writer is the one to record a failure: a malformed file is replaced
    s = {k: old[k] for k in ('completed_iterations', 'iterations', 'run_id') if k in old}
    s.update(state=state, message=message, updated=now())
    s.update({k: v for k, v in job.items() if v not in (None, '')})
    text = '# treward run status (treward learn; the Slurm array task of treward sweep)\n'
    write_atomic(os.path.join(run_dir, rd.STATUS), text + yaml.safe_dump(s, sort_keys=False))


def threads_extra(run, cpus):
    """The profile keys that give a run's SAC update the CPUs it has (@p cpus: a Slurm task's, or
    a machine's share per slot): its two lanes on two CPUs, one thread on one. Empty when the
    run's profile sets sac.threads itself. (Left to itself a run takes both lanes whenever its
    process may use two CPUs, which two runs sharing two cores should not.)"""
    profile = yaml.safe_load(run['profile_text']) or {}
    if 'threads' in (profile.get('sac') or {}):
        return {}
    return {'sac': {'threads': max(1, min(int(cpus), 2))}}


def slurm_task(runs_file, index):
    """Run entry @p index of @p runs_file (written by `treward sweep --backend slurm`)."""
    try:
        data = rd.load_mapping(runs_file)
    except rd.RunDirError as e:
        print('sweep_run: %s' % e, file=sys.stderr)
        return 2
    runs = data.get('runs') or []
    if not 0 <= index < len(runs):
        print('sweep_run: %s has no run %d (it lists %d)' % (runs_file, index, len(runs)), file=sys.stderr)
        return 2
    run = runs[index]
    out = data['out']
    run_dir = os.path.join(out, run['run'])
    work = os.path.join(run_dir, 'sweep')
    job_id = os.environ.get('SLURM_JOB_ID', '')
    array_id = '%s_%s' % (os.environ.get('SLURM_ARRAY_JOB_ID', ''), os.environ.get('SLURM_ARRAY_TASK_ID', ''))
    job = {'slurm_job': array_id if os.environ.get('SLURM_ARRAY_JOB_ID') else job_id,
           'slurm_job_id': job_id, 'host': os.uname().nodename}
    where = 'Slurm job %s on %s' % (job['slurm_job'] or '(none)', job['host'])
    cpus = int(os.environ.get('SLURM_CPUS_PER_TASK') or data.get('cpus_per_task') or 1)
    extra = threads_extra(run, cpus)
    def hear(state, message, progress):
        if progress:
            print('[%s] %s: iteration %d/%d, return %.1f' % (now(), run['run'], progress['iteration'],
                                                            progress['iterations'], progress['return_gt_mean']),
                  flush=True)

    steps = RunSteps(run, work, run_dir, os.path.join(out, '.sweep', 'bags'), where, hear, extra)

    def on_signal(signum, _frame):
        steps.stop()
        if steps.child is None:  # between commands: nothing to wait for
            raise Stopped('stopped by %s before its next step' % signal.Signals(signum).name)
    signal.signal(signal.SIGTERM, on_signal)
    signal.signal(signal.SIGINT, on_signal)
    os.makedirs(work, exist_ok=True)
    print('[%s] %s: %s, %d CPU(s); run directory %s' % (now(), run['run'], where, cpus, run_dir), flush=True)
    try:
        steps.execute()
    except Stopped as e:
        write_status(run_dir, 'stopped', '%s: %s (scancel or its time limit); submit the sweep again to resume '
                     'it' % (where, e), dict(job, exit_code=143))
        print('[%s] %s: %s' % (now(), run['run'], e), flush=True)
        return 143
    except Exception as e:  # noqa: BLE001  every failure ends in status.yaml with its reason
        code = getattr(e, 'exit_code', 1)
        write_status(run_dir, 'failed', str(e), dict(job, exit_code=code,
                                                                    log=getattr(e, 'log', '')))
        print('[%s] %s failed: %s' % (now(), run['run'], e), file=sys.stderr, flush=True)
        return 1
    write_atomic(os.path.join(run_dir, DONE_FILE), yaml.safe_dump({
        'run': run['run'], 'backend': 'slurm', 'slurm_job': job['slurm_job'], 'host': job['host'],
        'finished': now()}, sort_keys=False))
    print('[%s] %s: done (%s)' % (now(), run['run'], run_dir), flush=True)
    return 0


def main(argv):
    ap = argparse.ArgumentParser(prog='sweep_run.py', description='one Slurm array task of a treward sweep')
    ap.add_argument('--runs', required=True, help='the runs file of the submission (.sweep/slurm/...)')
    ap.add_argument('--index', type=int, help='the run (default: $SLURM_ARRAY_TASK_ID)')
    a = ap.parse_args(argv)
    index = a.index if a.index is not None else int(os.environ.get('SLURM_ARRAY_TASK_ID', '-1'))
    return slurm_task(a.runs, index)


if __name__ == '__main__':
    sys.exit(main(sys.argv[1:]))
