#include "cipher/planning/registry.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "cipher/baselines/coupled_rrt.hpp"
#include "cipher/baselines/decoupled_rrt.hpp"
#include "cipher/baselines/kino_baselines.hpp"
#include "cipher/planners/cipher_planner.hpp"
#include "cipher/planners/pp_rg_rrt.hpp"

namespace cipher {

namespace {
PlannerRegistry makeBuiltin() {
  PlannerRegistry registry;
  registry.add("decoupled-rrt", "prioritized RRT-Connect per robot with space-time velocity tuning",
               [] { return std::make_unique<DecoupledRrtPlanner>(); });
  registry.add("coupled-rrt", "RRT-Connect in the composite space of all robots (few robots only)",
               [] { return std::make_unique<CoupledRrtPlanner>(); });
  registry.add("cipher",
               "CIPHER: region MAPF, guided RRT-Connect, conflict repair, prioritized/coupled fallback",
               [] { return std::make_unique<CipherPlanner>(); });
  registry.add("pp-rg-rrt", "CIPHER phases 1-3 with prioritized planning (region-guided RRT-Connect)",
               [] { return std::make_unique<PpRgRrtPlanner>(); });
  registry.add("kino-cipher",
               "kinodynamic CIPHER: the cipher pipeline with the robot types' motion primitives (actions)",
               [] { return std::make_unique<CipherPlanner>(CipherPlanner::Motion::Kinodynamic); });
  registry.add("kino-pp-rg-rrt", "pp-rg-rrt with the robot types' motion primitives (actions)",
               [] { return std::make_unique<PpRgRrtPlanner>(true); });
  registry.add("kino-decoupled-rrt",
               "prioritized kinodynamic planning: OMPL SST/RRT/KPIECE1 per robot against the earlier ones",
               [] { return std::make_unique<KinoDecoupledRrtPlanner>(); });
  registry.add("kino-coupled-rrt", "one OMPL control planner in the composite state space (few robots only)",
               [] { return std::make_unique<KinoCoupledRrtPlanner>(); });
  return registry;
}
}  // namespace

const PlannerRegistry& PlannerRegistry::builtin() {
  static const PlannerRegistry registry = makeBuiltin();
  return registry;
}

void PlannerRegistry::add(const std::string& name, const std::string& description, Factory factory) {
  entries_.push_back({name, description, std::move(factory)});
}

bool PlannerRegistry::contains(const std::string& name) const {
  return std::any_of(entries_.begin(), entries_.end(), [&](const Entry& e) { return e.name == name; });
}

std::unique_ptr<Planner> PlannerRegistry::create(const std::string& name) const {
  for (const Entry& e : entries_) {
    if (e.name == name) return e.factory();
  }
  std::string known;
  for (const Entry& e : entries_) known += (known.empty() ? "" : ", ") + e.name;
  throw InputError(InputErrorCode::UnknownPlanner, "planner", -1,
                   fmt::format("unknown planner '{}' (known: {})", name, known));
}

}  // namespace cipher
