#pragma once

// Internal to core/src/execution: deriveDependencies in pieces (dependency_builder.cpp), so that
// deriveReplanDependencies (replan_dependencies.cpp) can run only the pieces a replan changes.
// Why the dependencies keep robots apart under any delays: dependencies.cpp.

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <map>
#include <tuple>
#include <utility>
#include <vector>

#include "cipher/model/plan.hpp"

namespace cipher::execution_detail {

/// A step at most this long is a wait.
inline constexpr double kStill = 1e-12;
/// Added to the two radii: steps closer than that touch.
inline constexpr double kSlack = 1e-9;

/// A run of one robot's steps over the same segment: one moving step, or consecutive waits.
struct Element {
  int robot = 0;
  std::size_t first = 0;  ///< step indices first..last
  std::size_t last = 0;
  Eigen::Vector2d from = Eigen::Vector2d::Zero();
  Eigen::Vector2d to = Eigen::Vector2d::Zero();
  double half = 0.0;  ///< half the segment's length
};

/// Appends the elements of `robot`'s trajectory to `out` (in step order).
void appendElements(const Trajectory& trajectory, int robot, std::vector<Element>& out);

/// The first step of the element that holds step `k` of `trajectory` (appendElements' runs).
std::size_t elementStart(const Trajectory& trajectory, std::size_t k);

/// How two touching steps with the same index are taken: the lower robot's first, the higher
/// robot's first, or in the same time step (a coupling).
enum class Order : std::uint8_t { LowerFirst, HigherFirst, Together };

struct SameIndexOutcome {
  std::size_t step = 0;
  int lower = 0;  ///< lower < higher: robot indices
  int higher = 0;
  Order order = Order::Together;
  bool operator<(const SameIndexOutcome& o) const {
    return std::tie(step, lower, higher, order) < std::tie(o.step, o.lower, o.higher, o.order);
  }
  bool operator==(const SameIndexOutcome& o) const {
    return step == o.step && lower == o.lower && higher == o.higher && order == o.order;
  }
};

/// The dependency an order adds (the second robot's step waits for the first's to end). Not for
/// Order::Together.
Dependency orderDependency(const SameIndexOutcome& outcome);

/// Per robot and robot it waits for, only the entries where the state to wait for increases,
/// sorted by robot, step, after: deriveDependencies' output from all the raw entries.
std::vector<Dependency> compress(std::vector<Dependency> raw);

/// Sorted by step, a, b, each once.
void sortCouplings(std::vector<Coupling>& couplings);

/// The elements of one plan and what their touching pairs make steps wait for.
class DependencyBuilder {
 public:
  /// `radius`: each robot's bounding radius (one per trajectory of `plan`).
  DependencyBuilder(const Plan& plan, std::vector<double> radius);

  /// Every pair of robots: deriveDependencies.
  ExecutionDependencies build();

  /// Finds the touching pairs of elements of which at least one is of a robot `fresh` marks,
  /// with their waits and same-index pairs.
  void touchPairsWith(const std::vector<char>& fresh);
  /// Finds every touching pair of elements of robots `lower` < `higher` and adds their waits
  /// only (their same-index pairs are added with addSameIndexPair).
  void touchRobots(int lower, int higher);
  /// Steps `step` of `lower` < `higher` touch (known from elsewhere).
  void addSameIndexPair(std::size_t step, int lower, int higher);
  /// Orders every pair of touching steps with the same index found or added so far. Sorted.
  std::vector<SameIndexOutcome> orderSameIndexSteps();
  /// What the steps wait for from the touching pairs found so far (not the same-index orders).
  std::vector<Dependency> takeWaits();

 private:
  /// An element as the candidate test reads it, stored in the grid cells side by side: its
  /// robot, its index, its first cell, its midpoint and half its length.
  struct Entry {
    int robot = 0;
    std::size_t element = 0;
    std::int64_t x0 = 0;
    std::int64_t y0 = 0;
    double mx = 0.0;
    double my = 0.0;
    double half = 0.0;
  };
  struct Groups;

  Eigen::Vector2d at(int robot, std::size_t k) const;
  double reach(int i, int j) const {
    return radius_[static_cast<std::size_t>(i)] + radius_[static_cast<std::size_t>(j)] + kSlack;
  }
  Entry entryOf(std::size_t element) const;
  /// Candidate pairs from a uniform grid over the boxes of the elements `members` (in element
  /// order), then the exact test: each element of `scanned` against the members near it (of a
  /// higher robot when `higherOnly`, else of any other), each pair once.
  void findTouchingPairs(const std::vector<std::size_t>& members, const std::vector<std::size_t>& scanned,
                         const std::vector<char>& higherOnly);
  bool touch(const Entry& a, const Entry& b) const;
  void after(std::size_t from, std::size_t to);
  void touching(std::size_t lower, std::size_t higher);
  bool mayGoFirst(int i, int j, std::size_t m) const;

  const Plan& plan_;
  std::vector<double> radius_;
  std::vector<Element> elements_;
  std::vector<std::size_t> robotElements_;      ///< per robot and one more: its first element
  std::vector<std::vector<Dependency>> waits_;  ///< per element: what its steps wait for
  std::map<std::size_t, std::vector<std::pair<int, int>>> sameIndex_;
};

}  // namespace cipher::execution_detail
