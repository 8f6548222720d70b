#include "instances.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cctype>
#include <exception>
#include <filesystem>
#include <set>
#include <stdexcept>
#include <string_view>

#include "cipher/io/instance_io.hpp"

namespace bench {

namespace fs = std::filesystem;

namespace {

bool allDigits(const std::string& text) {
  return !text.empty() &&
         std::all_of(text.begin(), text.end(), [](unsigned char c) { return std::isdigit(c) != 0; });
}

bool isYaml(const fs::path& path) {
  return path.extension() == ".yaml";
}

}  // namespace

std::string Instance::label() const {
  return fmt::format("{}/{}/{}", family, robots >= 0 ? std::to_string(robots) : std::string("?"), seed);
}

bool naturalLess(const std::string& a, const std::string& b) {
  std::size_t i = 0;
  std::size_t j = 0;
  while (i < a.size() && j < b.size()) {
    const bool da = std::isdigit(static_cast<unsigned char>(a[i])) != 0;
    const bool db = std::isdigit(static_cast<unsigned char>(b[j])) != 0;
    if (da && db) {
      std::size_t ei = i;
      std::size_t ej = j;
      while (ei < a.size() && std::isdigit(static_cast<unsigned char>(a[ei])) != 0) ++ei;
      while (ej < b.size() && std::isdigit(static_cast<unsigned char>(b[ej])) != 0) ++ej;
      // Compare the runs as numbers without overflow: strip leading zeros, then length, then text.
      std::size_t si = i;
      std::size_t sj = j;
      while (si + 1 < ei && a[si] == '0') ++si;
      while (sj + 1 < ej && b[sj] == '0') ++sj;
      const std::string_view ra(a.data() + si, ei - si);
      const std::string_view rb(b.data() + sj, ej - sj);
      if (ra.size() != rb.size()) return ra.size() < rb.size();
      if (ra != rb) return ra < rb;
      i = ei;
      j = ej;
    } else {
      if (a[i] != b[j]) return a[i] < b[j];
      ++i;
      ++j;
    }
  }
  if ((a.size() - i) != (b.size() - j)) return (a.size() - i) < (b.size() - j);
  return a < b;
}

std::vector<std::string> collectInstanceFiles(const std::vector<std::string>& paths) {
  std::vector<std::string> files;
  std::set<std::string> seen;
  auto add = [&](const std::string& file) {
    std::error_code ec;
    const fs::path canonical = fs::weakly_canonical(fs::path(file), ec);
    const std::string key = ec ? file : canonical.string();
    if (seen.insert(key).second) files.push_back(file);
  };
  for (const std::string& path : paths) {
    std::error_code ec;
    if (!fs::is_directory(path, ec)) {
      add(path);
      continue;
    }
    std::vector<std::string> found;
    const auto options =
        fs::directory_options::follow_directory_symlink | fs::directory_options::skip_permission_denied;
    for (fs::recursive_directory_iterator it(path, options, ec), end; !ec && it != end; it.increment(ec)) {
      std::error_code typeError;
      if (isYaml(it->path()) && it->is_regular_file(typeError)) found.push_back(it->path().string());
    }
    if (ec) throw std::runtime_error(fmt::format("cannot list {}: {}", path, ec.message()));
    if (found.empty()) spdlog::warn("{}: no *.yaml files in this folder", path);
    std::sort(found.begin(), found.end(), naturalLess);
    for (const std::string& file : found) add(file);
  }
  return files;
}

Instance loadBenchInstance(const std::string& path) {
  Instance instance;
  instance.path = path;
  fs::path p = fs::path(path).lexically_normal();
  if (!p.has_filename()) p = p.parent_path();  // "dir/" names "dir"
  instance.seed = p.stem().string();
  if (instance.seed.empty()) instance.seed = p.filename().string();
  const fs::path countDir = p.parent_path();
  const fs::path seedsDir = countDir.parent_path();
  if (seedsDir.filename() == "seeds" && allDigits(countDir.filename().string()) &&
      !seedsDir.parent_path().filename().empty()) {
    // The shared layout: FAMILY/seeds/ROBOTS/SEED.yaml.
    instance.family = seedsDir.parent_path().filename().string();
    instance.robots = std::stoi(countDir.filename().string());
  } else {
    instance.family = countDir.filename().string();
    if (instance.family.empty() || instance.family == "." || instance.family == "..") {
      std::error_code ec;
      instance.family = fs::weakly_canonical(p, ec).parent_path().filename().string();
    }
    if (instance.family.empty()) instance.family = "instances";
  }
  try {
    cipher::Problem problem = cipher::loadInstance(path);
    instance.robots = static_cast<int>(problem.robots.size());
    for (const auto& robot : problem.robots) {
      instance.straightLineSum += (robot.goalPosition() - robot.startPosition()).norm();
    }
    instance.problem = std::move(problem);
  } catch (const std::exception& e) {
    instance.loadError = e.what();
  }
  return instance;
}

}  // namespace bench
