#!/usr/bin/env python3
"""treward sweep: tasks x modes x IRL seeds as one command, on this machine, on a lab's ROS
machines, or on a Slurm cluster (docs/sweeps.md).

  treward sweep --spec sweep.yaml --out DIR [--machines machines.yaml]
  treward sweep --spec sweep.yaml --backend slurm --out DIR [--wait] [Slurm options]
  treward sweep --status DIR | --cancel DIR [--run RUN]
  treward sweep --report DIR

The Slurm backend (scripts/sweep_slurm.py) submits the runs as one job array and leaves queueing
to Slurm. The ROS backend (the default) keeps a queue of its own: the head (this process) keeps a queue of the spec's runs and hands the next one to a machine
with a free slot. Each run is a sweep_worker node in its own namespace, started by roslaunch
from a generated launch file whose <machine> entry is the machine's (roslaunch's multi-machine
mechanism: ssh and the env-loader). The worker learns and evaluates on its machine, publishes
treward/SweepProgress, and sends the run directory back over the head's ~deliver service
(treward/DeliverRun). The head writes it into DIR/<task>/<mode>/seed_<n>/: no shared
filesystem. Finished runs are skipped when the sweep is started again. An interrupted run is
given to a machine again, and its worker resumes the checkpoint it left there. A machine that
cannot be reached, or loses its run, is taken out of the sweep and its run goes to another
machine (the console says so). The console shows a progress table (run, machine, state,
iteration, return, ETA), and at the end the report (--report's tables).
"""
import argparse
import datetime
import functools
import math
import multiprocessing
import os
import re
import signal
import subprocess
import sys
import threading
import time

import yaml

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import runs_table  # noqa: E402  (the results tables' row reader)
import treward_run_dir as rd  # noqa: E402
from sweep_run import DONE_FILE, treward_command, write_atomic  # noqa: E402  (shared with the runs' side)

TASKS = ('half_cheetah', 'hopper', 'walker2d', 'ant')
PROTOCOLS = ('gymnasium', 'paper')
SPEC_KEYS = {'name', 'tasks', 'modes', 'seeds', 'profile', 'bags', 'non_expert_bags', 'record', 'protocols',
             'iterations', 'evaluate', 'work_root', 'slurm'}
BACKENDS = ('ros', 'slurm')
MACHINE_KEYS = {'name', 'address', 'user', 'env_loader', 'slots', 'ssh_port', 'timeout'}
# lines of a roslaunch log that say the machine, not the run, failed
MACHINE_FAILURE = re.compile(r'Unable to establish ssh connection|failed to launch on|remote\[.*\] failed|'
                             r'Cannot launch remote|Authentication failed|Name or service not known|'
                             r'unable to contact|lost connection', re.I)


def fail(msg):
    sys.exit('treward sweep: ' + msg)


def package_dir():
    """The treward package (config/, data/): TREWARD_PACKAGE_DIR, the ROS package path, or the
    source tree this script is in."""
    if os.environ.get('TREWARD_PACKAGE_DIR'):
        return os.environ['TREWARD_PACKAGE_DIR']
    try:
        import rospkg
        return rospkg.RosPack().get_path('treward')
    except Exception:
        return os.path.dirname(HERE)


# ---- spec and machines ------------------------------------------------------------------------

def load_yaml_file(path, what):
    try:
        return rd.load_mapping(path)
    except rd.RunDirError as e:
        fail('%s %s' % (what, e))


def as_list(spec, key, path, default=None):
    v = spec.get(key, default)
    if v is None:
        fail('%s: %s is required' % (path, key))
    return v if isinstance(v, list) else [v]


def read_profile(name_or_path, spec_path):
    """The profile with its base: chain merged in, as one YAML text (a worker on another machine
    needs no file of the head), and the file it came from. A path is relative to the spec's
    folder, a name is looked up there, then in config/profiles/, by treward's one rule
    (`treward settings --merged-profile --profile-folder`, io::findProfile); the merge is
    treward's own (RunConfig::mergedProfile)."""
    here = os.path.dirname(os.path.abspath(spec_path))
    p = name_or_path
    r = subprocess.run(treward_command() + ['settings', '--merged-profile', '--profile', p, '--profile-folder', here],
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True)
    if r.returncode != 0:
        fail('%s: profile: %s' % (spec_path, (r.stderr or r.stdout).strip().replace('treward settings: ', '')))
    first = r.stdout.splitlines()[0].split('--profile ', 1)[-1].strip() if r.stdout else p
    text = '\n'.join(line for line in r.stdout.splitlines() if not line.startswith('# treward settings')) + '\n'
    return text, first


