#!/usr/bin/env bash
# The crowded and puzzle generators on the command line: the set commands' layouts, a set file
# equal to the single command's with the same options, --size with --density and unknown names
# exiting 2, a too dense request exiting 2.
# Usage: generators_cli_test.sh PATH/TO/cipher-bench
set -uo pipefail
bench=$1
# shellcheck source=checks.sh
source "$(dirname "${BASH_SOURCE[0]}")/checks.sh"

"$bench" generate-crowded-set --robots 10,20 --density 0.08 --clutter none,heavy --seeds 2 --out "$work/c" \
    >/dev/null 2>&1
check crowded_set_exit test $? -eq 0
check crowded_set_files test "$(find "$work/c" -name '*.yaml' | wc -l)" -eq 8
check crowded_family test -s "$work/c/crowded_d8_heavy/seeds/20/2.yaml"
"$bench" generate-crowded --robots 20 --density 0.08 --clutter heavy --seed 2 -o "$work/one.yaml" >/dev/null 2>&1
check crowded_matches_set cmp -s "$work/one.yaml" "$work/c/crowded_d8_heavy/seeds/20/2.yaml"
"$bench" generate-crowded --robots 20 --clutter heavy --seed 3 -o "$work/other.yaml" >/dev/null 2>&1
check crowded_other_seed_differs bash -c "! cmp -s '$work/one.yaml' '$work/other.yaml'"
"$bench" generate-crowded-set --size 20 --robots 10 --clutter light --seeds 1 --out "$work/s" >/dev/null 2>&1
check crowded_size_family test -s "$work/s/crowded_20x20_light/seeds/10/1.yaml"

"$bench" generate-crowded --size 20 --density 0.05 --robots 10 -o "$work/x.yaml" >/dev/null 2>&1
check size_and_density_exit test $? -eq 2
"$bench" generate-crowded --robots 10 --clutter medium -o "$work/x.yaml" >/dev/null 2>&1
check unknown_clutter_exit test $? -eq 2
"$bench" generate-crowded --robots 10 --density 0.2 -o "$work/x.yaml" >/dev/null 2>&1
check too_dense_exit test $? -eq 2
check nothing_written test ! -e "$work/x.yaml"

"$bench" generate-puzzle-set --seeds 2 --out "$work/p" >/dev/null 2>&1
check puzzle_set_exit test $? -eq 0
check puzzle_set_files test "$(find "$work/p" -name '*.yaml' | wc -l)" -eq 12
for kind in corridor_alcove parked_robot window door_swap roundabout forest; do
  check "puzzle_matches_set_$kind" bash -c "'$bench' generate-puzzle --kind $kind --seed 2 -o '$work/$kind.yaml' \
      >/dev/null 2>&1 && cmp -s '$work/$kind.yaml' '$work/p/$kind/2.yaml'"
done
"$bench" generate-puzzle --kind maze -o "$work/y.yaml" >/dev/null 2>&1
check unknown_puzzle_exit test $? -eq 2

report
