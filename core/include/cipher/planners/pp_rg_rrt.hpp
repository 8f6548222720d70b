#pragma once

#include "cipher/prioritized/prioritized.hpp"
#include "cipher/regions/region_plan.hpp"

namespace cipher {

/// `pp-rg-rrt`: CIPHER's phases 1-3 with prioritized planning instead of conflict resolution.
/// The workspace is decomposed, MAPF on the region graph gives each robot a region path, and
/// robots are planned in order with region-guided RRT-Connect, each treating the trajectories of
/// earlier robots as moving obstacles. As published it does not reorder (max_restarts = 0), so it
/// fails when an early robot blocks a later one; raise max_restarts to let it reorder.
/// `kino-pp-rg-rrt` (kinodynamic = true) follows the paths with the robot types' motion
/// primitives, as kino-cipher does.
class PpRgRrtPlanner : public Planner {
 public:
  explicit PpRgRrtPlanner(bool kinodynamic = false);
  std::string name() const override {
    return prioritized_.motion.kinodynamic ? "kino-pp-rg-rrt" : "pp-rg-rrt";
  }
  bool supports(const RobotType& type) const override;
  bool kinodynamic() const override { return prioritized_.motion.kinodynamic; }
  PlannerOutput solve(const Problem& problem, const PlanningContext& context) override;

 private:
  RegionSettings regions_;
  PrioritizedSettings prioritized_;
};

}  // namespace cipher
