#!/usr/bin/env bash
# End-to-end checks of the `cipher` executable: exit codes, files written, error messages.
# Usage: test_cli.sh PATH/TO/cipher PATH/TO/instances PATH/TO/tests/data
set -uo pipefail
cipher=$1
instances=$2
test_data=$3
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

# within PLAN INSTANCE MAX_DISTANCE [MAX_YAW_GAP]: every robot's last state in PLAN (as `cipher`
# writes it) is within MAX_DISTANCE (m) of its goal position in INSTANCE (flow lists, robots in
# order), and with MAX_YAW_GAP within that of the goal yaw (modulo 2 pi). Prints the largest gaps.
within() {
  awk -v maxd="$3" -v maxy="${4:-}" '
    function row(line,   s) { s = line; sub(/\]\]?[[:space:]]*$/, "", s); sub(/.*\[/, "", s); return s }
    FNR == NR { if ($0 ~ /^[[:space:]]*-?[[:space:]]*goal:/) goal[ng++] = row($0); next }
    /^[[:space:]]*states:/ { last[nl++] = row($0) }
    END {
      if (ng == 0 || nl != ng) { print "robots: " ng " goals, " nl " trajectories"; exit 1 }
      d = 0; y = 0
      for (i = 0; i < ng; i++) {
        split(goal[i], g, /,[[:space:]]*/); split(last[i], s, /,[[:space:]]*/)
        di = sqrt((s[1] - g[1]) ^ 2 + (s[2] - g[2]) ^ 2); if (di > d) d = di
        e = s[3] - g[3]; e = atan2(sin(e), cos(e)); if (e < 0) e = -e; if (e > y) y = e
      }
      printf "largest distance %.6f m, largest yaw gap %.6f rad\n", d, y
      exit !(d <= maxd && (maxy == "" || y <= maxy))
    }' "$2" "$1"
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
sed 's/type: car_first_order_0/type: car_first_order_with_1_trailers_0/; /start:\|goal:/s/\]$/, 0.0]/' \
    "$instances/open_70x70_car/seeds/2/1.yaml" > "$work/trailers.yaml"
check unsupported_type 2 "robot 0: field 'type'.*unsupported robot type" -- "$cipher" plan "$work/trailers.yaml" --local \
    --planner kino-pp-rg-rrt
check trailers_plan 0 "^validated: yes" -- "$cipher" plan "$work/trailers.yaml" --local -o "$work/trailers-plan.yaml"
check car_family_plans 0 "^validated: yes" -- "$cipher" plan "$instances/open_70x70_car/seeds/2/1.yaml" --local \
    -o "$work/car.yaml"
# Replanning (cipher replan, validate --continues): new goals for two robots at t0 = 5 s.
r16=$instances/rooms_70x70/seeds/16/1.yaml
check replan_base 0 "^status: solved" -- "$cipher" plan "$r16" --local -q -o "$work/r0.yaml"
printf 'goals:\n  - {robot: 3, goal: [10, 10, 0]}\n  - {robot: 7, goal: [60, 12, 0]}\n' > "$work/new.yaml"
check replan_warm 0 "replanned_robots: \[3, 7\]" -- "$cipher" replan "$work/r0.yaml" --instance "$r16" --at 5 \
    --goals "$work/new.yaml" --local -q -o "$work/r1.yaml"
check replan_file 0 "^based_on: .*r0.yaml" -- cat "$work/r1.yaml"
check replan_continues 0 "^valid: 16 robots" -- "$cipher" validate "$r16" "$work/r1.yaml" --continues "$work/r0.yaml" \
    --from 5 --commit 1 --goals "$work/new.yaml"
check replan_other_t0_is_caught 1 "commit_mismatch: robot [0-9]+ leaves the previous plan" -- "$cipher" validate "$r16" \
    "$work/r1.yaml" --continues "$work/r0.yaml" --from 6 --goals "$work/new.yaml"
printf 'goals:\n  - {robot: 16, goal: [10, 10, 0]}\n' > "$work/bad-goal.yaml"
check replan_bad_robot 2 "bad-goal.yaml: field 'goals\[0\].robot': no robot 16: the instance has 16 robots" -- \
    "$cipher" replan "$work/r0.yaml" --instance "$r16" --at 5 --goals "$work/bad-goal.yaml" --local
