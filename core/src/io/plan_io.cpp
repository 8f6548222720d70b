#include "cipher/io/plan_io.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>

#include "yaml_util.hpp"

namespace cipher {

namespace {

void appendList(std::string& out, const char* key, const std::vector<Eigen::VectorXd>& rows) {
  out += fmt::format("    {}: [", key);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    if (k > 0) out += ", ";
    out += yamlutil::flowVector(rows[k]);
  }
  out += "]\n";
}

// Plain YAML scalar when it is a simple word (planner ids), quoted otherwise.
std::string scalar(const std::string& text) {
  static const char* const keywords[] = {"true", "false", "null", "yes", "no", "on", "off", "y", "n"};
  std::string lower(text);
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](char c) { return static_cast<char>(std::tolower(c)); });
  const bool word =
      !text.empty() && std::isalpha(static_cast<unsigned char>(text.front())) != 0 &&
      std::all_of(text.begin(), text.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '-' || c == '_' || c == '.';
      });
  if (word &&
      std::none_of(std::begin(keywords), std::end(keywords), [&](const char* k) { return lower == k; })) {
    return text;
  }
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    out += c;
  }
  return out + "\"";
}

}  // namespace

std::string formatPlan(const Plan& plan) {
  std::string out;
  out += fmt::format("status: {}\n", toString(plan.status));
  out += fmt::format("planner: {}\n", scalar(plan.planner.empty() ? "unknown" : plan.planner));
  out += fmt::format("planning_time_s: {}\n", yamlutil::number(plan.planningTimeS));
  out += fmt::format("dt: {}\n", yamlutil::number(plan.dt));
  if (!plan.reason.empty()) out += fmt::format("reason: {}\n", scalar(plan.reason));
  if (!plan.planId.empty()) out += fmt::format("plan_id: {}\n", scalar(plan.planId));
  if (!plan.server.empty()) out += fmt::format("server: {}\n", scalar(plan.server));
  if (const auto& c = plan.continuation) {
    const auto list = [](const std::vector<int>& robots) {
      return fmt::format("[{}]", fmt::join(robots, ", "));
    };
    out += fmt::format("based_on: {}\n", scalar(c->basedOn.empty() ? "unknown" : c->basedOn));
    out += fmt::format("replanned_from_s: {}\n", yamlutil::number(c->from));
    out += fmt::format("commit_s: {}\n", yamlutil::number(c->commit));
    out += fmt::format("replanned_robots: {}\n", list(c->replannedRobots));
    out += fmt::format("reported_robots: {}\n", list(c->reportedRobots));
    if (!c->removedRobots.empty()) out += fmt::format("removed_robots: {}\n", list(c->removedRobots));
    if (!c->addedRobots.empty()) out += fmt::format("added_robots: {}\n", list(c->addedRobots));
  }
  if (const auto& e = plan.execution) {
    out +=
        e->dependencies.empty() ? "dependencies: []\n" : "dependencies:  # [robot, step, after, reached]\n";
    for (const Dependency& d : e->dependencies) {
      out += fmt::format("  - [{}, {}, {}, {}]\n", d.robot, d.step, d.after, d.reached);
    }
    out += e->couplings.empty() ? "couplings: []\n" : "couplings:  # [a, b, step]\n";
    for (const Coupling& c : e->couplings) out += fmt::format("  - [{}, {}, {}]\n", c.a, c.b, c.step);
  }
  if (plan.result.empty()) {
    out += "result: []\n";
    return out;
  }
  out += "result:\n";
  for (const Trajectory& t : plan.result) {
    out += "  -\n";
    appendList(out, "states", t.states);
    if (!t.actions.empty()) appendList(out, "actions", t.actions);
  }
  return out;
}

void writePlan(const Plan& plan, const std::string& path) {
  std::ofstream out(path);
  if (!out) throw InputError(InputErrorCode::FileNotFound, "", -1, "cannot write plan file", path);
  out << formatPlan(plan);
  if (!out) throw InputError(InputErrorCode::FileNotFound, "", -1, "failed writing plan file", path);
}

