#!/usr/bin/env python3
"""Counts a CTest JUnit report's passes, skips and failures apart, and says why each test skipped.

CTest's own headline ("100% tests passed") counts a skipped test as passed; this line does not.
usage: ctest_summary.py JUNIT.xml
"""
import collections
import re
import sys
import xml.etree.ElementTree as ET


def skip_reason(output):
    # GoogleTest prints "file:line: Skipped" then the message; the shell tests print "SKIPPED: message".
    lines = output.splitlines()
    for i, line in enumerate(lines):
        if line.endswith(": Skipped") and i + 1 < len(lines):
            return lines[i + 1].strip()
        if line.startswith("SKIPPED: "):
            return line[len("SKIPPED: "):].strip()
    return "no reason given"


def main():
    root = ET.parse(sys.argv[1]).getroot()
    counts = collections.Counter()
    reasons = collections.Counter()
    for case in root.iter("testcase"):
        output = case.findtext("system-out") or ""
        if case.find("failure") is not None or case.get("status") == "fail":
            counts["failed"] += 1
        elif case.find("skipped") is not None or case.get("status") == "notrun" or re.search(
                r"^\[  SKIPPED \]", output, re.M):
            counts["skipped"] += 1
            reasons[skip_reason(output)] += 1
        else:
            counts["passed"] += 1
    print(f"tests: {counts['passed']} passed, {counts['skipped']} skipped, {counts['failed']} failed")
    for reason, n in reasons.most_common():
        print(f"  skipped {n}: {reason}")


if __name__ == "__main__":
    main()
