# Sourced by the cipher-bench shell tests: a scratch folder removed on exit ($work), pass/fail
# counters, `check NAME COMMAND...` (passes when the command succeeds) and `report` (prints the
# counts; its status is the script's: 0 only when nothing failed).
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
passed=0
failed=0

ok() { echo "ok   $1"; passed=$((passed + 1)); }
fail() { echo "FAIL $1: $2"; failed=$((failed + 1)); }
check() {  # check NAME CONDITION-COMMAND... : passes when the command succeeds
  local name=$1
  shift
  if "$@" >/dev/null 2>&1; then ok "$name"; else fail "$name" "$*"; fi
}
report() {
  echo "$passed passed, $failed failed"
  [ "$failed" -eq 0 ]
}