# Robots leaving and joining (--fleet): robot 2 leaves at t0, a new robot joins where robot 2
# started and takes over its goal; the new plan is one of 16 robots (15 kept, then the new one).
start2=$(awk '/start:/ { if (++n == 3) { sub(/.*start: /, ""); print } }' "$r16")
goal2=$(awk '/goal:/ { if (++n == 3) { sub(/.*goal: /, ""); print } }' "$r16")
printf 'remove: [2]\nadd:\n  - {type: unicycle_first_order_0_sphere, start: %s, goal: %s}\n' "$start2" "$goal2" \
    >"$work/fleet.yaml"
check replan_fleet 0 "^added_robots: \[15\]" -- "$cipher" replan "$work/r0.yaml" --instance "$r16" --at 5 \
    --fleet "$work/fleet.yaml" --local -q -o "$work/rf.yaml" --instance-out "$work/rf-instance.yaml"
check replan_fleet_file 0 "^removed_robots: \[2\]" -- cat "$work/rf.yaml"
check replan_fleet_continues 0 "^valid: 16 robots" -- "$cipher" validate "$r16" "$work/rf.yaml" \
    --continues "$work/r0.yaml" --from 5 --fleet "$work/fleet.yaml"
check replan_fleet_instance 0 "^valid: 16 robots" -- "$cipher" validate "$work/rf-instance.yaml" "$work/rf.yaml"
printf 'remove: [16]\n' >"$work/bad-fleet.yaml"
check replan_fleet_bad 2 "field 'remove\[0\]': no robot 16" -- "$cipher" replan "$work/r0.yaml" --instance "$r16" \
    --at 5 --fleet "$work/bad-fleet.yaml" --local
# A second-order unicycle reporting a moving state (v = 0.3 m/s where it starts, at t0 = 0): it
# brakes to rest and is replanned; the others go on, moving or not.
s8=$instances/rooms_70x70_second/seeds/8/1.yaml
check replan_moving_base 0 "^status: solved" -- "$cipher" plan "$s8" --local -q -o "$work/s0.yaml"
start0=$(awk '/start:/ { sub(/.*start: \[/, ""); sub(/, 0.0\]$/, ""); print; exit }' "$s8")
printf 'states:\n  - {robot: 0, state: [%s, 0.3, 0]}\n' "$start0" >"$work/moving.yaml"
check replan_moving 0 "replanned_robots: \[0\]" -- "$cipher" replan "$work/s0.yaml" --instance "$s8" --at 0 \
    --states "$work/moving.yaml" --local -q -o "$work/s1.yaml"
check replan_moving_continues 0 "^valid: 8 robots" -- "$cipher" validate "$s8" "$work/s1.yaml" \
    --continues "$work/s0.yaml" --from 0 --states "$work/moving.yaml"
check replan_off_step 2 "field 't0'.*not on a step" -- "$cipher" replan "$work/r0.yaml" --instance "$r16" --at 5.05 --local
# Through a server, a plan made locally is sent in full: 16 robots' plan from t0 = 5 s is too large
# for one request, refused before any server is looked for (no server on domain 201).
check replan_in_full_too_large 2 "field 'replan.previous'.*over the limit" -- timeout 20 "$cipher" replan \
    "$work/r0.yaml" --instance "$r16" --at 5 --goals "$work/new.yaml" --domain 201 --server-timeout 1
check timeout_reported 1 "^status: timeout" -- "$cipher" plan "$instances/examples/simple_16_robots.yaml" --local -q \
    --planner coupled-rrt --time-limit 0.2 -o "$work/t.yaml"
check timeout_plan_file 0 "^status: timeout" -- cat "$work/t.yaml"
sed '0,/states: \[\[/s//states: [[0.5, 0.5, 0], [/' "$work/p4.yaml" > "$work/tampered.yaml"
check validate_rejects 1 "start_mismatch: robot 0" -- "$cipher" validate "$ex4" "$work/tampered.yaml"
check validate_unreadable 2 "missing.yaml" -- "$cipher" validate "$ex4" "$work/missing.yaml"
check render_scene 0 "^svg: " -- "$cipher" render "$ex4" -o "$work/scene.svg"
check render_plan 0 "^svg: " -- "$cipher" render "$ex4" "$work/p4.yaml" -o "$work/plan.svg"
cp "$test_data/sealed_room.yaml" "$work/sealed.yaml"  # a goal no planner reaches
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

