#include "cipher/model/robot_types.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>

#include "cipher/model/errors.hpp"

namespace cipher {

const char* toString(Dynamics dynamics) {
  switch (dynamics) {
    case Dynamics::None:
      return "none";
    case Dynamics::UnicycleFirstOrder:
      return "unicycle_first_order";
    case Dynamics::UnicycleSecondOrder:
      return "unicycle_second_order";
    case Dynamics::DoubleIntegrator:
      return "double_integrator";
    case Dynamics::SingleIntegrator:
      return "single_integrator";
    case Dynamics::Car:
      return "car";
    case Dynamics::CarWithTrailer:
      return "car_with_trailer";
  }
  return "unknown";
}

bool atRest(const RobotType& type, const Eigen::VectorXd& state) {
  for (int c : type.velocityIndices) {
    if (c < state.size() && std::abs(state[c]) > kRestTolerance) return false;
  }
  return true;
}

double Trailer::reach() const {
  return std::hypot(hitchLength + 0.5 * length, 0.5 * width);
}

double Footprint::bodyRadius() const {
  if (shape == FootprintShape::Disk) return radius;
  return 0.5 * std::hypot(length, width);
}

double Footprint::boundingRadius() const {
  const double body = bodyRadius();
  return trailer ? std::max(body, trailer->reach()) : body;
}

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = 3.14159265358979323846;

// Explicit Euler steps, the integration docs/FORMATS.md specifies: every right-hand side uses
// the state at the start of the step, so between two states the position moves in a straight
// line at constant speed.
Eigen::VectorXd propagateUnicycleFirstOrder(const Eigen::VectorXd& s, const Eigen::VectorXd& u, double dt) {
  Eigen::VectorXd next = s;
  next[0] += u[0] * std::cos(s[2]) * dt;
  next[1] += u[0] * std::sin(s[2]) * dt;
  next[2] += u[1] * dt;
  return next;
}

// State (x, y, yaw, v, w), action (a, w_dot).
Eigen::VectorXd propagateUnicycleSecondOrder(const Eigen::VectorXd& s, const Eigen::VectorXd& u, double dt) {
  Eigen::VectorXd next = s;
  next[0] += s[3] * std::cos(s[2]) * dt;
  next[1] += s[3] * std::sin(s[2]) * dt;
  next[2] += s[4] * dt;
  next[3] += u[0] * dt;
  next[4] += u[1] * dt;
  return next;
}

// State (x, y, vx, vy), action (ax, ay).
Eigen::VectorXd propagateDoubleIntegrator(const Eigen::VectorXd& s, const Eigen::VectorXd& u, double dt) {
  Eigen::VectorXd next = s;
  next[0] += s[2] * dt;
  next[1] += s[3] * dt;
  next[2] += u[0] * dt;
  next[3] += u[1] * dt;
  return next;
}

// State (x, y), action (vx, vy).
Eigen::VectorXd propagateSingleIntegrator(const Eigen::VectorXd& s, const Eigen::VectorXd& u, double dt) {
  Eigen::VectorXd next = s;
  next[0] += u[0] * dt;
  next[1] += u[1] * dt;
  return next;
}

// Kinematic car (bicycle model), state (x, y, yaw[, trailer_yaw]), action (v, steering):
// yaw' = v tan(steering) / wheelbase; a trailer hitched at (x, y) turns with
// trailer_yaw' = v sin(yaw - trailer_yaw) / hitch_length.
Propagator carPropagator(double wheelbase, double hitchLength) {
  return [wheelbase, hitchLength](const Eigen::VectorXd& s, const Eigen::VectorXd& u, double dt) {
    Eigen::VectorXd next = s;
    next[0] += u[0] * std::cos(s[2]) * dt;
    next[1] += u[0] * std::sin(s[2]) * dt;
    next[2] += u[0] * std::tan(u[1]) / wheelbase * dt;
    if (hitchLength > 0.0) next[3] += u[0] * std::sin(s[2] - s[3]) / hitchLength * dt;
    return next;
  };
}

RobotType makeType(std::string name, Footprint footprint, std::vector<std::string> stateNames,
                   std::vector<std::string> actionNames, int yawIndex, Dynamics dynamics) {
  RobotType t;
  t.name = std::move(name);
  t.footprint = footprint;
  t.stateDim = static_cast<int>(stateNames.size());
  t.stateNames = std::move(stateNames);
  t.actionNames = std::move(actionNames);
  t.yawIndex = yawIndex;
  t.dynamics = dynamics;
  t.stateLower.assign(t.stateNames.size(), -kInf);
  t.stateUpper.assign(t.stateNames.size(), kInf);
  return t;
}

// The values that follow from the others: the propagator (with the row's own parameters), the
// geometric speed and whether geometric planners accept the type. Called for every built-in row
// and again for every custom row after its overrides.
void derive(RobotType& t) {
  switch (t.dynamics) {
    case Dynamics::UnicycleFirstOrder:
      t.propagate = propagateUnicycleFirstOrder;
      t.maxSpeed = std::min(-t.actionLower[0], t.actionUpper[0]);
      // A disk turning on the spot is a disk moving at will; a box is not (its yaw matters).
      t.geometricSupported = t.footprint.shape == FootprintShape::Disk;
      break;
    case Dynamics::UnicycleSecondOrder:
      t.propagate = propagateUnicycleSecondOrder;
      t.maxSpeed = std::min(-t.stateLower[3], t.stateUpper[3]);
      t.geometricSupported = false;
      break;
    case Dynamics::DoubleIntegrator:
      t.propagate = propagateDoubleIntegrator;
      // |vx|, |vy| <= v bounds the speed by v sqrt(2).
      t.maxSpeed = std::hypot(std::min(-t.stateLower[2], t.stateUpper[2]),
                              std::min(-t.stateLower[3], t.stateUpper[3]));
      t.geometricSupported = false;
      break;
    case Dynamics::SingleIntegrator:
      t.propagate = propagateSingleIntegrator;
      // A straight step at speed v is within the per-axis bounds in every direction.
      t.maxSpeed = std::min({-t.actionLower[0], t.actionUpper[0], -t.actionLower[1], t.actionUpper[1]});
      t.geometricSupported = t.footprint.shape == FootprintShape::Disk;
      break;
    case Dynamics::Car:
    case Dynamics::CarWithTrailer:
      t.propagate = carPropagator(t.wheelbase, t.footprint.trailer ? t.footprint.trailer->hitchLength : 0.0);
      t.maxSpeed = t.actionUpper[0];
      t.geometricSupported = false;
      break;
    case Dynamics::None:
      break;
  }
}

// Parameters follow the public dynobench models of each type (docs/FORMATS.md lists them with
// their sources).
std::vector<RobotTypePtr> makeTable() {
  const Footprint disk04{FootprintShape::Disk, 0.4, 0.0, 0.0, std::nullopt};
  const Footprint disk01{FootprintShape::Disk, 0.1, 0.0, 0.0, std::nullopt};
  const Footprint box{FootprintShape::Box, 0.0, 0.5, 0.25, std::nullopt};
  std::vector<RobotType> table;

  RobotType first = makeType("unicycle_first_order_0_sphere", disk04, {"x", "y", "yaw"}, {"v", "w"}, 2,
                             Dynamics::UnicycleFirstOrder);
  first.actionLower = {-0.5, -0.5};
  first.actionUpper = {0.5, 0.5};
  table.push_back(first);

  RobotType firstBox = first;
  firstBox.name = "unicycle_first_order_0";
  firstBox.footprint = box;
  table.push_back(std::move(firstBox));

  RobotType second = makeType("unicycle_second_order_0", box, {"x", "y", "yaw", "v", "w"}, {"a", "w_dot"}, 2,
                              Dynamics::UnicycleSecondOrder);
  second.actionLower = {-0.25, -0.25};
  second.actionUpper = {0.25, 0.25};
  second.stateLower = {-kInf, -kInf, -kInf, -0.5, -0.5};
  second.stateUpper = {kInf, kInf, kInf, 0.5, 0.5};
  second.velocityIndices = {3, 4};
  second.omittableTrailing = 1;  // the shared instances give [x, y, yaw, v]
  table.push_back(std::move(second));

  RobotType dint = makeType("double_integrator_0", disk01, {"x", "y", "vx", "vy"}, {"ax", "ay"}, -1,
                            Dynamics::DoubleIntegrator);
  dint.actionLower = {-1.0, -1.0};
  dint.actionUpper = {1.0, 1.0};
  dint.stateLower = {-kInf, -kInf, -1.0, -1.0};
  dint.stateUpper = {kInf, kInf, 1.0, 1.0};
  dint.velocityIndices = {2, 3};
  table.push_back(std::move(dint));

  RobotType single =
      makeType("single_integrator_0", disk01, {"x", "y"}, {"vx", "vy"}, -1, Dynamics::SingleIntegrator);
  single.actionLower = {-0.5, -0.5};
  single.actionUpper = {0.5, 0.5};
  table.push_back(std::move(single));

  RobotType car = makeType("car_first_order_0", box, {"x", "y", "yaw"}, {"v", "steering"}, 2, Dynamics::Car);
  car.actionLower = {-0.1, -kPi / 3.0};
  car.actionUpper = {0.5, kPi / 3.0};
  car.wheelbase = 0.25;
  table.push_back(car);

  RobotType trailer = car;
  trailer.name = "car_first_order_with_1_trailers_0";
  trailer.dynamics = Dynamics::CarWithTrailer;
  trailer.stateNames = {"x", "y", "yaw", "trailer_yaw"};
  trailer.stateDim = 4;
  trailer.stateLower.assign(4, -kInf);
  trailer.stateUpper.assign(4, kInf);
  trailer.footprint.trailer = Trailer{0.3, 0.25, 0.5, 3};
  trailer.hitchAngleMax = kPi / 4.0;
  table.push_back(std::move(trailer));

  std::vector<RobotTypePtr> out;
  for (RobotType& t : table) {
    derive(t);
    out.push_back(std::make_shared<const RobotType>(std::move(t)));
  }
  return out;
}

}  // namespace

