#!/usr/bin/env python3
"""The Slurm backend of `treward sweep` (docs/sweeps.md, "Slurm clusters").

  treward sweep --spec sweep.yaml --backend slurm --out DIR [--wait] [Slurm options]
  treward sweep --status DIR
  treward sweep --cancel DIR [--run TASK/MODE/seed_N]

A submission writes one batch script and one runs file into DIR/.sweep/slurm/submit_<k>/ and
hands them to `sbatch --array`: one array task per run that is not finished, queued or running.
Each task runs scripts/sweep_run.py, which runs the same `treward learn` and `treward evaluate`
commands as a run on a ROS machine, directly in DIR/<task>/<mode>/seed_<n>/ on the shared
filesystem (its checkpoint included, so a run stopped by its time limit or by scancel resumes in
the next submission). Slurm owns queueing, placement, retries and time limits; treward reads the
state back from squeue, sacct (when the cluster keeps accounting) or scontrol, and from the run
directories (status.yaml, sweep_done.yaml).
"""
import datetime
import fcntl
import getpass
import os
import re
import shlex
import shutil
import subprocess
import sys

import yaml

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import treward_run_dir as rd  # noqa: E402
from sweep_run import DONE_FILE, now, treward_command, write_atomic, write_status  # noqa: E402

SLURM_KEYS = {'partition', 'time', 'cpus_per_task', 'mem', 'account', 'qos', 'sbatch', 'prologue', 'env_loader',
              'max_running', 'job_name'}
# one run: the SAC update has two lanes (sac.threads 2), the environments one thread
DEFAULTS = {'cpus_per_task': 2, 'mem': '4G', 'time': '04:00:00'}
TIME_RE = re.compile(r'(\d+-)?\d+(:\d+){0,2}|\d+-\d+|UNLIMITED|INFINITE')
MEM_RE = re.compile(r'\d+[KMGT]?')


class SlurmError(RuntimeError):
    """A Slurm command failed or is missing; the message says which and what to do."""


def slurm_command(name):
    path = shutil.which(name)
    if not path:
        raise SlurmError('%s not found: the Slurm backend needs the Slurm client commands (sbatch, squeue, '
                         'scancel; Debian: apt-get install slurm-client) on this machine, configured for the '
                         'cluster (SLURM_CONF or /etc/slurm/slurm.conf)' % name)
    return path


def run_slurm(args, check=True):
    """Run a Slurm client command; its stdout, or SlurmError with its stderr."""
    try:
        p = subprocess.run([slurm_command(args[0])] + args[1:], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                           universal_newlines=True, timeout=120)
    except subprocess.TimeoutExpired:
        raise SlurmError('%s did not answer within 120 s (is slurmctld up? `scontrol ping` tells)' % ' '.join(args))
    if check and p.returncode != 0:
        raise SlurmError('%s failed (exit %d): %s' % (' '.join(args), p.returncode, (p.stderr or p.stdout).strip()))
    return p


def options(spec, spec_path, cli):
    """The Slurm options: DEFAULTS, then the spec's `slurm:` mapping, then the command line's
    (@p cli: the same keys, None where not given); validated, with errors naming the key."""
    given = spec.get('slurm') or {}
    if not isinstance(given, dict):
        raise ValueError('%s: slurm: expected a mapping (%s)' % (spec_path, ', '.join(sorted(SLURM_KEYS))))
    unknown = set(given) - SLURM_KEYS
    if unknown:
        raise ValueError('%s: slurm: unknown key(s) %s (accepted: %s)' % (spec_path, ', '.join(sorted(unknown)),
                                                                         ', '.join(sorted(SLURM_KEYS))))
    o = dict(DEFAULTS, **given)
    for k, v in (cli or {}).items():
        if v is None or v == []:
            continue
        o[k] = (list(o.get(k) or []) + list(v)) if k in ('sbatch', 'prologue') else v
    where = '%s: slurm' % spec_path

    def bad(key, why):
        raise ValueError('%s: %s: %r %s' % (where, key, o[key], why))
    c = o.get('cpus_per_task')
    if isinstance(c, str) and c.isdigit():
        o['cpus_per_task'] = c = int(c)
    if not isinstance(c, int) or isinstance(c, bool) or c < 1:
        bad('cpus_per_task', 'is not an integer >= 1')
    if o.get('max_running') is not None and (not isinstance(o['max_running'], int) or o['max_running'] < 1):
        bad('max_running', 'is not an integer >= 1')
    if o.get('time') is not None and not TIME_RE.fullmatch(str(o['time'])):
        bad('time', 'is not a Slurm time limit (minutes, MM:SS, HH:MM:SS, D-HH[:MM[:SS]])')
    if o.get('mem') is not None and not MEM_RE.fullmatch(str(o['mem'])):
        bad('mem', 'is not a Slurm memory size (e.g. 4G, 4000M)')
    for key in ('partition', 'account', 'qos', 'job_name', 'env_loader'):
        if o.get(key) is not None and (not isinstance(o[key], str) or not o[key] or '\n' in o[key]):
            bad(key, 'is not a one-line string')
    for key in ('sbatch', 'prologue'):
        v = o.get(key) or []
        o[key] = v = [v] if isinstance(v, str) else v
        if not isinstance(v, list) or not all(isinstance(x, str) and '\n' not in x for x in v):
            raise ValueError('%s: %s: expected a list of one-line strings' % (where, key))
    return o


