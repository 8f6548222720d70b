// `cipher-bench`: benchmarks planners over instance sets (each run isolated in a child process,
// every plan validated here), writes results.csv, summary.md and SVG plots, and generates seeded
// instance sets.

#include <fmt/format.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>
#include <thread>

#include "cipher/model/errors.hpp"
#include "cipher/model/robot_types.hpp"
#include "cipher/planning/registry.hpp"
#include "generator.hpp"
#include "instances.hpp"
#include "lifelong.hpp"
#include "replan_bench.hpp"
#include "report.hpp"
#include "runner.hpp"
#include "simulate.hpp"

namespace {

namespace fs = std::filesystem;

constexpr int kOk = 0;
constexpr int kFailure = 1;   // unexpected error
constexpr int kBadInput = 2;  // bad arguments, unknown planner or option, nothing to run
constexpr int kInterrupted = 130;

/// A usage error: printed as one line, exit code 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct RunArgs {
  std::vector<std::string> planners = {"decoupled-rrt", "coupled-rrt"};
  double timeLimit = 60.0;
  unsigned jobs = std::max(1U, std::thread::hardware_concurrency());
  std::uint64_t seed = 1;
  std::vector<std::string> options;
  std::string baseline;
  std::string out = "bench-results";
  bool keepPlans = false;
  std::vector<std::string> paths;
};

struct RunOneArgs {
  std::string instance;
  std::string planner;
  double timeLimit = 60.0;
  std::uint64_t seed = 1;
  std::vector<std::string> options;
  std::string outDir;
};

struct GenerateArgs {
  std::string kind = "rooms";
  int size = 100;
  int robots = 128;
  std::uint64_t seed = 1;
  std::string fleet = "sphere";
  std::string output;
};

struct GenerateSetArgs {
  std::vector<std::string> kinds;
  int size = 100;
  std::vector<int> robots = {128};
  int seeds = 10;
  std::vector<std::string> fleets = {"sphere"};
  std::string out;
};

struct CrowdedArgs {
  double size = 0.0;
  int robots = 100;
  double radius = 0.4;
  double density = 0.08;
  std::string clutter = "none";
  std::uint64_t seed = 1;
  std::string output;
};

struct CrowdedSetArgs {
  double size = 0.0;
  std::vector<int> robots = {40, 60, 80, 100};
  double radius = 0.4;
  std::string type;
  double density = 0.08;
  std::vector<std::string> clutters = {"none", "light", "heavy"};
  int seeds = 5;
  std::string out;
};

struct PuzzleArgs {
  std::string kind;
  std::uint64_t seed = 1;
  std::string output;
};

struct PuzzleSetArgs {
  std::vector<std::string> kinds;
  int seeds = 5;
  std::string out;
};

std::string knownPlanners() {
  std::vector<std::string> names;
  for (const auto& e : cipher::PlannerRegistry::builtin().entries()) names.push_back(e.name);
  return fmt::format("{}", fmt::join(names, ", "));
}

/// Splits NAME=VALUE; throws UsageError naming `what`.
std::pair<std::string, std::string> splitAssignment(const std::string& text, const std::string& what) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw UsageError(fmt::format("{} '{}' is not NAME=VALUE", what, text));
  return {text.substr(0, eq), text.substr(eq + 1)};
}

void writeText(const fs::path& path, const std::string& text) {
  if (path.has_parent_path()) fs::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error(fmt::format("cannot write {}", path.string()));
}

