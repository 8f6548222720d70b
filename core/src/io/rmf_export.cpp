#include "cipher/io/rmf_export.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <tuple>
#include <utility>

#include "cipher/execution/dependencies.hpp"
#include "cipher/model/errors.hpp"
#include "yaml_util.hpp"

namespace cipher {

namespace {

constexpr double kPi = 3.14159265358979323846;
// Velocities closer than this (m/s, rad/s) are one constant-velocity run: floating-point noise of
// the plan's positions, far below anything a robot does.
constexpr double kSameVelocity = 1e-9;

bool same(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return (a - b).cwiseAbs().maxCoeff() <= kSameVelocity;
}

std::int64_t nanoseconds(double seconds) {
  return static_cast<std::int64_t>(std::llround(seconds * 1e9));
}

// (x, y, yaw) of every state, the yaw unwrapped (each step turns by the shortest difference, as
// the validator reads it) so the spline never turns the long way round; 0 for types without yaw.
std::vector<Eigen::Vector3d> poses(const Trajectory& t, const RobotType& type) {
  std::vector<Eigen::Vector3d> out;
  out.reserve(t.states.size());
  for (std::size_t k = 0; k < t.states.size(); ++k) {
    const Eigen::VectorXd& s = t.states[k];
    double yaw = 0.0;
    if (type.yawIndex >= 0) {
      const double raw = s[type.yawIndex];
      yaw = k == 0 ? raw : out.back().z() + std::remainder(raw - t.states[k - 1][type.yawIndex], 2.0 * kPi);
    }
    out.emplace_back(s[0], s[1], yaw);
  }
  return out;
}

void checkInput(const Problem& problem, const Plan& plan, const ExecutionDependencies& deps,
                const RmfExportOptions& options) {
  if (plan.status != PlanStatus::Solved) {
    throw InputError(
        InputErrorCode::InvalidValue, "status", -1,
        fmt::format("only a solved plan can be exported, this one is {}", toString(plan.status)));
  }
  if (plan.result.size() != problem.robots.size()) {
    throw InputError(
        InputErrorCode::InvalidValue, "result", -1,
        fmt::format("the plan has {} robots, the instance {}", plan.result.size(), problem.robots.size()));
  }
  if (options.startNs < 0) {
    throw InputError(InputErrorCode::InvalidValue, "start_ns", -1,
                     fmt::format("the start time must be >= 0 ns, got {}", options.startNs));
  }
  if (!(options.cornerFraction > 0.0 && options.cornerFraction < 0.5) ||
      nanoseconds(options.cornerFraction * plan.dt) < 1) {
    throw InputError(InputErrorCode::InvalidValue, "corner_fraction", -1,
                     "the corner ramp must be in (0, 0.5) of dt and at least 1 ns");
  }
  for (std::size_t i = 0; i < plan.result.size(); ++i) {
    const std::vector<Eigen::VectorXd>& states = plan.result[i].states;
    if (states.empty())
      throw InputError(InputErrorCode::InvalidValue, "result", static_cast<int>(i),
                       "the robot has no states");
    const int size = problem.robots[i].type->stateDim;
    for (std::size_t k = 0; k < states.size(); ++k) {
      if (states[k].size() != size || !states[k].allFinite()) {
        throw InputError(
            InputErrorCode::InvalidValue, fmt::format("result[{}].states[{}]", i, k), static_cast<int>(i),
            fmt::format("a state of {} finite numbers is expected ({})", size, problem.robots[i].type->name));
      }
    }
  }
  for (std::size_t k = 0; k < deps.dependencies.size(); ++k) {
    const Dependency& d = deps.dependencies[k];
    const int n = static_cast<int>(plan.result.size());
    const bool robots = d.robot >= 0 && d.robot < n && d.after >= 0 && d.after < n && d.robot != d.after;
    if (!robots || d.step + 1 >= plan.result[static_cast<std::size_t>(d.robot)].states.size() ||
        d.reached >= plan.result[static_cast<std::size_t>(d.after)].states.size()) {
      throw InputError(InputErrorCode::InvalidValue, fmt::format("dependencies[{}]", k),
                       robots ? d.robot : -1,
                       fmt::format("[{}, {}, {}, {}] names a robot, step or state the plan does not have",
                                   d.robot, d.step, d.after, d.reached));
    }
  }
  if (!deps.couplings.empty()) {
    const Coupling& c = deps.couplings.front();
    throw InputError(InputErrorCode::InvalidValue, "couplings[0]", c.a,
                     fmt::format("robots {} and {} must take their step {} together ({} coupling(s) in all); "
                                 "RMF's traffic dependencies cannot express that (docs/RMF.md)",
                                 c.a, c.b, c.step, deps.couplings.size()));
  }
}

// Smallest distance between the bounding circles of robot `i` and any other robot over [from, to]
// (seconds), an interval inside one step of every robot, where each moves on a straight segment.
double gapDuring(const Problem& problem, const Plan& plan, std::size_t i, double from, double to) {
  double gap = std::numeric_limits<double>::infinity();
  const Trajectory& mine = plan.result[i];
  for (std::size_t j = 0; j < plan.result.size(); ++j) {
    if (j == i) continue;
    const Trajectory& other = plan.result[j];
    const Eigen::Vector2d r0 = other.positionAt(from, plan.dt) - mine.positionAt(from, plan.dt);
    const Eigen::Vector2d d = other.positionAt(to, plan.dt) - mine.positionAt(to, plan.dt) - r0;
    const double dd = d.squaredNorm();
    const double s = dd > 0.0 ? std::clamp(-r0.dot(d) / dd, 0.0, 1.0) : 0.0;
    gap = std::min(gap, (r0 + s * d).norm() - problem.robots[i].radius() - problem.robots[j].radius());
  }
  return gap;
}

// The ramp (ns) on either side of every state of robot `i` where it stops. Inside a ramp the curve
// is on the plan's segment but up to 4/27 of the ramp's length ahead of (before the corner) or
// behind (after it) the plan. Where other robots pass closer than that, the ramp is shortened so
// the curve departs from the plan by at most half the smallest gap between bounding circles near
// the corner (the other robot's own ramps take at most the other half), but never below 1 ns
// (a departure of under 1e-9 m at the speeds of these robots).
std::vector<std::int64_t> cornerRamps(const Problem& problem, const Plan& plan, std::size_t i,
                                      const std::vector<Eigen::Vector3d>& pose, std::int64_t longest) {
  const std::size_t n = pose.size() - 1;
  std::vector<std::int64_t> out(n + 1, longest);
  const Footprint& footprint = problem.robots[i].type->footprint;
  // A footprint point moves at most this fast at velocity v (the yaw turns a box, not a disk).
  const double arm =
      footprint.shape == FootprintShape::Disk && !footprint.trailer ? 0.0 : footprint.boundingRadius();
  const auto pointSpeed = [&](const Eigen::Vector3d& v) {
    return v.head<2>().norm() + arm * std::abs(v.z());
  };
  const double window = static_cast<double>(longest) * 1e-9;
  for (std::size_t b = 1; b <= n; ++b) {
    const Eigen::Vector3d in = (pose[b] - pose[b - 1]) / plan.dt;
    const Eigen::Vector3d next =
        b < n ? Eigen::Vector3d((pose[b + 1] - pose[b]) / plan.dt) : Eigen::Vector3d::Zero();
    const double speed = std::max(pointSpeed(in), pointSpeed(next));
    if (same(in, next) || speed <= 0.0) continue;
    const double t = static_cast<double>(b) * plan.dt;
    const double gap =
        std::min(gapDuring(problem, plan, i, t - window, t), gapDuring(problem, plan, i, t, t + window));
    const double allowed = gap > 0.0 ? gap / (2.0 * (4.0 / 27.0) * speed) : 0.0;
    out[b] = std::clamp(static_cast<std::int64_t>(std::floor(std::min(allowed, window) * 1e9)),
                        std::int64_t{1}, longest);
  }
  return out;
}

// Builds one robot's waypoints. Between consecutive breakpoints (corners, checkpoints, the ends)
// the plan moves at the constant chord velocity W; the Hermite spline of two waypoints that both
// carry W is exactly that straight, uniform motion. A corner (or the end) is a waypoint at rest;
// the runs next to it get an extra waypoint one ramp away that carries W, so only the ramp itself
// departs from the plan (along the plan's own segment: never off its path).
class RouteBuilder {
 public:
  RouteBuilder(const std::vector<Eigen::Vector3d>& pose, double dt, std::vector<std::int64_t> rampNs,
               std::int64_t startNs)
      : pose_(pose), dt_(dt), rampNs_(std::move(rampNs)), startNs_(startNs) {}

