#!/usr/bin/env bash
# Fault injection against the DDS service on loopback (not a test: it takes about a minute; the
# numbers go in server/README.md). Every `cipher plan` re-validates the plan it receives, so a
# run counts as solved only with a valid plan. Scenarios:
#   1. kill -9 of the server holding a goal, a second server up: the goal is resubmitted.
#   2. SIGSTOP of the server holding a goal (a hung server), a second server up: the same.
#   3. kill -9 of a client whose goal is running: the server cancels it (client lease: 30 s).
#   4. N concurrent `cipher plan` processes against one server (UDP, the default; then shared
#      memory + UDP) and against two servers: every one answered (solved, or a typed QUEUE_FULL
#      rejection), none "no server" / "no response".
#   5. A 1000-goal burst from 4 clients against 1 and 2 servers (cipher-dds-bench).
# Usage: bench/dds/fault_injection.sh [BUILD_DIR] [CONCURRENT_CLIENTS]
set -uo pipefail
cd "$(dirname "$0")/../.."
build=${1:-build}
concurrent=${2:-100}
server_exe="$build/bin/cipher-server"
cipher="$build/bin/cipher"
instances=../shared/instances
work=$(mktemp -d)
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill -CONT "$p" 2>/dev/null; kill -TERM "$p" 2>/dev/null; done
  wait 2>/dev/null
  rm -rf "$work"
}
trap cleanup EXIT

# A robot that can never reach its goal: planning runs to the deadline (a blocker).
cat >"$work/sealed.yaml" <<'EOF'
environment:
  min: [0, 0]
  max: [20, 20]
  obstacles:
    - {type: box, center: [15, 12.5], size: [10, 1]}
    - {type: box, center: [15, 7.5], size: [10, 1]}
    - {type: box, center: [10.5, 10], size: [1, 6]}
    - {type: box, center: [19.5, 10], size: [1, 6]}
robots:
  - {type: unicycle_first_order_0_sphere, start: [2, 2, 0], goal: [15, 10, 0]}
EOF
small="$instances/open/seeds/4/1.yaml"

start_server() {  # domain id workers [extra...]
  local domain=$1 id=$2 workers=$3
  shift 3
  "$server_exe" --domain "$domain" --id "$id" --workers "$workers" --log-level warn "$@" \
    >"$work/server-$id.log" 2>&1 &
  pids+=($!)
  echo $!
}

echo "# Cipher DDS fault injection ($(date -u +%FT%TZ), commit $(git rev-parse --short HEAD), load: $(cut -d' ' -f1-3 /proc/loadavg))"
echo

# 1 and 2: the server holding a queued goal dies or hangs; b takes it over.
for fault in KILL STOP; do
  d=$([ "$fault" = KILL ] && echo 81 || echo 82)
  a=$(start_server "$d" a 1)
  start_server "$d" b 2 >/dev/null
  "$cipher" status --domain "$d" --wait 10 >/dev/null 2>&1
  sleep 1
  "$cipher" plan "$work/sealed.yaml" --domain "$d" --server a --planner decoupled-rrt --time-limit 15 -q \
    -o "$work/blocker.yaml" >"$work/blocker.out" 2>&1 &
  blocker=$!
  sleep 0.5
  "$cipher" plan "$small" --domain "$d" --server a -q -o "$work/plan-$fault.yaml" >"$work/plan-$fault.out" 2>&1 &
  planner=$!
  # Until the goal waits in a's queue (behind the blocker): a's status shows 1 queued.
  for _ in $(seq 1 100); do
    "$cipher" status --domain "$d" --wait 2 2>/dev/null | awk '$1 == "a" && $5 ~ /^1\// {found = 1} END {exit !found}' && break
    sleep 0.1
  done
  started=$(date +%s.%N)
  kill -"$fault" "$a"
  wait "$planner"
  rc=$?
  took=$(echo "$(date +%s.%N) - $started" | bc)
  moved=$(grep -q "^resubmitted_from: \[a\]" "$work/plan-$fault.out" && echo "yes, a -> b" || echo no)
  valid=$("$cipher" validate "$small" "$work/plan-$fault.yaml" >/dev/null 2>&1 && echo yes || echo no)
  printf '| SIG%s of the server holding the goal | exit %s | resubmitted: %s | plan valid: %s | %.1f s after the fault |\n' \
    "$fault" "$rc" "$moved" "$valid" "$took"
  kill -CONT "$a" 2>/dev/null
  kill -TERM "$blocker" 2>/dev/null
  wait "$blocker" 2>/dev/null