int runCommand(const RunArgs& args, const std::string& logLevel) {
  const cipher::PlannerRegistry& registry = cipher::PlannerRegistry::builtin();
  bench::RunSettings settings;
  if (args.planners.empty()) throw UsageError("--planners is empty");
  for (const std::string& planner : args.planners) {
    if (!registry.contains(planner)) {
      throw UsageError(fmt::format("unknown planner '{}' (known: {})", planner, knownPlanners()));
    }
    if (std::find(settings.planners.begin(), settings.planners.end(), planner) == settings.planners.end()) {
      settings.planners.push_back(planner);
    }
  }
  if (!(args.timeLimit > 0.0) || !std::isfinite(args.timeLimit)) {
    throw UsageError(
        fmt::format("--time-limit must be a positive number of seconds, got {}", args.timeLimit));
  }
  if (args.jobs < 1) throw UsageError("--jobs must be at least 1");
  const std::string baseline = args.baseline.empty() ? settings.planners.front() : args.baseline;
  if (std::find(settings.planners.begin(), settings.planners.end(), baseline) == settings.planners.end()) {
    throw UsageError(fmt::format("--baseline {} is not one of --planners", baseline));
  }
  for (const std::string& option : args.options) {
    const auto colon = option.find(':');
    if (colon == std::string::npos || colon == 0) {
      throw UsageError(fmt::format("--option '{}' is not PLANNER:NAME=VALUE", option));
    }
    const std::string planner = option.substr(0, colon);
    if (std::find(settings.planners.begin(), settings.planners.end(), planner) == settings.planners.end()) {
      throw UsageError(
          fmt::format("--option '{}' is for planner {}, which is not in --planners", option, planner));
    }
    const auto [name, value] = splitAssignment(option.substr(colon + 1), "--option");
    // Refuse unknown names and out-of-range values now rather than in every run.
    registry.create(planner)->params().set(name, value);
    settings.options[planner][name] = value;
  }
  settings.timeLimitS = args.timeLimit;
  settings.seed = args.seed;
  settings.jobs = args.jobs;
  settings.logLevel = logLevel;
  if (args.keepPlans) settings.keepPlansDir = (fs::path(args.out) / "plans").string();

  const std::vector<std::string> files = bench::collectInstanceFiles(args.paths);
  if (files.empty()) throw UsageError("no instance files (*.yaml) found in the given paths");
  std::vector<bench::Instance> instances;
  instances.reserve(files.size());
  for (const std::string& file : files) {
    instances.push_back(bench::loadBenchInstance(file));
    if (!instances.back().problem) spdlog::warn("{}: {}", file, instances.back().loadError);
  }
  fs::create_directories(args.out);
  spdlog::info("{} instance(s) x {} planner(s), time limit {} s, {} parallel run(s), results in {}",
               instances.size(), settings.planners.size(), settings.timeLimitS, settings.jobs, args.out);

  bool interrupted = false;
  const std::vector<bench::RunResult> runs = bench::runBenchmark(instances, settings, interrupted);

  bench::ReportSettings report;
  report.planners = settings.planners;
  report.baseline = baseline;
  report.timeLimitS = settings.timeLimitS;
  report.hardLimitS = settings.timeLimitS + settings.graceS;
  report.seed = settings.seed;
  report.jobs = settings.jobs;
  report.interrupted = interrupted;
  const bench::Groups groups = bench::groupRuns(instances, runs, settings.timeLimitS);
  const fs::path out(args.out);
  writeText(out / "results.csv", bench::formatResultsCsv(instances, runs));
  const std::vector<std::string> plots = bench::writePlots(groups, report, args.out);
  writeText(out / "summary.md", bench::formatSummaryMarkdown(instances, runs, groups, report, plots));

  fmt::print("{}", bench::formatSummaryTable(groups, report));
  fmt::print(
      "\nsuccess = solved, valid and within the time limit; 'ok' times over successful runs, 'all' times\n"
      "count failures as the time limit; vs {} = median all / baseline's median all\n",
      baseline);
  fmt::print("results: {}\nsummary: {}\nplots: {} file(s) in {}\n", (out / "results.csv").string(),
             (out / "summary.md").string(), plots.size(), args.out);
  if (interrupted) {
    spdlog::warn("interrupted: the outputs hold only the {} run(s) that finished", runs.size());
    return kInterrupted;
  }
  return kOk;
}

int runOneCommand(const RunOneArgs& args) {
  std::map<std::string, std::string> options;
  for (const std::string& option : args.options) {
    const auto [name, value] = splitAssignment(option, "--option");
    options[name] = value;
  }
  return bench::runOne(args.instance, args.planner, args.timeLimit, args.seed, options, args.outDir);
}

