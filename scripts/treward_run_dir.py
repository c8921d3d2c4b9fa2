"""The run directory of a treward run, for the Python scripts: the file names of
`learn::run_files` (include/treward/learn/run_dir.h) and one reader of each file they read. The
formats are those of the C++ writers (src/learn/run_dir.cpp, src/io/; docs/architecture.md, "Run
directories").

Plain Python 3 and PyYAML, no ROS. A script in scripts/ imports it from its own folder (catkin
installs the scripts side by side). Every reader raises RunDirError, naming the file and, where it
is one, the field, when a file is missing (and required), unreadable or malformed.
"""
import csv
import os
import re

import yaml

# learn::run_files, one to one: its kName is NAME here (test/python/test_run_dir_py.py checks).
REWARD = 'reward.yaml'
METRICS = 'metrics.csv'
FEATURE_EXPECTATIONS = 'feature_expectations.csv'
POLICY = 'policy.bin'
KEPT = 'kept.yaml'
POLICY_LAST = 'policy_last.bin'
LAST_EVALUATION = 'last_evaluation.yaml'
INPUTS = 'inputs.yaml'
SETTINGS = 'settings.yaml'
SELECTION = 'selection.yaml'
INDUCTION = 'induction.yaml'
STATUS = 'status.yaml'
PROGRESS = 'progress.yaml'
CHECKPOINT = 'checkpoint'
CHECKPOINT_STATE = 'checkpoint/state.yaml'
DISCRIMINATOR = 'discriminator.bin'
DISCRIMINATOR_YAML = 'discriminator.yaml'
DISCRIMINATOR_CSV = 'discriminator.csv'
ROBOT_DESCRIPTION = 'robot_description.urdf'
DEMOS = 'demos.yaml'
EVALUATION = 'evaluation.yaml'

# run_files::rewardIter's name and isEvaluation's pattern
REWARD_ITER_FORMAT = 'reward_iter_%03d.yaml'
EVALUATION_PATTERN = r'evaluation.*\.yaml'

# the fields of learn::RunStatus and their types (readRunStatus); status.yaml may hold more
STATUS_FIELDS = {'state': str, 'message': str, 'completed_iterations': int, 'iterations': int, 'run_id': str,
                 'verdict': str, 'verdict_summary': str}


class RunDirError(ValueError):
    """A file of a run directory that is missing, unreadable or malformed; the message names it."""


def reward_iter(i):
    """"reward_iter_007.yaml": IRL's reward after iteration @p i."""
    return REWARD_ITER_FORMAT % i


def is_evaluation(name):
    """True for "evaluation.yaml", "evaluation_paper.yaml", ...: a `treward evaluate --out` file."""
    return re.fullmatch(EVALUATION_PATTERN, name) is not None


def load_yaml(path):
    """The YAML document in @p path (None for an empty file)."""
    try:
        with open(path) as f:
            return yaml.safe_load(f)
    except OSError as e:
        raise RunDirError('%s: %s' % (path, e.strerror)) from None
    except yaml.YAMLError as e:
        raise RunDirError('%s: not YAML: %s' % (path, e)) from None


def load_mapping(path, missing_ok=False):
    """The mapping in the YAML file @p path: {} for an empty file, and with @p missing_ok for a
    missing one."""
    if missing_ok and not os.path.exists(path):
        return {}
    data = load_yaml(path)
    if data is None:
        return {}
    if not isinstance(data, dict):
        raise RunDirError('%s: expected a mapping' % path)
    return data


def read(run_dir, name):
    """The mapping of the YAML run file @p name (SETTINGS, SELECTION, INDUCTION, REWARD, PROGRESS,
    CHECKPOINT_STATE, DISCRIMINATOR_YAML, ...) of @p run_dir; {} when the run has no such file."""
    return load_mapping(os.path.join(run_dir, name), missing_ok=True)


