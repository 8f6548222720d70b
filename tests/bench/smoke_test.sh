#!/usr/bin/env bash
# Smoke test of `cipher-bench`: a small benchmark run and its outputs, failure recording, and the
# seeded instance generator. Takes well under a minute.
# Usage: smoke_test.sh PATH/TO/cipher-bench PATH/TO/instances
set -uo pipefail
bench=$1
instances=$2
# shellcheck source=checks.sh
source "$(dirname "${BASH_SOURCE[0]}")/checks.sh"

header="family,robots,seed,planner,status,valid,planning_time_s,makespan_s,sum_of_costs,cost_ratio,conflicts,refinements,expansions,fallback,max_rss_mb,commit"
rows() { tail -n +2 "$1" | grep -c .; }
# Rows whose status is not solved or whose validator verdict is not yes.
unsolved() { tail -n +2 "$1" | awk -F, '$5 != "solved" || $6 != "yes"' | grep -c .; }
starts_with_svg() { head -c 4 "$1" | grep -q '^<svg'; }

# 1. A small benchmark: 10 two-robot rooms instances and the 4-robot example, two planners.
out=$work/run
n_rooms=$(find "$instances/rooms/seeds/2" -name '*.yaml' | wc -l)
expected=$(((n_rooms + 1) * 2))
"$bench" run --planners decoupled-rrt,coupled-rrt --time-limit 10 --out "$out" \
    "$instances/rooms/seeds/2" "$instances/examples/simple_4_robots.yaml" >"$work/run.stdout" 2>"$work/run.stderr"
rc=$?
check run_exit_code test "$rc" -eq 0
check csv_header test "$(head -n 1 "$out/results.csv")" = "$header"
check csv_row_count test "$(rows "$out/results.csv")" -eq "$expected"
check csv_all_solved_and_valid test "$(unsolved "$out/results.csv")" -eq 0
check csv_metrics_filled awk -F, 'NR > 1 && ($7 == "" || $8 == "" || $9 == "" || $10 == "") { exit 1 }' "$out/results.csv"
# Peak memory of every run's process: a number of MiB, more than a megabyte and less than 24 GiB.
check csv_max_rss_filled awk -F, 'NR > 1 && !($15 > 1 && $15 < 24576) { exit 1 }' "$out/results.csv"
check progress_lines test "$(grep -c "valid=yes" "$work/run.stderr")" -eq "$expected"
check summary_exists test -s "$out/summary.md"
check summary_table grep -q "^| family .*| robots .*| planner .*| *success |" "$out/summary.md"
check summary_rooms_100pct grep -qE "\| rooms +\| +2 \| decoupled-rrt +\| +$n_rooms \| +100% " "$out/summary.md"
check summary_on_stdout grep -q "median all" "$work/run.stdout"
for f in time_rooms success_rooms time_examples success_examples; do
  check "svg_$f" starts_with_svg "$out/$f.svg"
done

# 2. Bad input is recorded, never skipped or counted as solved; bad arguments exit 2.
printf 'environment: [unclosed\n' >"$work/broken.yaml"
"$bench" run --planners decoupled-rrt --time-limit 5 --out "$work/bad" "$work/broken.yaml" >/dev/null 2>&1
check broken_recorded grep -q ",decoupled-rrt,invalid_request,no," "$work/bad/results.csv"
check broken_reason grep -q "malformed_yaml" "$work/bad/summary.md"
"$bench" run --planners nope "$work/broken.yaml" --out "$work/bad2" >/dev/null 2>&1
check unknown_planner_exit test $? -eq 2

# 3. The generator: same seed, same bytes; another seed, another instance; and it is solvable.
gen() { "$bench" generate --kind rooms --size 20 --robots 8 --seed "$1" -o "$2" >/dev/null 2>&1; }
gen 7 "$work/g1.yaml"
gen 7 "$work/g2.yaml"
gen 8 "$work/g3.yaml"
check generate_wrote test -s "$work/g1.yaml"
check generate_deterministic cmp -s "$work/g1.yaml" "$work/g2.yaml"
check generate_seed_matters bash -c "! cmp -s '$work/g1.yaml' '$work/g3.yaml'"
check generate_8_robots test "$(grep -c "type: unicycle_first_order_0_sphere" "$work/g1.yaml")" -eq 8
"$bench" run --planners decoupled-rrt,coupled-rrt --time-limit 10 --out "$work/gen" "$work/g1.yaml" >/dev/null 2>&1
check generated_rows test "$(rows "$work/gen/results.csv")" -eq 2
check generated_solved test "$(unsolved "$work/gen/results.csv")" -eq 0

"$bench" generate-set --kinds rooms,high_clutter --size 20 --robots 4 --seeds 2 --out "$work/set" >/dev/null 2>&1
check generate_set_layout test -s "$work/set/high_clutter_20x20/seeds/4/2.yaml"
check generate_set_matches_generate bash -c "'$bench' generate --kind rooms --size 20 --robots 4 --seed 2 \
    -o '$work/s.yaml' >/dev/null 2>&1 && cmp -s '$work/s.yaml' '$work/set/rooms_20x20/seeds/4/2.yaml'"

# 4. Executions with random stops and replans (small: the full campaigns are in bench/results).
"$bench" simulate "$work/set/rooms_20x20/seeds/4" --runs 3 --out "$work/sim" >/dev/null 2>&1
check simulate_safe test $? -eq 0
check simulate_rows test "$(($(wc -l < "$work/sim/simulate.csv") - 1))" -eq 6
check simulate_summary grep -q "collided, deadlocked or not arrived: \*\*0\*\*" "$work/sim/summary.md"
"$bench" replan "$work/set/rooms_20x20/seeds/4" --changed 1,2 --trials 2 --out "$work/rp" >/dev/null 2>&1
check replan_solved test $? -eq 0
check replan_rows test "$(($(wc -l < "$work/rp/replan.csv") - 1))" -eq 8
check replan_summary grep -q "not solved replans: \*\*0\*\*" "$work/rp/summary.md"

report
