#!/usr/bin/env python3
"""Install treward and use the install as a user would (run by `catkin_make run_tests`).

1. install:    `cmake --install` of the workspace build into its configured install prefix
               (catkin's install space; the generated CMake config and setup files name that
               prefix, so it cannot be moved to a temporary one), then check the files a user
               needs are there.
2. downstream: configure, build and run test/downstream (a catkin package that only does
               find_package(catkin REQUIRED COMPONENTS treward)) in a fresh environment made
               from the install's setup.bash, so neither the devel space nor the source tree
               can stand in for the install.
3. lookup:     the installed `treward` tool finds config, models, profiles and policies in the
               install, ahead of the source tree it was built from (which still exists and is
               compiled in): through the ROS package path, and with no ROS environment at all
               (the install beside the libraries), and from a copy of the install elsewhere;
               TREWARD_PACKAGE_DIR overrides them. `roslaunch treward learn.launch` resolves the
               installed node and configs, and a short `treward box --task hopper` run loads
               the installed MuJoCo model.

Each step is one JUnit test case in the --xml file; a failed step fails the test (nothing is
skipped: a step that cannot run because an earlier one failed is reported as failed).
"""
import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
import xml.etree.ElementTree as ET


class StepFailed(Exception):
    pass


def run(cmd, env=None, cwd=None, timeout=600):
    """Run @p cmd (list, or str for bash -c); return stdout+stderr; raise StepFailed on rc != 0."""
    if isinstance(cmd, str):
        cmd = ["/bin/bash", "-c", cmd]
    p = subprocess.run(cmd, env=env, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       universal_newlines=True, timeout=timeout)
    if p.returncode != 0:
        raise StepFailed("command failed (rc %d): %s\n%s" % (p.returncode, " ".join(cmd), p.stdout[-6000:]))
    return p.stdout


def cache_value(build, key):
    cache = os.path.join(build, "CMakeCache.txt")
    if not os.path.isfile(cache):
        raise StepFailed("no %s: is --build the catkin build directory?" % cache)
    with open(cache) as f:
        for line in f:
            m = re.match(r"^%s:[A-Z]+=(.*)$" % re.escape(key), line.strip())
            if m:
                return m.group(1)
    raise StepFailed("%s not in %s/CMakeCache.txt: is --build the catkin build directory?" % (key, build))


def clean_env(extra=None):
    """An environment with no ROS, catkin or treward variables: PATH with /usr/bin first."""
    env = {"PATH": "/usr/bin:/bin", "HOME": os.environ.get("HOME", "/tmp"), "LANG": "C.UTF-8"}
    for k in ("TMPDIR", "ROS_HOME"):
        if k in os.environ:
            env[k] = os.environ[k]
    env.update(extra or {})
    return env


def installed_env(prefix, extra=None):
    """clean_env() plus what the install's setup.bash sets (and nothing of the devel space)."""
    out = run("source '%s/setup.bash' && env -0" % prefix, env=clean_env(extra))
    env = dict(kv.split("=", 1) for kv in out.split("\0") if "=" in kv)
    return env