done

# 3: a client is killed while its goal runs; the server cancels the goal.
start_server 83 c 1 >/dev/null
"$cipher" status --domain 83 --wait 10 >/dev/null 2>&1
"$cipher" plan "$work/sealed.yaml" --domain 83 --planner decoupled-rrt --time-limit 30 -q -o "$work/x.yaml" \
  >/dev/null 2>&1 &
client=$!
sleep 1.5
kill -9 "$client"
killed=$(date +%s.%N)
freed=no
for _ in $(seq 1 100); do
  if "$cipher" status --domain 83 --wait 2 2>/dev/null | awk 'NR == 2 {exit !($4 == 0)}'; then
    freed=yes
    break
  fi
  sleep 0.1
done
printf '| kill -9 of a client with a running goal | worker freed: %s | %.1f s after the kill |\n' \
  "$freed" "$(echo "$(date +%s.%N) - $killed" | bc)"

# 4: N clients at once against one server, with the default transport (UDP) and with shared
# memory + UDP (--shm), then against two servers.
concurrent_clients() {  # domain servers transport-flag...
  local domain=$1 servers=$2 s
  shift 2
  local server_transport=()
  [ "${1:-}" = --shm ] && server_transport=(--participant-profile cipher_participant)
  local spids=()
  for s in $(seq 1 "$servers"); do
    spids+=("$(start_server "$domain" "d$domain-$s" 2 "${server_transport[@]}")")
  done
  "$cipher" status --domain "$domain" --wait 10 "$@" >/dev/null 2>&1
  local started cpids=() solved=0 queue_full=0 unanswered=0 other=0 i rc
  started=$(date +%s.%N)
  for i in $(seq 1 "$concurrent"); do
    "$cipher" plan "$small" --domain "$domain" --seed "$i" --server-timeout 30 -q -o "$work/c$domain-$i.yaml" "$@" \
      >"$work/c$domain-$i.out" 2>&1 &
    cpids+=($!)
  done
  for i in $(seq 1 "$concurrent"); do
    wait "${cpids[$((i - 1))]}"
    rc=$?
    if [ "$rc" = 0 ] && "$cipher" validate "$small" "$work/c$domain-$i.yaml" >/dev/null 2>&1; then
      solved=$((solved + 1))
    elif grep -q "queue_full" "$work/c$domain-$i.out"; then
      queue_full=$((queue_full + 1))
    elif grep -qE "no Cipher server|no response|lost the connection" "$work/c$domain-$i.out"; then
      unanswered=$((unanswered + 1))
    else
      other=$((other + 1))
    fi
  done
  printf '| %s concurrent cipher plan %s, %s server(s) | solved+valid %s | queue_full %s | unanswered %s | other %s | %.1f s |\n' \
    "$concurrent" "${1:-(UDP)}" "$servers" "$solved" "$queue_full" "$unanswered" "$other" \
    "$(echo "$(date +%s.%N) - $started" | bc)"
  kill -TERM "${spids[@]}" 2>/dev/null  # no server left on the domains the burst uses
}
concurrent_clients 84 1
concurrent_clients 86 1 --shm
concurrent_clients 87 2

# 5: a 1000-goal burst.
echo
"$build/bin/cipher-dds-bench" --rounds 5 --burst 1000 --domain 90 | sed -n '/| servers/,$p'
