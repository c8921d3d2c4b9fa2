"""The entry point of the Python tests that need no ROS graph (test/python/test_*.py): plain
unittest, run by rosunit so that catkin_test_results reads its JUnit file
(`--gtest_output=xml:FILE`, given by CMakeLists.txt). Without that option (run by hand:
`python3 test/python/test_runs_table.py`) the results go to the terminal only."""
import os
import sys
import unittest

XML = '--gtest_output=xml:'


def main(name, case):
    out = next((a[len(XML):] for a in sys.argv if a.startswith(XML)), None)
    if out is None:
        sys.exit(0 if unittest.main(argv=[sys.argv[0]], exit=False).result.wasSuccessful() else 1)
    os.makedirs(os.path.dirname(os.path.abspath(out)), exist_ok=True)
    import rosunit
    rosunit.unitrun('treward', name, case, sysargs=[sys.argv[0], XML + out])