bench::InstanceKind kindFrom(const std::string& text) {
  bench::InstanceKind kind{};
  if (!bench::parseInstanceKind(text, kind)) {
    throw UsageError(fmt::format(
        "unknown kind '{}' (open, rooms, low_clutter, medium_clutter, high_clutter, warehouse)", text));
  }
  return kind;
}

std::string fleetNames() {
  std::vector<std::string> names;
  for (const bench::Fleet fleet : bench::allFleets()) names.emplace_back(bench::toString(fleet));
  return fmt::format("{}", fmt::join(names, ", "));
}

bench::Fleet fleetFrom(const std::string& text) {
  bench::Fleet fleet{};
  if (!bench::parseFleet(text, fleet)) {
    throw UsageError(fmt::format("unknown fleet '{}' ({})", text, fleetNames()));
  }
  return fleet;
}

int generateCommand(const GenerateArgs& args) {
  bench::GeneratorOptions options;
  options.kind = kindFrom(args.kind);
  options.size = args.size;
  options.robots = args.robots;
  options.seed = args.seed;
  options.fleet = fleetFrom(args.fleet);
  writeText(args.output, bench::generateInstance(options));
  fmt::print("instance: {} ({} {}x{}, {} {} robots, seed {})\n", args.output, args.kind, args.size, args.size,
             args.robots, args.fleet, args.seed);
  return kOk;
}

int generateSetCommand(const GenerateSetArgs& args) {
  std::vector<bench::InstanceKind> kinds;
  for (const std::string& k : args.kinds) kinds.push_back(kindFrom(k));
  if (kinds.empty()) kinds = bench::allInstanceKinds();
  if (args.seeds < 1) throw UsageError("--seeds must be at least 1");
  std::vector<bench::Fleet> fleets;
  for (const std::string& f : args.fleets) fleets.push_back(fleetFrom(f));
  if (fleets.empty()) throw UsageError("--fleet is empty");
  int written = 0;
  for (const bench::Fleet fleet : fleets) {
    for (const bench::InstanceKind kind : kinds) {
      // The default fleet keeps the family names it had before fleets existed.
      std::string family = fmt::format("{}_{}x{}", bench::toString(kind), args.size, args.size);
      if (fleet != bench::Fleet::Sphere) family += fmt::format("_{}", bench::toString(fleet));
      for (const int robots : args.robots) {
        for (int seed = 1; seed <= args.seeds; ++seed) {
          bench::GeneratorOptions options;
          options.kind = kind;
          options.size = args.size;
          options.robots = robots;
          options.seed = static_cast<std::uint64_t>(seed);
          options.fleet = fleet;
          const fs::path path =
              fs::path(args.out) / family / "seeds" / std::to_string(robots) / fmt::format("{}.yaml", seed);
          writeText(path, bench::generateInstance(options));
          ++written;
        }
        spdlog::info("{}: {} robots, seeds 1..{}", family, robots, args.seeds);
      }
    }
  }
  fmt::print("instances: {} written under {}\n", written, args.out);
  return kOk;
}

bench::Clutter clutterFrom(const std::string& text) {
  bench::Clutter clutter{};
  if (!bench::parseClutter(text, clutter)) {
    throw UsageError(fmt::format("unknown clutter '{}' (none, light, heavy)", text));
  }
  return clutter;
}

std::string puzzleKindNames() {
  std::vector<std::string> names;
  for (const bench::PuzzleKind kind : bench::allPuzzleKinds()) names.emplace_back(bench::toString(kind));
  return fmt::format("{}", fmt::join(names, ", "));
}

bench::PuzzleKind puzzleKindFrom(const std::string& text) {
  bench::PuzzleKind kind{};
  if (!bench::parsePuzzleKind(text, kind)) {
    throw UsageError(fmt::format("unknown puzzle kind '{}' ({})", text, puzzleKindNames()));
  }
  return kind;
}

/// --size and --density both set the workspace side: refuse both at once.
void checkSideOrDensity(double size, bool densityGiven) {
  if (size != 0.0 && densityGiven) throw UsageError("give --size or --density, not both");
}

