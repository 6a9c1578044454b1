#!/usr/bin/env python3
"""The options lightlab-render accepts, read from its sources rather than from --help: the settings
schema's `.cli("--flag", ...)` rows (render/settings/settings_schema.cpp) and the options and flags
app/render_main.cpp adds itself. Then checks that --help documents each one (a line of its own that
starts with it) and that the CLI tests exercise each one (it appears in a test under tests/cli or
tests/export), so an option added without help or without a test fails here.
usage: options_from_source.py LIGHTLAB_RENDER SOURCE_DIR"""
import os
import re
import subprocess
import sys

render, source = sys.argv[1:3]


def read(*parts):
    with open(os.path.join(source, *parts)) as f:
        return f.read()


schema = re.findall(r'\.cli\(\s*"(--[\w-]+)"', read("render", "settings", "settings_schema.cpp"))
main = read("app", "render_main.cpp")
own = re.findall(r'add_(?:option|flag)\(\s*"([^"]+)"', main)
own += re.findall(r'set_version_flag\(\s*"([^"]+)"', main)
hidden = set(re.findall(r'add_option\(\s*"([^"]+)"[^;]*->group\(""\)', main, re.S))
options = []
for names in own:
    spellings = names.split(",")
    if any(n.startswith("--") for n in spellings):
        options.append((spellings, names in hidden))
options += [([f], False) for f in schema]
failures = 0
if len(schema) < 25 or len(options) < 35:
    print("FAIL only %d schema flags and %d options found: has the source's form changed?" % (len(schema), len(options)))
    failures += 1

help_text = subprocess.run([render, "--help"], capture_output=True, text=True).stdout
help_flags = set()
for line in help_text.splitlines():
    m = re.match(r"\s+((?:-\w,)?--[\w-]+)", line)
    if m:
        help_flags.update(n for n in m.group(1).split(",") if n.startswith("--"))
tests = ""
for folder in ("cli", "export"):
    for root, _, files in os.walk(os.path.join(source, "tests", folder)):
        for name in files:
            if name != os.path.basename(__file__) and name.endswith((".sh", ".py", ".mjs")):
                with open(os.path.join(root, name)) as f:
                    tests += f.read()
for spellings, is_hidden in options:
    flag = [n for n in spellings if n.startswith("--")][0]
    documented = flag in help_flags
    if documented == is_hidden:
        print("FAIL %s %s in --help" % (flag, "is listed" if is_hidden else "is not documented"))
        failures += 1
    if not any(re.search(r"(?<![\w-])%s(?![\w-])" % re.escape(n), tests) for n in spellings):
        print("FAIL %s is used by no test under tests/cli or tests/export" % flag)
        failures += 1
print("%d options from the sources (%d schema rows), %d documented in --help; %d failures"
      % (len(options), len(schema), len(help_flags), failures))
sys.exit(1 if failures else 0)