class InstallTest:
    def __init__(self, args):
        self.source = os.path.realpath(args.source)
        self.build = os.path.realpath(args.build)
        self.setup_error = None
        try:
            self.prefix = cache_value(self.build, "CMAKE_INSTALL_PREFIX")
        except StepFailed as e:
            self.setup_error, self.prefix = e, "/nonexistent"
        self.share = os.path.join(self.prefix, "share", "treward")
        self.tmp = tempfile.mkdtemp(prefix="treward_install_test_")
        self.keep = args.keep
        self.workspace = os.path.dirname(self.build)

    # -- 1 ---------------------------------------------------------------------------------
    def step_install(self):
        if self.setup_error:
            raise self.setup_error
        prefix = os.path.realpath(self.prefix) + os.sep
        if prefix.startswith(self.source + os.sep):
            raise StepFailed(
                "CMAKE_INSTALL_PREFIX=%s lies inside the package directory %s: rosrun and roslaunch "
                "would find every installed executable and launch file a second time and refuse the "
                "other tests' `rosrun treward ...` as ambiguous. Configure a prefix outside it "
                "(./scripts/setup does)." % (self.prefix, self.source))
        ours = prefix.startswith(os.path.realpath(self.workspace) + os.sep) or \
            os.path.isfile(os.path.join(self.prefix, ".treward-setup-prefix"))
        if not ours and not os.environ.get("TREWARD_INSTALL_TEST_ANY_PREFIX"):
            raise StepFailed(
                "CMAKE_INSTALL_PREFIX=%s is neither in the workspace %s nor the install space "
                "./scripts/setup made; this test installs into the configured prefix and does so only "
                "into a prefix of the build's own. Configure with the default prefix (catkin_make), or "
                "set TREWARD_INSTALL_TEST_ANY_PREFIX=1 to install there anyway." % (self.prefix, self.workspace))
        out = run(["cmake", "--install", self.build])
        need = [
            "setup.bash",
            "lib/libtreward_core.so", "lib/libtreward_io.so", "lib/libtreward_rl.so", "lib/libtreward_sim.so",
            "lib/libtreward_learn.so", "lib/libtreward_ros.so",
            "lib/treward/treward", "lib/treward/sim", "lib/treward/reward_server",
            "lib/treward/irl_learner", "lib/treward/feature_selector", "lib/treward/demo_replayer",
            "lib/treward/reward_listener.py", "lib/treward/plot_results.py",
            "include/treward/core/reward_model.h", "include/treward/sim/model.h",
            "include/treward/ros/conversions.h", "include/treward/io/package_paths.h",
            "include/treward/RewardModel.h", "include/treward/SelectFeatures.h",
            "share/treward/package.xml",
            "share/treward/cmake/trewardConfig.cmake", "share/treward/cmake/treward-extras.cmake",
            "share/treward/launch/learn.launch",
            "share/treward/config/tasks/hopper.yaml", "share/treward/config/profiles/quick.yaml",
            "share/treward/config/examples/half_cheetah_reward.yaml",
            "share/treward/models/hopper.xml", "share/treward/data/policies/hopper_expert.bin",
            "share/treward/msg/RewardModel.msg", "share/treward/srv/AmendWeights.srv",
        ]
        missing = [n for n in need if not os.path.exists(os.path.join(self.prefix, n))]
        if not any(os.path.isfile(os.path.join(self.prefix, "share/treward/rviz", f))
                   for f in os.listdir(os.path.join(self.source, "rviz"))):
            missing.append("share/treward/rviz/*")
        pydirs = [d for d in ("lib/python3/dist-packages/treward/msg", "lib/python3.11/dist-packages/treward/msg")
                  if os.path.isdir(os.path.join(self.prefix, d))]
        if not pydirs:
            missing.append("lib/python3*/dist-packages/treward/msg (generated Python messages)")
        if missing:
            raise StepFailed("not installed under %s:\n  %s\n(cmake --install output:)\n%s"
                             % (self.prefix, "\n  ".join(missing), out[-3000:]))
        for exe in ("lib/treward/treward", "lib/treward/reward_listener.py"):
            if not os.access(os.path.join(self.prefix, exe), os.X_OK):
                raise StepFailed("%s/%s is not executable" % (self.prefix, exe))
        return "installed into %s" % self.prefix

    # -- 2 ---------------------------------------------------------------------------------
    def step_downstream(self):
        env = installed_env(self.prefix)
        banned = [os.path.join(self.workspace, "devel"), os.path.join(self.workspace, "src"), self.source]
        for var in ("CMAKE_PREFIX_PATH", "LD_LIBRARY_PATH", "ROS_PACKAGE_PATH", "PKG_CONFIG_PATH"):
            for entry in env.get(var, "").split(":"):
                real = os.path.realpath(entry) + os.sep
                if entry and any(real.startswith(os.path.realpath(b) + os.sep) for b in banned):
                    raise StepFailed("%s from the install's setup.bash contains %s (the devel space or "
                                     "source tree); the test would not test the install" % (var, entry))
        src = os.path.join(self.tmp, "downstream")
        shutil.copytree(os.path.join(self.source, "test", "downstream"), src)
        bld = os.path.join(self.tmp, "downstream_build")
        conf = run(["cmake", "-S", src, "-B", bld, "-DCMAKE_BUILD_TYPE=Release",
                    "-DCATKIN_DEVEL_PREFIX=%s" % os.path.join(self.tmp, "downstream_devel")], env=env)
        m = re.search(r"treward_DIR: (\S+)", conf)
        if not m or not os.path.realpath(m.group(1)).startswith(os.path.realpath(self.share)):
            raise StepFailed("the downstream package found treward at %s, not in the install %s\n%s"
                             % (m.group(1) if m else "(unknown)", self.share, conf[-3000:]))
        opts = re.search(r"treward_COMPILE_OPTIONS: (.*)", conf).group(1).strip()
        run(["cmake", "--build", bld, "--", "-j1"], env=env, timeout=900)
        exe = os.path.join(self.tmp, "downstream_devel", "lib", "treward_downstream_test", "use_treward")
        if not os.path.isfile(exe):
            raise StepFailed("the downstream build made no %s" % exe)
        ldd = run(["ldd", exe], env=env)
        for lib in ("libtreward_core.so", "libtreward_ros.so"):
            line = next((l for l in ldd.splitlines() if lib in l), "")
            if os.path.join(self.prefix, "lib") not in line:
                raise StepFailed("%s resolves %s outside the install: %r\n%s" % (exe, lib, line, ldd))
        out = run([exe], env=env)
        expect = ["reward 2.500000", "batch 2.500000 -2.000000", "message terms 2 task downstream",
                  "roundtrip 2.500000", "expression "]
        wrong = [e for e in expect if e not in out]
        if wrong:
            raise StepFailed("use_treward printed:\n%s\nmissing: %s" % (out, wrong))
        avx2 = "avx2 1" in out
        if "-mavx2" in opts and not avx2:
            raise StepFailed("treward was built with %s but the downstream code was compiled without "
                             "AVX2: the exported flags did not arrive\n%s" % (opts, out))
        if "-march=native" not in opts and "-mavx2" not in opts and avx2:
            raise StepFailed("treward was built without AVX2 but the downstream code has it\n%s" % out)
        return "treward flags %r; use_treward output:\n%s" % (opts, out)

    # -- 3 ---------------------------------------------------------------------------------
    def _paths(self, env, prefix):
        out = run([os.path.join(prefix, "lib", "treward", "treward"), "paths", "--task", "hopper"], env=env)
        first = re.search(r"package directories:\n  (\S+)", out)
        files = dict(re.findall(r"^(task config|model|expert policy|profile quick): (\S+)$", out, re.M))
        return out, (first.group(1) if first else ""), files

    def _check_in(self, root, env, what, prefix=None):
        """`treward paths --task hopper` of the tool in @p prefix (default: the install) must
        put @p root first and resolve every file under it."""
        out, first, files = self._paths(env, prefix or self.prefix)
        if os.path.realpath(first) != os.path.realpath(root):
            raise StepFailed("%s: the first package directory is %r, expected %s\n%s" % (what, first, root, out))
        for key in ("task config", "model", "expert policy", "profile quick"):
            f = files.get(key, "")
            if not os.path.realpath(f).startswith(os.path.realpath(root) + os.sep):
                raise StepFailed("%s: %s is %r, not under %s\n%s" % (what, key, f, root, out))
        return out

    def step_lookup(self):
        report = []
        env = installed_env(self.prefix)
        rospack = run(["rospack", "find", "treward"], env=env).strip()
        if os.path.realpath(rospack) != os.path.realpath(self.share):
            raise StepFailed("rospack find treward = %s in the installed environment, expected %s" % (rospack, self.share))
        report.append("installed environment:\n" + self._check_in(self.share, env, "installed environment"))
        # roslaunch resolves the installed launch file, node and config (no roscore needed).
        bag = os.path.join(self.share, "data", "half_cheetah_demo.bag")
        node = run(["roslaunch", "--args", "irl_learner", "treward", "learn.launch", "bag:=" + bag], env=env).strip()
        params = run(["roslaunch", "--dump-params", "treward", "learn.launch", "bag:=" + bag], env=env)
        # The profile goes to irl_learner as its name, which the node resolves with the same
        # package lookup as `treward paths` ("profile quick", checked under the install above).
        want = [os.path.join(self.prefix, "lib", "treward", "irl_learner"),
                os.path.join(self.share, "config", "tasks", "half_cheetah.yaml"),
                "/irl_learner/profile: quick"]
        if want[0] not in node or any(w not in params for w in want[1:]):
            raise StepFailed("roslaunch treward learn.launch does not use the install (%s):\n%s\n%s" % (want, node, params))
        report.append("roslaunch treward learn.launch: %s, %s, %s" % tuple(want))
        # No ROS environment at all: only the library path (the install beside the libraries).
        bare = clean_env({"LD_LIBRARY_PATH": os.path.join(self.prefix, "lib")})
        report.append("no ROS environment:\n" + self._check_in(self.share, bare, "no ROS environment"))
        # The install copied elsewhere (libraries, tool, share/treward) still finds its own files:
        # the lookup follows the library, not a compiled-in path.
        moved = os.path.join(self.tmp, "moved")
        shutil.copytree(os.path.join(self.prefix, "lib"), os.path.join(moved, "lib"), symlinks=True,
                        ignore=shutil.ignore_patterns("python*", "pkgconfig"))
        shutil.copytree(self.share, os.path.join(moved, "share", "treward"), symlinks=True)
        moved_env = clean_env({"LD_LIBRARY_PATH": os.path.join(moved, "lib")})
        self._check_in(os.path.join(moved, "share", "treward"), moved_env, "install copied to %s" % moved, moved)
        report.append("install copied to %s: ok" % moved)
        # An explicit override wins over the install.
        override = dict(env, TREWARD_PACKAGE_DIR=self.source)
        self._check_in(self.source, override, "TREWARD_PACKAGE_DIR=%s" % self.source)
        out = run([os.path.join(self.prefix, "lib", "treward", "treward"), "box", "--task", "hopper",
                   "--episodes", "1"], env=bare)
        if "box:" not in out or "low:" not in out:
            raise StepFailed("treward box --task hopper from the install printed:\n%s" % out)
        report.append("treward box --task hopper --episodes 1 (no ROS environment): ok")
        return "\n".join(report)

    def step_python_messages(self):
        """The installed Python messages and services import and work in the installed
        environment, from the install (not the devel space or the source tree)."""
        env = installed_env(self.prefix)
        code = ("import os, sys, io\n"
                "import treward.msg, treward.srv\n"
                "m = treward.msg.RewardModel(revision=3, run_id='r', state_names=['x'],\n"
                "    terms=[treward.msg.Monomial(index=[0], power=[1], weight=1.5, expr='x')])\n"
                "b = io.BytesIO(); m.serialize(b)\n"
                "n = treward.msg.RewardModel(); n.deserialize(b.getvalue())\n"
                "assert n.revision == 3 and n.run_id == 'r' and n.terms[0].weight == 1.5, n\n"
                "treward.srv.AbortRunRequest(source='s', reason='r'); treward.srv.GetRewardModelResponse()\n"
                "print(os.path.realpath(treward.msg.__file__)); print(os.path.realpath(treward.srv.__file__))\n")
        out = run(["python3", "-c", code], env=env)
        files = [line for line in out.splitlines() if line.strip()]
        prefix = os.path.realpath(self.prefix)
        if len(files) != 2 or not all(f.startswith(prefix + os.sep) for f in files):
            raise StepFailed("treward.msg / treward.srv were not imported from the install %s:\n%s" % (prefix, out))
        return "import treward.msg, treward.srv from the install: RewardModel round trip ok (%s)" % files[0]

    def run_all(self, xml_path):
        cases = []
        failed_before = None
        for name in ("install", "downstream", "lookup", "python_messages"):
            t0 = time.time()
            if failed_before:
                ok, text = False, "not run: step '%s' failed" % failed_before
            else:
                try:
                    ok, text = True, getattr(self, "step_" + name)()
                except StepFailed as e:
                    ok, text = False, str(e)
                except Exception as e:  # a bug in the test itself must fail it too
                    ok, text = False, "%s: %s" % (type(e).__name__, e)
            dt = time.time() - t0
            print("[%s] %s (%.1f s)\n%s\n" % ("ok" if ok else "FAILED", name, dt, text), flush=True)
            cases.append((name, ok, text, dt))
            if not ok and not failed_before:
                failed_before = name
        suite = ET.Element("testsuite", name="treward_install", tests=str(len(cases)),
                           failures=str(sum(not c[1] for c in cases)), errors="0",
                           time="%.3f" % sum(c[3] for c in cases))
        for name, ok, text, dt in cases:
            tc = ET.SubElement(suite, "testcase", classname="treward_install", name=name, time="%.3f" % dt)
            if ok:
                ET.SubElement(tc, "system-out").text = text
            else:
                ET.SubElement(tc, "failure", message=text.splitlines()[0] if text else "failed").text = text
        os.makedirs(os.path.dirname(os.path.abspath(xml_path)), exist_ok=True)
        ET.ElementTree(suite).write(xml_path, encoding="utf-8", xml_declaration=True)
        if not self.keep:
            shutil.rmtree(self.tmp, ignore_errors=True)
        else:
            print("kept %s" % self.tmp)
        return all(c[1] for c in cases)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--source", required=True, help="treward source directory")
    ap.add_argument("--build", required=True, help="the catkin workspace build directory")
    ap.add_argument("--xml", required=True, help="JUnit result file to write")
    ap.add_argument("--keep", action="store_true", help="keep the temporary downstream build")
    args = ap.parse_args()
    return 0 if InstallTest(args).run_all(args.xml) else 1


if __name__ == "__main__":
    sys.exit(main())