const std::vector<RobotTypePtr>& robotTypes() {
  static const std::vector<RobotTypePtr> table = makeTable();
  return table;
}

const std::vector<std::pair<std::string, std::string>>& robotTypeAliases() {
  static const std::vector<std::pair<std::string, std::string>> aliases = {
      {"unicycle_first_order", "unicycle_first_order_0"},
      {"single_integrator", "single_integrator_0"},
  };
  return aliases;
}

RobotTypePtr findRobotType(std::string_view name) {
  for (const auto& [alias, target] : robotTypeAliases()) {
    if (alias == name) name = target;
  }
  for (const RobotTypePtr& t : robotTypes()) {
    if (t->name == name) return t;
  }
  return nullptr;
}

RobotTypePtr resolveRobotType(std::string_view name, const std::vector<RobotTypePtr>& custom) {
  for (const RobotTypePtr& t : custom) {
    if (t != nullptr && t->name == name) return t;
  }
  return findRobotType(name);
}

// ---- custom rows ----------------------------------------------------------------------------

namespace {

constexpr double kMaxSize = 100.0;   // m: larger than any mobile robot; a typo beyond it
constexpr double kMaxSpeed = 100.0;  // m/s
constexpr double kMaxRate = 100.0;   // rad/s, rad/s^2, m/s^2

RobotTypeKey key(std::string name, int count, std::string unit, double lower, double upper,
                 std::string description) {
  return RobotTypeKey{std::move(name), count, std::move(unit), lower, upper, std::move(description), false};
}

bool hasHeading(const RobotType& t) {
  return t.yawIndex >= 0;
}

}  // namespace