def status(run_dir):
    """status.yaml of @p run_dir (learn::writeRunStatus; the Slurm array task of `treward sweep` adds
    its job, exit code and log): the mapping, its STATUS_FIELDS of their types and `state` among
    them; {} when the run has none."""
    path = os.path.join(run_dir, STATUS)
    if not os.path.exists(path):
        return {}
    s = load_mapping(path)
    if 'state' not in s:
        raise RunDirError('%s: malformed run status: state: missing' % path)
    for key, kind in STATUS_FIELDS.items():
        if key in s and (not isinstance(s[key], kind) or isinstance(s[key], bool)):
            raise RunDirError('%s: malformed run status: %s: expected %s, not %r' % (
                path, key, 'an integer' if kind is int else 'a string', s[key]))
    return s


def number(cell):
    """A CSV cell as an int or a float where it reads as one, else the cell itself."""
    if not isinstance(cell, str):
        return cell  # None: a short row's missing cell
    if re.fullmatch(r'[-+]?[0-9]+', cell):
        return int(cell)
    try:
        return float(cell)
    except ValueError:
        return cell


def read_csv(path, missing_ok=False):
    """The rows of the CSV file @p path (a header line, then one row per line: metrics.csv,
    learning_curve.csv), each a dict of the header's columns, the numbers as numbers; [] with
    @p missing_ok when there is no such file."""
    if missing_ok and not os.path.exists(path):
        return []
    try:
        with open(path, newline='') as f:
            return [{k: number(v) for k, v in r.items()} for r in csv.DictReader(f)]
    except OSError as e:
        raise RunDirError('%s: %s' % (path, e.strerror)) from None
    except csv.Error as e:
        raise RunDirError('%s: not CSV: %s' % (path, e)) from None


def write_text_atomic(path, text):
    """Write @p text to @p path through a temporary file beside it and a rename."""
    tmp = path + '.tmp'
    with open(tmp, 'w') as f:
        f.write(text)
    os.replace(tmp, path)


def metrics(run_dir, missing_ok=False):
    """metrics.csv of @p run_dir: one row per iteration (read_csv)."""
    return read_csv(os.path.join(run_dir, METRICS), missing_ok)


def evaluation_files(run_dir):
    """The names of the evaluation files of @p run_dir (evaluation.yaml, evaluation_paper.yaml,
    ...), sorted."""
    return sorted(f for f in os.listdir(run_dir) if is_evaluation(f))


def read_evaluation(path):
    """The mapping of the `treward evaluate --out` file @p path."""
    return load_mapping(path)


def demos(run_dir, evaluation=EVALUATION):
    """The bags @p run_dir learned from: demos.yaml's `bag` and, for a robot of one's own,
    `non_expert_bag` (learn::writeRunDemos); {} when the run records none."""
    path = os.path.join(run_dir, DEMOS)
    if os.path.exists(path):
        d = load_mapping(path)
        for key, value in (('bag', d.get('bag')), ('non_expert_bag', d.get('non_expert_bag', ''))):
            if not isinstance(value, str):
                raise RunDirError('%s: %s: expected a path, not %r' % (path, key, value))
        return {k: d[k] for k in ('bag', 'non_expert_bag') if k in d}
    # A run from before demos.yaml (every run under docs/results: none has one) names its bag only
    # in the command line at the top of its evaluation file @p evaluation (`# treward evaluate ...
    # --bag B`); this is the one reader of that line.
    try:
        with open(os.path.join(run_dir, evaluation)) as f:
            first = f.readline()
    except OSError:
        return {}
    m = re.search(r'--bag (\S+)', first)
    return {'bag': m.group(1)} if m else {}


def find_runs(root):
    """The run directories under @p root (the folders holding an evaluation.yaml), sorted."""
    runs = []
    for base, dirs, files in os.walk(root):
        dirs.sort()
        if EVALUATION in files:
            runs.append(base)
    return sorted(runs)