  std::vector<RmfWaypoint> build(const std::set<std::size_t>& checkpoints, double makespan,
                                 std::vector<std::size_t>& stateWaypoint) {
    const std::size_t n = pose_.size() - 1;
    std::vector<std::size_t> breaks = {0};
    for (std::size_t k = 1; k < n; ++k) {
      if (isCorner(k) || checkpoints.count(k) != 0) breaks.push_back(k);
    }
    if (n > 0) breaks.push_back(n);
    stateWaypoint.assign(n + 1, kNotAWaypoint);
    for (std::size_t b = 0; b + 1 < breaks.size(); ++b) {
      const std::size_t from = breaks[b];
      const std::size_t to = breaks[b + 1];
      const Eigen::Vector3d w = (pose_[to] - pose_[from]) / (static_cast<double>(to - from) * dt_);
      const bool moving = !same(w, Eigen::Vector3d::Zero());
      const bool startsAtRest = from > 0 && isCorner(from);
      const bool endsAtRest = to == n || isCorner(to);
      if (b == 0) add(from, pose_[from], w, stateWaypoint);
      if (startsAtRest && moving) ramp(from, rampNs_[from], w);
      if (endsAtRest && moving) ramp(to, -rampNs_[to], w);
      add(to, pose_[to], endsAtRest ? Eigen::Vector3d::Zero() : w, stateWaypoint);
    }
    if (n == 0) add(0, pose_[0], Eigen::Vector3d::Zero(), stateWaypoint);
    if (makespan > static_cast<double>(n) * dt_)
      push(nanoseconds(makespan), pose_[n], Eigen::Vector3d::Zero());
    return std::move(out_);
  }

