#include "runner.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <signal.h>
#include <spawn.h>
#include <spdlog/spdlog.h>
#include <sys/prctl.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <utility>

#include "cipher/io/instance_io.hpp"
#include "cipher/io/plan_io.hpp"
#include "cipher/planning/run.hpp"
#include "cipher/validate/validate.hpp"
#include "temp_dir.hpp"

extern char** environ;

namespace bench {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

// ---------------------------------------------------------------------------------------------
// Signals

volatile std::sig_atomic_t gStopRequested = 0;

extern "C" void onStopSignal(int /*signal*/) {
  gStopRequested = 1;
}

/// Installs the parent's SIGINT/SIGTERM handlers for its lifetime and restores the old ones.
class StopSignalGuard {
 public:
  StopSignalGuard() {
    gStopRequested = 0;
    struct sigaction action {};
    action.sa_handler = onStopSignal;
    sigemptyset(&action.sa_mask);
    action.sa_flags = 0;
    sigaction(SIGINT, &action, &oldInt_);
    sigaction(SIGTERM, &action, &oldTerm_);
  }
  ~StopSignalGuard() {
    sigaction(SIGINT, &oldInt_, nullptr);
    sigaction(SIGTERM, &oldTerm_, nullptr);
  }
  StopSignalGuard(const StopSignalGuard&) = delete;
  StopSignalGuard& operator=(const StopSignalGuard&) = delete;

 private:
  struct sigaction oldInt_ {};
  struct sigaction oldTerm_ {};
};

cipher::CancelToken& childCancelToken() {
  static cipher::CancelToken token;
  return token;
}

extern "C" void onChildStopSignal(int /*signal*/) {
  childCancelToken().cancel();
}

// ---------------------------------------------------------------------------------------------
// Child processes

class SpawnFileActions {
 public:
  SpawnFileActions() { posix_spawn_file_actions_init(&actions_); }
  ~SpawnFileActions() { posix_spawn_file_actions_destroy(&actions_); }
  SpawnFileActions(const SpawnFileActions&) = delete;
  SpawnFileActions& operator=(const SpawnFileActions&) = delete;
  posix_spawn_file_actions_t* get() { return &actions_; }

