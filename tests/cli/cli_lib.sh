# Shared by the cli tests: `check` and `expect_error` count failures; `finish` reports and sets the exit code.
# Sourced after setting render=PATH-TO-lightlab-render, before leaving the script's folder.
# The checks written in Python read PNGs with tests/pylib/png.py, the Python tests' one PNG reader.
PYTHONPATH=$(cd "$(dirname "${BASH_SOURCE[0]}")/../pylib" && pwd)${PYTHONPATH:+:$PYTHONPATH}
export PYTHONPATH
failures=0 checks=0
check() {  # check DESCRIPTION COMMAND...: the command must succeed
  local what=$1; shift
  checks=$((checks + 1))
  if "$@"; then echo "ok   $what"; else echo "FAIL $what"; failures=$((failures + 1)); fi
}
# expect_error CODE PATTERN ARGS...: exits with CODE and prints exactly one line, matching the grep PATTERN
# (the file it names, and where given its reason)
expect_error() {
  local code=$1 name=$2; shift 2
  checks=$((checks + 1))
  "$render" "$@" >out.txt 2>err.txt
  local rc=$?
  local lines; lines=$(wc -l <err.txt)
  if [ "$rc" -eq "$code" ] && [ "$lines" -eq 1 ] && grep -q "^lightlab-render: error: .*$name" err.txt; then
    echo "ok   exit $code, one line naming '$name': $(cat err.txt)"
  else
    echo "FAIL $* -> exit $rc, $lines stderr lines: $(cat err.txt)"
    failures=$((failures + 1))
  fi
}
finish() {
  echo "$failures of $checks checks failed"
  [ "$failures" -eq 0 ] && [ "$checks" -gt 0 ]
}