@functools.lru_cache(maxsize=None)
def accepted_modes():
    """The modes `treward learn --mode` accepts (selection modes, then the learners without a
    selection), from treward's own tables (`treward settings --modes`)."""
    r = subprocess.run(treward_command() + ['settings', '--modes'], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                       universal_newlines=True)
    if r.returncode != 0 or not r.stdout.split():
        fail('treward settings --modes failed: %s' % (r.stderr or r.stdout).strip())
    return tuple(r.stdout.split())


def task_entry(t, path):
    """A spec's task: a shipped name, or a task file (a robot of one's own; relative to the spec
    file, and at that path on every machine, as a bag). (name, task argument for treward)."""
    if t in TASKS:
        return t, t
    if not isinstance(t, str) or not (t.endswith('.yaml') or t.endswith('.yml') or '/' in t):
        fail('%s: tasks: unknown task %r (one of %s, or a task file)' % (path, t, ', '.join(TASKS)))
    f = t if os.path.isabs(t) else os.path.join(os.path.dirname(os.path.abspath(path)), t)
    if not os.path.isfile(f):
        fail('%s: tasks: no task file %s' % (path, f))
    data = load_yaml_file(f, 'task file')
    robot = data.get('robot') if isinstance(data, dict) else None
    if not isinstance(robot, dict):
        fail('%s: tasks: %s has no robot: section (a task file of a robot of your own; docs/robots.md)' % (path, f))
    name = str(robot.get('name') or os.path.splitext(os.path.basename(f))[0])
    if not re.fullmatch(r'[A-Za-z][A-Za-z0-9_]*', name):
        fail('%s: tasks: %s: robot.name %r: letters, digits and _ only (it names the run folders)' % (path, f, name))
    return name, f


def load_spec(path):
    spec = load_yaml_file(path, 'spec')
    unknown = set(spec) - SPEC_KEYS
    if unknown:
        fail('%s: unknown key(s) %s (accepted: %s)' % (path, ', '.join(sorted(unknown)), ', '.join(sorted(SPEC_KEYS))))
    tasks = as_list(spec, 'tasks', path)
    modes = as_list(spec, 'modes', path, ['proposed'])
    seeds = as_list(spec, 'seeds', path, [0])
    protocols = as_list(spec, 'protocols', path, ['gymnasium'])
    entries = [task_entry(t, path) for t in tasks]
    names = [n for n, _ in entries]
    for n in names:
        if names.count(n) > 1:
            fail('%s: tasks: %r is named twice' % (path, n))
    for m in modes:
        if m not in accepted_modes():
            fail('%s: modes: unknown mode %r (one of %s)' % (path, m, ', '.join(accepted_modes())))
    for s in seeds:
        if not isinstance(s, int) or isinstance(s, bool) or s < 0:
            fail('%s: seeds: %r is not an integer >= 0' % (path, s))
    for p in protocols:
        if p not in PROTOCOLS:
            fail('%s: protocols: unknown protocol %r (one of %s)' % (path, p, ', '.join(PROTOCOLS)))
    text, profile_file = read_profile(str(spec.get('profile', 'standard')), path)
    bags = spec.get('bags') or {}
    if not isinstance(bags, dict):
        fail('%s: bags: expected a mapping task -> bag path or "record"' % path)
    non_expert_bags = spec.get('non_expert_bags') or {}
    if not isinstance(non_expert_bags, dict):
        fail('%s: non_expert_bags: expected a mapping task -> bag path' % path)
    here = os.path.dirname(os.path.abspath(path))
    record = spec.get('record') or {}
    runs = []
    for t, task in entries:
        bag = bags.get(t)
        if bag is None and task != t:
            fail('%s: bags: %s is a robot of your own: give its bag (bags: {%s: PATH}; record is for the '
                 'shipped tasks)' % (path, t, t))
        if bag is None:
            shipped = os.path.join(package_dir(), 'data', t + '_demo.bag')
            bag = shipped if os.path.isfile(shipped) else 'record'
        elif bag == 'record' and task != t:
            fail('%s: bags: %s: record needs a shipped task (scripts/record_bag); record its bag with '
                 'scripts/record_robot_bag and give the path' % (path, t))
        elif bag != 'record' and not os.path.isabs(bag):
            bag = os.path.join(here, bag)
        non_expert = non_expert_bags.get(t) or ''
        if non_expert and not os.path.isabs(non_expert):
            non_expert = os.path.join(here, non_expert)
        for m in modes:
            for s in seeds:
                runs.append({
                    'run': '%s/%s/seed_%d' % (t, m, s), 'task': task, 'task_name': t, 'mode': m, 'seed': s,
                    'non_expert_bag': non_expert,
                    'profile_text': text, 'profile_file': profile_file,
                    'bag': '' if bag == 'record' else bag, 'record': record if bag == 'record' else False,
                    'protocols': protocols, 'iterations': spec.get('iterations') or 0,
                    'evaluate': spec.get('evaluate') or {},
                    'work_root': spec.get('work_root',
                                          '~/.ros/treward/sweep/' + str(spec.get('name', 'sweep'))),
                })
    return spec, runs


