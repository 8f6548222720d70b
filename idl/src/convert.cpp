#include "cipher/protocol/convert.hpp"

#include <fmt/format.h>

#include <chrono>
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

// ---- error codes: the one place where core codes meet wire codes ----

msg::ErrorCode toWire(InputErrorCode code) {
  switch (code) {
    case InputErrorCode::FileNotFound:
      return msg::ERROR_FILE_NOT_FOUND;
    case InputErrorCode::MalformedYaml:
      return msg::ERROR_MALFORMED_YAML;
    case InputErrorCode::MissingField:
      return msg::ERROR_MISSING_FIELD;
    case InputErrorCode::InvalidValue:
      return msg::ERROR_INVALID_VALUE;
    case InputErrorCode::NonFiniteNumber:
      return msg::ERROR_NON_FINITE_NUMBER;
    case InputErrorCode::UnknownRobotType:
      return msg::ERROR_UNKNOWN_ROBOT_TYPE;
    case InputErrorCode::UnsupportedRobotType:
      return msg::ERROR_UNSUPPORTED_ROBOT_TYPE;
    case InputErrorCode::InvalidWorkspace:
      return msg::ERROR_INVALID_WORKSPACE;
    case InputErrorCode::InvalidObstacle:
      return msg::ERROR_INVALID_OBSTACLE;
    case InputErrorCode::NoRobots:
      return msg::ERROR_NO_ROBOTS;
    case InputErrorCode::TooManyRobots:
      return msg::ERROR_TOO_MANY_ROBOTS;
    case InputErrorCode::StartOutsideWorkspace:
      return msg::ERROR_START_OUTSIDE_WORKSPACE;
    case InputErrorCode::GoalOutsideWorkspace:
      return msg::ERROR_GOAL_OUTSIDE_WORKSPACE;
    case InputErrorCode::StartInObstacle:
      return msg::ERROR_START_IN_OBSTACLE;
    case InputErrorCode::GoalInObstacle:
      return msg::ERROR_GOAL_IN_OBSTACLE;
    case InputErrorCode::StartsOverlap:
      return msg::ERROR_STARTS_OVERLAP;
    case InputErrorCode::GoalsOverlap:
      return msg::ERROR_GOALS_OVERLAP;
    case InputErrorCode::UnknownPlanner:
      return msg::ERROR_UNKNOWN_PLANNER;
    case InputErrorCode::InvalidOption:
      return msg::ERROR_INVALID_OPTION;
  }
  return msg::ERROR_INTERNAL;
}

std::optional<InputErrorCode> fromWire(msg::ErrorCode code) {
  switch (code) {
    case msg::ERROR_FILE_NOT_FOUND:
      return InputErrorCode::FileNotFound;
    case msg::ERROR_MALFORMED_YAML:
      return InputErrorCode::MalformedYaml;
    case msg::ERROR_MISSING_FIELD:
      return InputErrorCode::MissingField;
    case msg::ERROR_INVALID_VALUE:
      return InputErrorCode::InvalidValue;
    case msg::ERROR_NON_FINITE_NUMBER:
      return InputErrorCode::NonFiniteNumber;
    case msg::ERROR_UNKNOWN_ROBOT_TYPE:
      return InputErrorCode::UnknownRobotType;
    case msg::ERROR_UNSUPPORTED_ROBOT_TYPE:
      return InputErrorCode::UnsupportedRobotType;
    case msg::ERROR_INVALID_WORKSPACE:
      return InputErrorCode::InvalidWorkspace;
    case msg::ERROR_INVALID_OBSTACLE:
      return InputErrorCode::InvalidObstacle;
    case msg::ERROR_NO_ROBOTS:
      return InputErrorCode::NoRobots;
    case msg::ERROR_TOO_MANY_ROBOTS:
      return InputErrorCode::TooManyRobots;
    case msg::ERROR_START_OUTSIDE_WORKSPACE:
      return InputErrorCode::StartOutsideWorkspace;
    case msg::ERROR_GOAL_OUTSIDE_WORKSPACE:
      return InputErrorCode::GoalOutsideWorkspace;
    case msg::ERROR_START_IN_OBSTACLE:
      return InputErrorCode::StartInObstacle;
    case msg::ERROR_GOAL_IN_OBSTACLE:
      return InputErrorCode::GoalInObstacle;
    case msg::ERROR_STARTS_OVERLAP:
      return InputErrorCode::StartsOverlap;
    case msg::ERROR_GOALS_OVERLAP:
      return InputErrorCode::GoalsOverlap;
    case msg::ERROR_UNKNOWN_PLANNER:
      return InputErrorCode::UnknownPlanner;
    case msg::ERROR_INVALID_OPTION:
      return InputErrorCode::InvalidOption;
    default:
      return std::nullopt;
  }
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
    default:
      return "unknown_error";
  }
}