# Goal and yaw tolerances (first-order unicycles, 2 robots). A tight goal tolerance holds in the
# plan file and `validate` accepts the plan with it; a yaw tolerance makes the (kinodynamic)
# planner end facing the goal heading.
open2=$instances/open_70x70/seeds/2/1.yaml
check tight_goal_solves 0 "^status: solved" -- "$cipher" plan "$open2" --local -q --goal-tolerance 0.02 \
    -o "$work/tight.yaml"
check tight_goal_holds 0 "largest distance" -- within "$work/tight.yaml" "$open2" 0.02
check tight_goal_valid 0 "^valid: 2 robots" -- "$cipher" validate "$open2" "$work/tight.yaml" --goal-tolerance 0.02
check yaw_solves 0 "^status: solved" -- "$cipher" plan "$open2" --local -q --planner kino-cipher \
    --goal-tolerance 0.02 --yaw-tolerance 0.1 -o "$work/yaw.yaml"
check yaw_holds 0 "largest distance" -- within "$work/yaw.yaml" "$open2" 0.02 0.1
check yaw_valid 0 "^valid: 2 robots" -- "$cipher" validate "$open2" "$work/yaw.yaml" --goal-tolerance 0.02 \
    --yaw-tolerance 0.1
# The same planner without a yaw tolerance leaves the heading free; validating with one says so.
check free_yaw_solves 0 "^status: solved" -- "$cipher" plan "$open2" --local -q --planner kino-cipher \
    -o "$work/free.yaml"
check free_yaw_missed 1 "goal_yaw_missed: robot" -- "$cipher" validate "$open2" "$work/free.yaml" \
    --yaw-tolerance 0.1
# A geometric planner does not turn to the goal heading: a request with a yaw tolerance goes to
# its kinodynamic counterpart, which does.
check yaw_picks_kino 0 "^planner: kino-cipher" -- "$cipher" plan "$open2" --local -q --yaw-tolerance 0.1 \
    -o "$work/auto_yaw.yaml"
check yaw_picks_kino_holds 0 "largest distance" -- within "$work/auto_yaw.yaml" "$open2" 0.1 0.1
check goal_tolerance_negative 2 "field '--goal-tolerance'.*got -1 \(invalid_value\)" -- \
    "$cipher" plan "$open2" --local --goal-tolerance -1 -o "$work/x.yaml"
check goal_tolerance_zero 2 "field '--goal-tolerance'.*got 0 " -- "$cipher" plan "$open2" --local \
    --goal-tolerance 0 -o "$work/x.yaml"
check goal_tolerance_nan 2 "--goal-tolerance" -- "$cipher" plan "$open2" --local --goal-tolerance nan \
    -o "$work/x.yaml"
check goal_tolerance_text 2 "--goal-tolerance" -- "$cipher" plan "$open2" --local --goal-tolerance far \
    -o "$work/x.yaml"
check yaw_tolerance_negative 2 "field '--yaw-tolerance'.*got -0.5 \(invalid_value\)" -- \
    "$cipher" plan "$open2" --local --yaw-tolerance -0.5 -o "$work/x.yaml"
check validate_tolerance_negative 2 "field '--goal-tolerance'" -- "$cipher" validate "$open2" "$work/tight.yaml" \
    --goal-tolerance -1
check validate_yaw_negative 2 "field '--yaw-tolerance'" -- "$cipher" validate "$open2" "$work/tight.yaml" \
    --yaw-tolerance -1
# Checked before any server is looked for (no server on domain 203).
check dds_goal_tolerance_negative 2 "field '--goal-tolerance'" -- timeout 20 "$cipher" plan "$open2" \
    --domain 203 --server-timeout 1 --udp --goal-tolerance -1 -o "$work/x.yaml"
