# cipher-server configuration. Every key is optional; the values below are the defaults.
# Flags override: --domain, --workers, --id, --profiles, --participant-profile, --log-level,
# --security.

# DDS domain id (0..232). Clients use the same one (`cipher plan --domain`).
domain: 0
# Unique id of this server in the domain; empty: "<hostname>-<pid>-<n>".
server_id: ""
# Planning threads; 0: one per core.
workers: 0
# Threads one plan may use (planners with a `threads` parameter, e.g. cipher), never more than
# the cores not busy with other goals when it starts; a goal's own `threads` option is capped the
# same way. 0: the cores divided among the workers (at least 1).
planning_threads: 0
# Goals waiting for a worker; one more is rejected with QUEUE_FULL (the queue never grows).
queue_size: 64
# Larger problems are rejected with TOO_MANY_ROBOTS.
max_robots: 256
# Admission limits, the same checks as local planning (core/planning/admission.hpp): more
# obstacles, or a workspace spanning more coarse cells of 5 diameters of the largest robot, are
# rejected with LIMIT_EXCEEDED naming the field. A goal also travels as one sample of at most
# MAX_GOAL_BYTES (60000 bytes, about 1800 boxes; the client refuses larger ones).
max_obstacles: 100000
max_workspace_cells: 250000
# Planner for goals that name none, its options when the goal gives none, and the time limit
# for goals that say 0. Longer time limits are clamped to max_time_limit_s.
default_planner: cipher
default_options: {}
default_time_limit_s: 30
max_time_limit_s: 600
# trace, debug, info, warn, error, off. Every line about a goal carries goal=<uuid>.
log_level: info
# Fast DDS QoS and transports (relative to this file). participant_profile picks the transport:
# cipher_participant_udp (UDP only) or cipher_participant (shared memory + UDP; under a storm of
# clients Fast DDS 2.9 can leave the server's shared-memory input dead, see server/README.md).
profiles: dds/profiles.xml
participant_profile: cipher_participant_udp
# On SIGINT/SIGTERM: no new goals, queued goals answered CANCELED, running goals get this long
# to finish and are then cancelled; every goal is answered before exit (code 0).
shutdown_grace_s: 2
# ServerStatus heartbeat (also re-published on every load change).
status_period_s: 1
# Finished results kept for ResultRequest (re-delivery) and for cancel replies: at most
# result_cache_size of them, holding at most result_cache_mb MB (MiB) of memory; the oldest go
# first. A 32-robot plan of 1000 states per robot holds about 1.6 MB, a 128-robot plan about 6 MB.
# A result larger than the whole bound is sent but not kept (re-fetching it says unknown_goal).
result_cache_size: 256
result_cache_mb: 256
# Solved plans kept for replans that name them by goal id (protocol 6, idl/README.md
# "Replanning"): plan_keep_s seconds after they were sent, at most plan_keep_count of them holding
# at most plan_keep_mb MB (MiB); the oldest go first. A replan naming a plan no longer kept is
# refused with PLAN_EXPIRED (the client may send the plan in full instead).
plan_keep_s: 600
plan_keep_count: 256
plan_keep_mb: 512
# How long a reply waits for the client's readers to be matched (discovery race: a server
# discovering 100 new clients at once matched some of them seconds after their goals arrived).
# Keep it below the clients' response timeout (10 s).
client_match_timeout_s: 8
# Nice increment (0..19) of the planning threads: planning yields the CPU to the DDS threads, so
# discovery and replies stay prompt while every worker plans. 0: same priority as the server.
worker_niceness: 10
# At start, how long to listen for another live server with the same id in the domain; if one
# is found the server refuses to start (exit 3, naming its host and pid). 0: no check.
unique_id_wait_s: 1
# DDS-Security identity folder (relative to this file), made by
# scripts/security/make-identities.sh OUT_DIR ... (use OUT_DIR/server, or OUT_DIR/server-2 for a
# second server): authentication, access control and encryption (docs/SECURITY.md). Empty: off.
# Flag: --security DIR.
security: ""
# With security: identities (certificate CN, e.g. "ops") that may cancel or re-fetch any goal.
# Everyone else acts only on their own goals (the same identity from any process; without
# security, the same participant). Example: admins: [ops]
admins: []
