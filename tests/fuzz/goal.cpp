// Goal (client -> server): one serialized sample decoded as the server's goal reader does, then
// through admission as the server takes a goal in: the problem and the request from the wire,
// then admitRequest with the built-in planners and the server's default limits, and a replan's
// input (replanOf, fleetChangeOf; applyFleetChange and continuationOf when it sends its previous
// plan). A refused goal
// throws cipher::InputError (the server answers it with a typed rejection); any other exception,
// crash or sanitizer report is a finding.

#include <cstddef>
#include <cstdint>
#include <string>

#include "cipher/model/errors.hpp"
#include "cipher/planning/admission.hpp"
#include "cipher/planning/registry.hpp"
#include "cipher/protocol/convert.hpp"
#include "wire.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace cipher;
  msg::Goal goal;
  if (!fuzzing::decode<msg::GoalPubSubType>(data, size, goal, msg::MAX_GOAL_BYTES)) return 0;
  (void)protocol::toString(goal.goal_id().uuid());
  AdmissionLimits limits;
  limits.maxRobots = 128;  // config/server.yaml's max_robots
  try {
    const Problem problem = protocol::fromWire(goal.problem());
    const PlanRequest request = protocol::requestOf(goal);
    const Admission admission = admitRequest(problem, request, PlannerRegistry::builtin(), limits);
    (void)admission;
    if (goal.replan().enabled()) {  // protocol 6: as the server takes a replan in
      const ReplanInput input = protocol::replanOf(goal.replan(), problem.robots.size());
      const FleetChange change = protocol::fleetChangeOf(goal.replan(), problem);
      if (!protocol::basedOnOf(goal.replan())) {
        const ChangedFleet changed = applyFleetChange(problem, input, change);
        (void)continuationOf(changed.instance, changed.input);
      }
    }
  } catch (const InputError& e) {
    (void)protocol::toWire(e.code());
  }
  return 0;
}