int generateCrowdedCommand(const CrowdedArgs& args, bool densityGiven) {
  checkSideOrDensity(args.size, densityGiven);
  bench::CrowdedOptions options;
  options.size = args.size;
  options.robots = args.robots;
  options.radius = args.radius;
  options.density = args.density;
  options.clutter = clutterFrom(args.clutter);
  options.seed = args.seed;
  const double side = bench::crowdedSide(options);
  writeText(args.output, bench::generateCrowdedInstance(options));
  fmt::print("instance: {} (crowded {}x{}, {} clutter, {} robots of radius {}, seed {})\n", args.output, side,
             side, args.clutter, args.robots, args.radius, args.seed);
  return kOk;
}

int generateCrowdedSetCommand(const CrowdedSetArgs& args, bool densityGiven) {
  checkSideOrDensity(args.size, densityGiven);
  if (args.seeds < 1) throw UsageError("--seeds must be at least 1");
  if (args.robots.empty()) throw UsageError("--robots is empty");
  std::vector<bench::Clutter> clutters;
  for (const std::string& c : args.clutters) clutters.push_back(clutterFrom(c));
  if (clutters.empty()) throw UsageError("--clutter is empty");
  // Check every combination before writing anything.
  std::vector<bench::CrowdedOptions> all;
  for (const bench::Clutter clutter : clutters) {
    for (const int robots : args.robots) {
      for (int seed = 1; seed <= args.seeds; ++seed) {
        bench::CrowdedOptions options;
        options.size = args.size;
        options.robots = robots;
        options.radius = args.radius;
        options.type = args.type;
        if (!args.type.empty()) {
          const cipher::RobotTypePtr type = cipher::findRobotType(args.type);
          if (type == nullptr)
            throw UsageError(fmt::format("--type: no built-in robot type '{}'", args.type));
          options.radius = type->footprint.boundingRadius();
        }
        options.density = args.density;
        options.clutter = clutter;
        options.seed = static_cast<std::uint64_t>(seed);
        bench::crowdedSide(options);
        all.push_back(options);
      }
    }
  }
  for (const bench::CrowdedOptions& options : all) {
    // crowded_<S>x<S>_<clutter> for a fixed side, crowded_d<percent>_<clutter> for a density.
    const std::string family =
        (args.size != 0.0
             ? fmt::format("crowded_{:g}x{:g}_{}", args.size, args.size, bench::toString(options.clutter))
             : fmt::format("crowded_d{:g}_{}", args.density * 100.0, bench::toString(options.clutter))) +
        (args.type.empty() ? std::string() : "_" + args.type);
    const fs::path path = fs::path(args.out) / family / "seeds" / std::to_string(options.robots) /
                          fmt::format("{}.yaml", options.seed);
    writeText(path, bench::generateCrowdedInstance(options));
    if (static_cast<int>(options.seed) == args.seeds) {
      spdlog::info("{}: {} robots on {}x{}, seeds 1..{}", family, options.robots, bench::crowdedSide(options),
                   bench::crowdedSide(options), args.seeds);
    }
  }
  fmt::print("instances: {} written under {}\n", all.size(), args.out);
  return kOk;
}

int generatePuzzleCommand(const PuzzleArgs& args) {
  bench::PuzzleOptions options;
  options.kind = puzzleKindFrom(args.kind);
  options.seed = args.seed;
  writeText(args.output, bench::generatePuzzle(options));
  fmt::print("instance: {} (puzzle {}, seed {})\n", args.output, args.kind, args.seed);
  return kOk;
}

int generatePuzzleSetCommand(const PuzzleSetArgs& args) {
  std::vector<bench::PuzzleKind> kinds;
  for (const std::string& k : args.kinds) kinds.push_back(puzzleKindFrom(k));
  if (kinds.empty()) kinds = bench::allPuzzleKinds();
  if (args.seeds < 1) throw UsageError("--seeds must be at least 1");
  int written = 0;
  for (const bench::PuzzleKind kind : kinds) {
    for (int seed = 1; seed <= args.seeds; ++seed) {
      bench::PuzzleOptions options;
      options.kind = kind;
      options.seed = static_cast<std::uint64_t>(seed);
      writeText(fs::path(args.out) / bench::toString(kind) / fmt::format("{}.yaml", seed),
                bench::generatePuzzle(options));
      ++written;
    }
  }
  fmt::print("instances: {} written under {}\n", written, args.out);
  return kOk;
}