 private:
  Eigen::Vector3d step(std::size_t k) const { return (pose_[k + 1] - pose_[k]) / dt_; }
  bool isCorner(std::size_t k) const { return !same(step(k - 1), step(k)); }
  std::int64_t time(std::size_t k) const { return nanoseconds(static_cast<double>(k) * dt_); }

  void push(std::int64_t t, const Eigen::Vector3d& p, const Eigen::Vector3d& v) {
    RmfWaypoint w;
    w.time = startNs_ + t;
    w.position = p;
    w.velocity = v;
    out_.push_back(w);
  }
  // The waypoint `offset` ns from state k (after it when positive), on the plan's straight step.
  void ramp(std::size_t k, std::int64_t offset, const Eigen::Vector3d& w) {
    push(time(k) + offset, pose_[k] + w * (static_cast<double>(offset) * 1e-9), w);
  }
  void add(std::size_t k, const Eigen::Vector3d& p, const Eigen::Vector3d& v,
           std::vector<std::size_t>& index) {
    index[k] = out_.size();
    push(time(k), p, v);
  }

  const std::vector<Eigen::Vector3d>& pose_;
  double dt_;
  std::vector<std::int64_t> rampNs_;
  std::int64_t startNs_;
  std::vector<RmfWaypoint> out_;
};

// The states each robot's dependencies refer to (its own waits and the states others wait for).
std::vector<std::set<std::size_t>> checkpointStates(std::size_t robots, const ExecutionDependencies& deps) {
  std::vector<std::set<std::size_t>> out(robots);
  for (const Dependency& d : deps.dependencies) {
    out[static_cast<std::size_t>(d.robot)].insert(d.step);
    out[static_cast<std::size_t>(d.after)].insert(d.reached);
  }
  return out;
}

// Each robot's dependencies as RMF's: its route waits at the waypoint of state `step` for the
// other's waypoint of state `reached`. rmf_traffic keeps one dependent checkpoint per checkpoint
// waited for (a map keyed by the latter), so of several only the earliest is written: a robot
// passes its checkpoints in order, so the later ones hold whenever the earliest does.
void addDependencies(RmfExport& out, const ExecutionDependencies& deps, std::uint64_t planId) {
  std::map<std::tuple<int, int, std::size_t>, std::size_t> earliest;
  for (const Dependency& d : deps.dependencies) {
    const auto key = std::make_tuple(d.robot, d.after, d.reached);
    const auto it = earliest.find(key);
    if (it == earliest.end() || d.step < it->second) earliest[key] = d.step;
  }
  for (const auto& [key, step] : earliest) {
    const auto [robot, after, reached] = key;
    RmfParticipant& p = out.participants[static_cast<std::size_t>(robot)];
    const RmfParticipant& other = out.participants[static_cast<std::size_t>(after)];
    RmfDependency dep;
    dep.dependentCheckpoint = p.stateWaypoint[step];
    dep.onParticipant = other.id;
    dep.onPlan = planId;
    dep.onRoute = 0;
    dep.onCheckpoint = other.stateWaypoint[reached];
    p.itinerary.front().dependencies.push_back(dep);
  }
  for (RmfParticipant& p : out.participants) {
    std::vector<RmfDependency>& list = p.itinerary.front().dependencies;
    std::sort(list.begin(), list.end(), [](const RmfDependency& a, const RmfDependency& b) {
      return std::tie(a.dependentCheckpoint, a.onParticipant, a.onCheckpoint) <
             std::tie(b.dependentCheckpoint, b.onParticipant, b.onCheckpoint);
    });
  }
}

// A double-quoted YAML scalar.
std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c == '\n' ? ' ' : c;
  }
  return out + "\"";
}

