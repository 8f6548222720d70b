#!/usr/bin/env bash
# Smoke test of `cipher-bench lifelong`: 8 robots, 1 simulated minute on a warehouse and a rooms
# map, warm and cold, every predicted plan validated; the runs are safe, tasks get done, the
# files are written. Takes well under a minute.
# Usage: lifelong_test.sh PATH/TO/cipher-bench
set -uo pipefail
bench=$1
# shellcheck source=checks.sh
source "$(dirname "${BASH_SOURCE[0]}")/checks.sh"

out=$work/life
"$bench" lifelong --kinds warehouse,rooms --modes warm,cold --robots 8 --size 30 --minutes 1 --seed 1 \
    --time-limit 10 --check-inputs --out "$out" >"$work/life.stdout" 2>"$work/life.stderr"
check exit_code test $? -eq 0
check runs_csv_rows test "$(tail -n +2 "$out/runs.csv" | grep -c .)" -eq 4
column() { head -n 1 "$out/runs.csv" | tr ',' '\n' | grep -nx "$1" | cut -d: -f1; }
c_error=$(column error)
c_tasks=$(column tasks)
c_replans=$(column replans)
c_solved=$(column solved)
c_warm=$(column warm)
c_collisions=$(column collisions)
c_deadlock=$(column deadlock)
c_simulated=$(column simulated_s)
each() { awk -F, -v c="$1" "NR > 1 && !(\$c $2) { bad = 1 } END { exit bad }" "$out/runs.csv"; }
check every_run_ran each "$c_error" '== "\"\""'
check simulated_one_minute each "$c_simulated" '== 60.0'
check tasks_done each "$c_tasks" '> 0'
check replans_made each "$c_replans" '> 0'
check zero_collisions each "$c_collisions" '== 0'
check no_deadlock each "$c_deadlock" '== 0'
check every_replan_solved awk -F, -v r="$c_replans" -v s="$c_solved" 'NR > 1 && $r != $s { bad = 1 } END { exit bad }' \
    "$out/runs.csv"
check warm_runs_replan_warm awk -F, -v w="$c_warm" '$2 == "warm" && $w == 0 { bad = 1 } END { exit bad }' "$out/runs.csv"
check cold_runs_never_warm awk -F, -v w="$c_warm" '$2 == "cold" && $w != 0 { bad = 1 } END { exit bad }' "$out/runs.csv"
check replans_csv_rows test "$(tail -n +2 "$out/replans.csv" | grep -c .)" -eq \
    "$(awk -F, -v r="$c_replans" 'NR > 1 { s += $r } END { print s }' "$out/runs.csv")"
check summary_table grep -q "^| warehouse | warm |" "$out/summary.md"
check summary_on_stdout grep -q "^| rooms | cold |" "$work/life.stdout"
for kind in warehouse rooms; do
  check "svg_$kind" grep -q '^<svg' "$out/latency_$kind.svg"
done
"$bench" lifelong --kinds nowhere --out "$out/bad" >/dev/null 2>&1
check unknown_kind_exit_2 test $? -eq 2
"$bench" generate --kind warehouse --size 30 --robots 8 --seed 1 -o "$work/w.yaml" >/dev/null 2>&1
check generate_warehouse grep -q "obstacles" "$work/w.yaml"
report
