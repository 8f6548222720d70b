// The client's codec glue: wire statuses, error codes and received results as GoalResult, and
// the names of the outcomes.

#include "client_impl.hpp"

namespace cipher::client {

const char* toString(Outcome outcome) {
  switch (outcome) {
    case Outcome::Succeeded:
      return "succeeded";
    case Outcome::Aborted:
      return "aborted";
    case Outcome::Canceled:
      return "canceled";
    case Outcome::TimedOut:
      return "timed_out";
    case Outcome::Rejected:
      return "rejected";
    case Outcome::TransportError:
      return "transport_error";
  }
  return "transport_error";
}

const char* toString(CancelOutcome outcome) {
  switch (outcome) {
    case CancelOutcome::Accepted:
      return "accepted";
    case CancelOutcome::AlreadyDone:
      return "already_done";
    case CancelOutcome::UnknownGoal:
      return "unknown_goal";
    case CancelOutcome::NotOwner:
      return "not_owner";
    case CancelOutcome::NoServer:
      return "no_server";
    case CancelOutcome::NoAnswer:
      return "no_answer";
  }
  return "no_answer";
}

namespace {

Outcome outcomeOf(msg::GoalStatus status) {
  switch (status) {
    case msg::STATUS_SUCCEEDED:
      return Outcome::Succeeded;
    case msg::STATUS_CANCELED:
      return Outcome::Canceled;
    case msg::STATUS_TIMED_OUT:
      return Outcome::TimedOut;
    case msg::STATUS_REJECTED:
      return Outcome::Rejected;
    case msg::STATUS_ABORTED:
      return Outcome::Aborted;
    case msg::STATUS_UNKNOWN:
      break;
  }
  return Outcome::TransportError;
}

}  // namespace

namespace detail {

void setError(GoalResult& out, msg::ErrorCode code, const std::string& field, int robot,
              const std::string& message) {
  out.errorCode = protocol::toString(code);
  out.inputError = protocol::fromWire(code);
  out.badInput = protocol::isInputError(code);
  out.errorField = field;
  out.errorRobot = robot;
  out.message = message;
}

GoalResult fromResult(protocol::ReceivedResult&& received, const std::vector<RobotTypePtr>& types) {
  const msg::Result& result = received.header;
  GoalResult out;
  out.goalId = protocol::toString(result.goal_id().uuid());
  out.serverId = result.server_id();
  out.outcome = outcomeOf(result.status());
  setError(out, result.error_code(), result.error_field(), result.error_robot(), result.message());
  std::string error = received.error;
  if (error.empty() && !types.empty()) error = protocol::checkAgainstRequest(received, types);
  if (error.empty()) {
    out.plan = std::move(received.plan);
    out.robotTypes = std::move(received.robotTypes);
  } else {
    out.outcome = Outcome::Aborted;
    out.message = error;
  }
  out.makespanS = result.makespan_s();
  out.sumOfCosts = result.sum_of_costs();
  out.feedbackSent = result.feedback_count();
  return out;
}

}  // namespace detail

}  // namespace cipher::client
