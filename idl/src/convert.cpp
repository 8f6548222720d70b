#include "cipher/protocol/convert.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <random>
#include <stdexcept>
#include <type_traits>

#include "cipher/model/robot_types.hpp"

namespace cipher::protocol {

GoalIdBytes newGoalId() {
  // One generator per thread, seeded from the OS, so ids from concurrent threads never collide.
  thread_local std::mt19937_64 generator([] {
    std::random_device device;
    std::seed_seq seed{device(), device(), device(), device(), device(), device()};
    return std::mt19937_64(seed);
  }());
  GoalIdBytes id{};
  for (std::size_t i = 0; i < id.size(); i += 8) {
    std::uint64_t bits = generator();
    for (std::size_t k = 0; k < 8; ++k) id[i + k] = static_cast<std::uint8_t>(bits >> (8 * k));
  }
  id[6] = static_cast<std::uint8_t>((id[6] & 0x0F) | 0x40);  // version 4
  id[8] = static_cast<std::uint8_t>((id[8] & 0x3F) | 0x80);  // RFC 4122 variant
  return id;
}

std::string toString(const GoalIdBytes& id) {
  std::string text;
  for (std::size_t i = 0; i < id.size(); ++i) {
    if (i == 4 || i == 6 || i == 8 || i == 10) text += '-';
    text += fmt::format("{:02x}", id[i]);
  }
  return text;
}

std::optional<GoalIdBytes> parseGoalId(const std::string& text) {
  std::string hex;
  for (char c : text) {
    if (c == '-') continue;
    if (!std::isxdigit(static_cast<unsigned char>(c))) return std::nullopt;
    hex += c;
  }
  if (hex.size() != 32) return std::nullopt;
  GoalIdBytes id{};
  for (std::size_t i = 0; i < id.size(); ++i) {
    id[i] = static_cast<std::uint8_t>(std::stoul(hex.substr(2 * i, 2), nullptr, 16));
  }
  return id;
}

long long nowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

// ---- error codes and statuses: the one place where core values meet wire values ----

namespace {

struct InputCodePair {
  InputErrorCode core;
  msg::ErrorCode wire;
};
// Every cipher::InputErrorCode and its wire code (the first block of msg::ErrorCode).
constexpr InputCodePair kInputCodes[] = {
    {InputErrorCode::FileNotFound, msg::ERROR_FILE_NOT_FOUND},
    {InputErrorCode::MalformedYaml, msg::ERROR_MALFORMED_YAML},
    {InputErrorCode::MissingField, msg::ERROR_MISSING_FIELD},
    {InputErrorCode::InvalidValue, msg::ERROR_INVALID_VALUE},
    {InputErrorCode::NonFiniteNumber, msg::ERROR_NON_FINITE_NUMBER},
    {InputErrorCode::UnknownRobotType, msg::ERROR_UNKNOWN_ROBOT_TYPE},
    {InputErrorCode::UnsupportedRobotType, msg::ERROR_UNSUPPORTED_ROBOT_TYPE},
    {InputErrorCode::InvalidWorkspace, msg::ERROR_INVALID_WORKSPACE},
    {InputErrorCode::InvalidObstacle, msg::ERROR_INVALID_OBSTACLE},
    {InputErrorCode::NoRobots, msg::ERROR_NO_ROBOTS},
    {InputErrorCode::TooManyRobots, msg::ERROR_TOO_MANY_ROBOTS},
    {InputErrorCode::StartOutsideWorkspace, msg::ERROR_START_OUTSIDE_WORKSPACE},
    {InputErrorCode::GoalOutsideWorkspace, msg::ERROR_GOAL_OUTSIDE_WORKSPACE},
    {InputErrorCode::StartInObstacle, msg::ERROR_START_IN_OBSTACLE},
    {InputErrorCode::GoalInObstacle, msg::ERROR_GOAL_IN_OBSTACLE},
    {InputErrorCode::StartsOverlap, msg::ERROR_STARTS_OVERLAP},
    {InputErrorCode::GoalsOverlap, msg::ERROR_GOALS_OVERLAP},
    {InputErrorCode::UnknownPlanner, msg::ERROR_UNKNOWN_PLANNER},
    {InputErrorCode::InvalidOption, msg::ERROR_INVALID_OPTION},
    {InputErrorCode::LimitExceeded, msg::ERROR_LIMIT_EXCEEDED},
};

struct StatusPair {
  PlanStatus core;
  msg::GoalStatus wire;
};
constexpr StatusPair kStatuses[] = {
    {PlanStatus::Solved, msg::STATUS_SUCCEEDED},        {PlanStatus::Failed, msg::STATUS_ABORTED},
    {PlanStatus::Timeout, msg::STATUS_TIMED_OUT},       {PlanStatus::Cancelled, msg::STATUS_CANCELED},
    {PlanStatus::InvalidRequest, msg::STATUS_REJECTED},
};

}  // namespace

msg::ErrorCode toWire(InputErrorCode code) {
  for (const auto& pair : kInputCodes) {
    if (pair.core == code) return pair.wire;
  }
  return msg::ERROR_INTERNAL;
}

std::optional<InputErrorCode> fromWire(msg::ErrorCode code) {
  for (const auto& pair : kInputCodes) {
    if (pair.wire == code) return pair.core;
  }
  return std::nullopt;
}

const char* toString(msg::ErrorCode code) {
  if (auto core = fromWire(code)) return cipher::toString(*core);
  switch (code) {
    case msg::ERROR_NONE:
      return "none";
    case msg::ERROR_QUEUE_FULL:
      return "queue_full";
    case msg::ERROR_SERVER_SHUTTING_DOWN:
      return "server_shutting_down";
    case msg::ERROR_DUPLICATE_GOAL_ID:
      return "duplicate_goal_id";
    case msg::ERROR_PROTOCOL_MISMATCH:
      return "protocol_mismatch";
    case msg::ERROR_NO_PLAN_FOUND:
      return "no_plan_found";
    case msg::ERROR_INTERNAL:
      return "internal_error";
    case msg::ERROR_UNKNOWN_GOAL:
      return "unknown_goal";
    case msg::ERROR_NOT_OWNER:
      return "not_owner";
    case msg::ERROR_UNKNOWN_PLAN:
      return "unknown_plan";
    case msg::ERROR_PLAN_EXPIRED:
      return "plan_expired";
    case msg::ERROR_PLAN_NOT_SOLVED:
      return "plan_not_solved";
    default:
      return "unknown_error";
  }
}

bool isInputError(msg::ErrorCode code) {
  return fromWire(code).has_value() || code == msg::ERROR_PROTOCOL_MISMATCH ||
         code == msg::ERROR_DUPLICATE_GOAL_ID || code == msg::ERROR_UNKNOWN_PLAN ||
         code == msg::ERROR_PLAN_EXPIRED || code == msg::ERROR_PLAN_NOT_SOLVED;
}

const char* toString(msg::GoalStatus status) {
  switch (status) {
    case msg::STATUS_SUCCEEDED:
      return "succeeded";
    case msg::STATUS_ABORTED:
      return "aborted";
    case msg::STATUS_CANCELED:
      return "canceled";
    case msg::STATUS_TIMED_OUT:
      return "timed_out";
    case msg::STATUS_REJECTED:
      return "rejected";
    case msg::STATUS_UNKNOWN:
      break;
  }
  return "unknown";
}

msg::GoalStatus toWire(PlanStatus status) {
  for (const auto& pair : kStatuses) {
    if (pair.core == status) return pair.wire;
  }
  return msg::STATUS_ABORTED;
}

PlanStatus planStatusFor(msg::GoalStatus status) {
  for (const auto& pair : kStatuses) {
    if (pair.wire == status) return pair.core;
  }
  return PlanStatus::Failed;  // ABORTED, UNKNOWN
}

// ---- problem ----

namespace {
msg::Vector2 vec(const Eigen::Vector2d& v) {
  msg::Vector2 out;
  out.x(v.x());
  out.y(v.y());
  return out;
}
Eigen::Vector2d vec(const msg::Vector2& v) {
  return {v.x(), v.y()};
}
std::vector<double> values(const Eigen::VectorXd& v) {
  return {v.data(), v.data() + v.size()};
}
Eigen::VectorXd values(const std::vector<double>& v) {
  Eigen::VectorXd out(static_cast<Eigen::Index>(v.size()));
  for (std::size_t i = 0; i < v.size(); ++i) out[static_cast<Eigen::Index>(i)] = v[i];
  return out;
}
}  // namespace

msg::Problem toWire(const Problem& problem) {
  msg::Problem out;
  out.workspace().min(vec(problem.workspace.min));
  out.workspace().max(vec(problem.workspace.max));
  for (const Box& box : problem.workspace.obstacles) {
    msg::Box b;
    b.center(vec(box.center));
    b.size(vec(box.size));
    out.workspace().obstacles().push_back(b);
  }
  for (const Robot& robot : problem.robots) {
    msg::Robot r;
    r.type(robot.type != nullptr ? robot.type->name : std::string());
    r.start(values(robot.start));
    r.goal(values(robot.goal));
    out.robots().push_back(std::move(r));
  }
  for (const RobotTypeRow& row : problem.robotTypes) {
    msg::RobotTypeRow r;
    r.name(row.name);
    r.like(row.like);
    for (const auto& [key, numbers] : row.values) {
      msg::RobotTypeValue value;
      value.key(key);
      value.values(numbers);
      r.values().push_back(std::move(value));
    }
    out.robot_types().push_back(std::move(r));
  }
  return out;
}

namespace {

void requireShort(const std::string& value, const std::string& field, int robot, std::size_t limit) {
  if (value.size() <= limit) return;
  throw InputError(InputErrorCode::LimitExceeded, field, robot,
                   fmt::format("{} is {} characters long, over the limit of {}", field, value.size(), limit));
}

// The rows of a wire problem, within the limits (checked before makeRobotTypes reads any).
std::vector<RobotTypeRow> rowsOf(const msg::Problem& problem, const ProblemWireLimits& limits) {
  const auto& wire = problem.robot_types();
  if (wire.size() > limits.maxRobotTypes) {
    throw InputError(InputErrorCode::LimitExceeded, "robot_types", -1,
                     fmt::format("{} robot types, over the limit of {}", wire.size(), limits.maxRobotTypes));
  }
  std::vector<RobotTypeRow> rows;
  rows.reserve(wire.size());
  for (std::size_t i = 0; i < wire.size(); ++i) {
    const msg::RobotTypeRow& in = wire[i];
    const std::string field = fmt::format("robot_types[{}]", i);
    requireShort(in.name(), field + ".name", -1, limits.maxStringLength);
    requireShort(in.like(), field + ".like", -1, limits.maxStringLength);
    if (in.values().size() > limits.maxRobotTypeValues) {
      throw InputError(InputErrorCode::LimitExceeded, field, -1,
                       fmt::format("{}: {} values, over the limit of {}", field, in.values().size(),
                                   limits.maxRobotTypeValues));
    }
    RobotTypeRow row;
    row.name = in.name();
    row.like = in.like();
    for (std::size_t j = 0; j < in.values().size(); ++j) {
      const msg::RobotTypeValue& value = in.values()[j];
      // Named by its place on the wire: the key is what is too long.
      requireShort(value.key(), fmt::format("{}.values[{}].key", field, j), -1, limits.maxStringLength);
      row.values.emplace_back(value.key(), value.values());
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace

Problem fromWire(const msg::Problem& problem, const ProblemWireLimits& limits) {
  Problem out;
  // The rows first, as an instance file reads them: a robot may name any of them.
  out.robotTypes = rowsOf(problem, limits);
  const std::vector<RobotTypePtr> custom = makeRobotTypes(out.robotTypes);
  out.workspace.min = vec(problem.workspace().min());
  out.workspace.max = vec(problem.workspace().max());
  for (const msg::Box& b : problem.workspace().obstacles()) {
    Box box;
    box.center = vec(b.center());
    box.size = vec(b.size());
    out.workspace.obstacles.push_back(box);
  }
  for (std::size_t i = 0; i < problem.robots().size(); ++i) {
    const msg::Robot& r = problem.robots()[i];
    Robot robot;
    requireShort(r.type(), "type", static_cast<int>(i), limits.maxStringLength);
    robot.type = resolveRobotType(r.type(), custom);
    if (robot.type == nullptr) {
      throw InputError(
          InputErrorCode::UnknownRobotType, "type", static_cast<int>(i),
          fmt::format("unknown robot type '{}' (neither built-in nor in robot_types)", r.type()));
    }
    robot.start = values(r.start());
    robot.goal = values(r.goal());
    out.robots.push_back(std::move(robot));
  }
  return out;
}

void fillGoal(msg::Goal& goal, const PlanRequest& request) {
  goal.planner(request.planner);
  goal.time_limit_s(request.timeLimitS);
  goal.seed(request.seed);
  goal.goal_tolerance(request.goalTolerance);
  // Core: a negative yaw tolerance is "free"; NaN and infinities travel so the server names them.
  const bool yawGiven = !(request.yawTolerance < 0.0) || std::isinf(request.yawTolerance);
  goal.has_yaw_tolerance(yawGiven);
  goal.yaw_tolerance(yawGiven ? request.yawTolerance : 0.0);
  goal.options().clear();
  for (const auto& [name, value] : request.options) {
    msg::Option option;
    option.name(name);
    option.value(value);
    goal.options().push_back(option);
  }
}

PlanRequest requestOf(const msg::Goal& goal) {
  PlanRequest request;
  request.planner = goal.planner();
  request.timeLimitS = goal.time_limit_s();
  request.seed = goal.seed();
  if (goal.goal_tolerance() != 0.0) {
    if (!(goal.goal_tolerance() > 0.0) || !std::isfinite(goal.goal_tolerance())) {
      throw InputError(InputErrorCode::InvalidValue, "goal_tolerance", -1,
                       fmt::format("goal tolerance must be a positive distance in metres (0: the default "
                                   "0.1), got {}",
                                   goal.goal_tolerance()));
    }
    request.goalTolerance = goal.goal_tolerance();
  }
  if (goal.has_yaw_tolerance()) {
    if (!(goal.yaw_tolerance() >= 0.0) || !std::isfinite(goal.yaw_tolerance())) {
      throw InputError(InputErrorCode::InvalidValue, "yaw_tolerance", -1,
                       fmt::format("yaw tolerance must be a finite angle >= 0 in radians (has_yaw_tolerance "
                                   "false: free), got {}",
                                   goal.yaw_tolerance()));
    }
    request.yawTolerance = goal.yaw_tolerance();
  }
  for (const msg::Option& option : goal.options()) request.options[option.name()] = option.value();
  return request;
}

// ---- progress events ----
// Each event's fields are listed once (Wire<E>::fields) and copied in both directions by the same
// code; Wire<E> also names the union member and its kind (the variant's order is the kinds').

namespace {

template <typename A, typename B>
std::enable_if_t<std::is_arithmetic_v<A> && std::is_arithmetic_v<B>> assign(const A& from, B& to) {
  to = static_cast<B>(from);
}
void assign(const std::string& from, std::string& to) {
  to = from;
}
void assign(const Eigen::Vector2d& from, msg::Vector2& to) {
  to = vec(from);
}
void assign(const msg::Vector2& from, Eigen::Vector2d& to) {
  to = vec(from);
}
void assign(const events::ConflictSummary& from, msg::ConflictSummary& to);
void assign(const msg::ConflictSummary& from, events::ConflictSummary& to);
template <typename A, typename B>
void assign(const std::vector<A>& from, std::vector<B>& to) {
  to.resize(from.size());
  for (std::size_t i = 0; i < from.size(); ++i) assign(from[i], to[i]);
}

// f(core field, wire field) for every field; the direction is f's.
struct ToWireField {
  template <typename C, typename W>
  void operator()(const C& core, W& wire) const {
    assign(core, wire);
  }
};
struct FromWireField {
  template <typename C, typename W>
  void operator()(C& core, const W& wire) const {
    assign(wire, core);
  }
};

template <typename Event>
struct Wire;

template <>
struct Wire<events::ConflictSummary> {
  template <typename F, typename E, typename M>
  static void fields(F f, E& e, M& m) {
    f(e.robotA, m.robot_a());
    f(e.robotB, m.robot_b());
    f(e.time, m.time());
    f(e.position, m.position());
  }
};

void assign(const events::ConflictSummary& from, msg::ConflictSummary& to) {
  Wire<events::ConflictSummary>::fields(ToWireField{}, from, to);
}
void assign(const msg::ConflictSummary& from, events::ConflictSummary& to) {
  Wire<events::ConflictSummary>::fields(FromWireField{}, to, from);
}

// The union member of each event: its kind, setter and getter.
#define CIPHER_EVENT_MEMBER(Type, member, kindValue)     \
  using Msg = msg::Type;                                 \
  static constexpr msg::EventKind kind = msg::kindValue; \
  static void put(msg::ProgressEvent& u, Msg&& m) {      \
    u.member(std::move(m));                              \
  }                                                      \
  static const Msg& get(const msg::ProgressEvent& u) {   \
    return u.member();                                   \
  }

template <>
struct Wire<events::PhaseStarted> {
  CIPHER_EVENT_MEMBER(PhaseStarted, phase_started, EVENT_PHASE_STARTED)
  template <typename F, typename E, typename M>
  static void fields(F f, E& e, M& m) {
    f(e.phase, m.phase());
  }
};
template <>
struct Wire<events::PhaseFinished> {
  CIPHER_EVENT_MEMBER(PhaseFinished, phase_finished, EVENT_PHASE_FINISHED)
  template <typename F, typename E, typename M>
  static void fields(F f, E& e, M& m) {
    f(e.phase, m.phase());
    f(e.seconds, m.seconds());
    f(e.success, m.success());
  }
};
template <>
struct Wire<events::RobotPlanned> {
  CIPHER_EVENT_MEMBER(RobotPlanned, robot_planned, EVENT_ROBOT_PLANNED)
  template <typename F, typename E, typename M>
  static void fields(F f, E& e, M& m) {
    f(e.robot, m.robot());
    f(e.seconds, m.seconds());
    f(e.pathLength, m.path_length());
    f(e.success, m.success());
  }
};
template <>
struct Wire<events::MapfSolved> {
  CIPHER_EVENT_MEMBER(MapfSolved, mapf_solved, EVENT_MAPF_SOLVED)
  template <typename F, typename E, typename M>
  static void fields(F f, E& e, M& m) {
    f(e.solved, m.solved());
    f(e.sumOfCosts, m.sum_of_costs());
    f(e.makespan, m.makespan());
    f(e.nodesExpanded, m.nodes_expanded());
    f(e.lowLevelExpansions, m.low_level_expansions());
    f(e.seconds, m.seconds());
    f(e.message, m.message());
  }
};
template <>
struct Wire<events::ConflictsFound> {
  CIPHER_EVENT_MEMBER(ConflictsFound, conflicts_found, EVENT_CONFLICTS_FOUND)
  template <typename F, typename E, typename M>
  static void fields(F f, E& e, M& m) {
    f(e.count, m.count());
    f(e.first, m.first());
  }
};
template <>
struct Wire<events::CellRefined> {
  CIPHER_EVENT_MEMBER(CellRefined, cell_refined, EVENT_CELL_REFINED)
  template <typename F, typename E, typename M>
  static void fields(F f, E& e, M& m) {
    f(e.cell, m.cell());
    f(e.level, m.level());
    f(e.min, m.min());
    f(e.max, m.max());
    f(e.children, m.children());
  }
};
template <>
struct Wire<events::AreaExpanded> {
  CIPHER_EVENT_MEMBER(AreaExpanded, area_expanded, EVENT_AREA_EXPANDED)
  template <typename F, typename E, typename M>
  static void fields(F f, E& e, M& m) {
    f(e.ring, m.ring());
    f(e.cells, m.cells());
    f(e.robots, m.robots());
  }
};
template <>
struct Wire<events::FallbackEntered> {
  CIPHER_EVENT_MEMBER(FallbackEntered, fallback_entered, EVENT_FALLBACK_ENTERED)
  template <typename F, typename E, typename M>
  static void fields(F f, E& e, M& m) {
    f(e.planner, m.planner());
    f(e.reason, m.reason());
  }
};
template <>
struct Wire<events::PlanValidated> {
  CIPHER_EVENT_MEMBER(PlanValidated, plan_validated, EVENT_PLAN_VALIDATED)
  template <typename F, typename E, typename M>
  static void fields(F f, E& e, M& m) {
    f(e.valid, m.valid());
    f(e.violations, m.violations());
    f(e.firstViolation, m.first_violation());
  }
};
template <>
struct Wire<events::Message> {
  CIPHER_EVENT_MEMBER(Note, text_note, EVENT_MESSAGE)
  template <typename F, typename E, typename M>
  static void fields(F f, E& e, M& m) {
    f(e.text, m.text());
  }
};
#undef CIPHER_EVENT_MEMBER

template <std::size_t I = 0>
ProgressEvent eventFromWire(const msg::ProgressEvent& event) {
  if constexpr (I == std::variant_size_v<ProgressEvent>) {
    return events::Message{"unknown progress event"};
  } else {
    using Event = std::variant_alternative_t<I, ProgressEvent>;
    if (event._d() != Wire<Event>::kind) return eventFromWire<I + 1>(event);
    Event out;
    Wire<Event>::fields(FromWireField{}, out, Wire<Event>::get(event));
    return out;
  }
}

}  // namespace

msg::ProgressEvent toWire(const ProgressEvent& event) {
  msg::ProgressEvent out;
  std::visit(
      [&](const auto& e) {
        using W = Wire<std::decay_t<decltype(e)>>;
        typename W::Msg m;
        W::fields(ToWireField{}, e, m);
        W::put(out, std::move(m));
      },
      event);
  return out;
}

ProgressEvent fromWire(const msg::ProgressEvent& event) {
  return eventFromWire(event);
}

// ---- result ----

void fillResultHeader(msg::Result& result, const Plan& plan) {
  result.status(toWire(plan.status));
  result.message(plan.reason);
  result.planner(plan.planner);
  result.planning_time_s(plan.planningTimeS);
  result.dt(plan.dt);
  result.makespan_s(plan.status == PlanStatus::Solved ? plan.makespan() : 0.0);
  result.sum_of_costs(plan.status == PlanStatus::Solved ? plan.sumOfCosts() : 0.0);
  result.stats().clear();
  for (const auto& [name, value] : plan.stats) {
    msg::Statistic stat;
    stat.name(name);
    stat.value(value);
    result.stats().push_back(stat);
  }
  fillResultExtras(result, plan);
}

TrajectoryShape shapeOf(std::size_t robot, const Trajectory& trajectory, const RobotType* type) {
  const auto sameSize = [robot](const std::vector<Eigen::VectorXd>& rows, const char* what) -> std::uint32_t {
    const Eigen::Index dim = rows.empty() ? 0 : rows.front().size();
    for (std::size_t k = 0; k < rows.size(); ++k) {
      if (rows[k].size() != dim) {
        throw std::invalid_argument(
            fmt::format("robot {}: {} {} has {} components, not {}", robot, what, k, rows[k].size(), dim));
      }
    }
    return static_cast<std::uint32_t>(dim);
  };
  TrajectoryShape shape;
  shape.stateDim = trajectory.states.empty()
                       ? static_cast<std::uint32_t>(type != nullptr ? type->stateDim : 0)
                       : sameSize(trajectory.states, "state");
  shape.controlDim = sameSize(trajectory.actions, "control");
  return shape;
}

void fillResult(msg::Result& result, const Problem& problem, const Plan& plan) {
  fillResultHeader(result, plan);
  result.trajectories().clear();
  result.trajectories().reserve(plan.result.size());
  for (std::size_t i = 0; i < plan.result.size(); ++i) {
    const Trajectory& trajectory = plan.result[i];
    const RobotType* type = i < problem.robots.size() ? problem.robots[i].type.get() : nullptr;
    const TrajectoryShape shape = shapeOf(i, trajectory, type);
    msg::RobotTrajectory out;
    out.robot_type(type != nullptr ? type->name : std::string());
    out.state_dim(shape.stateDim);
    out.t().reserve(trajectory.states.size());
    out.states().reserve(trajectory.states.size() * shape.stateDim);
    for (std::size_t k = 0; k < trajectory.states.size(); ++k) {
      const Eigen::VectorXd& s = trajectory.states[k];
      out.t().push_back(static_cast<double>(k) * plan.dt);
      out.states().insert(out.states().end(), s.data(), s.data() + s.size());
    }
    out.control_dim(shape.controlDim);
    out.controls().reserve(trajectory.actions.size() * shape.controlDim);
    for (const Eigen::VectorXd& a : trajectory.actions)
      out.controls().insert(out.controls().end(), a.data(), a.data() + a.size());
    result.trajectories().push_back(std::move(out));
  }
}

void checkTrajectory(int robot, const std::string& typeName, std::size_t stateDim, std::size_t states,
                     std::size_t stateNumbers, std::size_t controlDim, std::size_t controlNumbers) {
  // A built-in type fixes the state size; any other name (one of the request's robot_types
  // rows, which the receiver of a result does not see here, or a newer peer's type) is taken as
  // the wire describes it: position first, at least x and y. The client then checks the plan
  // against the request's own types (checkAgainstRequest).
  const RobotType* type = findRobotType(typeName).get();
  if (type != nullptr ? stateDim != static_cast<std::size_t>(type->stateDim) : stateDim < 2) {
    throw InputError(InputErrorCode::InvalidValue, "states", robot,
                     type != nullptr
                         ? fmt::format("result trajectory has states of dimension {} ({} expects {})",
                                       stateDim, type->name, type->stateDim)
                         : fmt::format("result trajectory has states of dimension {}", stateDim));
  }
  if (stateNumbers != states * stateDim) {
    throw InputError(InputErrorCode::InvalidValue, "states", robot,
                     fmt::format("result trajectory has {} numbers for {} states of dimension {}",
                                 stateNumbers, states, stateDim));
  }
  const std::size_t rows = controlDim == 0 ? 0 : controlNumbers / controlDim;
  if ((controlDim == 0 && controlNumbers != 0) || (controlDim != 0 && controlNumbers % controlDim != 0) ||
      (rows != 0 && rows + 1 != states)) {
    throw InputError(InputErrorCode::InvalidValue, "actions", robot,
                     fmt::format("result trajectory has {} control numbers of dimension {} for {} states",
                                 controlNumbers, controlDim, states));
  }
}

void fillPlanHeader(Plan& plan, const msg::Result& result) {
  plan.status = planStatusFor(result.status());
  plan.planner = result.planner();
  plan.planningTimeS = result.planning_time_s();
  plan.dt = result.dt();
  plan.reason = result.message();
  plan.stats.clear();
  for (const msg::Statistic& stat : result.stats()) plan.stats[stat.name()] = stat.value();
  fillPlanExtras(plan, result);
}

Plan planOf(const msg::Result& result) {
  Plan plan;
  fillPlanHeader(plan, result);
  const auto rowsOf = [](const std::vector<double>& numbers, std::size_t dim) {
    std::vector<Eigen::VectorXd> rows;
    rows.reserve(dim == 0 ? 0 : numbers.size() / dim);
    for (std::size_t k = 0; dim != 0 && k < numbers.size() / dim; ++k) {
      rows.emplace_back(
          Eigen::Map<const Eigen::VectorXd>(numbers.data() + k * dim, static_cast<Eigen::Index>(dim)));
    }
    return rows;
  };
  for (std::size_t i = 0; i < result.trajectories().size(); ++i) {
    const msg::RobotTrajectory& in = result.trajectories()[i];
    checkTrajectory(static_cast<int>(i), in.robot_type(), in.state_dim(), in.t().size(), in.states().size(),
                    in.control_dim(), in.controls().size());
    Trajectory trajectory;
    trajectory.states = rowsOf(in.states(), in.state_dim());
    trajectory.actions = rowsOf(in.controls(), in.control_dim());
    plan.result.push_back(std::move(trajectory));
  }
  return plan;
}

}  // namespace cipher::protocol
