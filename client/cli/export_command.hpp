#pragma once

// `cipher export`: a solved plan in another system's format (Open-RMF traffic itineraries,
// docs/RMF.md).

#include <CLI/CLI.hpp>

#include <cstdint>
#include <string>

namespace cipher::cli {

struct ExportArgs {
  std::string plan;
  std::string instance;
  std::string format;
  long long startNs = 0;  ///< the plan's time 0 (ns), >= 0
  std::string map = "L1";
  std::uint64_t planId = 0;
  std::string output;
};

CLI::App* addExportCommand(CLI::App& app, ExportArgs& args);
int runExport(const ExportArgs& args);

}  // namespace cipher::cli