std::string vector3(const Eigen::Vector3d& v) {
  return yamlutil::flowVector(Eigen::VectorXd(v));
}

}  // namespace

RmfExport exportRmf(const Problem& problem, const Plan& plan,
                    const std::optional<ExecutionDependencies>& given, const RmfExportOptions& options) {
  checkInput(problem, plan, given.value_or(ExecutionDependencies{}), options);
  const ExecutionDependencies deps = given ? *given : deriveDependencies(problem, plan);
  if (!given) checkInput(problem, plan, deps, options);  // a derived coupling is refused too
  RmfExport out;
  out.startNs = options.startNs;
  out.planId = options.planId;
  out.dt = plan.dt;
  const std::vector<std::set<std::size_t>> checkpoints = checkpointStates(plan.result.size(), deps);
  const double makespan = plan.makespan();
  const std::int64_t longest = nanoseconds(options.cornerFraction * plan.dt);
  std::size_t shortened = 0;
  for (std::size_t i = 0; i < plan.result.size(); ++i) {
    const RobotType& type = *problem.robots[i].type;
    RmfParticipant p;
    p.id = i;
    p.name = fmt::format("robot_{}", i);
    p.owner = options.owner;
    p.radius = type.footprint.boundingRadius();
    const std::vector<Eigen::Vector3d> pose = poses(plan.result[i], type);
    std::vector<std::int64_t> ramps = cornerRamps(problem, plan, i, pose, longest);
    for (std::size_t k = 0; k < ramps.size(); ++k) shortened += ramps[k] < longest ? 1 : 0;
    RouteBuilder builder(pose, plan.dt, std::move(ramps), options.startNs);
    RmfRoute route;
    route.map = options.map;
    route.waypoints = builder.build(checkpoints[i], makespan, p.stateWaypoint);
    for (std::size_t k : checkpoints[i]) route.checkpoints.push_back(p.stateWaypoint[k]);
    for (std::size_t k = 1; k < route.waypoints.size(); ++k) {
      if (route.waypoints[k].time <= route.waypoints[k - 1].time) {
        throw InputError(InputErrorCode::InvalidValue, "dt", static_cast<int>(i),
                         "waypoints would share a time: dt is too short for nanosecond times");
      }
    }
    p.itinerary.push_back(std::move(route));
    out.participants.push_back(std::move(p));
  }
  addDependencies(out, deps, options.planId);
  out.shortenedRamps = shortened;
  return out;
}

std::string formatRmf(const RmfExport& exported) {
  std::string out;
  out += "# Open-RMF traffic itineraries (rmf_traffic_msgs shapes), written by cipher export; docs/RMF.md\n";
  out += "format: rmf_traffic\n";
  out += fmt::format("start_ns: {}\n", exported.startNs);
  out += fmt::format("plan_id: {}\n", exported.planId);
  out += "participants:\n";
  for (const RmfParticipant& p : exported.participants) {
    out += fmt::format("  - id: {}\n", p.id);
    out += "    description:  # ParticipantDescription\n";
    out += fmt::format("      name: {}\n      owner: {}\n", quoted(p.name), quoted(p.owner));
    out += fmt::format("      responsiveness: {}  # RX_UNRESPONSIVE\n", static_cast<int>(p.responsiveness));
    out += "      profile:\n";
    out += "        footprint: {type: 2, index: 0}  # ConvexShape CIRCLE, circles[0]\n";
    out += "        vicinity: {type: 2, index: 0}\n";
    out += fmt::format("        shape_context: {{boxes: [], circles: [{{radius: {}}}]}}\n",
                       yamlutil::number(p.radius));
    out += "    itinerary:  # Route[]\n";
    for (const RmfRoute& r : p.itinerary) {
      out += fmt::format("      - map: {}\n", quoted(r.map));
      out +=
          "        trajectory:\n          waypoints:  # {time ns, position [x, y, yaw], velocity [vx, vy, "
          "w]}\n";
      for (const RmfWaypoint& w : r.waypoints) {
        out += fmt::format("            - {{time: {}, position: {}, velocity: {}}}\n", w.time,
                           vector3(w.position), vector3(w.velocity));
      }
      out += fmt::format("        checkpoints: [{}]\n", fmt::join(r.checkpoints, ", "));
      out += r.dependencies.empty() ? "        dependencies: []\n" : "        dependencies:\n";
      for (const RmfDependency& d : r.dependencies) {
        out += fmt::format(
            "          - {{dependent_checkpoint: {}, on_participant: {}, on_plan: {}, on_route: {}, "
            "on_checkpoint: {}}}\n",
            d.dependentCheckpoint, d.onParticipant, d.onPlan, d.onRoute, d.onCheckpoint);
      }
    }
  }
  return out;
}