std::vector<RobotTypeKey> robotTypeKeys(const RobotType& base) {
  std::vector<RobotTypeKey> keys;
  keys.push_back(key("radius", 1, "m", 0.0, kMaxSize / 2.0, "disk footprint of this radius"));
  if (hasHeading(base)) {
    keys.push_back(key("size", 2, "m", 0.0, kMaxSize,
                       "box footprint [length along the heading, width], centred on (x, y)"));
  }
  switch (base.dynamics) {
    case Dynamics::UnicycleFirstOrder:
      keys.push_back(key("v_max", 1, "m/s", 0.0, kMaxSpeed, "|v| <= v_max (forwards and backwards)"));
      keys.push_back(key("w_max", 1, "rad/s", 0.0, kMaxRate, "|w| <= w_max"));
      break;
    case Dynamics::UnicycleSecondOrder:
      keys.push_back(key("v_max", 1, "m/s", 0.0, kMaxSpeed, "state bound |v| <= v_max"));
      keys.push_back(key("w_max", 1, "rad/s", 0.0, kMaxRate, "state bound |w| <= w_max"));
      keys.push_back(key("a_max", 1, "m/s^2", 0.0, kMaxRate, "|a| <= a_max"));
      keys.push_back(key("w_dot_max", 1, "rad/s^2", 0.0, kMaxRate, "|w_dot| <= w_dot_max"));
      break;
    case Dynamics::DoubleIntegrator:
      keys.push_back(key("v_max", 1, "m/s", 0.0, kMaxSpeed, "state bounds |vx|, |vy| <= v_max"));
      keys.push_back(key("a_max", 1, "m/s^2", 0.0, kMaxRate, "|ax|, |ay| <= a_max"));
      break;
    case Dynamics::SingleIntegrator:
      keys.push_back(key("v_max", 1, "m/s", 0.0, kMaxSpeed, "|vx|, |vy| <= v_max"));
      break;
    case Dynamics::Car:
    case Dynamics::CarWithTrailer:
      keys.push_back(key("v_max", 1, "m/s", 0.0, kMaxSpeed, "forward speed v <= v_max"));
      keys.push_back(key("v_reverse_max", 1, "m/s", 0.0, kMaxSpeed,
                         "reverse speed -v <= v_reverse_max (0: never reverses)"));
      keys.back().lowerIncluded = true;
      keys.push_back(key("steering_max", 1, "rad", 0.0, 1.5, "|steering| <= steering_max (< pi/2)"));
      keys.push_back(key("wheelbase", 1, "m", 0.0, kMaxSize, "distance between the axles"));
      if (base.dynamics == Dynamics::CarWithTrailer) {
        keys.push_back(key("trailer_size", 2, "m", 0.0, kMaxSize, "trailer box [length, width]"));
        keys.push_back(key("hitch_length", 1, "m", 0.0, kMaxSize, "hitch (x, y) to the trailer's centre"));
        keys.push_back(
            key("hitch_angle_max", 1, "rad", 0.0, kPi / 2.0, "|yaw - trailer_yaw| <= hitch_angle_max"));
      }
      break;
    case Dynamics::None:
      break;
  }
  return keys;
}

