#!/usr/bin/env python3
"""tests/ctest_summary.py on JUnit reports written by CTest itself: small projects configured and run here
with tests that pass, fail, skip by exit code 77 and by GoogleTest's "[  SKIPPED ]", cannot start
(missing executable, missing required file) or are disabled, and one with no test at all (what a tree
configured with LIGHTLAB_BUILD_TESTS=OFF gives). Each report's counts and the stage's exit status are the
ones the project's tests are known to give.
usage: ctest_summary_test.py CMAKE CTEST WORK_DIR
"""
import os
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
SUMMARY = os.path.join(HERE, "ctest_summary.py")

TESTS = {
    "pass": 'add_test(NAME pass COMMAND true)',
    "fail": 'add_test(NAME fail COMMAND false)',
    "skip77": 'add_test(NAME skip77 COMMAND sh -c "echo SKIPPED: no corpus here; exit 77")\n'
              'set_tests_properties(skip77 PROPERTIES SKIP_RETURN_CODE 77)',
    "gtest_skip": 'add_test(NAME gtest_skip COMMAND sh -c "printf \'x.cpp:3: Skipped\\nno GPU\\n'
                  '[  SKIPPED ] A.B\\n\'")\n'
                  'set_tests_properties(gtest_skip PROPERTIES SKIP_REGULAR_EXPRESSION "\\\\[  SKIPPED \\\\]")',
    "missing": 'add_test(NAME missing COMMAND /nonexistent/lightlab_test)',
    "required": 'add_test(NAME required COMMAND true)\n'
                'set_tests_properties(required PROPERTIES REQUIRED_FILES /nonexistent/fixture.gltf)',
    "disabled": 'add_test(NAME disabled COMMAND true)\nset_tests_properties(disabled PROPERTIES DISABLED TRUE)',
}


def junit(cmake, ctest, work, name, tests):
    """The JUnit report CTest writes for a project holding `tests` (keys of TESTS)."""
    src, build = os.path.join(work, name), os.path.join(work, name, "build")
    shutil.rmtree(src, ignore_errors=True)
    os.makedirs(src)
    with open(os.path.join(src, "CMakeLists.txt"), "w") as f:
        f.write("cmake_minimum_required(VERSION 3.18)\nproject(summary NONE)\n")
        if tests is not None:  # None: testing never enabled, as with LIGHTLAB_BUILD_TESTS=OFF
            f.write("enable_testing()\n" + "\n".join(TESTS[t] for t in tests) + "\n")
    subprocess.run([cmake, "-S", src, "-B", build], check=True, stdout=subprocess.DEVNULL)
    subprocess.run([ctest, "--test-dir", build, "--output-junit", "ctest.xml"], stdout=subprocess.DEVNULL,
                   stderr=subprocess.DEVNULL)
    return os.path.join(build, "ctest.xml")


def summary(path):
    p = subprocess.run([sys.executable, SUMMARY, path], capture_output=True, text=True)
    return p.returncode, p.stdout


def main():
    cmake, ctest, work = sys.argv[1:4]
    os.makedirs(work, exist_ok=True)
    # (project, its tests, the exit status, the counts line, lines the output must hold)
    cases = [
        ("passing", ["pass", "skip77", "gtest_skip"], 0,
         "tests: 1 passed, 0 failed, 2 skipped, 0 not run", ["  skipped 1: no corpus here", "  skipped 1: no GPU"]),
        ("no_tests", None, 1, "tests: 0 passed, 0 failed, 0 skipped, 0 not run", ["no test passed"]),
        ("empty", [], 1, "tests: 0 passed, 0 failed, 0 skipped, 0 not run", ["no test passed"]),
        ("only_skips", ["skip77"], 1, "tests: 0 passed, 0 failed, 1 skipped, 0 not run", ["no test passed"]),
        ("missing_executable", ["pass", "missing"], 1, "tests: 1 passed, 0 failed, 0 skipped, 1 not run",
         ["  not run 1: Unable to find executable", "  not run: missing", "tests: FAIL: 1 not run"]),
        ("missing_file", ["pass", "required"], 1, "tests: 1 passed, 0 failed, 0 skipped, 1 not run",
         ["  not run 1: Required Files Missing"]),
        ("disabled", ["pass", "disabled"], 1, "tests: 1 passed, 0 failed, 0 skipped, 1 not run",
         ["  not run 1: disabled"]),
        ("failing", ["pass", "fail"], 1, "tests: 1 passed, 1 failed, 0 skipped, 0 not run",
         ["tests: FAIL: 1 failed"]),
    ]
    wrong = []
    for name, tests, status, counts, lines in cases:
        rc, out = summary(junit(cmake, ctest, work, name, tests))
        got = out.splitlines()
        if rc != status or not got or got[0] != counts or any(line not in out for line in lines):
            wrong.append(f"{name}: exit {rc} (want {status}), output:\n{out}  want first line: {counts}, "
                         f"and {lines}")
    rc, out = summary(os.path.join(work, "no_such_report.xml"))
    if rc != 1 or "no report" not in out:
        wrong.append(f"a missing report: exit {rc}, output: {out}")
    for w in wrong:
        print("FAIL " + w)
    print(f"ctest_summary: {len(cases) + 1 - len(wrong)} passed, {len(wrong)} failed")
    return 1 if wrong else 0


if __name__ == "__main__":
    sys.exit(main())