class SlurmSweep:
    """The Slurm side of one sweep folder @p out.

    @param runs    the spec's runs (load_spec), or None for --status / --cancel (read from the
                   folder's last submission)
    @param opts    options()' result (None for --status / --cancel)
    @param report  report(out) -> text, printed after --wait
    """

    def __init__(self, out, runs=None, opts=None, name='sweep', report=None, env_loader=None):
        self.out = os.path.abspath(out)
        self.dir = os.path.join(self.out, '.sweep', 'slurm')
        self.opts, self.name, self.report = opts, name, report
        self.env_loader = env_loader
        self.user = getpass.getuser()
        if runs is None:
            data = rd.load_mapping(os.path.join(self.dir, 'sweep.yaml'), missing_ok=True)
            if not data.get('runs'):
                raise ValueError('%s is not a Slurm sweep folder (no %s; `treward sweep --spec S --backend slurm '
                                 '--out %s` makes one)' % (out, os.path.join(self.dir, 'sweep.yaml'), out))
            self.names = list(data['runs'])
            self.name = data.get('name', name)
        else:
            self.runs = runs
            self.names = [r['run'] for r in runs]

    def log(self, msg):
        print('[sweep %s] %s' % (datetime.datetime.now().strftime('%H:%M:%S'), msg), flush=True)

    # ---- what Slurm and the run directories say ------------------------------------------------

    def submissions(self):
        return rd.load_mapping(os.path.join(self.dir, 'submissions.yaml'), missing_ok=True).get('submissions') or []

    def jobs(self):
        """run -> its latest array task: {job (array id), task (index), submission, log}."""
        out = {}
        for s in self.submissions():
            for i, run in enumerate(s.get('runs') or []):
                out[run] = {'job': str(s['job_id']), 'task': i, 'submission': s['id'],
                            'log': os.path.join(self.dir, 'logs', '%s_%d.log' % (s['job_id'], i))}
        return out

    def queue(self, job_ids):
        """(array job id, task index) -> (state, reason) of the user's queued and running array
        tasks of @p job_ids (squeue, one line per array task)."""
        if not job_ids:
            return {}
        p = run_slurm(['squeue', '-h', '-r', '-u', self.user, '-o', '%F|%K|%T|%r'])
        out = {}
        for line in p.stdout.splitlines():
            parts = line.strip().split('|')
            if len(parts) == 4 and parts[0] in job_ids and parts[1].isdigit():
                out[(parts[0], int(parts[1]))] = (parts[2], parts[3])
        return out

    def ended(self, job_ids):
        """(array job id, task index) -> (state, exit code) of ended array tasks: from sacct when
        the cluster keeps accounting, else from scontrol (which remembers a job for MinJobAge)."""
        out = {}
        if not job_ids:
            return out
        p = run_slurm(['sacct', '-n', '-P', '-X', '-j', ','.join(sorted(job_ids)), '-o', 'JobID,State,ExitCode'],
                      check=False) if shutil.which('sacct') else None
        if p is not None and p.returncode == 0 and 'disabled' not in p.stdout + p.stderr:
            for line in p.stdout.splitlines():
                m = re.match(r'(\d+)_(\d+)\|(\S+)[^|]*\|(\d+):(\d+)', line.strip())
                if m:
                    out[(m.group(1), int(m.group(2)))] = (m.group(3), int(m.group(4)))
            return out
        for job in sorted(job_ids):
            p = run_slurm(['scontrol', '-o', 'show', 'job', job], check=False)
            for line in p.stdout.splitlines():
                f = dict(kv.split('=', 1) for kv in line.split() if '=' in kv)
                if f.get('ArrayJobId') == job and f.get('ArrayTaskId', '').isdigit():
                    code = f.get('ExitCode', '0:0').split(':')[0]
                    out[(job, int(f['ArrayTaskId']))] = (f.get('JobState', ''), int(code) if code.isdigit() else -1)
        return out

    def states(self):
        """run -> a mapping: state (done, queued, running, failed, stopped, lost, new), slurm
        (Slurm's state of its latest array task), job (ARRAYID_TASK), exit_code, message, log,
        iteration, iterations, return, line (the run's last log line)."""
        jobs = self.jobs()
        ids = {j['job'] for j in jobs.values()}
        queued = self.queue(ids)
        out = {}
        pending_ended = []
        for run in self.names:
            d = os.path.join(self.out, run)
            j = jobs.get(run)
            st = rd.status(d)
            s = {'state': 'new', 'slurm': '', 'job': '', 'exit_code': st.get('exit_code', ''),
                 'message': st.get('message', ''), 'log': '', 'line': last_line(d)}
            p = rd.read(d, rd.PROGRESS)
            s['iteration'], s['iterations'] = p.get('iteration', ''), p.get('iterations', '')
            s['return'] = p.get('return_gt_mean', '')
            if j:
                s['job'], s['log'] = '%s_%d' % (j['job'], j['task']), j['log']
                q = queued.get((j['job'], j['task']))
                if q:
                    s['slurm'] = q[0]
                    s['state'] = 'running' if q[0] in ('RUNNING', 'COMPLETING') else 'queued'
                    if q[0] == 'PENDING' and q[1] not in ('None', ''):
                        s['slurm'] += ' (%s)' % q[1]
            if s['state'] not in ('queued', 'running'):
                if os.path.isfile(os.path.join(d, DONE_FILE)):
                    s['state'] = 'done'
                elif st.get('state') in ('failed', 'stopped'):
                    s['state'] = st['state']
                elif j:
                    s['state'] = 'lost'  # ended without a word of its own: ask Slurm how
                    pending_ended.append(run)
            out[run] = s
        # Slurm's word on the ended tasks (state, exit code); a task that ended without writing its
        # run's status (killed outright, its node lost) gets status.yaml 'failed' from here
        ended = self.ended({jobs[r]['job'] for r in self.names if r in jobs and out[r]['state'] != 'new'})
        for run in self.names:
            j = jobs.get(run)
            if not j or out[run]['state'] in ('queued', 'running'):
                continue
            e = ended.get((j['job'], j['task']))
            if e:
                out[run]['slurm'] = e[0]
                if out[run]['exit_code'] in ('', None) and out[run]['state'] != 'done':
                    out[run]['exit_code'] = e[1]
            if run in pending_ended:
                s = out[run]
                d = os.path.join(self.out, run)
                never_started = rd.status(d).get('state') == 'queued'
                if (e and e[0].startswith('CANCELLED')) or (not e and never_started):
                    # cancelled (or gone) before its task started: nothing ran, the next
                    # submission starts it
                    s['state'] = 'stopped'
                    s['message'] = 'Slurm job %s was cancelled before it started (%s)' % (
                        s['job'], e[0] if e else 'Slurm no longer knows it')
                    write_status(d, 'stopped', s['message'], {'slurm_job': s['job']})
                    continue
                s['state'] = 'failed'
                s['message'] = ('Slurm job %s ended (%s, exit code %s) without a result or a status of its own; '
                                'its log: %s' % (s['job'], e[0] if e else 'state no longer known',
                                                 e[1] if e else 'unknown', j['log']))
                write_status(d, 'failed', s['message'],
                             {'slurm_job': s['job'], 'exit_code': e[1] if e else None, 'log': j['log']})
        return out

    def table(self, states):
        rows = [('run', 'state', 'Slurm job', 'Slurm state', 'iteration', 'return', 'last line')]
        for run in self.names:
            s = states[run]
            it = '%s/%s' % (s['iteration'], s['iterations']) if s['iterations'] != '' else ''
            ret = '%.0f' % s['return'] if isinstance(s['return'], (int, float)) else ''
            rows.append((run, s['state'], s['job'], s['slurm'], it, ret, s['line'][:80]))
        w = [max(len(str(row[i])) for row in rows) for i in range(len(rows[0]))]
        return '\n'.join('  '.join(str(v).ljust(w[i]) for i, v in enumerate(row)).rstrip() for row in rows)

    def failures(self, states):
        """The failed runs, each with its job id, exit code, message and the tail of its logs."""
        out = []
        for run in self.names:
            s = states[run]
            if s['state'] != 'failed':
                continue
            out.append('%s failed: Slurm job %s, exit code %s: %s' % (run, s['job'] or '?', s['exit_code'],
                                                                     s['message']))
            for path in (s['log'], os.path.join(self.out, run, 'sweep', 'learn.log'),
                         os.path.join(self.out, run, 'sweep', 'evaluate.log')):
                tail = tail_lines(path, 8)
                if tail:
                    out.append('  --- the tail of %s\n%s' % (path, '\n'.join('  | ' + t for t in tail)))
        return '\n'.join(out)

    # ---- submit, status, cancel ------------------------------------------------------------------

    def batch_script(self, sub_dir, runs_file, count):
        o = self.opts
        job_name = o.get('job_name') or 'treward_' + re.sub(r'[^A-Za-z0-9_.-]', '_', self.name)
        lines = ['#!/bin/bash',
                 '#SBATCH --job-name=%s' % job_name,
                 '#SBATCH --array=0-%d%s' % (count - 1, '%%%d' % o['max_running'] if o.get('max_running') else ''),
                 '#SBATCH --cpus-per-task=%d' % o['cpus_per_task'],
                 '#SBATCH --ntasks=1',
                 '#SBATCH --output=%s' % os.path.join(self.dir, 'logs', '%A_%a.log')]
        for key, flag in (('mem', 'mem'), ('time', 'time'), ('partition', 'partition'), ('account', 'account'),
                          ('qos', 'qos')):
            if o.get(key) is not None:
                lines.append('#SBATCH --%s=%s' % (flag, o[key]))
        for extra in o.get('sbatch') or []:
            lines.append(extra if extra.startswith('#SBATCH') else '#SBATCH ' + extra)
        lines += ['# treward sweep %s, submission %s: one array task per run of %s.' % (
            self.name, os.path.basename(sub_dir), runs_file),
                  '# Written by `treward sweep --backend slurm`; submit the sweep again rather than this file.',
                  '# (sbatch reads the #SBATCH lines above; a line after the first command is not read.)']
        lines += ['# prologue (the spec\'s slurm.prologue)'] + list(o.get('prologue') or []) if o.get('prologue') else []
        exe = treward_command()[0]  # the array tasks run the executable that submitted them
        if os.path.isabs(exe):
            lines.append('export TREWARD_BIN=%s' % shlex.quote(os.path.dirname(exe)))
        loader = o.get('env_loader') or self.env_loader
        cmd = [sys.executable if os.path.isabs(sys.executable) else '/usr/bin/python3',
               os.path.join(HERE, 'sweep_run.py'), '--runs', runs_file, '--index']
        lines.append('exec %s%s "${SLURM_ARRAY_TASK_ID}"' % (shlex.quote(loader) + ' ' if loader else '',
                                                             ' '.join(shlex.quote(c) for c in cmd)))
        return '\n'.join(lines) + '\n'

    def submit(self, spec):
        """Submit every run that is not done, queued or running; returns the number submitted."""
        slurm_command('sbatch')
        os.makedirs(os.path.join(self.dir, 'logs'), exist_ok=True)
        with open(os.path.join(self.dir, 'lock'), 'w') as lock:
            fcntl.flock(lock, fcntl.LOCK_EX)  # one submission at a time per sweep folder
            write_atomic(os.path.join(self.dir, 'sweep.yaml'), yaml.safe_dump({
                'name': self.name, 'backend': 'slurm', 'spec': spec, 'options': self.opts, 'runs': self.names},
                sort_keys=False))
            states = self.states()
            todo = []
            for r in self.runs:
                s = states[r['run']]
                if s['state'] == 'done':
                    continue
                if s['state'] in ('queued', 'running'):
                    self.log('%s is %s as Slurm job %s: not submitted again' % (r['run'], s['state'], s['job']))
                    continue
                if s['state'] == 'failed':
                    self.log('%s failed before (Slurm job %s, exit code %s): submitted again' % (
                        r['run'], s['job'], s['exit_code']))
                if os.path.isfile(os.path.join(self.out, r['run'], rd.CHECKPOINT_STATE)):
                    self.log('%s resumes its checkpoint' % r['run'])
                todo.append(r)
            done = sum(1 for s in states.values() if s['state'] == 'done')
            if done:
                self.log('skipping %d finished run(s) in %s' % (done, self.out))
            if not todo:
                self.log('nothing to submit: %d of %d runs done, %d queued or running' % (
                    done, len(self.names), sum(1 for s in states.values() if s['state'] in ('queued', 'running'))))
                return 0
            subs = self.submissions()
            k = 1 + max([s['id'] for s in subs] or [0])
            sub_dir = os.path.join(self.dir, 'submit_%03d' % k)
            runs_file = os.path.join(sub_dir, 'runs.yaml')
            write_atomic(runs_file, yaml.safe_dump({'out': self.out, 'cpus_per_task': self.opts['cpus_per_task'],
                                                    'runs': todo}, sort_keys=False))
            script = os.path.join(sub_dir, 'sweep.sbatch')
            write_atomic(script, self.batch_script(sub_dir, runs_file, len(todo)))
            p = run_slurm(['sbatch', '--parsable', script])
            job_id = p.stdout.strip().split(';')[0]
            if not job_id.isdigit():
                raise SlurmError('sbatch %s printed %r, not a job id' % (script, p.stdout.strip()))
            subs.append({'id': k, 'job_id': job_id, 'submitted': now(), 'script': script,
                         'runs': [r['run'] for r in todo]})
            write_atomic(os.path.join(self.dir, 'submissions.yaml'), yaml.safe_dump({'submissions': subs},
                                                                                    sort_keys=False))
            for r in todo:  # the run directory says it is queued until its task starts
                d = os.path.join(self.out, r['run'])
                os.makedirs(d, exist_ok=True)
                write_status(d, 'queued', 'Slurm job %s_%d (submission %d)' % (job_id, todo.index(r), k),
                             {'slurm_job': '%s_%d' % (job_id, todo.index(r))})
            self.log('submitted %d run(s) as Slurm array job %s (%s; logs in %s)' % (
                len(todo), job_id, script, os.path.join(self.dir, 'logs')))
            return len(todo)

    def wait(self, poll=5.0, print_every=60.0):
        """Until no run of the sweep is queued or running; then the table, the failures and the
        report. Exit status: 0 when every run is done, 1 otherwise."""
        import time
        last = 0.0
        while True:
            states = self.states()
            active = [r for r, s in states.items() if s['state'] in ('queued', 'running')]
            if not active:
                break
            if time.time() - last >= print_every:
                print(self.table(states), flush=True)
                last = time.time()
            time.sleep(poll)
        return self.finish(states)

    def finish(self, states):
        print(self.table(states), flush=True)
        f = self.failures(states)
        if f:
            print(f, flush=True)
        if self.report:
            print(self.report(self.out), flush=True)
        notdone = [r for r in self.names if states[r]['state'] != 'done']
        if notdone:
            self.log('%d run(s) not done: %s' % (len(notdone), ', '.join(notdone)))
            return 1
        self.log('all %d runs done: %s' % (len(self.names), self.out))
        return 0

    def status(self):
        states = self.states()
        print(self.table(states), flush=True)
        f = self.failures(states)
        if f:
            print(f, flush=True)
        return 0

    def cancel(self, only=None):
        """scancel the sweep's queued and running array tasks (or only run @p only)."""
        if only and only not in self.names:
            raise ValueError('--run %s is not a run of the sweep in %s (its runs: %s)' % (
                only, self.out, ', '.join(self.names)))
        states = self.states()
        ids = [s['job'] for r, s in states.items() if s['state'] in ('queued', 'running') and (not only or r == only)]
        if not ids:
            self.log('nothing to cancel: no run of %s is queued or running' % self.out)
            return 0
        run_slurm(['scancel'] + ids)
        self.log('cancelled %d array task(s): %s; `treward sweep --spec ... --backend slurm --out %s` again '
                 'resumes them' % (len(ids), ' '.join(ids), self.out))
        return 0


def last_line(run_dir):
    """The last non-empty line of the newer of the run's learn and evaluate logs."""
    logs = [os.path.join(run_dir, 'sweep', n) for n in ('learn.log', 'evaluate.log', 'record.log')]
    logs = [p for p in logs if os.path.isfile(p)]
    if not logs:
        return ''
    tail = tail_lines(max(logs, key=os.path.getmtime), 1)
    return tail[-1] if tail else ''


def tail_lines(path, n):
    try:
        with open(path, 'rb') as f:
            f.seek(0, os.SEEK_END)
            f.seek(max(0, f.tell() - 8192))
            text = f.read().decode(errors='replace')
    except OSError:
        return []
    return [line.rstrip() for line in text.splitlines() if line.strip() and not line.startswith('# ')][-n:]
