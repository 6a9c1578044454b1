#!/usr/bin/env python3
"""Puts each wrong implementation in tests/mutants/cases/ into LightLab and checks the suite kills it.

usage: run.py [--keep DIR] [FILTER...]

The current commit is exported (git archive) into a scratch folder, built once and its named tests run
once unmutated: they must pass, or nothing a mutant does could be told apart. Then, for each case, its
edits go in, the tree is rebuilt incrementally, its tests run, and the edits come out again. A case is
"killed" when a named test fails, "survived" when they all pass, "broken" when an edit no longer
applies, the mutant does not compile or its regexes select no test. The exit status is 1 unless every
case was killed. The format of a case is in README.md beside this script.
"""
import argparse
import json
import os
import pathlib
import shutil
import subprocess
import sys
import tempfile
import time

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parent.parent

CONFIGURE = {
    "release": ["-DCMAKE_BUILD_TYPE=Release"],
    "sanitize": ["-DCMAKE_BUILD_TYPE=Debug", "-DLIGHTLAB_SANITIZE=ON", "-DLIGHTLAB_BUILD_EDITOR=ON"],
}


class Broken(Exception):
    """A case that cannot say anything about the suite: its text moved or it does not build."""


def load_cases(filters):
    cases = []
    for path in sorted((HERE / "cases").glob("*.json")):
        if filters and not any(f in path.stem for f in filters):
            continue
        case = json.loads(path.read_text())
        for key in ("wrong", "edits", "tests"):
            if key not in case:
                sys.exit(f"run.py: {path}: missing '{key}'")
        case["name"] = path.stem
        case.setdefault("build", "release")
        if case["build"] not in CONFIGURE:
            sys.exit(f"run.py: {path}: build must be one of {sorted(CONFIGURE)}")
        cases.append(case)
    return cases


def export_tree(dest):
    dest.mkdir(parents=True, exist_ok=True)
    archive = subprocess.run(["git", "-C", str(ROOT), "archive", "HEAD"], check=True, capture_output=True)
    subprocess.run(["tar", "-x", "-C", str(dest)], input=archive.stdout, check=True)
    # The corpus is found beside the checkout by default; point the scratch tree at the real one.
    return ["-DLIGHTLAB_CORPUS_DIR=" + str((ROOT.parent / "shared" / "corpus").resolve())]


def configure(tree, kind, extra):
    build = tree / ("build-" + kind)
    if (build / "build.ninja").exists():
        return build
    launcher = []
    if shutil.which("ccache"):
        launcher = ["-DCMAKE_CXX_COMPILER_LAUNCHER=ccache", "-DCMAKE_C_COMPILER_LAUNCHER=ccache"]
        # Paths relative to a common base let the scratch tree share the checkout's cached objects.
        os.environ.setdefault("CCACHE_BASEDIR", os.path.commonpath([str(tree), str(ROOT)]))
    subprocess.run(["cmake", "-S", str(tree), "-B", str(build), "-G", "Ninja", "-DLIGHTLAB_BUILD_TESTS=ON",
                    *CONFIGURE[kind], *launcher, *extra], check=True, stdout=subprocess.DEVNULL)
    return build


def build_ok(build):
    result = subprocess.run(["cmake", "--build", str(build)], capture_output=True, text=True)
    return result.returncode == 0, result.stdout[-4000:] + result.stderr[-4000:]


def run_tests(build, regexes, log):
    """True when every selected test passed; Broken when the regexes select nothing."""
    env = dict(os.environ)
    env.setdefault("LSAN_OPTIONS", f"suppressions={ROOT}/tests/sanitizer/lsan.supp:print_suppressions=0")
    regex = "|".join(f"({r})" for r in regexes)
    result = subprocess.run(["ctest", "--test-dir", str(build), "-R", regex, "--no-tests=error",
                             "--timeout", "900", "-j2", "--output-on-failure"],
                            capture_output=True, text=True, env=env)
    log.write(result.stdout + result.stderr)
    if "No tests were found" in result.stdout + result.stderr:
        raise Broken(f"no test matches {regex}")
    return result.returncode == 0


def apply_edits(tree, case):
    originals = {}
    for edit in case["edits"]:
        path = tree / edit["file"]
        if not path.exists():
            raise Broken(f"{edit['file']} does not exist")
        text = originals.get(path) or path.read_text()
        originals.setdefault(path, text)
        current = path.read_text()
        count = current.count(edit["find"])
        if count != 1:
            raise Broken(f"{edit['file']}: the text to replace occurs {count} times, not once")
        path.write_text(current.replace(edit["find"], edit["replace"]))
    return originals


def restore(originals):
    for path, text in originals.items():
        path.write_text(text)
        # A restored file keeps a new mtime, so Ninja rebuilds it: the next mutant starts from HEAD.


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("filters", nargs="*", help="run the cases whose file name contains one of these")
    parser.add_argument("--keep", help="scratch folder to build in and keep (default: a temporary one)")
    args = parser.parse_args()
    cases = load_cases(args.filters)
    if not cases:
        sys.exit("run.py: no case matches")

    tree = pathlib.Path(args.keep or tempfile.mkdtemp(prefix="lightlab-mutants-"))
    extra = export_tree(tree)
    log_path = tree / "mutants.log"
    results = []
    with open(log_path, "w") as log:
        for kind in sorted({c["build"] for c in cases}):
            group = [c for c in cases if c["build"] == kind]
            build = configure(tree, kind, extra)
            ok, out = build_ok(build)
            if not ok:
                sys.exit(f"run.py: the unmutated {kind} tree does not build:\n{out}")
            regexes = sorted({r for c in group for r in c["tests"]})
            log.write(f"=== baseline ({kind}) ===\n")
            if not run_tests(build, regexes, log):
                sys.exit(f"run.py: the named tests fail without any mutant ({kind}); see {log_path}")
            for case in group:
                start = time.monotonic()
                log.write(f"=== {case['name']}: {case['wrong']} ===\n")
                originals = {}
                try:
                    originals = apply_edits(tree, case)
                    ok, out = build_ok(build)
                    if not ok:
                        raise Broken("the mutant does not compile: " + out.strip().splitlines()[-1])
                    verdict = "survived" if run_tests(build, case["tests"], log) else "killed"
                except Broken as why:
                    verdict = f"broken ({why})"
                finally:
                    restore(originals)
                seconds = time.monotonic() - start
                results.append((case["name"], verdict))
                print(f"{verdict:>10}  {case['name']}: {case['wrong']} ({seconds:.0f} s)", flush=True)
    killed = sum(1 for _, v in results if v == "killed")
    print(f"mutants: {killed} of {len(results)} killed; log in {log_path}")
    if not args.keep and killed == len(results):
        shutil.rmtree(tree, ignore_errors=True)
    return 0 if killed == len(results) else 1


if __name__ == "__main__":
    sys.exit(main())