def load_machines(path):
    if not path:
        return [{'name': 'local', 'address': 'localhost', 'slots': max(1, multiprocessing.cpu_count()),
                 'env_loader': default_env_loader()}]
    data = load_yaml_file(path, 'machines')
    ms = data.get('machines')
    if not isinstance(ms, list) or not ms:
        fail('%s: machines: expected a list of machine entries' % path)
    seen = set()
    out = []
    for i, m in enumerate(ms):
        where = '%s: machines[%d]' % (path, i)
        if not isinstance(m, dict):
            fail(where + ': expected a mapping')
        unknown = set(m) - MACHINE_KEYS
        if unknown:
            fail('%s: unknown key(s) %s (accepted: %s)' % (where, ', '.join(sorted(unknown)),
                                                          ', '.join(sorted(MACHINE_KEYS))))
        for key in ('name', 'address'):
            if not isinstance(m.get(key), str) or not m[key]:
                fail('%s: %s is required' % (where, key))
        if not re.fullmatch(r'[A-Za-z][A-Za-z0-9_]*', m['name']):
            fail('%s: name %r: letters, digits and _ only (it names a ROS machine)' % (where, m['name']))
        if m['name'] in seen:
            fail('%s: name %r is used twice' % (where, m['name']))
        seen.add(m['name'])
        slots = m.get('slots', 1)
        if not isinstance(slots, int) or slots < 1:
            fail('%s: slots: %r is not an integer >= 1' % (where, slots))
        out.append(dict(m, slots=slots, env_loader=m.get('env_loader') or default_env_loader()))
    return out


def default_env_loader():
    ws = os.environ.get('TREWARD_WS', os.path.join(package_dir(), '.ws'))
    return os.path.join(ws, 'devel', 'env.sh')


# ---- launching --------------------------------------------------------------------------------

def xml_escape(s):
    return (str(s).replace('&', '&amp;').replace('<', '&lt;').replace('>', '&gt;').replace('"', '&quot;'))


def launch_xml(run, machine, head):
    """The launch file of one run: its machine entry and its worker in its own namespace."""
    attrs = 'name="%s" address="%s" env-loader="%s"' % (
        xml_escape(machine['name']), xml_escape(machine['address']), xml_escape(machine['env_loader']))
    if machine.get('user'):
        attrs += ' user="%s"' % xml_escape(machine['user'])
    if machine.get('ssh_port'):
        attrs += ' ssh-port="%s"' % xml_escape(machine['ssh_port'])
    if machine.get('timeout'):
        attrs += ' timeout="%s"' % xml_escape(machine['timeout'])
    ns = 'sweep_' + re.sub(r'[^A-Za-z0-9_]', '_', run['run'])
    payload = {k: v for k, v in run.items() if k != 'profile_file'}
    return ('<launch>\n'
            '  <machine %s/>\n'
            '  <group ns="%s">\n'
            '    <node machine="%s" pkg="treward" type="sweep_worker.py" name="worker" required="true" output="screen">\n'
            '      <param name="machine" value="%s"/>\n'
            '      <param name="slots" value="%d"/>\n'
            '      <param name="progress_topic" value="%s/progress"/>\n'
            '      <param name="deliver_service" value="%s/deliver"/>\n'
            '      <rosparam param="run">%s</rosparam>\n'
            '    </node>\n'
            '  </group>\n'
            '</launch>\n') % (attrs, ns, xml_escape(machine['name']), xml_escape(machine['name']), machine['slots'],
                              head, head,
                              xml_escape(yaml.safe_dump(payload, default_flow_style=True, width=1 << 20).strip()))