RmfSample sampleRoute(const RmfRoute& route, double t) {
  const std::vector<RmfWaypoint>& w = route.waypoints;
  RmfSample s;
  if (w.empty()) return s;
  const auto seconds = [&](std::size_t k) { return static_cast<double>(w[k].time - w.front().time) * 1e-9; };
  if (t <= 0.0 || w.size() == 1) {
    s.position = w.front().position;
    s.velocity = t <= 0.0 && w.size() > 1 ? w.front().velocity : Eigen::Vector3d::Zero();
    return s;
  }
  if (t >= seconds(w.size() - 1)) {
    s.position = w.back().position;
    return s;
  }
  // The segment [k, k + 1] holding t.
  std::size_t lo = 0;
  std::size_t hi = w.size() - 1;
  while (hi - lo > 1) {
    const std::size_t mid = (lo + hi) / 2;
    (seconds(mid) <= t ? lo : hi) = mid;
  }
  const double t0 = seconds(lo);
  const double span = seconds(hi) - t0;
  const double u = (t - t0) / span;
  const double u2 = u * u;
  const double u3 = u2 * u;
  const Eigen::Vector3d& p0 = w[lo].position;
  const Eigen::Vector3d& p1 = w[hi].position;
  const Eigen::Vector3d m0 = w[lo].velocity * span;
  const Eigen::Vector3d m1 = w[hi].velocity * span;
  s.position = (2 * u3 - 3 * u2 + 1) * p0 + (u3 - 2 * u2 + u) * m0 + (-2 * u3 + 3 * u2) * p1 + (u3 - u2) * m1;
  s.velocity =
      ((6 * u2 - 6 * u) * p0 + (3 * u2 - 4 * u + 1) * m0 + (-6 * u2 + 6 * u) * p1 + (3 * u2 - 2 * u) * m1) /
      span;
  return s;
}

Plan sampledPlan(const Problem& problem, const Plan& plan, const RmfExport& exported, double step) {
  Plan out;
  out.status = PlanStatus::Solved;
  out.planner = plan.planner;
  out.dt = step;
  for (std::size_t i = 0; i < exported.participants.size(); ++i) {
    const RobotType& type = *problem.robots[i].type;
    const RmfRoute& route = exported.participants[i].itinerary.front();
    const Trajectory& planned = plan.result[i];
    const double end = static_cast<double>(route.waypoints.back().time - route.waypoints.front().time) * 1e-9;
    const auto samples = static_cast<std::size_t>(std::llround(end / step));
    Trajectory t;
    for (std::size_t m = 0; m <= samples; ++m) {
      const double time = static_cast<double>(m) * step;
      const RmfSample s = sampleRoute(route, time);
      // Components the curve does not carry (a trailer's yaw): the plan's, linear between samples.
      const double at = std::min(time / plan.dt, static_cast<double>(planned.states.size() - 1));
      const auto k = std::min(static_cast<std::size_t>(at), planned.states.size() - 1);
      const std::size_t next = std::min(k + 1, planned.states.size() - 1);
      Eigen::VectorXd state =
          planned.states[k] + (at - static_cast<double>(k)) * (planned.states[next] - planned.states[k]);
      state[0] = s.position.x();
      state[1] = s.position.y();
      if (type.yawIndex >= 0) state[type.yawIndex] = s.position.z();
      if (type.dynamics == Dynamics::DoubleIntegrator) {
        state[2] = s.velocity.x();
        state[3] = s.velocity.y();
      } else if (type.dynamics == Dynamics::UnicycleSecondOrder) {
        state[3] = s.velocity.x() * std::cos(s.position.z()) + s.velocity.y() * std::sin(s.position.z());
        state[4] = s.velocity.z();
      }
      t.states.push_back(state);
    }
    out.result.push_back(std::move(t));
  }
  return out;
}

}  // namespace cipher