bool isInputError(msg::ErrorCode code) {
  return fromWire(code).has_value() || code == msg::ERROR_PROTOCOL_MISMATCH ||
         code == msg::ERROR_DUPLICATE_GOAL_ID;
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
  switch (status) {
    case PlanStatus::Solved:
      return msg::STATUS_SUCCEEDED;
    case PlanStatus::Failed:
      return msg::STATUS_ABORTED;
    case PlanStatus::Timeout:
      return msg::STATUS_TIMED_OUT;
    case PlanStatus::Cancelled:
      return msg::STATUS_CANCELED;
    case PlanStatus::InvalidRequest:
      return msg::STATUS_REJECTED;
  }
  return msg::STATUS_ABORTED;
}

PlanStatus planStatusFor(msg::GoalStatus status) {
  switch (status) {
    case msg::STATUS_SUCCEEDED:
      return PlanStatus::Solved;
    case msg::STATUS_TIMED_OUT:
      return PlanStatus::Timeout;
    case msg::STATUS_CANCELED:
      return PlanStatus::Cancelled;
    case msg::STATUS_REJECTED:
      return PlanStatus::InvalidRequest;
    case msg::STATUS_ABORTED:
    case msg::STATUS_UNKNOWN:
      break;
  }
  return PlanStatus::Failed;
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
  return out;
}

