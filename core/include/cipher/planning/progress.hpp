#pragma once

#include <Eigen/Core>
#include <string>
#include <variant>
#include <vector>

namespace cipher {

/// Typed progress events. Planners emit them as they happen, from the planning thread; the CLI
/// prints them and the DDS service streams them.
namespace events {
struct PhaseStarted {
  std::string phase;
};
struct PhaseFinished {
  std::string phase;
  double seconds = 0.0;
  bool success = false;
};
struct RobotPlanned {
  int robot = -1;
  double seconds = 0.0;
  double pathLength = 0.0;
  bool success = false;
};
struct MapfSolved {
  bool solved = false;
  int sumOfCosts = 0;
  int makespan = 0;
  long long nodesExpanded = 0;  ///< high-level (constraint tree) nodes
  long long lowLevelExpansions = 0;
  double seconds = 0.0;
  std::string message;  ///< solved: the solver and its reorderings ("by ecbs, 0 reordering(s)"); else why not
};
struct ConflictSummary {
  int robotA = -1;
  int robotB = -1;
  double time = 0.0;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
};
struct ConflictsFound {
  int count = 0;                       ///< conflicting pairs
  std::vector<ConflictSummary> first;  ///< the earliest few
};
struct CellRefined {
  int cell = -1;
  int level = 0;
  Eigen::Vector2d min = Eigen::Vector2d::Zero();  ///< bounds of the refined cell
  Eigen::Vector2d max = Eigen::Vector2d::Zero();
  int children = 0;
};
struct AreaExpanded {
  int ring = 0;             ///< rings of cells around the conflict cell (diagonals included)
  int cells = 0;            ///< leaves in the area
  std::vector<int> robots;  ///< robots being repaired
};
struct FallbackEntered {
  std::string planner;
  std::string reason;
};
struct PlanValidated {
  bool valid = false;
  int violations = 0;
  std::string firstViolation;
};
/// Free-form note for anything not covered above (e.g. a priority restart).
struct Message {
  std::string text;
};
}  // namespace events

using ProgressEvent =
    std::variant<events::PhaseStarted, events::PhaseFinished, events::RobotPlanned, events::MapfSolved,
                 events::ConflictsFound, events::CellRefined, events::AreaExpanded, events::FallbackEntered,
                 events::PlanValidated, events::Message>;

/// One line of text describing an event, for logs and the CLI.
std::string describe(const ProgressEvent& event);

class ProgressObserver {
 public:
  virtual ~ProgressObserver() = default;
  virtual void onEvent(const ProgressEvent& event) = 0;
};

}  // namespace cipher