# An empty planner and a time limit of 0 are refused in server mode as they are locally (the
# server would take them as "its default").
check dds_planner_empty 2 "field 'planner'.*planner id is empty" -- timeout 20 "$cipher" plan "$open2" --domain 203 \
    --server-timeout 1 --udp --planner '' -o "$work/x.yaml"
check dds_time_limit_zero 2 "field 'time_limit_s'" -- timeout 20 "$cipher" plan "$open2" --domain 203 \
    --server-timeout 1 --udp --time-limit 0 -o "$work/x.yaml"
# An unknown key is named, not ignored.
sed 's/^\( *\)\(start: .*\)$/\1\2\n\1radius: -1/' "$open2" >"$work/radius.yaml"
check unknown_key_named 2 "field 'radius': unknown key" -- "$cipher" plan "$work/radius.yaml" --local \
    -o "$work/x.yaml"

# Over DDS: start a server, plan through it, status, cancel, stop it (SIGTERM -> exit 0).
server=$(dirname "$cipher")/cipher-server
if [ -x "$server" ]; then
  "$server" --domain 202 --workers 1 --id cli-test --participant-profile cipher_participant_udp --log-level warn &
  spid=$!
  check status_lists_server 0 "cli-test .* yes" -- timeout 20 "$cipher" status --domain 202 --udp --wait 10
  check dds_plan_solves 0 "^status: solved" -- timeout 60 "$cipher" plan "$ex4" --domain 202 --udp -q \
      -o "$work/d4.yaml" --svg "$work/d4.svg"
  # UDP is the default; --shm adds shared memory (the server still answers it over UDP).
  check dds_plan_default_transport 0 "^status: solved" -- timeout 60 "$cipher" plan "$ex4" --domain 202 -q \
      -o "$work/d4-default.yaml"
  check dds_status_shm 0 "cli-test .* yes" -- timeout 20 "$cipher" status --domain 202 --shm --wait 10
  check dds_plan_valid 0 "^valid: 4 robots" -- "$cipher" validate "$ex4" "$work/d4.yaml"
  # Replanning through the server (protocol 6): the plan file of a server's plan records its id and
  # server; `cipher replan` names the plan by it, and the server continues the plan it kept.
  check dds_replan_base 0 "^status: solved" -- timeout 60 "$cipher" plan "$r16" --domain 202 -q -o "$work/dr0.yaml"
  check dds_plan_records_id 0 '^plan_id: "?[0-9a-f-]{36}"?$' -- grep "^plan_id:" "$work/dr0.yaml"
  check dds_plan_records_server 0 "^server: cli-test$" -- grep "^server:" "$work/dr0.yaml"
  check dds_plan_carries_dependencies 0 "^dependencies" -- grep -m1 "^dependencies" "$work/dr0.yaml"
  planid=$(sed -n 's/^plan_id: "\{0,1\}\([0-9a-f-]*\)"\{0,1\}$/\1/p' "$work/dr0.yaml")
  check dds_replan_by_id 0 "^based_on: $planid" -- timeout 60 "$cipher" replan "$work/dr0.yaml" --instance "$r16" \
      --at 5 --goals "$work/new.yaml" --domain 202 -q -o "$work/dr1.yaml"
  check dds_replan_robots 0 "^replanned_robots: \[3, 7\]" -- cat "$work/dr1.yaml"
  check dds_replan_continues 0 "^valid: 16 robots" -- "$cipher" validate "$r16" "$work/dr1.yaml" \
      --continues "$work/dr0.yaml" --from 5 --commit 1 --goals "$work/new.yaml"
  check dds_replan_bad_robot 2 "field 'goals\[0\].robot'" -- timeout 30 "$cipher" replan "$work/dr0.yaml" \
      --instance "$r16" --at 5 --goals "$work/bad-goal.yaml" --domain 202
  # Sent in full, from 80 % of the plan on: only the steps from t0 on travel (one request's worth).
  late=$(awk '/^dt:/ { dt = $2 } /states:/ { n = gsub(/\], \[/, "&") + 1; if (n > m) m = n }
              END { printf "%.1f", int(0.8 * (m - 1)) * dt }' "$work/d4.yaml")
  check dds_replan_sent_in_full 0 "^based_on: .*d4.yaml" -- timeout 60 "$cipher" replan "$work/d4.yaml" \
      --instance "$ex4" --at "$late" --domain 202 --send-plan -q -o "$work/d4r.yaml"
  check dds_replan_in_full_valid 0 "^valid: 4 robots" -- "$cipher" validate "$ex4" "$work/d4r.yaml" \
      --continues "$work/d4.yaml" --from "$late"
  sed "s/^plan_id: .*/plan_id: 0f0e0d0c-0b0a-4908-8706-050403020100/" "$work/dr0.yaml" >"$work/dr-unknown.yaml"
  check dds_replan_unknown_plan 2 "never had a plan of goal 0f0e0d0c" -- timeout 30 "$cipher" replan \
      "$work/dr-unknown.yaml" --instance "$r16" --at 5 --domain 202 -o "$work/x.yaml"
  # The instance's own robot types (robot_types, protocol 5) travel with the goal; the plan
  # file validates against them.
  cat >"$work/custom.yaml" <<'EOF'
environment:
  min: [0, 0]
  max: [18, 8]
  obstacles: []
robot_types:
  - name: amr_large
    like: unicycle_first_order_0_sphere
    radius: 0.5
    v_max: 1.2
  - name: tugger
    like: unicycle_first_order_0
    size: [1.2, 0.7]
robots:
  - type: amr_large
    start: [3, 2, 0]
    goal: [15, 2, 0]
  - type: tugger
    start: [3, 4.5, 0]
    goal: [15, 4.5, 0]
  - type: amr_large
    start: [15, 6.5, 3.14159]
    goal: [3, 6.5, 3.14159]
EOF
  check dds_custom_types_solve 0 "^status: solved" -- timeout 90 "$cipher" plan "$work/custom.yaml" --domain 202 \
      --udp -q -o "$work/custom-plan.yaml"
  check dds_custom_types_valid 0 "^valid: 3 robots" -- "$cipher" validate "$work/custom.yaml" "$work/custom-plan.yaml"
  sed 's/radius: 0.5/radius: -1/' "$work/custom.yaml" >"$work/custom-bad.yaml"
  check dds_custom_type_bad_row 2 "robot_types\[0\]\.radius" -- timeout 30 "$cipher" plan "$work/custom-bad.yaml" \
      --domain 202 --udp -o "$work/x.yaml"
  # A kinodynamic request (second-order unicycles) goes to kino-cipher and comes back with actions.
  check dds_kinodynamic_solves 0 "^planner: kino-cipher" -- timeout 60 "$cipher" plan \
      "$instances/rooms_70x70_second/seeds/4/1.yaml" --domain 202 --udp -q -o "$work/k4.yaml"
  check dds_kinodynamic_valid 0 "^valid: 4 robots" -- "$cipher" validate "$instances/rooms_70x70_second/seeds/4/1.yaml" \
      "$work/k4.yaml"
  check dds_kinodynamic_actions 0 "actions:" -- grep -m1 "actions:" "$work/k4.yaml"
  # Tolerances travel to the server, which plans and validates with them.
  check dds_tolerances_solve 0 "^status: solved" -- timeout 90 "$cipher" plan "$open2" --domain 202 --udp -q \
      --planner kino-cipher --goal-tolerance 0.02 --yaw-tolerance 0.1 -o "$work/dyaw.yaml"
  check dds_tolerances_hold 0 "largest distance" -- within "$work/dyaw.yaml" "$open2" 0.02 0.1
  check dds_tolerances_valid 0 "^valid: 2 robots" -- "$cipher" validate "$open2" "$work/dyaw.yaml" \
      --goal-tolerance 0.02 --yaw-tolerance 0.1
  check dds_bad_input_local 2 "robot 1: field 'start'.*start_in_obstacle" -- "$cipher" plan "$work/occupied.yaml" \
      --domain 202 --udp
  check dds_unknown_planner 2 "unknown planner 'nope'" -- timeout 30 "$cipher" plan \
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

# DDS-Security (docs/SECURITY.md): identities from scripts/security/make-identities.sh, a secure
# server on domain 209; a client with an identity plans, one without sees no server.
make_identities=$(cd "$(dirname "$0")/../.." && pwd)/scripts/security/make-identities.sh
if [ -x "$server" ] && bash "$make_identities" "$work/ids" alice >/dev/null 2>&1; then
  "$server" --domain 209 --workers 1 --id cli-secure --participant-profile cipher_participant_udp \
      --security "$work/ids/server" --log-level warn &
  spid=$!
  check secure_status_lists_server 0 "cli-secure .* yes" -- timeout 20 "$cipher" status --domain 209 --udp \
      --wait 10 --security "$work/ids/alice"
  check secure_plan_solves 0 "^status: solved" -- timeout 60 "$cipher" plan "$ex4" --domain 209 --udp -q \
      --security "$work/ids/alice" -o "$work/s4.yaml"
  check secure_plan_valid 0 "^valid: 4 robots" -- "$cipher" validate "$ex4" "$work/s4.yaml"
  check insecure_client_sees_no_server 3 "no Cipher server" -- timeout 20 "$cipher" status --domain 209 --udp \
      --wait 2
  check security_missing_file 3 "missing cert.pem" -- timeout 20 "$cipher" status --domain 209 --udp \
      --security "$work/ids/ca"
  kill -TERM "$spid"
  wait "$spid"
  src=$?
  if [ "$src" -eq 0 ]; then echo "ok   secure_server_stops_cleanly"; passed=$((passed + 1));
  else echo "FAIL secure_server_stops_cleanly: exit $src"; failed=$((failed + 1)); fi
fi

# cipher export --format rmf (docs/RMF.md): Open-RMF itineraries of the plan written at the top.
check export_rmf 0 "^participants: 4" -- "$cipher" export "$work/p4.yaml" --instance "$ex4" --format rmf \
    --start-ns 1000 --map level_2 -o "$work/p4-rmf.yaml"
check export_rmf_waypoints 0 "time: 1000, position" -- grep -m1 "time: 1000," "$work/p4-rmf.yaml"
check export_rmf_map 0 "map: \"level_2\"" -- grep -m1 "map:" "$work/p4-rmf.yaml"
check export_rmf_footprint 0 "circles: \[\{radius: 0.4\}\]" -- grep -m1 "circles:" "$work/p4-rmf.yaml"
"$cipher" plan "$ex4" --local -q --no-dependencies -o "$work/p4-nodeps.yaml" > /dev/null
check export_rmf_derives 0 "deriving them" -- "$cipher" export "$work/p4-nodeps.yaml" --instance "$ex4" \
    --format rmf --start-ns 1000 --map level_2 -o "$work/p4-rmf-derived.yaml"
check export_rmf_same_dependencies 0 "" -- cmp "$work/p4-rmf.yaml" "$work/p4-rmf-derived.yaml"
check export_unknown_format 2 "field '--format'.*unknown format 'ros'" -- "$cipher" export "$work/p4.yaml" \
    --instance "$ex4" --format ros -o "$work/x-rmf.yaml"
check export_negative_start 2 "field '--start-ns'" -- "$cipher" export "$work/p4.yaml" --instance "$ex4" \
    --format rmf --start-ns -1 -o "$work/x-rmf.yaml"
check export_robot_count 2 "field 'result'.*4 robots, the instance 2" -- "$cipher" export "$work/p4.yaml" \
    --instance "$instances/examples/simple_2_robots.yaml" --format rmf -o "$work/x-rmf.yaml"
sed 's/^status: solved/status: timeout/' "$work/p4.yaml" > "$work/p4-timeout.yaml"
check export_unsolved 2 "field 'status'.*timeout" -- "$cipher" export "$work/p4-timeout.yaml" --instance "$ex4" \
    --format rmf -o "$work/x-rmf.yaml"
sed 's/^couplings: \[\]/couplings: [[0, 1, 3]]/' "$work/p4.yaml" > "$work/p4-coupled.yaml"
check export_coupling_refused 2 "field 'couplings\[0\]'.*robots 0 and 1" -- "$cipher" export "$work/p4-coupled.yaml" \
    --instance "$ex4" --format rmf -o "$work/x-rmf.yaml"

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
