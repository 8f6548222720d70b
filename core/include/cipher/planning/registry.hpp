#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "cipher/planning/planner.hpp"

namespace cipher {

/// Planners by id, as Nav2's planner server looks up plug-ins. Thread-safe for lookups.
class PlannerRegistry {
 public:
  using Factory = std::function<std::unique_ptr<Planner>()>;

  /// The registry with every built-in planner.
  static const PlannerRegistry& builtin();

  void add(const std::string& name, const std::string& description, Factory factory);
  /// Creates a fresh planner; throws InputError(UnknownPlanner) for an unknown name.
  std::unique_ptr<Planner> create(const std::string& name) const;
  bool contains(const std::string& name) const;

  struct Entry {
    std::string name;
    std::string description;
    Factory factory;
  };
  const std::vector<Entry>& entries() const { return entries_; }

 private:
  std::vector<Entry> entries_;
};

}  // namespace cipher
