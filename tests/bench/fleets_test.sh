#!/usr/bin/env bash
# The generator's --fleet option on the command line: generate-set's family folders, generate
# and generate-set give the same bytes, the default fleet is the sphere fleet, bad names exit 2.
# Usage: fleets_test.sh PATH/TO/cipher-bench
set -uo pipefail
bench=$1
# shellcheck source=checks.sh
source "$(dirname "${BASH_SOURCE[0]}")/checks.sh"

fleets=(sphere box_unicycle car second_order double_integrator single_integrator hetero large_disk small_disk
  fast tugger trailer)
"$bench" generate-set --kinds open,rooms --size 20 --robots 3 --seeds 2 \
    --fleet "$(IFS=,; echo "${fleets[*]}")" --out "$work/set" >/dev/null 2>&1
check generate_set_exit test $? -eq 0
# The default fleet keeps the family names of before; every other fleet adds _<fleet>.
check sphere_family_unsuffixed test -s "$work/set/rooms_20x20/seeds/3/2.yaml"
check no_sphere_suffix test ! -e "$work/set/rooms_20x20_sphere"
for fleet in "${fleets[@]:1}"; do
  check "family_$fleet" test -s "$work/set/open_20x20_$fleet/seeds/3/1.yaml"
  check "generate_matches_set_$fleet" bash -c "'$bench' generate --kind rooms --size 20 --robots 3 --seed 2 \
      --fleet $fleet -o '$work/$fleet.yaml' >/dev/null 2>&1 &&
      cmp -s '$work/$fleet.yaml' '$work/set/rooms_20x20_$fleet/seeds/3/2.yaml'"
done
check count_families test "$(find "$work/set" -mindepth 1 -maxdepth 1 -type d | wc -l)" -eq 24
check count_files test "$(find "$work/set" -name '*.yaml' | wc -l)" -eq 48

# Without --fleet: the sphere fleet, byte for byte.
"$bench" generate --kind rooms --size 20 --robots 3 --seed 2 -o "$work/default.yaml" >/dev/null 2>&1
check default_is_sphere cmp -s "$work/default.yaml" "$work/set/rooms_20x20/seeds/3/2.yaml"
check tugger_row grep -q "^  - name: tugger$" "$work/tugger.yaml"
check tugger_size grep -q "^    size: \[1.2, 0.7\]$" "$work/tugger.yaml"
check car_types test "$(grep -c "type: car_first_order_0$" "$work/car.yaml")" -eq 3
check trailer_types test "$(grep -c "type: car_first_order_with_1_trailers_0$" "$work/trailer.yaml")" -eq 3
check trailer_no_rows bash -c "! grep -q '^robot_types:' '$work/trailer.yaml'"

# Unknown fleets are usage errors.
"$bench" generate --kind rooms --size 20 --robots 3 --fleet trailers -o "$work/x.yaml" >/dev/null 2>&1
check unknown_fleet_exit test $? -eq 2
"$bench" generate-set --kinds rooms --size 20 --robots 3 --seeds 1 --fleet car,nope --out "$work/y" \
    >/dev/null 2>&1
check unknown_fleet_set_exit test $? -eq 2
check unknown_fleet_wrote_nothing test ! -e "$work/y"
# Too many large disks for the space: exit 1.
"$bench" generate --kind open --size 5 --robots 30 --fleet large_disk -o "$work/z.yaml" >/dev/null 2>&1
check too_many_exit test $? -eq 1

report