namespace {

// Sets the value of `k` on `t` (already checked for count and range).
void apply(RobotType& t, const std::string& k, const std::vector<double>& v) {
  if (k == "radius") {
    t.footprint.shape = FootprintShape::Disk;
    t.footprint.radius = v[0];
    t.footprint.length = t.footprint.width = 0.0;
  } else if (k == "size") {
    t.footprint.shape = FootprintShape::Box;
    t.footprint.length = v[0];
    t.footprint.width = v[1];
    t.footprint.radius = 0.0;
  } else if (k == "v_max") {
    switch (t.dynamics) {
      case Dynamics::UnicycleFirstOrder:
        t.actionLower[0] = -v[0];
        t.actionUpper[0] = v[0];
        break;
      case Dynamics::UnicycleSecondOrder:
        t.stateLower[3] = -v[0];
        t.stateUpper[3] = v[0];
        break;
      case Dynamics::DoubleIntegrator:
        t.stateLower[2] = t.stateLower[3] = -v[0];
        t.stateUpper[2] = t.stateUpper[3] = v[0];
        break;
      case Dynamics::SingleIntegrator:
        t.actionLower[0] = t.actionLower[1] = -v[0];
        t.actionUpper[0] = t.actionUpper[1] = v[0];
        break;
      default:  // cars: forwards only
        t.actionUpper[0] = v[0];
        break;
    }
  } else if (k == "w_max") {
    if (t.dynamics == Dynamics::UnicycleFirstOrder) {
      t.actionLower[1] = -v[0];
      t.actionUpper[1] = v[0];
    } else {
      t.stateLower[4] = -v[0];
      t.stateUpper[4] = v[0];
    }
  } else if (k == "a_max") {
    t.actionLower[0] = -v[0];
    t.actionUpper[0] = v[0];
    if (t.dynamics == Dynamics::DoubleIntegrator) {
      t.actionLower[1] = -v[0];
      t.actionUpper[1] = v[0];
    }
  } else if (k == "w_dot_max") {
    t.actionLower[1] = -v[0];
    t.actionUpper[1] = v[0];
  } else if (k == "v_reverse_max") {
    t.actionLower[0] = -v[0];
  } else if (k == "steering_max") {
    t.actionLower[1] = -v[0];
    t.actionUpper[1] = v[0];
  } else if (k == "wheelbase") {
    t.wheelbase = v[0];
  } else if (k == "trailer_size") {
    t.footprint.trailer->length = v[0];
    t.footprint.trailer->width = v[1];
  } else if (k == "hitch_length") {
    t.footprint.trailer->hitchLength = v[0];
  } else if (k == "hitch_angle_max") {
    t.hitchAngleMax = v[0];
  }
}

}  // namespace