 private:
  posix_spawn_file_actions_t actions_{};
};

/// Starts this very binary with `args` (args[0] is the displayed name), stdin from /dev/null and
/// stdout/stderr into files. Throws std::runtime_error if the process cannot be created.
pid_t spawnSelf(const std::vector<std::string>& args, const fs::path& stdoutPath,
                const fs::path& stderrPath) {
  const std::string outPath = stdoutPath.string();
  const std::string errPath = stderrPath.string();
  SpawnFileActions actions;
  posix_spawn_file_actions_addopen(actions.get(), STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(actions.get(), STDOUT_FILENO, outPath.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(actions.get(), STDERR_FILENO, errPath.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::vector<std::string> storage = args;
  std::vector<char*> argv;
  argv.reserve(storage.size() + 1);
  for (std::string& arg : storage) argv.push_back(arg.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, "/proc/self/exe", actions.get(), nullptr, argv.data(), environ);
  if (rc != 0) throw std::runtime_error(fmt::format("cannot start a child process: {}", std::strerror(rc)));
  return pid;
}

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// The last non-empty line of a file (a child's last log line), shortened.
std::string lastLine(const fs::path& path) {
  const std::string text = readFile(path);
  std::size_t end = text.find_last_not_of(" \t\r\n");
  if (end == std::string::npos) return {};
  const std::size_t begin = text.rfind('\n', end);
  std::string line = text.substr(begin == std::string::npos ? 0 : begin + 1,
                                 end + 1 - (begin == std::string::npos ? 0 : begin + 1));
  if (line.size() > 300) line = line.substr(0, 300) + "...";
  return line;
}

/// `key: value` lines of a stats sidecar; nullopt when the file is missing.
std::optional<std::map<std::string, std::string>> readSidecar(const fs::path& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return std::nullopt;
  std::map<std::string, std::string> values;
  std::istringstream lines(readFile(path));
  std::string line;
  while (std::getline(lines, line)) {
    const auto colon = line.find(": ");
    if (colon == std::string::npos) continue;
    values[line.substr(0, colon)] = line.substr(colon + 2);
  }
  return values;
}

std::optional<double> parseDouble(const std::string& text) {
  try {
    std::size_t used = 0;
    const double value = std::stod(text, &used);
    if (used != text.size()) return std::nullopt;
    return value;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

std::string signalName(int signal) {
  const char* name = strsignal(signal);
  return name != nullptr ? std::string(name) : std::string("unknown signal");
}

struct Job {
  std::size_t instance = 0;
  std::string planner;
};

struct Running {
  pid_t pid = -1;
  std::size_t job = 0;
  Clock::time_point started;
  fs::path dir;
  bool killed = false;  ///< SIGKILLed at the hard limit
};

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

/// Fills `result` from a finished child's files: status and statistics from the sidecar, and
/// validity and metrics from the parent's own validation of the plan file.
void readChildOutput(const Instance& instance, const Running& child,
                     const std::map<std::string, std::string>& sidecar, double timeLimitS,
                     const std::string& keepPlansDir, RunResult& result) {
  const auto status = sidecar.find("status");
  result.status = status != sidecar.end() ? status->second : std::string("crash");
  if (const auto it = sidecar.find("planning_time_s"); it != sidecar.end())
    result.planningTimeS = parseDouble(it->second);
  if (const auto it = sidecar.find("reason"); it != sidecar.end()) result.reason = it->second;
  if (const auto it = sidecar.find("max_rss_mb"); it != sidecar.end())
    result.maxRssMb = parseDouble(it->second);
  for (const auto& [key, value] : sidecar) {
    if (key.rfind("stats.", 0) != 0) continue;
    if (const auto number = parseDouble(value)) result.stats[key.substr(6)] = *number;
  }

  const fs::path planPath = child.dir / "plan.yaml";
  std::error_code ec;
  if (!instance.problem || !fs::is_regular_file(planPath, ec)) {
    if (result.status == "solved") result.reason = "the child claimed solved but wrote no plan file";
    return;
  }
  try {
    const cipher::Plan plan = cipher::loadPlan(planPath.string());
    const cipher::ValidationReport report = cipher::validatePlan(*instance.problem, plan);
    result.valid = report.valid();
    if (result.valid) {
      result.makespanS = plan.makespan();
      result.sumOfCosts = plan.sumOfCosts();
      result.costRatio = instance.straightLineSum > 0.0 ? *result.sumOfCosts / instance.straightLineSum : 1.0;
    } else if (result.status == "solved") {
      result.reason = fmt::format("rejected by the benchmark's validator ({} violations): {}",
                                  report.violations.size(), report.violations.front().message);
    }
  } catch (const std::exception& e) {
    result.valid = false;
    result.reason = fmt::format("plan file unreadable: {}", e.what());
  }
  if (result.status == "solved" && result.valid && result.planningTimeS &&
      *result.planningTimeS > timeLimitS) {
    result.reason =
        fmt::format("solved after the time limit ({:.3f} s > {} s)", *result.planningTimeS, timeLimitS);
  }
  if (!keepPlansDir.empty()) {
    const fs::path target =
        fs::path(keepPlansDir) / instance.family /
        (instance.robots >= 0 ? std::to_string(instance.robots) : std::string("unknown")) /
        fmt::format("{}.{}.yaml", instance.seed, result.planner);
    fs::create_directories(target.parent_path(), ec);
    fs::copy_file(planPath, target, fs::copy_options::overwrite_existing, ec);
    if (ec) spdlog::warn("cannot keep plan {}: {}", target.string(), ec.message());
  }
}

RunResult finishRun(const Instance& instance, const Job& job, const Running& child, int waitStatus,
                    const RunSettings& settings) {
  RunResult result;
  result.instance = job.instance;
  result.planner = job.planner;
  const double wall = secondsSince(child.started);
  const std::string stderrLine = lastLine(child.dir / "stderr.txt");
  const std::string detail =
      stderrLine.empty() ? std::string() : fmt::format(" (last output: {})", stderrLine);
  if (WIFSIGNALED(waitStatus)) {
    result.planningTimeS = wall;
    if (child.killed && WTERMSIG(waitStatus) == SIGKILL) {
      result.status = "hang";
      result.reason = fmt::format("still running at the hard limit of {} s; killed",
                                  settings.timeLimitS + settings.graceS);
    } else {
      result.status = "crash";
      result.reason = fmt::format("killed by signal {} ({}){}", WTERMSIG(waitStatus),
                                  signalName(WTERMSIG(waitStatus)), detail);
    }
    return result;
  }
  const int code = WIFEXITED(waitStatus) ? WEXITSTATUS(waitStatus) : -1;
  const auto sidecar = readSidecar(child.dir / "stats.txt");
  if (code != 0 || !sidecar) {
    result.status = "crash";
    result.planningTimeS = wall;
    result.reason = code != 0 ? fmt::format("exited with code {}{}", code, detail)
                              : fmt::format("exited without writing its statistics{}", detail);
    return result;
  }
  readChildOutput(instance, child, *sidecar, settings.timeLimitS, settings.keepPlansDir, result);
  return result;
}

std::vector<std::string> childArguments(const Instance& instance, const std::string& planner,
                                        const RunSettings& settings, const fs::path& dir) {
  std::vector<std::string> args = {"cipher-bench",    "--log-level",
                                   settings.logLevel, "run-one",
                                   instance.path,     planner,
                                   "--time-limit",    fmt::format("{}", settings.timeLimitS),
                                   "--seed",          std::to_string(settings.seed),
                                   "--out-dir",       dir.string()};
  const auto options = settings.options.find(planner);
  if (options != settings.options.end()) {
    for (const auto& [name, value] : options->second) {
      args.push_back("--option");
      args.push_back(fmt::format("{}={}", name, value));
    }
  }
  return args;
}

void logFinished(std::size_t done, std::size_t total, const Instance& instance, const RunResult& r) {
  spdlog::info("[{}/{}] {} {}: {}, valid={}, {}{}", done, total, instance.label(), r.planner, r.status,
               r.valid ? "yes" : "no",
               r.planningTimeS ? fmt::format("{:.3f} s", *r.planningTimeS) : std::string("-"),
               r.reason.empty() || (r.status == "solved" && r.valid) ? std::string() : " -- " + r.reason);
}

}  // namespace

std::vector<RunResult> runBenchmark(const std::vector<Instance>& instances, const RunSettings& settings,
                                    bool& interrupted) {
  interrupted = false;
  std::vector<Job> jobs;
  for (std::size_t i = 0; i < instances.size(); ++i) {
    for (const std::string& planner : settings.planners) jobs.push_back(Job{i, planner});
  }
  std::vector<std::optional<RunResult>> results(jobs.size());
  std::size_t done = 0;

  // Instances that did not load are bad requests for every planner: recorded, never run.
  std::vector<std::size_t> pending;
  for (std::size_t j = 0; j < jobs.size(); ++j) {
    const Instance& instance = instances[jobs[j].instance];
    if (instance.problem) {
      pending.push_back(j);
      continue;
    }
    RunResult r;
    r.instance = jobs[j].instance;
    r.planner = jobs[j].planner;
    r.status = "invalid_request";
    r.reason = instance.loadError;
    logFinished(++done, jobs.size(), instance, r);
    results[j] = std::move(r);
  }

  const TempDir temp("cipher-bench-");
  const StopSignalGuard signals;
  const double hardLimitS = settings.timeLimitS + settings.graceS;
  const unsigned maxRunning = std::max(1U, settings.jobs);
  std::vector<Running> running;
  std::size_t next = 0;
  bool stopping = false;
  Clock::time_point stopDeadline;

  while (true) {
    if (gStopRequested != 0 && !stopping) {
      stopping = true;
      interrupted = true;
      spdlog::warn("interrupted: stopping {} running child process(es)", running.size());
      for (const Running& child : running) kill(child.pid, SIGTERM);
      stopDeadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                        std::chrono::duration<double>(settings.graceS));
    }
    while (!stopping && running.size() < maxRunning && next < pending.size()) {
      const std::size_t j = pending[next++];
      const Instance& instance = instances[jobs[j].instance];
      Running child;
      child.job = j;
      child.dir = temp.path() / fmt::format("run-{}", j);
      child.started = Clock::now();
      try {
        fs::create_directories(child.dir);
        child.pid = spawnSelf(childArguments(instance, jobs[j].planner, settings, child.dir),
                              child.dir / "stdout.txt", child.dir / "stderr.txt");
        running.push_back(child);
      } catch (const std::exception& e) {
        RunResult r;
        r.instance = jobs[j].instance;
        r.planner = jobs[j].planner;
        r.status = "crash";
        r.reason = e.what();
        logFinished(++done, jobs.size(), instance, r);
        results[j] = std::move(r);
      }
    }
    if (running.empty() && (stopping || next >= pending.size())) break;

    bool reaped = false;
    while (true) {
      int waitStatus = 0;
      const pid_t pid = waitpid(-1, &waitStatus, WNOHANG);
      if (pid <= 0) break;
      const auto it =
          std::find_if(running.begin(), running.end(), [pid](const Running& c) { return c.pid == pid; });
      if (it == running.end()) continue;
      reaped = true;
      const Running child = *it;
      running.erase(it);
      if (!stopping) {
        const Job& job = jobs[child.job];
        RunResult r = finishRun(instances[job.instance], job, child, waitStatus, settings);
        logFinished(++done, jobs.size(), instances[job.instance], r);
        results[child.job] = std::move(r);
      }
      std::error_code ec;
      fs::remove_all(child.dir, ec);
    }

    const auto now = Clock::now();
    for (Running& child : running) {
      const bool overdue = std::chrono::duration<double>(now - child.started).count() > hardLimitS;
      if (!child.killed && (overdue || (stopping && now > stopDeadline))) {
        kill(child.pid, SIGKILL);
        child.killed = true;
      }
    }
    if (!reaped) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }

  std::vector<RunResult> finished;
  for (auto& r : results) {
    if (r) finished.push_back(std::move(*r));
  }
  return finished;
}

/// This process's peak resident memory (MiB) since it was started: VmHWM of /proc/self/status,
/// which counts this program's own memory only. (getrusage and wait4 report the largest of the
/// process's address spaces, the benchmark's own, copied at spawn, included.)
std::optional<double> peakResidentMb() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("VmHWM:", 0) == 0) {
      std::istringstream fields(line.substr(6));
      double kib = 0.0;
      if (fields >> kib) return kib / 1024.0;
    }
  }
  return std::nullopt;
}

int runOne(const std::string& instancePath, const std::string& planner, double timeLimitS, std::uint64_t seed,
           const std::map<std::string, std::string>& options, const std::string& outDir) {
  // Die with the benchmark (e.g. when it is SIGKILLed); cancel cleanly on SIGINT/SIGTERM.
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  std::signal(SIGINT, onChildStopSignal);
  std::signal(SIGTERM, onChildStopSignal);
  const fs::path dir(outDir);
  std::string sidecar;
  try {
    const cipher::Problem problem = cipher::loadInstance(instancePath);
    cipher::PlanRequest request;
    request.planner = planner;
    request.timeLimitS = timeLimitS;
    request.seed = seed;
    request.options = options;
    const cipher::Plan plan = cipher::runPlanner(problem, request, nullptr, childCancelToken());
    cipher::writePlan(plan, (dir / "plan.yaml").string());
    sidecar += fmt::format("status: {}\n", cipher::toString(plan.status));
    sidecar += fmt::format("planner: {}\n", plan.planner);
    sidecar += fmt::format("planning_time_s: {}\n", plan.planningTimeS);
    for (const auto& [name, value] : plan.stats) sidecar += fmt::format("stats.{}: {}\n", name, value);
    std::string reason = plan.reason;
    std::replace(reason.begin(), reason.end(), '\n', ' ');
    if (!reason.empty()) sidecar += fmt::format("reason: {}\n", reason);
  } catch (const cipher::InputError& e) {
    std::string reason = e.what();
    std::replace(reason.begin(), reason.end(), '\n', ' ');
    sidecar = fmt::format("status: invalid_request\nplanner: {}\nreason: {}\n", planner, reason);
  }
  if (const std::optional<double> peak = peakResidentMb()) sidecar += fmt::format("max_rss_mb: {}\n", *peak);
  // Written under a temporary name and renamed, so the parent never reads half a file.
  const fs::path tmp = dir / "stats.txt.tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    out << sidecar;
    if (!out) throw std::runtime_error(fmt::format("cannot write {}", tmp.string()));
  }
  fs::rename(tmp, dir / "stats.txt");
  return 0;
}

}  // namespace bench
