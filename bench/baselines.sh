#!/usr/bin/env bash
# Smoke benchmark of the baseline planners until cipher-bench exists (issue 3): runs one planner
# over instance folders, validates every plan with `cipher validate`, and prints a CSV line per
# run plus success counts and median planning times per family and robot count.
# Usage: bench/baselines.sh PLANNER TIME_LIMIT OUT.csv DIR [DIR...]
#   DIR is a folder of instances, e.g. ../shared/instances/rooms/seeds/8
set -euo pipefail
planner=$1; limit=$2; out=$3; shift 3
bin=${CIPHER_BIN:-build/bin/cipher}
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
echo "family,robots,instance,planner,status,valid,planning_time_s,makespan_s,sum_of_costs" > "$out"
for dir in "$@"; do
  robots=$(basename "$dir"); family=$(basename "$(dirname "$(dirname "$dir")")")
  for inst in "$dir"/*.yaml; do
    set +e
    summary=$("$bin" plan "$inst" --local -q --planner "$planner" --time-limit "$limit" -o "$tmp/plan.yaml" 2>/dev/null)
    "$bin" validate "$inst" "$tmp/plan.yaml" >/dev/null 2>&1; vrc=$?
    set -e
    status=$(sed -n 's/^status: //p' <<<"$summary")
    t=$(sed -n 's/^planning_time_s: //p' <<<"$summary")
    mk=$(sed -n 's/^makespan_s: //p' <<<"$summary")
    soc=$(sed -n 's/^sum_of_costs: //p' <<<"$summary")
    valid=$([ $vrc -eq 0 ] && echo yes || echo no)
    echo "$family,$robots,$(basename "$inst"),$planner,$status,$valid,$t,$mk,$soc" >> "$out"
  done
done
python3 - "$out" <<'PY'
import csv, statistics, sys, collections
rows = list(csv.DictReader(open(sys.argv[1])))
groups = collections.OrderedDict()
for r in rows:
    groups.setdefault((r["family"], r["robots"]), []).append(r)
print(f"{'family':<16}{'robots':>7}{'solved':>9}{'median_s':>10}{'max_s':>9}")
for (fam, n), rs in groups.items():
    ok = [r for r in rs if r["status"] == "solved" and r["valid"] == "yes"]
    times = [float(r["planning_time_s"]) for r in ok]
    med = f"{statistics.median(times):.3f}" if times else "-"
    mx = f"{max(times):.3f}" if times else "-"
    print(f"{fam:<16}{n:>7}{len(ok):>5}/{len(rs):<3}{med:>10}{mx:>9}")
PY