RobotTypePtr makeRobotType(const RobotTypeRow& row, int index, const std::vector<RobotTypePtr>& taken) {
  const std::string prefix = fmt::format("robot_types[{}]", index);
  const std::string who =
      row.name.empty() ? std::string("robot type") : fmt::format("robot type '{}'", row.name);
  auto fail = [&](const std::string& field, const std::string& detail) {
    return InputError(InputErrorCode::InvalidValue, prefix + "." + field, -1, who + ": " + detail);
  };
  if (row.name.empty()) throw fail("name", "the name is empty");
  const bool plain =
      row.name.size() <= 64 && std::all_of(row.name.begin(), row.name.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || c == '-' || c == '.';
      });
  if (!plain) throw fail("name", "a name is at most 64 letters, digits, '_', '-' or '.'");
  if (findRobotType(row.name) != nullptr) {
    throw fail("name", "the name is a built-in type and cannot be redefined");
  }
  for (const RobotTypePtr& t : taken) {
    if (t != nullptr && t->name == row.name)
      throw fail("name", "the name is already taken by an earlier row");
  }
  if (row.like.empty()) throw fail("like", "'like' must name the built-in type this row starts from");
  const RobotTypePtr base = findRobotType(row.like);
  if (base == nullptr) {
    std::string known;
    for (const RobotTypePtr& t : robotTypes()) known += (known.empty() ? "" : ", ") + t->name;
    throw fail("like", fmt::format("unknown built-in type '{}' (known: {})", row.like, known));
  }
  RobotType t = *base;
  t.name = row.name;
  t.like = base->name;
  const std::vector<RobotTypeKey> keys = robotTypeKeys(*base);
  bool radius = false;
  bool size = false;
  for (std::size_t i = 0; i < row.values.size(); ++i) {
    const std::string& k = row.values[i].first;  // named, not bound: a lambda below uses it
    const std::vector<double>& v = row.values[i].second;
    for (std::size_t j = 0; j < i; ++j) {
      if (row.values[j].first == k) throw fail(k, "given twice");
    }
    auto it = std::find_if(keys.begin(), keys.end(),
                           [&](const RobotTypeKey& candidate) { return candidate.key == k; });
    if (it == keys.end()) {
      std::string expected;
      for (const RobotTypeKey& candidate : keys) expected += (expected.empty() ? "" : ", ") + candidate.key;
      throw fail(k, fmt::format("unknown key '{}' for a type like '{}' (expected: name, like, {})", k,
                                base->name, expected));
    }
    if (static_cast<int>(v.size()) != it->count) {
      throw fail(k, it->count == 1 ? fmt::format("expected one number, got {}", v.size())
                                   : fmt::format("expected {} numbers, got {}", it->count, v.size()));
    }
    for (double x : v) {
      if (!std::isfinite(x)) throw fail(k, "not a finite number");
      const double lower = it->lower;
      const bool aboveLower = it->lowerIncluded ? x >= lower : x > lower;
      if (!aboveLower || x > it->upper) {
        throw fail(k, fmt::format("{} {} is out of range: {} {} and at most {} {}", k, x,
                                  it->lowerIncluded ? "at least" : "more than", lower, it->upper, it->unit));
      }
    }
    radius = radius || k == "radius";
    size = size || k == "size";
    apply(t, k, v);
  }
  if (radius && size) throw fail("size", "give either radius (a disk) or size (a box), not both");
  derive(t);
  return std::make_shared<const RobotType>(std::move(t));
}

