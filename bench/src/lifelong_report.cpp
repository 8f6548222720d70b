// `cipher-bench lifelong`'s outputs: runs.csv, replans.csv, summary.md, latency_<kind>.svg and
// the table on stdout.

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <map>

#include "lifelong.hpp"
#include "plot.hpp"

namespace bench {

namespace {

struct RunNumbers {
  double tasksPerHour = 0.0;
  std::size_t solved = 0;
  std::size_t warm = 0;
  std::size_t late = 0;
  double p50 = 0.0;
  double p99 = 0.0;
  double max = 0.0;
};

RunNumbers numbersOf(const LifelongRun& r, double commit) {
  RunNumbers n;
  if (r.simulatedS > 0.0) n.tasksPerHour = static_cast<double>(r.tasks) * 3600.0 / r.simulatedS;
  std::vector<double> latencies;
  for (const ReplanRecord& p : r.replans) {
    latencies.push_back(p.latencyS);
    n.solved += p.status == "solved" ? 1 : 0;
    n.warm += p.warm ? 1 : 0;
    n.late += p.latencyS > commit ? 1 : 0;
  }
  n.p50 = quantile(latencies, 0.5);
  n.p99 = quantile(latencies, 0.99);
  n.max = quantile(latencies, 1.0);
  return n;
}

/// Per simulated minute: the median and the largest replan latency of a run.
std::vector<Series> latencySeries(const LifelongRun& r) {
  std::map<long, std::vector<double>> byMinute;
  for (const ReplanRecord& p : r.replans) byMinute[static_cast<long>(p.time / 60.0)].push_back(p.latencyS);
  Series median{fmt::format("{} p50", r.mode), {}};
  Series worst{fmt::format("{} max", r.mode), {}};
  for (const auto& [minute, values] : byMinute) {
    median.points.emplace_back(static_cast<double>(minute) + 0.5, std::max(1e-4, quantile(values, 0.5)));
    worst.points.emplace_back(static_cast<double>(minute) + 0.5, std::max(1e-4, quantile(values, 1.0)));
  }
  return {median, worst};
}

}  // namespace

void writeLifelongReport(const std::vector<LifelongRun>& runs, const LifelongSettings& settings,
                         const std::string& commit) {
  namespace fs = std::filesystem;
  const fs::path out(settings.out);
  fs::create_directories(out);
  std::ofstream csv(out / "runs.csv");
  csv << "kind,mode,robots,size,minutes,error,initial_plan_s,simulated_s,tasks,tasks_per_hour,replans,solved,"
         "warm,cold,late,stalled_s,p50_s,p99_s,max_s,collisions,deadlock,stopped_steps,waited_steps,idle_"
         "steps,"
         "wall_s,commit\n";
  std::ofstream replans(out / "replans.csv");
  replans << "kind,mode,time_s,new_goals,status,warm,replanned,latency_s,replan_s,derive_s,late\n";
  std::string table = fmt::format(
      "| kind | mode | tasks | tasks / h | replans | solved | warm | cold | late (> {} s) | stalled [s] | "
      "p50 [s] | p99 [s] | max [s] | collisions | deadlock |\n"
      "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|\n",
      settings.commit);
  std::string problems;
  for (const LifelongRun& r : runs) {
    const RunNumbers n = numbersOf(r, settings.commit);
    const double stalled = static_cast<double>(r.stalledSteps) * r.dt;
    csv << fmt::format("{},{},{},{},{},\"{}\",{:.4f},{:.1f},{},{:.1f},{},{},{},{},{},{:.1f},", r.kind, r.mode,
                       settings.robots, settings.size, settings.minutes, r.error, r.initialPlanS,
                       r.simulatedS, r.tasks, n.tasksPerHour, r.replans.size(), n.solved, n.warm,
                       n.solved - n.warm, n.late, stalled)
        << fmt::format("{:.4f},{:.4f},{:.4f},{},{},{},{},{},{:.1f},{}\n", n.p50, n.p99, n.max, r.collisions,
                       r.deadlock ? 1 : 0, r.stopped, r.waited, r.idle, r.wallS, commit);
    for (const ReplanRecord& p : r.replans) {
      replans << fmt::format("{},{},{:.1f},{},{},{},{},{:.4f},{:.4f},{:.4f},{}\n", r.kind, r.mode, p.time,
                             p.goals, p.status, p.warm ? 1 : 0, p.replanned, p.latencyS, p.replanS, p.deriveS,
                             p.latencyS > settings.commit ? 1 : 0);
    }
    table += fmt::format(
        "| {} | {} | {} | {:.1f} | {} | {} | {} | {} | {} | {:.1f} | {:.3f} | {:.3f} | {:.3f} | {} | {} |\n",
        r.kind, r.mode, r.tasks, n.tasksPerHour, r.replans.size(), n.solved, n.warm, n.solved - n.warm,
        n.late, stalled, n.p50, n.p99, n.max, r.collisions, r.deadlock ? "yes" : "no");
    if (!r.error.empty()) problems += fmt::format("- {} {}: did not run: {}\n", r.kind, r.mode, r.error);
    if (r.collisions > 0)
      problems +=
          fmt::format("- {} {}: {} violations, first: {}\n", r.kind, r.mode, r.collisions, r.firstViolation);
    if (n.solved < r.replans.size())
      problems += fmt::format(
          "- {} {}: {} replans not solved (the fleet kept its plan, the goals waited, retried 1 s later)\n",
          r.kind, r.mode, r.replans.size() - n.solved);
  }
  std::map<std::string, std::vector<Series>> plots;
  for (const LifelongRun& r : runs) {
    for (Series& s : latencySeries(r)) plots[r.kind].push_back(std::move(s));
  }
  std::string links;
  for (const auto& [kind, series] : plots) {
    PlotSpec spec;
    spec.title = fmt::format("Replan latency, {} ({} robots)", kind, settings.robots);
    spec.xLabel = "simulated time [min]";
    spec.yLabel = "replan latency [s]";
    spec.logY = true;
    spec.hline = std::make_pair(settings.commit, fmt::format("commit h = {} s", settings.commit));
    std::ofstream(out / fmt::format("latency_{}.svg", kind)) << renderLinePlot(spec, series);
    links += fmt::format("- [latency_{0}.svg](latency_{0}.svg)\n", kind);
  }
  std::ofstream summary(out / "summary.md");
  summary << fmt::format(
      "# Lifelong replanning\n\n- commit: {}\n- {} robots (disks 0.4 m) on {}x{} maps, {} simulated minutes "
      "per run, "
      "seed {}\n- planner {} (time limit {} s per plan and replan), commit horizon h = {} s\n- random stops: "
      "probability {} per robot and time step, 1-{} steps\n- warm: replan() (the robots with new goals "
      "planned around the others, cold if that fails); cold: every robot planned from the commit "
      "horizon\n\n{}\n",
      commit, settings.robots, settings.size, settings.size, settings.minutes, settings.seed,
      settings.planner, settings.timeLimit, settings.commit, settings.stopProbability, settings.maxStopSteps,
      table);
  summary
      << "Latency: wall time of one replan (the predicted plan, replan(), deriving the dependencies). "
         "The simulated clock stands still while a replan runs, up to the commit horizon h: the robots "
         "carry out the committed motion meanwhile. A replan longer than h is `late`: every robot holds "
         "for the rest of its latency (`stalled`, simulated seconds lost; they then depend on the "
         "machine's load). A replan that is not solved stalls the same way, then the fleet keeps its "
         "plan. Collisions: validator violations of the whole executed run (every robot, every step).\n\n";
  summary << (problems.empty() ? std::string("Every run ran, every replan was solved.\n") : problems);
  summary << "\n" << links << "\nPer run: runs.csv. Per replan: replans.csv.\n";
  fmt::print("{}", table);
  if (!problems.empty()) fmt::print("{}", problems);
}

}  // namespace bench