namespace {

std::vector<Eigen::VectorXd> parseRows(const YAML::Node& node, const char* field, int robot) {
  if (!node.IsSequence())
    throw InputError(InputErrorCode::InvalidValue, field, robot, "expected a list of lists");
  std::vector<Eigen::VectorXd> rows;
  rows.reserve(node.size());
  for (std::size_t k = 0; k < node.size(); ++k) {
    rows.push_back(yamlutil::toVector(node[k], fmt::format("{}[{}]", field, k), robot, -1));
  }
  return rows;
}

std::vector<int> parseRobotList(const YAML::Node& node, const char* field) {
  std::vector<int> robots;
  if (!node.IsDefined() || node.IsNull()) return robots;
  if (!node.IsSequence())
    throw InputError(InputErrorCode::InvalidValue, field, -1, "expected a list of robot indices");
  for (std::size_t k = 0; k < node.size(); ++k) {
    const double v = yamlutil::toDouble(node[k], fmt::format("{}[{}]", field, k), -1);
    if (!(v >= 0.0) || v != std::floor(v) || v > 1e9) {
      throw InputError(InputErrorCode::InvalidValue, fmt::format("{}[{}]", field, k), -1,
                       fmt::format("{} is not a robot index", yamlutil::number(v)));
    }
    robots.push_back(static_cast<int>(v));
  }
  return robots;
}

Continuation parseContinuation(const YAML::Node& root) {
  using namespace yamlutil;
  Continuation c;
  c.basedOn = toString(root["based_on"], "based_on", -1);
  c.from = toDouble(require(root, "replanned_from_s", "replanned_from_s", -1), "replanned_from_s", -1);
  c.commit = toDouble(require(root, "commit_s", "commit_s", -1), "commit_s", -1);
  c.replannedRobots = parseRobotList(root["replanned_robots"], "replanned_robots");
  c.reportedRobots = parseRobotList(root["reported_robots"], "reported_robots");
  if (root["removed_robots"]) c.removedRobots = parseRobotList(root["removed_robots"], "removed_robots");
  if (root["added_robots"]) c.addedRobots = parseRobotList(root["added_robots"], "added_robots");
  return c;
}

/// Rows of `count` non-negative integers under `key` (absent: none).
std::vector<std::vector<std::size_t>> parseIndexRows(const YAML::Node& node, const char* key, int count) {
  std::vector<std::vector<std::size_t>> rows;
  if (!node.IsDefined() || node.IsNull()) return rows;
  if (!node.IsSequence()) throw InputError(InputErrorCode::InvalidValue, key, -1, "expected a list of rows");
  for (std::size_t k = 0; k < node.size(); ++k) {
    const std::string field = fmt::format("{}[{}]", key, k);
    const Eigen::VectorXd row = yamlutil::toVector(node[k], field, -1, count);
    std::vector<std::size_t> values;
    for (Eigen::Index c = 0; c < row.size(); ++c) {
      if (!(row[c] >= 0.0) || row[c] != std::floor(row[c]) || row[c] > 1e12) {
        throw InputError(InputErrorCode::InvalidValue, field, -1,
                         fmt::format("{} is not an index", yamlutil::number(row[c])));
      }
      values.push_back(static_cast<std::size_t>(row[c]));
    }
    rows.push_back(std::move(values));
  }
  return rows;
}

ExecutionDependencies parseExecution(const YAML::Node& root) {
  ExecutionDependencies e;
  for (const auto& r : parseIndexRows(root["dependencies"], "dependencies", 4)) {
    e.dependencies.push_back({static_cast<int>(r[0]), r[1], static_cast<int>(r[2]), r[3]});
  }
  for (const auto& r : parseIndexRows(root["couplings"], "couplings", 3)) {
    e.couplings.push_back({static_cast<int>(r[0]), static_cast<int>(r[1]), r[2]});
  }
  return e;
}

Plan parseRoot(const YAML::Node& root) {
  using namespace yamlutil;
  Plan plan;
  const std::string status = toString(require(root, "status", "status", -1), "status", -1);
  if (!parsePlanStatus(status, plan.status)) {
    throw InputError(InputErrorCode::InvalidValue, "status", -1, fmt::format("unknown status '{}'", status));
  }
  if (root["planner"]) plan.planner = toString(root["planner"], "planner", -1);
  if (root["planning_time_s"]) plan.planningTimeS = toDouble(root["planning_time_s"], "planning_time_s", -1);
  if (root["reason"]) plan.reason = toString(root["reason"], "reason", -1);
  plan.dt = toDouble(require(root, "dt", "dt", -1), "dt", -1);
  if (root["plan_id"]) plan.planId = toString(root["plan_id"], "plan_id", -1);
  if (root["server"]) plan.server = toString(root["server"], "server", -1);
  if (root["based_on"]) plan.continuation = parseContinuation(root);
  if (root["dependencies"] || root["couplings"]) plan.execution = parseExecution(root);
  const YAML::Node result = root["result"];
  if (!result.IsDefined() || result.IsNull()) {
    if (plan.status == PlanStatus::Solved)
      throw InputError(InputErrorCode::MissingField, "result", -1, "missing");
    return plan;
  }
  if (!result.IsSequence()) throw InputError(InputErrorCode::InvalidValue, "result", -1, "expected a list");
  for (std::size_t i = 0; i < result.size(); ++i) {
    const int idx = static_cast<int>(i);
    const YAML::Node entry = result[i];
    if (!entry.IsMap()) throw InputError(InputErrorCode::InvalidValue, "result", idx, "expected a mapping");
    Trajectory t;
    t.states = parseRows(require(entry, "states", "states", idx), "states", idx);
    if (entry["actions"]) t.actions = parseRows(entry["actions"], "actions", idx);
    plan.result.push_back(std::move(t));
  }
  return plan;
}

}  // namespace

Plan parsePlan(const std::string& yaml, const std::string& source) {
  return yamlutil::attributeTo(source, [&] { return parseRoot(yamlutil::loadString(yaml, source)); });
}

Plan loadPlan(const std::string& path) {
  return yamlutil::attributeTo(path, [&] { return parseRoot(yamlutil::loadFile(path)); });
}

}  // namespace cipher