/// `run`: planners over instance files and folders, validated, reported.
CLI::App* addRunCommand(CLI::App& app, RunArgs& args) {
  CLI::App* run = app.add_subcommand("run", "Run planners over instance files and folders, validate, report");
  run->add_option("paths", args.paths, "instance files or folders (recursed for *.yaml)")->required();
  run->add_option("--planners", args.planners, "planner ids, comma-separated")
      ->delimiter(',')
      ->capture_default_str();
  run->add_option("--time-limit", args.timeLimit, "seconds per run (killed as hang 2 s later)")
      ->capture_default_str();
  run->add_option("--jobs", args.jobs, "runs at once (default: the number of cores)")->capture_default_str();
  run->add_option("--seed", args.seed, "random seed of every run")->capture_default_str();
  run->add_option("--option", args.options, "planner parameter PLANNER:NAME=VALUE (repeatable)");
  run->add_option("--baseline", args.baseline,
                  "planner the time ratios refer to (default: the first planner)");
  run->add_option("--out", args.out, "output folder")->capture_default_str();
  run->add_flag("--keep-plans", args.keepPlans, "also keep every plan file under OUT/plans/");
  run->footer(
      "Writes OUT/results.csv, OUT/summary.md, OUT/time_<family>.svg and OUT/success_<family>.svg.\n"
      "Exit codes: 0 benchmark completed (whatever the planners achieved), 2 bad arguments, 130 "
      "interrupted.");
  return run;
}

/// `run-one` (hidden): one isolated run, what `run` starts in each child process.
CLI::App* addRunOneCommand(CLI::App& app, RunOneArgs& args) {
  CLI::App* runOne = app.add_subcommand("run-one", "Internal: one isolated run (used by `run`)");
  runOne->group("");  // hidden
  runOne->add_option("instance", args.instance)->required();
  runOne->add_option("planner", args.planner)->required();
  runOne->add_option("--time-limit", args.timeLimit);
  runOne->add_option("--seed", args.seed);
  runOne->add_option("--option", args.options);
  runOne->add_option("--out-dir", args.outDir)->required();
  return runOne;
}

/// `generate`: one seeded random instance file.
CLI::App* addGenerateCommand(CLI::App& app, GenerateArgs& args) {
  CLI::App* generate = app.add_subcommand("generate", "Write one seeded random instance file");
  generate
      ->add_option("--kind", args.kind, "open, rooms, low_clutter, medium_clutter, high_clutter or warehouse")
      ->capture_default_str();
  generate->add_option("--size", args.size, "side of the square workspace (m)")->capture_default_str();
  generate->add_option("--robots", args.robots, "number of robots")->capture_default_str();
  generate->add_option("--seed", args.seed, "random seed; the same seed gives the same file")
      ->capture_default_str();
  generate->add_option("--fleet", args.fleet, "robot types: " + fleetNames())->capture_default_str();
  generate->add_option("-o,--output", args.output, "instance file to write")->required();
  return generate;
}

/// `generate-set`: the seeded instances of every kind, robot count and fleet asked for.
CLI::App* addGenerateSetCommand(CLI::App& app, GenerateSetArgs& args) {
  CLI::App* generateSet = app.add_subcommand(
      "generate-set", "Write OUT/<kind>_<S>x<S>[_<fleet>]/seeds/<N>/<seed>.yaml for seeds 1..K");
  generateSet->add_option("--kinds", args.kinds, "kinds, comma-separated (default: all five)")
      ->delimiter(',');
  generateSet->add_option("--size", args.size, "side of the square workspace (m)")->capture_default_str();
  generateSet->add_option("--robots", args.robots, "robot counts, comma-separated")
      ->delimiter(',')
      ->capture_default_str();
  generateSet->add_option("--seeds", args.seeds, "seeds 1..K per kind and robot count")
      ->capture_default_str();
  generateSet
      ->add_option(
          "--fleet", args.fleets,
          "fleets, comma-separated (" + fleetNames() + "); others than sphere add _<fleet> to the family")
      ->delimiter(',')
      ->capture_default_str();
  generateSet->add_option("--out", args.out, "output folder")->required();
  return generateSet;
}