def ensure_master():
    """A ROS master for the sweep: the one at ROS_MASTER_URI, or a roscore started for it
    (returned, to be ended with the sweep)."""
    import rosgraph
    if rosgraph.is_master_online():
        return None
    uri = os.environ.get('ROS_MASTER_URI', 'http://localhost:11311')
    port = re.search(r':(\d+)', uri.split('//')[-1])
    p = subprocess.Popen(['roscore', '-p', port.group(1) if port else '11311'], stdout=subprocess.DEVNULL,
                         stderr=subprocess.DEVNULL, start_new_session=True)
    for _ in range(300):
        if rosgraph.is_master_online():
            return p
        time.sleep(0.1)
    p.terminate()
    fail('no ROS master at %s and roscore did not start' % uri)


class Sweep:
    def __init__(self, spec_path, machines_path, out, poll=1.0, print_every=30.0):
        self.spec, self.runs = load_spec(spec_path)
        self.machines = load_machines(machines_path)
        self.out = os.path.abspath(out)
        self.poll, self.print_every = poll, print_every
        self.state = {r['run']: {'state': 'queued', 'machine': '', 'iteration': 0, 'iterations': 0,
                                 'return': float('nan'), 'eta': float('nan'), 'message': '', 'attempts': 0}
                      for r in self.runs}
        self.down = set()
        self.procs = {}  # run -> (Popen, machine name, log path)
        self.delivered = set()
        self.lock = threading.Lock()
        self.stopping = False

    def done_file(self, run):
        return os.path.join(self.out, run, DONE_FILE)

    def log(self, msg):
        print('[sweep %s] %s' % (time.strftime('%H:%M:%S'), msg), flush=True)

    # the head's ROS side
    def on_progress(self, m):
        with self.lock:
            s = self.state.get(m.run)
            if s is None or m.run in self.delivered:
                return
            s.update(state=m.state, iteration=m.iteration, iterations=m.iterations, message=m.message)
            if not math.isnan(m.return_gt_mean):
                s['return'] = m.return_gt_mean
            s['eta'] = m.eta_s

    def on_deliver(self, req):
        from treward.srv import DeliverRunResponse
        if req.run not in self.state:
            return DeliverRunResponse(accepted=False, message='%s is not a run of this sweep' % req.run)
        dest = os.path.join(self.out, req.run)
        for f in req.files:
            p = os.path.normpath(f.path)
            if p.startswith('..') or os.path.isabs(p):
                return DeliverRunResponse(accepted=False, message='file path %r leaves the run directory' % f.path)
        for f in req.files:
            write_atomic(os.path.join(dest, os.path.normpath(f.path)), bytes(f.data))
        write_atomic(self.done_file(req.run), yaml.safe_dump({
            'run': req.run, 'machine': req.machine, 'files': len(req.files),
            'delivered': datetime.datetime.utcnow().strftime('%Y-%m-%dT%H:%M:%SZ')}).encode())
        with self.lock:
            self.delivered.add(req.run)
            self.state[req.run].update(state='done', machine=req.machine)
        self.log('%s delivered by %s (%d files) -> %s' % (req.run, req.machine, len(req.files), dest))
        return DeliverRunResponse(accepted=True, message='written to %s on the head' % dest)

    def free_slots(self, machine):
        busy = sum(1 for (_, m, _) in self.procs.values() if m == machine['name'])
        return machine['slots'] - busy

    def start(self, run, machine):
        s = self.state[run['run']]
        s['attempts'] += 1
        d = os.path.join(self.out, '.sweep')
        name = re.sub(r'[^A-Za-z0-9_]', '_', run['run'])
        launch = os.path.join(d, 'launch', '%s.launch' % name)
        write_atomic(launch, launch_xml(run, machine, '/treward_sweep').encode())
        logp = os.path.join(d, 'logs', '%s.%d.log' % (name, s['attempts']))
        os.makedirs(os.path.dirname(logp), exist_ok=True)
        log = open(logp, 'w')
        p = subprocess.Popen(['roslaunch', '--disable-title', launch], stdout=log, stderr=subprocess.STDOUT,
                             start_new_session=True)
        self.procs[run['run']] = (p, machine['name'], logp)
        s.update(state='starting', machine=machine['name'])
        self.log('%s -> %s (attempt %d)' % (run['run'], machine['name'], s['attempts']))

    def reap(self):
        for run in list(self.procs):
            p, mname, logp = self.procs[run]
            if p.poll() is None:
                continue
            del self.procs[run]
            s = self.state[run]
            if run in self.delivered:
                continue
            with open(logp, errors='replace') as f:
                text = f.read()
            if self.stopping:
                s['state'] = 'interrupted'
                continue
            worker_failed = s['state'] == 'failed'
            if not worker_failed and (MACHINE_FAILURE.search(text) or s['state'] in ('queued', 'starting')):
                self.down.add(mname)
                s.update(state='queued', machine='')
                self.log('machine %s dropped off (its run %s ended without a result; log %s): its runs go to '
                         'the other machines' % (mname, run, logp))
            elif worker_failed and s['attempts'] < 2:
                self.log('%s failed on %s: %s; trying once more' % (run, mname, s['message']))
                s['state'] = 'queued'
            else:
                s['state'] = 'failed'
                self.log('%s failed on %s: %s (log %s)' % (run, mname, s['message'] or 'see the log', logp))

    def table(self):
        rows = [('run', 'machine', 'state', 'iteration', 'return', 'ETA')]
        for r in self.runs:
            s = self.state[r['run']]
            it = '%d/%d' % (s['iteration'], s['iterations']) if s['iterations'] else ''
            ret = '' if math.isnan(s['return']) else '%.0f' % s['return']
            eta = '' if s['state'] != 'learning' or math.isnan(s['eta']) else '%d s' % s['eta']
            rows.append((r['run'], s['machine'], s['state'], it, ret, eta))
        w = [max(len(str(row[i])) for row in rows) for i in range(len(rows[0]))]
        return '\n'.join('  '.join(str(v).ljust(w[i]) for i, v in enumerate(row)) for row in rows)

    def run(self):
        import rospy
        from treward.msg import SweepProgress
        from treward.srv import DeliverRun
        os.makedirs(self.out, exist_ok=True)
        write_atomic(os.path.join(self.out, 'sweep.yaml'), yaml.safe_dump(dict(
            self.spec, machines=[dict(m) for m in self.machines])).encode())
        for r in self.runs:
            if os.path.isfile(self.done_file(r['run'])):
                self.delivered.add(r['run'])
                self.state[r['run']]['state'] = 'done'
        if self.delivered:
            self.log('skipping %d finished run(s) already in %s' % (len(self.delivered), self.out))
        master = ensure_master()
        rospy.init_node('treward_sweep', disable_signals=True)
        rospy.Subscriber('/treward_sweep/progress', SweepProgress, self.on_progress, queue_size=100)
        rospy.Service('/treward_sweep/deliver', DeliverRun, self.on_deliver)
        self.log('%d runs on %s' % (len(self.runs), ', '.join('%s (%s, %d slots)' % (
            m['name'], m['address'], m['slots']) for m in self.machines)))

        def stop(signum, _frame):
            self.stopping = True
        signal.signal(signal.SIGINT, stop)
        signal.signal(signal.SIGTERM, stop)
        last_print = 0.0
        while not self.stopping:
            self.reap()
            queued = [r for r in self.runs if self.state[r['run']]['state'] == 'queued']
            for m in self.machines:
                if m['name'] in self.down:
                    continue
                while queued and self.free_slots(m) > 0:
                    self.start(queued.pop(0), m)
            if not self.procs and not queued:
                break
            if not self.procs and all(m['name'] in self.down for m in self.machines):
                self.log('no machine left: %d run(s) not done' % len(queued))
                break
            if time.time() - last_print >= self.print_every:
                print(self.table(), flush=True)
                last_print = time.time()
            time.sleep(self.poll)
        if self.stopping:
            self.log('stopping: ending %d run(s); start the sweep again to resume them' % len(self.procs))
            for p, _, _ in self.procs.values():
                try:
                    os.killpg(p.pid, signal.SIGINT)
                except ProcessLookupError:
                    pass
            for p, _, _ in self.procs.values():
                try:
                    p.wait(timeout=30)
                except subprocess.TimeoutExpired:
                    os.killpg(p.pid, signal.SIGKILL)
            self.reap()
        print(self.table(), flush=True)
        failed = [r for r, s in self.state.items() if s['state'] != 'done']
        if not self.stopping:
            print(report(self.out), flush=True)
        rospy.signal_shutdown('sweep over')
        if master:
            master.terminate()
            master.wait(timeout=30)
        if self.stopping:
            return 130
        if failed:
            self.log('%d run(s) not done: %s' % (len(failed), ', '.join(failed)))
            return 1
        self.log('all %d runs done: %s' % (len(self.runs), self.out))
        return 0