Problem fromWire(const msg::Problem& problem) {
  Problem out;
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
    robot.type = findRobotType(r.type());
    if (robot.type == nullptr) {
      throw InputError(InputErrorCode::UnknownRobotType, "type", static_cast<int>(i),
                       fmt::format("unknown robot type '{}'", r.type()));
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
  if (goal.goal_tolerance() > 0.0) request.goalTolerance = goal.goal_tolerance();
  for (const msg::Option& option : goal.options()) request.options[option.name()] = option.value();
  return request;
}

// ---- progress events ----

namespace {
struct ToWire {
  msg::ProgressEvent out;
  void operator()(const events::PhaseStarted& e) {
    msg::PhaseStarted m;
    m.phase(e.phase);
    out.phase_started(m);
  }
  void operator()(const events::PhaseFinished& e) {
    msg::PhaseFinished m;
    m.phase(e.phase);
    m.seconds(e.seconds);
    m.success(e.success);
    out.phase_finished(m);
  }
  void operator()(const events::RobotPlanned& e) {
    msg::RobotPlanned m;
    m.robot(e.robot);
    m.seconds(e.seconds);
    m.path_length(e.pathLength);
    m.success(e.success);
    out.robot_planned(m);
  }
  void operator()(const events::MapfSolved& e) {
    msg::MapfSolved m;
    m.solved(e.solved);
    m.sum_of_costs(e.sumOfCosts);
    m.makespan(e.makespan);
    m.nodes_expanded(e.nodesExpanded);
    m.low_level_expansions(e.lowLevelExpansions);
    m.seconds(e.seconds);
    m.message(e.message);
    out.mapf_solved(m);
  }
  void operator()(const events::ConflictsFound& e) {
    msg::ConflictsFound m;
    m.count(e.count);
    for (const auto& c : e.first) {
      msg::ConflictSummary s;
      s.robot_a(c.robotA);
      s.robot_b(c.robotB);
      s.time(c.time);
      s.position(vec(c.position));
      m.first().push_back(s);
    }
    out.conflicts_found(m);
  }
  void operator()(const events::CellRefined& e) {
    msg::CellRefined m;
    m.cell(e.cell);
    m.level(e.level);
    m.min(vec(e.min));
    m.max(vec(e.max));
    m.children(e.children);
    out.cell_refined(m);
  }
  void operator()(const events::AreaExpanded& e) {
    msg::AreaExpanded m;
    m.ring(e.ring);
    m.cells(e.cells);
    m.robots(std::vector<int32_t>(e.robots.begin(), e.robots.end()));
    out.area_expanded(m);
  }
  void operator()(const events::FallbackEntered& e) {
    msg::FallbackEntered m;
    m.planner(e.planner);
    m.reason(e.reason);
    out.fallback_entered(m);
  }
  void operator()(const events::PlanValidated& e) {
    msg::PlanValidated m;
    m.valid(e.valid);
    m.violations(e.violations);
    m.first_violation(e.firstViolation);
    out.plan_validated(m);
  }
  void operator()(const events::Message& e) {
    msg::Note m;
    m.text(e.text);
    out.text_note(m);
  }
};
}  // namespace

msg::ProgressEvent toWire(const ProgressEvent& event) {
  ToWire visitor;
  std::visit(visitor, event);
  return visitor.out;
}

ProgressEvent fromWire(const msg::ProgressEvent& event) {
  switch (event._d()) {
    case msg::EVENT_PHASE_STARTED:
      return events::PhaseStarted{event.phase_started().phase()};
    case msg::EVENT_PHASE_FINISHED: {
      const auto& m = event.phase_finished();
      return events::PhaseFinished{m.phase(), m.seconds(), m.success()};
    }
    case msg::EVENT_ROBOT_PLANNED: {
      const auto& m = event.robot_planned();
      return events::RobotPlanned{m.robot(), m.seconds(), m.path_length(), m.success()};
    }
    case msg::EVENT_MAPF_SOLVED: {
      const auto& m = event.mapf_solved();
      return events::MapfSolved{m.solved(),         m.sum_of_costs(),         m.makespan(),
                                m.nodes_expanded(), m.low_level_expansions(), m.seconds(),
                                m.message()};
    }
    case msg::EVENT_CONFLICTS_FOUND: {
      const auto& m = event.conflicts_found();
      events::ConflictsFound e;
      e.count = m.count();
      for (const auto& s : m.first())
        e.first.push_back({s.robot_a(), s.robot_b(), s.time(), vec(s.position())});
      return e;
    }
    case msg::EVENT_CELL_REFINED: {
      const auto& m = event.cell_refined();
      return events::CellRefined{m.cell(), m.level(), vec(m.min()), vec(m.max()), m.children()};
    }
    case msg::EVENT_AREA_EXPANDED: {
      const auto& m = event.area_expanded();
      return events::AreaExpanded{m.ring(), m.cells(),
                                  std::vector<int>(m.robots().begin(), m.robots().end())};
    }
    case msg::EVENT_FALLBACK_ENTERED: {
      const auto& m = event.fallback_entered();
      return events::FallbackEntered{m.planner(), m.reason()};
    }
    case msg::EVENT_PLAN_VALIDATED: {
      const auto& m = event.plan_validated();
      return events::PlanValidated{m.valid(), m.violations(), m.first_violation()};
    }
    case msg::EVENT_MESSAGE:
      return events::Message{event.text_note().text()};
  }
  return events::Message{"unknown progress event"};
}

// ---- result ----

void fillResult(msg::Result& result, const Problem& problem, const Plan& plan) {
  result.status(toWire(plan.status));
  result.message(plan.reason);
  result.planner(plan.planner);
  result.planning_time_s(plan.planningTimeS);
  result.dt(plan.dt);
  result.trajectories().clear();
  result.trajectories().reserve(plan.result.size());
  for (std::size_t i = 0; i < plan.result.size(); ++i) {
    const Trajectory& trajectory = plan.result[i];
    const RobotType* type = i < problem.robots.size() ? problem.robots[i].type : nullptr;
    msg::RobotTrajectory out;
    out.robot_type(type != nullptr ? type->name : std::string());
    const Eigen::Index stateDim =
        trajectory.states.empty() ? (type != nullptr ? type->stateDim : 0) : trajectory.states.front().size();
    out.state_dim(static_cast<std::uint32_t>(stateDim));
    out.t().reserve(trajectory.states.size());
    out.states().reserve(trajectory.states.size() * static_cast<std::size_t>(stateDim));
    for (std::size_t k = 0; k < trajectory.states.size(); ++k) {
      const Eigen::VectorXd& s = trajectory.states[k];
      if (s.size() != stateDim) {
        throw std::invalid_argument(
            fmt::format("robot {}: state {} has {} components, not {}", i, k, s.size(), stateDim));
      }
      out.t().push_back(static_cast<double>(k) * plan.dt);
      out.states().insert(out.states().end(), s.data(), s.data() + s.size());
    }
    const Eigen::Index controlDim = trajectory.actions.empty() ? 0 : trajectory.actions.front().size();
    out.control_dim(static_cast<std::uint32_t>(controlDim));
    out.controls().reserve(trajectory.actions.size() * static_cast<std::size_t>(controlDim));
    for (std::size_t k = 0; k < trajectory.actions.size(); ++k) {
      const Eigen::VectorXd& a = trajectory.actions[k];
      if (a.size() != controlDim) {
        throw std::invalid_argument(
            fmt::format("robot {}: control {} has {} components, not {}", i, k, a.size(), controlDim));
      }
      out.controls().insert(out.controls().end(), a.data(), a.data() + a.size());
    }
    result.trajectories().push_back(std::move(out));
  }
  result.makespan_s(plan.status == PlanStatus::Solved ? plan.makespan() : 0.0);
  result.sum_of_costs(plan.status == PlanStatus::Solved ? plan.sumOfCosts() : 0.0);
  result.stats().clear();
  for (const auto& [name, value] : plan.stats) {
    msg::Statistic stat;
    stat.name(name);
    stat.value(value);
    result.stats().push_back(stat);
  }
}

Plan planOf(const msg::Result& result) {
  Plan plan;
  plan.status = planStatusFor(result.status());
  plan.planner = result.planner();
  plan.planningTimeS = result.planning_time_s();
  plan.dt = result.dt();
  plan.reason = result.message();
  for (std::size_t i = 0; i < result.trajectories().size(); ++i) {
    const msg::RobotTrajectory& in = result.trajectories()[i];
    const int robot = static_cast<int>(i);
    const RobotType* type = findRobotType(in.robot_type());
    if (type == nullptr) {
      throw InputError(InputErrorCode::UnknownRobotType, "type", robot,
                       fmt::format("result names unknown robot type '{}'", in.robot_type()));
    }
    const std::size_t stateDim = in.state_dim();
    const std::size_t count = in.t().size();
    if (stateDim != static_cast<std::size_t>(type->stateDim) || in.states().size() != count * stateDim) {
      throw InputError(
          InputErrorCode::InvalidValue, "states", robot,
          fmt::format("result trajectory has {} numbers for {} states of dimension {} ({} expects {})",
                      in.states().size(), count, stateDim, type->name, type->stateDim));
    }
    const std::size_t controlDim = in.control_dim();
    if ((controlDim == 0 && !in.controls().empty()) ||
        (controlDim != 0 && (in.controls().size() % controlDim != 0))) {
      throw InputError(InputErrorCode::InvalidValue, "actions", robot,
                       fmt::format("result trajectory has {} control numbers of dimension {}",
                                   in.controls().size(), controlDim));
    }
    Trajectory trajectory;
    trajectory.states.reserve(count);
    for (std::size_t k = 0; k < count; ++k) {
      trajectory.states.push_back(Eigen::Map<const Eigen::VectorXd>(in.states().data() + k * stateDim,
                                                                    static_cast<Eigen::Index>(stateDim)));
    }
    const std::size_t controls = controlDim == 0 ? 0 : in.controls().size() / controlDim;
    trajectory.actions.reserve(controls);
    for (std::size_t k = 0; k < controls; ++k) {
      trajectory.actions.push_back(Eigen::Map<const Eigen::VectorXd>(in.controls().data() + k * controlDim,
                                                                     static_cast<Eigen::Index>(controlDim)));
    }
    plan.result.push_back(std::move(trajectory));
  }
  for (const msg::Statistic& stat : result.stats()) plan.stats[stat.name()] = stat.value();
  return plan;
}

}  // namespace cipher::protocol