/// `generate-crowded`: one seeded crowded instance.
CLI::App* addGenerateCrowdedCommand(CLI::App& app, CrowdedArgs& args) {
  CLI::App* crowded = app.add_subcommand(
      "generate-crowded",
      "Write one seeded crowded instance (disks at a given density, optional box clutter)");
  crowded->add_option("--size", args.size, "side of the square workspace (m); default: from --density");
  crowded->add_option("--robots", args.robots, "number of robots")->capture_default_str();
  crowded->add_option("--radius", args.radius, "disk radius (m)")->capture_default_str();
  crowded
      ->add_option("--density", args.density,
                   "robot disk area / free area, at most 0.10; sets the side (not with --size)")
      ->capture_default_str();
  crowded->add_option("--clutter", args.clutter, "none, light (8 % boxes) or heavy (16 %)")
      ->capture_default_str();
  crowded->add_option("--seed", args.seed, "random seed; the same seed gives the same file")
      ->capture_default_str();
  crowded->add_option("-o,--output", args.output, "instance file to write")->required();
  return crowded;
}

/// `generate-crowded-set`: the seeded crowded instances of every clutter and robot count asked for.
CLI::App* addGenerateCrowdedSetCommand(CLI::App& app, CrowdedSetArgs& args) {
  CLI::App* crowdedSet = app.add_subcommand(
      "generate-crowded-set",
      "Write OUT/crowded_d<percent>_<clutter>/seeds/<N>/<seed>.yaml (crowded_<S>x<S>_<clutter> with --size)");
  crowdedSet->add_option("--size", args.size, "side of the square workspace (m); default: from --density");
  crowdedSet->add_option("--robots", args.robots, "robot counts, comma-separated")
      ->delimiter(',')
      ->capture_default_str();
  crowdedSet->add_option("--radius", args.radius, "disk radius (m)")->capture_default_str();
  crowdedSet->add_option("--type", args.type,
                         "a built-in robot type for every robot instead of a disk (its bounding radius "
                         "replaces --radius; the family name gets _<type>)");
  crowdedSet
      ->add_option("--density", args.density,
                   "robot disk area / free area, at most 0.10; sets the side (not with --size)")
      ->capture_default_str();
  crowdedSet->add_option("--clutter", args.clutters, "clutters, comma-separated (none, light, heavy)")
      ->delimiter(',')
      ->capture_default_str();
  crowdedSet->add_option("--seeds", args.seeds, "seeds 1..K per clutter and robot count")
      ->capture_default_str();
  crowdedSet->add_option("--out", args.out, "output folder")->required();
  return crowdedSet;
}

/// `generate-puzzle`: one seeded coordination puzzle.
CLI::App* addGeneratePuzzleCommand(CLI::App& app, PuzzleArgs& args) {
  CLI::App* puzzle = app.add_subcommand("generate-puzzle", "Write one seeded coordination puzzle");
  puzzle->add_option("--kind", args.kind, puzzleKindNames())->required();
  puzzle->add_option("--seed", args.seed, "random seed; the same seed gives the same file")
      ->capture_default_str();
  puzzle->add_option("-o,--output", args.output, "instance file to write")->required();
  return puzzle;
}

/// `generate-puzzle-set`: the seeded puzzles of every kind asked for.
CLI::App* addGeneratePuzzleSetCommand(CLI::App& app, PuzzleSetArgs& args) {
  CLI::App* puzzleSet =
      app.add_subcommand("generate-puzzle-set", "Write OUT/<kind>/<seed>.yaml for every kind and seeds 1..K");
  puzzleSet->add_option("--kinds", args.kinds, "kinds, comma-separated (default: all six)")->delimiter(',');
  puzzleSet->add_option("--seeds", args.seeds, "seeds 1..K per kind")->capture_default_str();
  puzzleSet->add_option("--out", args.out, "output folder")->required();
  return puzzleSet;
}

