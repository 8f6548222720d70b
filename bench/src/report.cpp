#include "report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <iterator>
#include <set>
#include <stdexcept>

#include "cipher_commit.hpp"
#include "plot.hpp"

namespace bench {

namespace {

std::string csvField(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  out += '"';
  return out;
}

std::string optionalNumber(const std::optional<double>& value, const char* format) {
  return value ? fmt::format(fmt::runtime(format), *value) : std::string();
}

std::string robotsText(int robots) {
  return robots >= 0 ? std::to_string(robots) : std::string("?");
}

std::string seconds(const std::optional<double>& value) {
  return value ? fmt::format("{:.3f}", *value) : std::string("-");
}

/// Pads every column of `rows` (the first is the header) and writes a Markdown table; columns
/// listed in `rightAligned` are right-aligned.
std::string alignedTable(const std::vector<std::vector<std::string>>& rows,
                         const std::set<std::size_t>& rightAligned) {
  if (rows.empty()) return {};
  std::vector<std::size_t> widths(rows.front().size(), 3);
  for (const auto& row : rows) {
    for (std::size_t c = 0; c < row.size() && c < widths.size(); ++c)
      widths[c] = std::max(widths[c], row[c].size());
  }
  auto line = [&](const std::vector<std::string>& row) {
    std::string text = "|";
    for (std::size_t c = 0; c < widths.size(); ++c) {
      const std::string cell = c < row.size() ? row[c] : std::string();
      const std::string pad(widths[c] - cell.size(), ' ');
      text += " " + (rightAligned.count(c) != 0 ? pad + cell : cell + pad) + " |";
    }
    return text + "\n";
  };
  std::string out = line(rows.front());
  out += "|";
  for (std::size_t c = 0; c < widths.size(); ++c) {
    out += rightAligned.count(c) != 0 ? " " + std::string(widths[c] - 1, '-') + ":" + " |"
                                      : " " + std::string(widths[c], '-') + " |";
  }
  out += "\n";
  for (std::size_t r = 1; r < rows.size(); ++r) out += line(rows[r]);
  return out;
}

std::string oneLine(std::string text, std::size_t maxLength) {
  std::replace(text.begin(), text.end(), '\n', ' ');
  std::replace(text.begin(), text.end(), '\r', ' ');
  std::replace(text.begin(), text.end(), '|', '/');
  if (text.size() > maxLength) text = text.substr(0, maxLength) + "...";
  return text;
}

}  // namespace

bool isSuccess(const RunResult& run, double timeLimitS) {
  return run.status == "solved" && run.valid && run.planningTimeS && *run.planningTimeS <= timeLimitS;
}

std::string formatResultsCsv(const std::vector<Instance>& instances, const std::vector<RunResult>& runs) {
  std::string out =
      "family,robots,seed,planner,status,valid,planning_time_s,makespan_s,sum_of_costs,cost_ratio,conflicts,"
      "refinements,expansions,fallback,max_rss_mb,commit\n";
  for (const RunResult& run : runs) {
    const Instance& instance = instances.at(run.instance);
    std::vector<std::string> fields = {csvField(instance.family),
                                       instance.robots >= 0 ? std::to_string(instance.robots) : std::string(),
                                       csvField(instance.seed),
                                       csvField(run.planner),
                                       run.status,
                                       run.valid ? "yes" : "no",
                                       optionalNumber(run.planningTimeS, "{:.4f}"),
                                       optionalNumber(run.makespanS, "{:.2f}"),
                                       optionalNumber(run.sumOfCosts, "{:.3f}"),
                                       optionalNumber(run.costRatio, "{:.4f}")};
    for (const char* key : {"conflicts", "refinements", "expansions", "fallback"}) {
      const auto it = run.stats.find(key);
      fields.push_back(it != run.stats.end() ? fmt::format("{}", it->second) : std::string());
    }
    fields.push_back(optionalNumber(run.maxRssMb, "{:.1f}"));
    fields.push_back(CIPHER_COMMIT);
    out += fmt::format("{}\n", fmt::join(fields, ","));
  }
  return out;
}

bool GroupKey::operator<(const GroupKey& other) const {
  if (family != other.family) return family < other.family;
  return robots < other.robots;
}

Groups groupRuns(const std::vector<Instance>& instances, const std::vector<RunResult>& runs,
                 double timeLimitS) {
  Groups groups;
  for (const RunResult& run : runs) {
    const Instance& instance = instances.at(run.instance);
    GroupStats& g = groups[GroupKey{instance.family, instance.robots}][run.planner];
    ++g.runs;
    if (isSuccess(run, timeLimitS)) {
      ++g.successes;
      g.successTimes.push_back(*run.planningTimeS);
      g.allTimes.push_back(*run.planningTimeS);
    } else {
      g.allTimes.push_back(timeLimitS);
    }
  }
  return groups;
}

std::optional<double> median(std::vector<double> values) {
  if (values.empty()) return std::nullopt;
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

std::optional<double> maximum(const std::vector<double>& values) {
  if (values.empty()) return std::nullopt;
  return *std::max_element(values.begin(), values.end());
}

std::string formatSummaryTable(const Groups& groups, const ReportSettings& settings) {
  std::vector<std::vector<std::string>> rows;
  rows.push_back({"family", "robots", "planner", "runs", "success", "median ok [s]", "max ok [s]",
                  "median all [s]", "max all [s]", fmt::format("vs {}", settings.baseline)});
  for (const auto& [key, byPlanner] : groups) {
    std::optional<double> baselineMedian;
    const auto base = byPlanner.find(settings.baseline);
    if (base != byPlanner.end()) baselineMedian = median(base->second.allTimes);
    for (const std::string& planner : settings.planners) {
      const auto it = byPlanner.find(planner);
      if (it == byPlanner.end()) continue;
      const GroupStats& g = it->second;
      const std::optional<double> medianAll = median(g.allTimes);
      std::string ratio = "-";
      if (baselineMedian && medianAll && *baselineMedian > 0.0)
        ratio = fmt::format("{:.2f}", *medianAll / *baselineMedian);
      rows.push_back({key.family, robotsText(key.robots), planner, std::to_string(g.runs),
                      fmt::format("{:.0f}% ({}/{})", g.runs > 0 ? 100.0 * g.successes / g.runs : 0.0,
                                  g.successes, g.runs),
                      seconds(median(g.successTimes)), seconds(maximum(g.successTimes)), seconds(medianAll),
                      seconds(maximum(g.allTimes)), ratio});
    }
  }
  return alignedTable(rows, {1, 3, 4, 5, 6, 7, 8, 9});
}

std::string formatSummaryMarkdown(const std::vector<Instance>& instances, const std::vector<RunResult>& runs,
                                  const Groups& groups, const ReportSettings& settings,
                                  const std::vector<std::string>& plotFiles) {
  std::string out = "# Cipher benchmark summary\n\n";
  if (settings.interrupted) out += "**Interrupted: partial results (only the runs that finished).**\n\n";
  std::size_t loadFailures = 0;
  for (const Instance& instance : instances) loadFailures += instance.problem ? 0 : 1;
  out +=
      fmt::format("- planners: {} (baseline: {})\n", fmt::join(settings.planners, ", "), settings.baseline);
  out += fmt::format(
      "- time limit: {} s per run (hard wall-clock limit {} s, then the run is killed as `hang`)\n",
      settings.timeLimitS, settings.hardLimitS);
  out += fmt::format("- seed: {}; parallel runs: {}; cipher-bench built at commit {}\n", settings.seed,
                     settings.jobs, CIPHER_COMMIT);
  out += fmt::format("- instances: {} ({} failed to load); runs: {}\n\n", instances.size(), loadFailures,
                     runs.size());
  out +=
      "A run is a **success** when its plan says `solved`, the benchmark's own validator (run by the parent\n"
      "process on the plan file) accepts it, and its planning time is within the time limit. `success` is "
      "the\n"
      "share of successful runs. Planning times are wall-clock seconds from request to validated plan.\n"
      "`median ok` / `max ok`: over successful runs only (`-` when there are none). `median all` / `max "
      "all`:\n"
      "over all runs, every unsuccessful run counted as the time limit. `vs " +
      settings.baseline +
      "`: this planner's `median all` divided by the\n"
      "baseline's `median all` on the same family and robot count (below 1 = faster than the baseline).\n\n";
  out += formatSummaryTable(groups, settings);

  // Status counts per planner.
  std::vector<std::string> statuses = {"solved",          "failed", "timeout", "cancelled",
                                       "invalid_request", "crash",  "hang"};
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> header = {"planner", "runs", "success", "solved but invalid"};
  header.insert(header.end(), statuses.begin(), statuses.end());
  rows.push_back(header);
  for (const std::string& planner : settings.planners) {
    int total = 0;
    int ok = 0;
    int invalid = 0;
    std::map<std::string, int> counts;
    for (const RunResult& run : runs) {
      if (run.planner != planner) continue;
      ++total;
      ok += isSuccess(run, settings.timeLimitS) ? 1 : 0;
      invalid += run.status == "solved" && !run.valid ? 1 : 0;
      ++counts[run.status];
    }
    std::vector<std::string> row = {planner, std::to_string(total), std::to_string(ok),
                                    std::to_string(invalid)};
    for (const std::string& s : statuses) row.push_back(std::to_string(counts[s]));
    rows.push_back(row);
  }
  std::set<std::size_t> right;
  for (std::size_t c = 1; c < header.size(); ++c) right.insert(c);
  out += "\n## Outcomes per planner\n\n" + alignedTable(rows, right);

  // Runs that did not succeed.
  std::vector<std::vector<std::string>> failures = {
      {"instance", "planner", "status", "valid", "time [s]", "reason"}};
  for (const RunResult& run : runs) {
    if (isSuccess(run, settings.timeLimitS)) continue;
    failures.push_back({instances.at(run.instance).path, run.planner, run.status, run.valid ? "yes" : "no",
                        seconds(run.planningTimeS), oneLine(run.reason, 240)});
  }
  out += "\n## Runs that did not succeed\n\n";
  out += failures.size() > 1 ? alignedTable(failures, {4}) : std::string("None.\n");

  if (!plotFiles.empty()) {
    out += "\n## Plots\n\n";
    out +=
        "Planning time: median over all runs (an unsuccessful run counts as the time limit), log scale.\n\n";
    for (const std::string& file : plotFiles) out += fmt::format("![{0}]({0})\n", file);
  }
  return out;
}

std::string fileSafe(const std::string& name) {
  std::string out;
  for (const char c : name) {
    const bool ok = std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || c == '-' || c == '.';
    out += ok ? c : '_';
  }
  if (out.empty() || out.front() == '.') out.insert(out.begin(), '_');
  return out;
}

std::vector<std::string> writePlots(const Groups& groups, const ReportSettings& settings,
                                    const std::string& outDir) {
  std::vector<std::string> written;
  std::set<std::string> families;
  for (const auto& entry : groups) {
    if (entry.first.robots >= 0) families.insert(entry.first.family);
  }
  auto write = [&](const std::string& name, const std::string& text) {
    const std::string path = outDir + "/" + name;
    std::ofstream file(path, std::ios::binary);
    file << text;
    if (!file) throw std::runtime_error(fmt::format("cannot write {}", path));
    written.push_back(name);
  };
  for (const std::string& family : families) {
    std::vector<Series> times;
    std::vector<Series> rates;
    for (const std::string& planner : settings.planners) {
      Series t{planner, {}};
      Series r{planner, {}};
      for (const auto& [key, byPlanner] : groups) {
        if (key.family != family || key.robots < 0) continue;
        const auto it = byPlanner.find(planner);
        if (it == byPlanner.end() || it->second.runs == 0) continue;
        const GroupStats& g = it->second;
        t.points.emplace_back(key.robots, *median(g.allTimes));
        r.points.emplace_back(key.robots, 100.0 * g.successes / g.runs);
      }
      times.push_back(std::move(t));
      rates.push_back(std::move(r));
    }
    PlotSpec timeSpec;
    timeSpec.title = fmt::format("{}: planning time", family);
    timeSpec.xLabel = "number of robots";
    timeSpec.yLabel = "median planning time [s] (failure = time limit)";
    timeSpec.logY = true;
    timeSpec.hline = std::make_pair(settings.timeLimitS, fmt::format("time limit {} s", settings.timeLimitS));
    write(fmt::format("time_{}.svg", fileSafe(family)), renderLinePlot(timeSpec, times));

    PlotSpec rateSpec;
    rateSpec.title = fmt::format("{}: success rate", family);
    rateSpec.xLabel = "number of robots";
    rateSpec.yLabel = "success rate [%]";
    rateSpec.yMin = 0.0;
    rateSpec.yMax = 100.0;
    rateSpec.yUnitSuffix = "%";
    write(fmt::format("success_{}.svg", fileSafe(family)), renderLinePlot(rateSpec, rates));
  }
  return written;
}

}  // namespace bench
