#!/usr/bin/env bash
# End-to-end checks of the `cipher` executable: exit codes, files written, error messages.
# Usage: test_cli.sh PATH/TO/cipher PATH/TO/instances
set -uo pipefail
cipher=$1
instances=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
passed=0
failed=0

check() {  # check NAME EXPECTED_EXIT PATTERN -- command...
  local name=$1 expected=$2 pattern=$3
  shift 4
  local output rc
  output=$("$@" 2>&1)
  rc=$?
  if [ "$rc" -ne "$expected" ]; then
    echo "FAIL $name: exit $rc, expected $expected"; echo "$output" | tail -5; failed=$((failed + 1)); return
  fi
  if [ -n "$pattern" ] && ! grep -qE -- "$pattern" <<<"$output"; then
    echo "FAIL $name: output lacks /$pattern/"; echo "$output" | tail -5; failed=$((failed + 1)); return
  fi
  echo "ok   $name"; passed=$((passed + 1))
}

ex4=$instances/examples/simple_4_robots.yaml
check help 0 "--local" -- "$cipher" plan --help
check plan_solves 0 "^status: solved" -- "$cipher" plan "$ex4" --local -q -o "$work/p4.yaml" --svg "$work/p4.svg"
check plan_file_valid 0 "^valid: 4 robots" -- "$cipher" validate "$ex4" "$work/p4.yaml"
check svg_written 0 "<svg" -- head -c 200 "$work/p4.svg"
check plan_deterministic 0 "" -- cmp <("$cipher" plan "$ex4" --local -q --seed 7 -o /dev/stdout | grep -v planning_time) \
                                      <("$cipher" plan "$ex4" --local -q --seed 7 -o /dev/stdout | grep -v planning_time)
check coupled_solves 0 "^status: solved" -- "$cipher" plan "$instances/examples/simple_2_robots.yaml" --local -q \
    --planner coupled-rrt -o "$work/c2.yaml"
check coupled_valid 0 "^valid: 2 robots" -- "$cipher" validate "$instances/examples/simple_2_robots.yaml" "$work/c2.yaml"
# Server mode with no server on the domain: exit 3 within the wait timeout, never a hang.
check no_server_exits_3 3 "no Cipher server on DDS domain 201" -- timeout 20 "$cipher" plan "$ex4" --domain 201 \
    --server-timeout 1 --udp -o "$work/x.yaml"
check missing_instance 2 "nope.yaml.*no such file" -- "$cipher" plan "$work/nope.yaml" --local
printf 'environment: [unclosed\n' > "$work/bad.yaml"
check malformed_yaml 2 "bad.yaml.*YAML syntax error.*malformed_yaml" -- "$cipher" plan "$work/bad.yaml" --local
sed 's/start: \[28.0, 2.0, 0.0\]/start: [10.0, 10.0, 0.0]/' "$ex4" > "$work/occupied.yaml"
check start_in_obstacle 2 "robot 1: field 'start'.*start_in_obstacle" -- "$cipher" plan "$work/occupied.yaml" --local
check unknown_planner 2 "unknown planner 'nope'" -- "$cipher" plan "$ex4" --local --planner nope
check bad_option 2 "field 'clearance'.*invalid_option" -- "$cipher" plan "$ex4" --local --option clearance=-3
check unsupported_type 2 "robot 0: field 'type'.*unsupported robot type" -- \
    "$cipher" plan "$instances/open_70x70_car/seeds/2/1.yaml" --local
check timeout_reported 1 "^status: timeout" -- "$cipher" plan "$instances/examples/simple_16_robots.yaml" --local -q \
    --planner coupled-rrt --time-limit 0.2 -o "$work/t.yaml"