/// What `command` returns, or the exit code of the error it throws (logged).
template <typename Command>
int exitCodeOf(Command command) {
  try {
    return command();
  } catch (const UsageError& e) {
    spdlog::error("{}", e.what());
    return kBadInput;
  } catch (const bench::GenerationError& e) {
    spdlog::error("{}", e.what());
    return kFailure;
  } catch (const std::invalid_argument& e) {
    spdlog::error("{}", e.what());
    return kBadInput;
  } catch (const cipher::InputError& e) {
    spdlog::error("{}", e.what());
    return kBadInput;
  } catch (const std::exception& e) {
    spdlog::critical("{}", e.what());
    return kFailure;
  }
}

}  // namespace

// `cipher-bench simulate`.
CLI::App* addSimulateCommand(CLI::App& app, bench::SimulateSettings& s, std::vector<std::string>& paths) {
  CLI::App* simulate = app.add_subcommand(
      "simulate", "Plan instances, then execute each plan with random stops honouring its dependencies");
  simulate->add_option("paths", paths, "instance files and folders")->required();
  simulate->add_option("--planner", s.planner, "planner")->capture_default_str();
  simulate->add_option("--time-limit", s.timeLimit, "seconds per plan")->capture_default_str();
  simulate->add_option("--seed", s.seed, "planning seed")->capture_default_str();
  simulate->add_option("--runs", s.runs, "executions per plan (stop seeds 1..runs)")->capture_default_str();
  simulate->add_option("--stop-probability", s.stopProbability, "chance per robot and time step to stop")
      ->capture_default_str();
  simulate->add_option("--max-stop", s.maxStopSteps, "a stop lasts 1 to this many time steps")
      ->capture_default_str();
  simulate->add_option("--out", s.out, "folder for simulate.csv and summary.md")->required();
  simulate->footer("Exit codes: 0 every execution safe, 1 some collided or deadlocked, 2 bad input.");
  return simulate;
}

// `cipher-bench replan`.
CLI::App* addReplanCommand(CLI::App& app, bench::ReplanBenchSettings& s, std::vector<std::string>& paths) {
  CLI::App* replan = app.add_subcommand(
      "replan", "Cold plans, then seeded replans giving a few robots new goals at a random time on the plan");
  replan->add_option("paths", paths, "instance files and folders")->required();
  replan->add_option("--planner", s.planner, "planner (cold plans and cold replans)")->capture_default_str();
  replan->add_option("--time-limit", s.timeLimit, "seconds per plan")->capture_default_str();
  replan->add_option("--seed", s.seed, "seed")->capture_default_str();
  replan->add_option("--changed", s.changed, "robots given new goals per replan (list)")->delimiter(',');
  replan->add_option("--trials", s.trials, "replans per instance and count")->capture_default_str();
  replan->add_option("--commit", s.commit, "commit horizon (s)")->capture_default_str();
  replan->add_option("--out", s.out, "folder for replan.csv and summary.md")->required();
  replan->footer("Exit codes: 0 every replan solved, 1 some not, 2 bad input.");
  return replan;
}

// `cipher-bench lifelong`.
CLI::App* addLifelongCommand(CLI::App& app, bench::LifelongSettings& s) {
  CLI::App* lifelong = app.add_subcommand(
      "lifelong",
      "Task streams on generated maps, executed with random stops and replanned on every arrival");
  lifelong->add_option("--kinds", s.kinds, "map kinds, comma-separated (warehouse, rooms, ...)")
      ->delimiter(',')
      ->capture_default_str();
  lifelong->add_option("--modes", s.modes, "warm (replan) and/or cold (every robot replanned)")
      ->delimiter(',')
      ->capture_default_str();
  lifelong->add_option("--robots", s.robots, "robots")->capture_default_str();
  lifelong->add_option("--size", s.size, "side of the square map (m)")->capture_default_str();
  lifelong->add_option("--minutes", s.minutes, "simulated minutes per run")->capture_default_str();
  lifelong->add_option("--seed", s.seed, "map, task, stop and planner seed")->capture_default_str();
  lifelong->add_option("--planner", s.planner, "planner (first plans and cold replans)")
      ->capture_default_str();
  lifelong->add_option("--time-limit", s.timeLimit, "seconds per plan and replan")->capture_default_str();
  lifelong->add_option("--commit", s.commit, "commit horizon h (s), the latency budget")
      ->capture_default_str();
  lifelong->add_option("--stop-probability", s.stopProbability, "chance per robot and time step to stop")
      ->capture_default_str();
  lifelong->add_option("--max-stop", s.maxStopSteps, "a stop lasts 1 to this many time steps")
      ->capture_default_str();
  lifelong->add_flag("--check-inputs", s.checkInputs,
                     "validate every predicted plan handed to replan, compare every replan's dependencies "
                     "with those derived from scratch");
  lifelong->add_flag("--derive-in-full", s.deriveInFull,
                     "derive every replan's dependencies from scratch (the same ones, slower)");
  lifelong->add_option("--out", s.out, "folder for runs.csv, replans.csv, summary.md, latency_<kind>.svg")
      ->required();
  lifelong->footer(
      "Exit codes: 0 every run safe, 1 a run collided, deadlocked or did not start, 2 bad input.");
  return lifelong;
}