# ---- report -----------------------------------------------------------------------------------

def report(out, write=True, cells=None):
    """Markdown tables from the run directories under out/<task>/<mode>/seed_<n>/: per task, mode
    and protocol the mean +- std over the seeds' mean returns (population std, as RESULTS' cells)
    and every seed's figure; then every run. Written to out/report.md, plots next to it."""
    rows = []
    for run in rd.find_runs(out):
        for e in rd.evaluation_files(run):
            r = runs_table.row(out, run, e)
            m = re.search(r'seed_(\d+)$', run)
            if not r['irl_seed'] and m:
                r['irl_seed'] = m.group(1)
            rows.append(r)
    rows = [r for r in rows if not r['run_dir'].startswith('.sweep')]
    groups = {}
    for r in rows:
        parts = r['run_dir'].split(os.sep)
        if len(parts) != 3 or not re.fullmatch(r'seed_\d+', parts[2]):
            continue  # not a sweep's <task>/<mode>/seed_<n>: only in the cells and every-run tables
        groups.setdefault((parts[0], parts[1], r['protocol']), []).append(r)
    head = ['task', 'mode', 'protocol', 'runs', 'env steps', 'mean +- std over the seeds', 'worst seed',
            'every seed (IRL seed: return)']
    lines = ['# Sweep report: %s' % out, '',
             'Generated by `treward sweep --report %s` from the run directories.' % out, '',
             '| ' + ' | '.join(head) + ' |', '|' + '---|' * len(head)]
    if not groups:
        lines.append('| (no run directory in the layout <task>/<mode>/seed_<n>) |' + ' |' * (len(head) - 1))
    for (task, mode, proto), rs in sorted(groups.items()):
        rs.sort(key=lambda r: int(r['irl_seed']) if str(r['irl_seed']).isdigit() else -1)
        means = [float(r['return_mean']) for r in rs if r['return_mean'] != '']
        if not means:
            continue
        mean = sum(means) / len(means)
        std = math.sqrt(sum((x - mean) ** 2 for x in means) / len(means))
        steps = ', '.join(sorted(set(str(r['env_steps']) for r in rs)))
        every = ', '.join('%s: %.0f' % (r['irl_seed'], float(r['return_mean'])) for r in rs if r['return_mean'] != '')
        lines.append('| %s | %s | %s | %d | %s | **%.0f +- %.0f** | %.0f | %s |' % (
            task, mode, proto, len(means), steps, mean, std, min(means), every))
    if cells is not None:  # curated cells of runs in any layout (docs/results/cells.yaml)
        lines += ['', '## Cells (%s)' % cells[0], '', runs_table.cells_markdown(cells[1], rows)]
    lines += ['', '## Every run', '', runs_table.markdown(sorted(rows, key=lambda r: (r['task'], r['mode'],
                                                                                     r['run_dir'], r['protocol']))), '']
    text = '\n'.join(lines)
    if write:
        write_atomic(os.path.join(out, 'report.md'), text.encode())
        plot(out, groups)
    return text