check timeout_plan_file 0 "^status: timeout" -- cat "$work/t.yaml"
sed '0,/states: \[\[/s//states: [[0.5, 0.5, 0], [/' "$work/p4.yaml" > "$work/tampered.yaml"
check validate_rejects 1 "start_mismatch: robot 0" -- "$cipher" validate "$ex4" "$work/tampered.yaml"
check validate_unreadable 2 "missing.yaml" -- "$cipher" validate "$ex4" "$work/missing.yaml"
check render_scene 0 "^svg: " -- "$cipher" render "$ex4" -o "$work/scene.svg"
check render_plan 0 "^svg: " -- "$cipher" render "$ex4" "$work/p4.yaml" -o "$work/plan.svg"
cat > "$work/sealed.yaml" <<'YAML'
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
YAML
interrupted() {
  "$cipher" plan "$work/sealed.yaml" --local -q --time-limit 60 -o "$work/int.yaml" &
  local pid=$!
  sleep 1
  kill -INT "$pid"
  wait "$pid"
  local rc=$?
  grep -q "^status: cancelled" "$work/int.yaml" && return "$rc"
  return 99
}
check sigint_cancels 1 "" -- interrupted
check planners_listed 0 "decoupled-rrt" -- "$cipher" planners

# Over DDS: start a server, plan through it, status, cancel, stop it (SIGTERM -> exit 0).
server=$(dirname "$cipher")/cipher-server
if [ -x "$server" ]; then
  "$server" --domain 202 --workers 1 --id cli-test --participant-profile cipher_participant_udp --log-level warn &
  spid=$!
  check status_lists_server 0 "cli-test .* yes" -- timeout 20 "$cipher" status --domain 202 --udp --wait 10
  check dds_plan_solves 0 "^status: solved" -- timeout 60 "$cipher" plan "$ex4" --domain 202 --udp -q \
      -o "$work/d4.yaml" --svg "$work/d4.svg"
  check dds_plan_valid 0 "^valid: 4 robots" -- "$cipher" validate "$ex4" "$work/d4.yaml"
  # A kinodynamic request (second-order unicycles) goes to kino-cipher and comes back with actions.
  check dds_kinodynamic_solves 0 "^planner: kino-cipher" -- timeout 60 "$cipher" plan \
      "$instances/rooms_70x70_second/seeds/4/1.yaml" --domain 202 --udp -q -o "$work/k4.yaml"
  check dds_kinodynamic_valid 0 "^valid: 4 robots" -- "$cipher" validate "$instances/rooms_70x70_second/seeds/4/1.yaml" \
      "$work/k4.yaml"
  check dds_kinodynamic_actions 0 "actions:" -- grep -m1 "actions:" "$work/k4.yaml"
  check dds_bad_input_local 2 "robot 1: field 'start'.*start_in_obstacle" -- "$cipher" plan "$work/occupied.yaml" \
      --domain 202 --udp
  check dds_unknown_planner 2 "rejected by server cli-test.*unknown planner 'nope'" -- timeout 30 "$cipher" plan \
      "$ex4" --domain 202 --udp --planner nope
  check dds_timeout 1 "^status: timeout" -- timeout 30 "$cipher" plan "$work/sealed.yaml" --domain 202 --udp -q \
      --time-limit 0.3 -o "$work/dt.yaml"
  check cancel_unknown 1 "unknown goal" -- timeout 20 "$cipher" cancel 00000000-0000-4000-8000-000000000000 \
      --domain 202 --udp
  check cancel_malformed 2 "not a goal id" -- "$cipher" cancel nope --domain 202
  dds_interrupted() {
    "$cipher" plan "$work/sealed.yaml" --domain 202 --udp -q --time-limit 60 -o "$work/dint.yaml" &
    local pid=$!
    sleep 2
    kill -INT "$pid"
    wait "$pid"
    local rc=$?
    grep -q "^status: cancelled" "$work/dint.yaml" && return "$rc"
    return 99
  }
  check dds_sigint_cancels 1 "" -- dds_interrupted
  kill -TERM "$spid"
  wait "$spid"
  src=$?
  if [ "$src" -eq 0 ]; then echo "ok   server_stops_cleanly"; passed=$((passed + 1));
  else echo "FAIL server_stops_cleanly: exit $src"; failed=$((failed + 1)); fi
fi

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
