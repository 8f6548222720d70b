#include "export_command.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <cstddef>
#include <fstream>

#include "cipher/io/instance_io.hpp"
#include "cipher/io/plan_io.hpp"
#include "cipher/io/rmf_export.hpp"
#include "cli_common.hpp"

namespace cipher::cli {

CLI::App* addExportCommand(CLI::App& app, ExportArgs& args) {
  CLI::App* exp = app.add_subcommand("export", "Write a solved plan in another system's format");
  exp->add_option("plan", args.plan, "plan file (solved)")->required();
  exp->add_option("--instance", args.instance, "the instance file the plan solves")->required();
  exp->add_option("--format", args.format, "rmf: Open-RMF traffic itineraries (docs/RMF.md)")->required();
  exp->add_option("--start-ns", args.startNs, "the plan's time 0 in ns (RMF times, >= 0)")
      ->capture_default_str();
  exp->add_option("--map", args.map, "map (level) name of every route")->capture_default_str();
  exp->add_option("--plan-id", args.planId, "RMF plan id of every itinerary (on_plan of dependencies)")
      ->capture_default_str();
  exp->add_option("-o,--output", args.output, "file to write")->required();
  exp->footer(
      "The execution dependencies are read from the plan file, or derived when it has none; a plan\n"
      "with couplings is refused (RMF cannot make two robots step together).\n"
      "Exit codes: 0 written, 2 bad input (the message names the field).");
  return exp;
}

int runExport(const ExportArgs& args) {
  if (args.format != "rmf") {
    throw InputError(InputErrorCode::InvalidOption, "--format", -1,
                     fmt::format("unknown format '{}' (known: rmf)", args.format));
  }
  if (args.startNs < 0) {
    throw InputError(InputErrorCode::InvalidValue, "--start-ns", -1,
                     fmt::format("the start time must be >= 0 ns, got {}", args.startNs));
  }
  const Problem problem = loadInstance(args.instance);
  const Plan plan = loadPlan(args.plan);
  RmfExportOptions options;
  options.startNs = args.startNs;
  options.map = args.map;
  options.planId = args.planId;
  try {
    if (!plan.execution && plan.status == PlanStatus::Solved)
      spdlog::info("{}: no execution dependencies in the plan file, deriving them", args.plan);
    const RmfExport exported = exportRmf(problem, plan, plan.execution, options);
    std::ofstream out(args.output);
    if (!out) throw InputError(InputErrorCode::FileNotFound, "", -1, "cannot write the export", args.output);
    out << formatRmf(exported);
    std::size_t waypoints = 0;
    std::size_t dependencies = 0;
    for (const RmfParticipant& p : exported.participants) {
      waypoints += p.itinerary.front().waypoints.size();
      dependencies += p.itinerary.front().dependencies.size();
    }
    fmt::print("participants: {}\nwaypoints: {}\ndependencies: {}\nshortened_ramps: {}\nrmf: {}\n",
               exported.participants.size(), waypoints, dependencies, exported.shortenedRamps, args.output);
  } catch (const InputError& e) {
    if (!e.file().empty()) throw;
    throw e.inFile(args.plan);
  }
  return kSolved;
}

}  // namespace cipher::cli