def plot(out, groups):
    """out/<task>_curves.png: each run's learner return per iteration (metrics.csv)."""
    try:
        import matplotlib
        matplotlib.use('Agg')
        import matplotlib.pyplot as plt
    except ImportError:
        return
    tasks = sorted(set(k[0] for k in groups))
    for task in tasks:
        fig, ax = plt.subplots(figsize=(7, 4))
        modes = sorted(set(k[1] for k in groups if k[0] == task))
        for i, mode in enumerate(modes):
            mdir = os.path.join(out, task, mode)
            seeds = [d for d in sorted(os.listdir(mdir)) if re.fullmatch(r'seed_\d+', d)] if os.path.isdir(mdir) else []
            labelled = False
            for seed in seeds:
                path = os.path.join(mdir, seed, rd.METRICS)
                if not os.path.isfile(path):
                    continue
                try:
                    rs = rd.read_csv(path)
                    xs = [float(r['env_steps_total']) for r in rs]
                    ys = [float(r['return_gt_mean']) for r in rs]
                except (KeyError, TypeError, ValueError) as e:  # not an IRL metrics.csv: no curve, the tables stand
                    print('treward sweep: %s: no curve (column %s missing or not a number)' % (path, e), file=sys.stderr)
                    continue
                ax.plot(xs, ys, color='C%d' % i, alpha=0.8, label=None if labelled else mode)
                labelled = True
        ax.set_xlabel('env steps')
        ax.set_ylabel('learner return (ground truth)')
        ax.set_title(task)
        ax.legend()
        fig.tight_layout()
        fig.savefig(os.path.join(out, '%s_curves.png' % task), dpi=90)
        plt.close(fig)