int main(int argc, char** argv) {
  auto logger = spdlog::stderr_color_mt("cipher-bench");
  spdlog::set_default_logger(logger);
  spdlog::set_pattern("[%H:%M:%S.%e] [%^%l%$] %v");

  CLI::App app{"cipher-bench: benchmark Cipher's planners and generate instance sets"};
  app.require_subcommand(1);
  std::string logLevel = "info";
  app.add_option("--log-level", logLevel, "trace, debug, info, warn, error, off")->capture_default_str();
  RunArgs runArgs;
  CLI::App* run = addRunCommand(app, runArgs);
  RunOneArgs oneArgs;
  CLI::App* runOne = addRunOneCommand(app, oneArgs);
  GenerateArgs genArgs;
  CLI::App* generate = addGenerateCommand(app, genArgs);
  GenerateSetArgs setArgs;
  CLI::App* generateSet = addGenerateSetCommand(app, setArgs);
  CrowdedArgs crowdedArgs;
  CLI::App* crowded = addGenerateCrowdedCommand(app, crowdedArgs);
  CrowdedSetArgs crowdedSetArgs;
  CLI::App* crowdedSet = addGenerateCrowdedSetCommand(app, crowdedSetArgs);
  PuzzleArgs puzzleArgs;
  CLI::App* puzzle = addGeneratePuzzleCommand(app, puzzleArgs);
  PuzzleSetArgs puzzleSetArgs;
  CLI::App* puzzleSet = addGeneratePuzzleSetCommand(app, puzzleSetArgs);
  bench::SimulateSettings simulateSettings;
  std::vector<std::string> simulatePaths;
  CLI::App* simulate = addSimulateCommand(app, simulateSettings, simulatePaths);
  bench::ReplanBenchSettings replanSettings;
  std::vector<std::string> replanPaths;
  CLI::App* replanBench = addReplanCommand(app, replanSettings, replanPaths);
  bench::LifelongSettings lifelongSettings;
  CLI::App* lifelong = addLifelongCommand(app, lifelongSettings);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kOk : kBadInput;
  }
  spdlog::set_level(spdlog::level::from_str(logLevel));

  return exitCodeOf([&] {
    if (*run) return runCommand(runArgs, logLevel);
    if (*runOne) return runOneCommand(oneArgs);
    if (*generate) return generateCommand(genArgs);
    if (*generateSet) return generateSetCommand(setArgs);
    if (*crowded) return generateCrowdedCommand(crowdedArgs, crowded->get_option("--density")->count() > 0);
    if (*crowdedSet) {
      return generateCrowdedSetCommand(crowdedSetArgs, crowdedSet->get_option("--density")->count() > 0);
    }
    if (*puzzle) return generatePuzzleCommand(puzzleArgs);
    if (*puzzleSet) return generatePuzzleSetCommand(puzzleSetArgs);
    if (*simulate) return bench::simulatePlans(simulatePaths, simulateSettings) == 0 ? kOk : 1;
    if (*replanBench) return bench::benchmarkReplans(replanPaths, replanSettings) == 0 ? kOk : 1;
    if (*lifelong) return bench::lifelongBenchmark(lifelongSettings) == 0 ? kOk : 1;
    return kBadInput;
  });
}
