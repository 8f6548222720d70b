#pragma once

// `cipher replan` and `cipher validate --continues`: replanning a plan the fleet is following.

#include <CLI/CLI.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "cipher/model/problem.hpp"
#include "cipher/replanning/fleet_change.hpp"
#include "cipher/replanning/replan.hpp"

namespace cipher::cli {

struct ReplanArgs {
  std::string previous;  ///< the plan being followed
  std::string instance;
  double at = 0.0;      ///< t0 on the previous plan (s)
  double commit = 1.0;  ///< h (s)
  std::string goals;    ///< NEW.yaml (optional)
  std::string states;   ///< NOW.yaml (optional)
  std::string output = "replan.yaml";
  std::string planner;  ///< empty: the previous plan's
  double timeLimit = 10.0;
  std::uint64_t seed = 1;
  std::vector<std::string> options;
  double goalTolerance = 0.1;
  bool local = false;
  bool quiet = false;
  bool noDependencies = false;
  // through a DDS server
  int domain = 0;
  std::string
      server;  ///< empty: the server that made the previous plan (its `server`), else the least loaded
  double serverTimeout = 5.0;
  std::string profiles;
  bool shm = false;
  bool sendPlan = false;    ///< send the previous plan in full even when the server keeps it
  std::string fleet;        ///< FLEET.yaml: robots removed and added at t0 (optional)
  std::string instanceOut;  ///< write the instance the new plan solves (starts at t0, its goals)
};

CLI::App* addReplanCommand(CLI::App& app, ReplanArgs& args);
int runReplan(const ReplanArgs& args);

/// `cipher validate --continues OLD --from T0 [--commit H] [--goals NEW.yaml] [--states NOW.yaml]`.
struct ContinuesArgs {
  std::string previous;  ///< empty: not a continuation check
  double from = 0.0;
  double commit = 1.0;
  std::string goals;
  std::string states;
  std::string fleet;
};

void addContinuesOptions(CLI::App& validate, ContinuesArgs& args);

/// What a replan's plan is checked against (cipher::checkReplan).
using Continued = CheckedReplan;
/// checkReplan for `cipher validate --continues`: the files of `args` read against `instance`.
Continued continuedFor(const Problem& instance, const ContinuesArgs& args);

/// The replan input of `args` against `instance` (files read, InputError on bad ones).
ReplanInput replanInput(const Problem& instance, const std::string& previous, double t0, double commit,
                        const std::string& goals, const std::string& states);

}  // namespace cipher::cli