namespace {

std::string listOf(const std::vector<std::string>& names) {
  std::string out = "[";
  for (std::size_t i = 0; i < names.size(); ++i) out += (i == 0 ? "" : ", ") + names[i];
  return out + "]";
}

std::string bound(double lo, double hi) {
  if (std::isinf(lo) && std::isinf(hi)) return "free";
  if (lo == -hi) return fmt::format("|.| <= {:.4g}", hi);
  return fmt::format("[{:.4g}, {:.4g}]", lo, hi);
}

}  // namespace

std::vector<std::string> describeRobotType(const RobotType& t) {
  std::vector<std::string> lines;
  const Footprint& f = t.footprint;
  std::string footprint =
      f.shape == FootprintShape::Disk
          ? fmt::format("disk r = {:.4g} m", f.radius)
          : fmt::format("box {:.4g} x {:.4g} m (length along the heading)", f.length, f.width);
  if (f.trailer) {
    footprint += fmt::format(" + trailer box {:.4g} x {:.4g} m, centre {:.4g} m behind the hitch (x, y)",
                             f.trailer->length, f.trailer->width, f.trailer->hitchLength);
  }
  lines.push_back("footprint: " + footprint);
  lines.push_back("state: " + listOf(t.stateNames));
  lines.push_back("action: " + listOf(t.actionNames));
  std::string bounds;
  for (std::size_t i = 0; i < t.actionNames.size() && i < t.actionLower.size(); ++i) {
    bounds += fmt::format("{}{} {}", bounds.empty() ? "" : ", ", t.actionNames[i],
                          bound(t.actionLower[i], t.actionUpper[i]));
  }
  for (std::size_t i = 0; i < t.stateNames.size() && i < t.stateLower.size(); ++i) {
    if (std::isinf(t.stateLower[i]) && std::isinf(t.stateUpper[i])) continue;
    bounds += fmt::format(", {} {}", t.stateNames[i], bound(t.stateLower[i], t.stateUpper[i]));
  }
  if (t.wheelbase > 0.0) bounds += fmt::format(", wheelbase {:.4g} m", t.wheelbase);
  if (t.hitchAngleMax > 0.0) bounds += fmt::format(", |yaw - trailer_yaw| <= {:.4g} rad", t.hitchAngleMax);
  lines.push_back("bounds: " + bounds);
  lines.push_back(fmt::format(
      "dynamics: {}; {}", toString(t.dynamics),
      t.geometricSupported
          ? fmt::format("geometric planners move it at will at up to v_max {:.4g} m/s", t.maxSpeed)
          : std::string("kinodynamic only")));
  return lines;
}

std::vector<RobotTypePtr> makeRobotTypes(const std::vector<RobotTypeRow>& rows) {
  std::vector<RobotTypePtr> out;
  out.reserve(rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i)
    out.push_back(makeRobotType(rows[i], static_cast<int>(i), out));
  return out;
}

}  // namespace cipher
