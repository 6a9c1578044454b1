#!/usr/bin/env python3
"""Counts a CTest JUnit report's passes, skips, tests not run and failures apart, says why each test
skipped or did not run, and fails the stage unless it ran a test and every test ran.

CTest's own headline ("100% tests passed") counts a skipped test as passed, and its JUnit report marks a
test that could not start (executable missing, required files missing, a fixture's setup failed) "notrun"
with a <skipped> element, like a skip. Here:
  skipped   the test ran and said it skipped: SKIP_RETURN_CODE (the shell tests' exit 77) or
            SKIP_REGULAR_EXPRESSION (GoogleTest's "[  SKIPPED ]", GTEST_SKIP)
  not run   it never ran: any other "notrun", and "disabled"; a test that could not start is no skip
Exits 1 when a test failed, a test did not run, or no test passed (a tree configured without its tests
gives a report of 0 tests); 0 otherwise.
usage: ctest_summary.py JUNIT.xml
"""
import collections
import re
import sys
import xml.etree.ElementTree as ET

# The messages CTest gives a test that ran and skipped itself.
SKIP_MESSAGES = ("SKIP_RETURN_CODE", "SKIP_REGULAR_EXPRESSION")


def skip_reason(output):
    # GoogleTest prints "file:line: Skipped" then the message; the shell tests print "SKIPPED: message".
    lines = output.splitlines()
    for i, line in enumerate(lines):
        if line.endswith(": Skipped") and i + 1 < len(lines):
            return lines[i + 1].strip()
        if line.startswith("SKIPPED: "):
            return line[len("SKIPPED: "):].strip()
    return "no reason given"


def classify(case):
    """('passed' | 'skipped' | 'not run' | 'failed', reason or None) of one <testcase>."""
    status = case.get("status")
    output = case.findtext("system-out") or ""
    skipped = case.find("skipped")
    message = skipped.get("message", "") if skipped is not None else ""
    if case.find("failure") is not None or status == "fail":
        return "failed", None
    if status == "disabled":
        return "not run", "disabled"
    if status == "notrun" or skipped is not None:
        if message.startswith(SKIP_MESSAGES):
            return "skipped", skip_reason(output)
        first = output.strip().splitlines()[0] if output.strip() else "no reason given"
        return "not run", message or first
    if re.search(r"^\[  SKIPPED \]", output, re.M):
        return "skipped", skip_reason(output)
    return "passed", None


def summarize(path):
    """The summary lines of the report at `path` and the stage's exit status."""
    try:
        root = ET.parse(path).getroot()
    except (OSError, ET.ParseError) as e:
        return [f"tests: no report: {path}: {e}"], 1
    counts = collections.Counter()
    reasons = {"skipped": collections.Counter(), "not run": collections.Counter()}
    names = {"not run": [], "failed": []}
    for case in root.iter("testcase"):
        kind, reason = classify(case)
        counts[kind] += 1
        if kind in reasons:
            reasons[kind][reason] += 1
        if kind in names:
            names[kind].append(case.get("name", "?"))
    lines = [f"tests: {counts['passed']} passed, {counts['failed']} failed, {counts['skipped']} skipped, "
             f"{counts['not run']} not run"]
    for kind in ("skipped", "not run"):
        for reason, n in reasons[kind].most_common():
            lines.append(f"  {kind} {n}: {reason}")
    if names["not run"]:
        lines.append("  not run: " + ", ".join(names["not run"][:20]))
    if counts["passed"] == 0:
        lines.append("tests: FAIL: no test passed (were the tests configured? LIGHTLAB_BUILD_TESTS=ON)")
    elif counts["not run"] or counts["failed"]:
        lines.append("tests: FAIL: " + ", ".join(
            f"{counts[k]} {k}" for k in ("not run", "failed") if counts[k]))
    status = 0 if counts["passed"] > 0 and not counts["not run"] and not counts["failed"] else 1
    return lines, status


def main():
    if len(sys.argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    lines, status = summarize(sys.argv[1])
    print("\n".join(lines))
    return status


if __name__ == "__main__":
    sys.exit(main())