def slurm_cli(a):
    """The Slurm options given on the command line (None where not given)."""
    return {'partition': a.partition, 'time': a.time, 'cpus_per_task': a.cpus_per_task, 'mem': a.mem,
            'account': a.account, 'qos': a.qos, 'max_running': a.max_running, 'sbatch': a.sbatch or [],
            'prologue': a.prologue or []}


def slurm_sweep(a):
    import sweep_slurm
    try:
        if a.status or a.cancel:
            sw = sweep_slurm.SlurmSweep(a.status or a.cancel, report=report)
            return sw.status() if a.status else sw.cancel(a.run)
        spec, runs = load_spec(a.spec)
        opts = sweep_slurm.options(spec, a.spec, slurm_cli(a))
        for r in runs:  # the array tasks read the bags from the shared filesystem
            if r['bag'] and not os.path.isfile(r['bag']):
                fail('%s: bags: %s: no bag %s (on a cluster it must be on the shared filesystem)' % (
                    a.spec, r['task_name'], r['bag']))
            if r['non_expert_bag'] and not os.path.isfile(r['non_expert_bag']):
                fail('%s: non_expert_bags: %s: no bag %s (on a cluster it must be on the shared filesystem)' % (
                    a.spec, r['task_name'], r['non_expert_bag']))
        for r in runs:
            r.pop('work_root', None)  # the run directories are the workers' (shared filesystem)
        sw = sweep_slurm.SlurmSweep(a.out, runs, opts, name=str(spec.get('name', 'sweep')), report=report,
                                    env_loader=default_env_loader())
        sw.submit({k: v for k, v in spec.items()})
        return sw.wait(print_every=a.print_every) if a.wait else 0
    except (sweep_slurm.SlurmError, ValueError) as e:
        fail(str(e))


def main(argv):
    ap = argparse.ArgumentParser(prog='treward sweep', description=__doc__.split('\n\n')[0])
    ap.add_argument('--spec', help='sweep spec YAML (tasks, modes, seeds, profile, bags, protocols, slurm)')
    ap.add_argument('--backend', choices=BACKENDS, default='ros',
                    help='ros: this machine or the ROS machines of --machines (default); slurm: a Slurm job array')
    ap.add_argument('--machines', help='machines YAML (default: this machine, one slot per core)')
    ap.add_argument('--out', help='results directory on the head')
    ap.add_argument('--report', metavar='DIR', help='only write the tables of DIR (report.md) and print them')
    ap.add_argument('--cells', metavar='FILE', help='with --report: also the pooled cells of FILE (default '
                    'DIR/cells.yaml if present; the format of docs/results/cells.yaml)')
    ap.add_argument('--dry-run', action='store_true', help='print the runs and their launch files, start nothing')
    ap.add_argument('--print-every', type=float, default=30.0, help='seconds between progress tables (default 30)')
    sl = ap.add_argument_group('Slurm (--backend slurm; each also a key of the spec\'s slurm: mapping, which '
                               'the command line overrides)')
    sl.add_argument('--status', metavar='DIR', help='the runs of the Slurm sweep in DIR: state, job, last line')
    sl.add_argument('--cancel', metavar='DIR', help='scancel the queued and running runs of the Slurm sweep in DIR')
    sl.add_argument('--run', metavar='TASK/MODE/seed_N', help='with --cancel: only this run')
    sl.add_argument('--wait', action='store_true', help='after submitting, wait for the runs and print the report')
    sl.add_argument('--partition', help='sbatch --partition')
    sl.add_argument('--time', help='sbatch --time, per run (default 04:00:00; a run stopped by it resumes in '
                    'the next submission)')
    sl.add_argument('--cpus-per-task', type=int, help='sbatch --cpus-per-task (default 2: one run)')
    sl.add_argument('--mem', help='sbatch --mem (default 4G)')
    sl.add_argument('--account', help='sbatch --account')
    sl.add_argument('--qos', help='sbatch --qos')
    sl.add_argument('--max-running', type=int, help='at most this many runs at a time (--array=...%%N)')
    sl.add_argument('--sbatch', action='append', metavar='OPTION', help='an extra #SBATCH line, e.g. '
                    '"--gres=gpu:0" (repeatable)')
    sl.add_argument('--prologue', action='append', metavar='LINE', help='a shell line each array task runs first, '
                    'e.g. "module load ros" (repeatable)')
    a = ap.parse_args(argv)
    if a.report:
        if not os.path.isdir(a.report):
            fail('--report: no directory %s' % a.report)
        root = os.path.abspath(a.report)
        cells_file = a.cells or os.path.join(root, 'cells.yaml')
        cells = None
        if a.cells or os.path.isfile(cells_file):
            data = rd.load_yaml(cells_file) if os.path.isfile(cells_file) else None
            if not isinstance(data, list):
                fail('--cells %s: expected a list of cells (cell, runs)' % cells_file)
            cells = (cells_file, data)
        print(report(root, cells=cells))
        return 0
    if a.status or a.cancel:
        d = a.status or a.cancel
        if not os.path.isdir(d):
            fail('%s: no directory %s' % ('--status' if a.status else '--cancel', d))
        if not os.path.isfile(os.path.join(d, '.sweep', 'slurm', 'sweep.yaml')):
            fail('%s is not a Slurm sweep folder: --status and --cancel are for `--backend slurm`; a ROS-machine '
                 'sweep shows its progress on the head\'s console and stops with Ctrl-C' % d)
        return slurm_sweep(a)
    if a.run:
        ap.error('--run goes with --cancel DIR')
    if not a.spec or not a.out:
        ap.error('--spec and --out are required (or --report DIR, --status DIR, --cancel DIR)')
    if a.backend == 'slurm':
        if a.machines or a.dry_run:
            ap.error('--machines and --dry-run are for the ROS backend; with --backend slurm, Slurm places the runs')
        return slurm_sweep(a)
    if a.wait or any(v not in (None, []) for v in slurm_cli(a).values()):
        ap.error('--wait and the Slurm options go with --backend slurm')
    sweep = Sweep(a.spec, a.machines, a.out, print_every=a.print_every)
    if a.dry_run:
        for i, r in enumerate(sweep.runs):
            m = sweep.machines[i % len(sweep.machines)]
            print('# %s on %s\n%s' % (r['run'], m['name'], launch_xml(r, m, '/treward_sweep')))
        return 0
    return sweep.run()


if __name__ == '__main__':
    try:
        sys.exit(main(sys.argv[1:]))
    except rd.RunDirError as e:  # a malformed file of a run directory, named
        fail(str(e))
