#include "cipher/protocol/result_parts.hpp"

#include "cipher/protocol/guarded.hpp"

#include <fastcdr/Cdr.h>
#include <fastcdr/FastBuffer.h>
#include <fastcdr/exceptions/NotEnoughMemoryException.h>
#include <fmt/format.h>

#include <algorithm>
#include <cstring>
#include <stdexcept>

namespace cipher::protocol {

namespace cdr = eprosima::fastcdr;

namespace {

// Encodes into `bytes` (resized, capacity kept); returns the encoded length.
std::size_t encodeInto(const msg::Result& result, std::vector<std::uint8_t>& bytes) {
  // Encapsulation (4 bytes) + the body; the generated size is an upper bound.
  const std::size_t bound = 4 + msg::Result::getCdrSerializedSize(result);
  if (bytes.size() < bound) bytes.resize(bound);
  cdr::FastBuffer buffer(reinterpret_cast<char*>(bytes.data()), bytes.size());
  cdr::Cdr out(buffer, cdr::Cdr::DEFAULT_ENDIAN, cdr::Cdr::DDS_CDR);
  out.serialize_encapsulation();
  result.serialize(out);
  return out.getSerializedDataLength();
}

// ---- the direct path: the calls below mirror the generated msg::Result::serialize and
// ---- deserialize (cipher_planning.cxx) field for field, so the bytes are the same.

std::size_t stringBound(const std::string& s) {
  return 4 + s.size() + 1 + 8;
}

// An upper bound of the encoding: every field with its worst alignment.
std::size_t boundOf(const OutgoingResult& result, const std::string& clientId) {
  const msg::Result& h = result.header;
  std::size_t bound = 4 + 256 + stringBound(clientId) + stringBound(h.server_id()) +
                      stringBound(h.error_field()) + stringBound(h.message()) + stringBound(h.planner());
  for (const msg::Statistic& stat : h.stats()) bound += stringBound(stat.name()) + 16;
  bound += 64 + 16 * h.dependencies().size() + 12 * h.couplings().size() +
           stringBound(h.replan().based_on()) +
           4 * (h.replan().replanned_robots().size() + h.replan().reported_robots().size());
  for (std::size_t i = 0; i < result.trajectories.size(); ++i) {
    const RobotType* type = i < result.types.size() ? result.types[i].get() : nullptr;
    const Trajectory& t = result.trajectories[i];
    bound += 64 + (type != nullptr ? stringBound(type->name) : stringBound({}));
    bound += 8 * t.states.size();
    for (const auto& s : t.states) bound += 8 * static_cast<std::size_t>(s.size());
    for (const auto& a : t.actions) bound += 8 * static_cast<std::size_t>(a.size());
  }
  return bound;
}

// Where a sequence of `n` doubles starts after its length: aligned to 8 relative to `body` (the
// byte after the encapsulation), as Fast CDR aligns it. Moves `cdr` past the numbers; false when
// they do not fit in its buffer.
bool jumpDoubles(cdr::Cdr& cdr, const char* body, std::size_t n, char*& numbers) {
  const auto offset = static_cast<std::size_t>(cdr.getCurrentPosition() - body);
  numbers = cdr.getCurrentPosition() + cdr::Cdr::alignment(offset, sizeof(double));
  return cdr.jump(static_cast<std::size_t>(numbers - cdr.getCurrentPosition()) + sizeof(double) * n);
}

// A sequence<double> of `count` rows of `dim` numbers, row k at rowAt(k): the bytes of
// `scdr << std::vector<double>` for the same numbers, copied row by row straight from the plan.
template <typename RowAt>
void serializeRows(cdr::Cdr& out, const char* body, std::size_t count, std::uint32_t dim, RowAt rowAt) {
  const std::size_t n = count * dim;
  out << static_cast<std::int32_t>(n);
  if (n == 0) {
    const double none = 0.0;
    out.serializeArray(&none, 0);  // what an empty std::vector<double> gives
    return;
  }
  char* numbers = nullptr;
  if (!jumpDoubles(out, body, n, numbers)) throw std::length_error("result encoding exceeds its bound");
  const std::size_t rowBytes = sizeof(double) * dim;
  for (std::size_t k = 0; k < count; ++k) std::memcpy(numbers + k * rowBytes, rowAt(k), rowBytes);
}

}  // namespace

std::size_t OutgoingResult::memoryBytes() const {
  // glibc: a block is its size plus 8 bytes of header, in 16-byte steps, 32 bytes at least.
  const auto block = [](std::size_t bytes) { return std::max<std::size_t>(32, (bytes + 8 + 15) / 16 * 16); };
  const auto rows = [&](const std::vector<Eigen::VectorXd>& v) {
    std::size_t total = v.capacity() * sizeof(Eigen::VectorXd);
    for (const auto& row : v) total += block(sizeof(double) * static_cast<std::size_t>(row.size()));
    return total;
  };
  std::size_t total = sizeof(*this) + header.message().capacity() + header.error_field().capacity() +
                      types.capacity() * sizeof(RobotTypePtr) + trajectories.capacity() * sizeof(Trajectory);
  for (const Trajectory& t : trajectories) total += rows(t.states) + rows(t.actions);
  return total;
}

std::size_t encodeResult(const OutgoingResult& result, const std::string& clientId,
                         std::vector<std::uint8_t>& bytes) {
  const std::size_t bound = boundOf(result, clientId);
  if (bytes.size() < bound) bytes.resize(bound);
  cdr::FastBuffer buffer(reinterpret_cast<char*>(bytes.data()), bytes.size());
  cdr::Cdr out(buffer, cdr::Cdr::DEFAULT_ENDIAN, cdr::Cdr::DDS_CDR);
  out.serialize_encapsulation();
  const char* body = out.getCurrentPosition();
  const msg::Result& h = result.header;
  out << clientId.c_str();
  out << h.goal_id();
  out << h.server_id().c_str();
  out << static_cast<std::uint32_t>(h.status());
  out << static_cast<std::uint32_t>(h.error_code());
  out << h.error_field().c_str();
  out << h.error_robot();
  out << h.message().c_str();
  out << h.planner().c_str();
  out << h.planning_time_s();
  out << h.dt();
  out << static_cast<std::int32_t>(result.trajectories.size());
  double time = 0.0;
  for (std::size_t i = 0; i < result.trajectories.size(); ++i) {
    const Trajectory& trajectory = result.trajectories[i];
    const RobotType* type = i < result.types.size() ? result.types[i].get() : nullptr;
    const TrajectoryShape shape = shapeOf(i, trajectory, type);
    out << (type != nullptr ? type->name.c_str() : "");
    out << shape.stateDim;
    const auto& states = trajectory.states;
    const auto& actions = trajectory.actions;
    serializeRows(out, body, states.size(), 1, [&](std::size_t k) {
      time = static_cast<double>(k) * h.dt();  // t[k], as fillResult computes it
      return &time;
    });
    serializeRows(out, body, states.size(), shape.stateDim, [&](std::size_t k) { return states[k].data(); });
    out << shape.controlDim;
    serializeRows(out, body, actions.size(), shape.controlDim,
                  [&](std::size_t k) { return actions[k].data(); });
  }
  out << h.makespan_s();
  out << h.sum_of_costs();
  out << h.feedback_count();
  out << h.stats();
  out << h.stamp_ns();
  out << h.has_dependencies();
  out << h.dependencies();
  out << h.couplings();
  out << h.replan();
  return out.getSerializedDataLength();
}

std::vector<std::uint8_t> encodeResult(const msg::Result& result) {
  std::vector<std::uint8_t> bytes;
  bytes.resize(encodeInto(result, bytes));
  return bytes;
}

msg::Result decodeResult(std::vector<std::uint8_t>& bytes) {
  cdr::FastBuffer buffer(reinterpret_cast<char*>(bytes.data()), bytes.size());
  cdr::Cdr in(buffer, cdr::Cdr::DEFAULT_ENDIAN, cdr::Cdr::DDS_CDR);
  msg::Result result;
  try {
    in.read_encapsulation();
    result.deserialize(in);
  } catch (const std::exception& e) {
    throw std::runtime_error(fmt::format("result of {} bytes cannot be decoded: {}", bytes.size(), e.what()));
  }
  return result;
}

std::size_t ResultSplitter::encode(const msg::Result& result, std::size_t partBytes) {
  if (partBytes == 0) throw std::invalid_argument("result part size 0");
  length_ = encodeInto(result, buffer_);
  return cut(result, result.client_id(), partBytes);
}

std::size_t ResultSplitter::encode(const OutgoingResult& result, const std::string& clientId,
                                   std::size_t partBytes) {
  if (partBytes == 0) throw std::invalid_argument("result part size 0");
  length_ = encodeResult(result, clientId, buffer_);
  return cut(result.header, clientId, partBytes);
}

std::size_t ResultSplitter::cut(const msg::Result& header, const std::string& clientId,
                                std::size_t partBytes) {
  partBytes_ = partBytes;
  parts_ = std::max<std::size_t>(1, (length_ + partBytes - 1) / partBytes);
  clientId_ = clientId;
  serverId_ = header.server_id();
  goalId_ = header.goal_id();
  status_ = header.status();
  return parts_;
}

void ResultSplitter::fill(std::size_t index, msg::ResultPart& part) const {
  if (index >= parts_) throw std::out_of_range(fmt::format("result part {} of {}", index, parts_));
  part.client_id(clientId_);
  part.goal_id(goalId_);
  part.server_id(serverId_);
  part.status(status_);
  part.part(static_cast<std::uint32_t>(index));
  part.parts(static_cast<std::uint32_t>(parts_));
  part.total_bytes(static_cast<std::uint32_t>(length_));
  const std::size_t begin = std::min(length_, index * partBytes_);
  const std::size_t end = std::min(length_, begin + partBytes_);
  part.data().assign(buffer_.begin() + static_cast<std::ptrdiff_t>(begin),
                     buffer_.begin() + static_cast<std::ptrdiff_t>(end));
}

std::vector<msg::ResultPart> splitResult(const msg::Result& result, std::size_t partBytes) {
  ResultSplitter splitter;
  std::vector<msg::ResultPart> out(splitter.encode(result, partBytes));
  for (std::size_t i = 0; i < out.size(); ++i) splitter.fill(i, out[i]);
  return out;
}

// ---- reassembly ----

PartSequence::PartSequence(const msg::ResultPart& first)
    : serverId(first.server_id()), parts(first.parts()), totalBytes(first.total_bytes()) {}

std::string PartSequence::refuse(const msg::ResultPart& part, std::size_t received) const {
  if (part.part() != next || part.parts() != parts || part.total_bytes() != totalBytes ||
      part.server_id() != serverId) {
    return fmt::format("expected part {}/{} from {}", next + 1, parts, serverId);
  }
  if (received + part.data().size() > totalBytes) return "more bytes than announced";
  if (next + 1 == parts && received + part.data().size() != totalBytes) {
    return fmt::format("{} bytes, {} announced", received + part.data().size(), totalBytes);
  }
  return {};
}

namespace {

// Counts `part` as the next one of `sequence` (nullptr: none started); else `forget()`s the goal
// and throws.
template <typename Forget>
void takeNext(PartSequence* sequence, const msg::ResultPart& part, std::size_t received, Forget forget) {
  const std::string why = sequence == nullptr ? "no part 1 before it" : sequence->refuse(part, received);
  if (why.empty()) {
    ++sequence->next;
    return;
  }
  forget();
  throw std::runtime_error(fmt::format("result part {}/{} of goal {}: {}", part.part() + 1, part.parts(),
                                       toString(GoalIdBytes(part.goal_id().uuid())), why));
}

}  // namespace

std::optional<msg::Result> ResultAssembler::add(const msg::ResultPart& part) {
  const GoalIdBytes goal = part.goal_id().uuid();
  if (part.part() == 0) {
    Partial fresh{PartSequence(part), std::move(spare_)};  // warm memory from the last result
    fresh.bytes.clear();
    fresh.bytes.reserve(part.total_bytes());
    partial_.insert_or_assign(goal, std::move(fresh));
  }
  auto it = partial_.find(goal);
  takeNext(it == partial_.end() ? nullptr : &it->second.sequence, part,
           it == partial_.end() ? 0 : it->second.bytes.size(), [&] {
             if (it != partial_.end()) partial_.erase(it);
           });
  Partial& p = it->second;
  p.bytes.insert(p.bytes.end(), part.data().begin(), part.data().end());
  if (p.sequence.next < p.sequence.parts) return std::nullopt;
  std::vector<std::uint8_t> bytes = std::move(p.bytes);
  partial_.erase(it);
  msg::Result result = decodeResult(bytes);
  spare_ = std::move(bytes);
  return result;
}

void ResultAssembler::drop(const GoalIdBytes& goal) {
  partial_.erase(goal);
}

// ---- streaming decode into the plan ----

namespace {

// Reads a sequence<double>'s length into `n` and jumps over its numbers (aligned as Fast CDR
// aligns them, relative to `body`); false when they are not all in.
bool jumpNumbers(cdr::Cdr& in, const char* body, std::uint32_t& n) {
  in >> n;
  char* numbers = nullptr;
  return n == 0 || jumpDoubles(in, body, n, numbers);
}

// Reads a sequence<double> of rows of `dim` numbers (complete: checked before) into `into`.
void readRows(cdr::Cdr& in, const char* body, bool swap, std::vector<Eigen::VectorXd>& into,
              std::uint32_t dim) {
  std::uint32_t n = 0;
  in >> n;
  if (n == 0) return;
  char* numbers = nullptr;
  if (!jumpDoubles(in, body, n, numbers)) {
    throw cdr::exception::NotEnoughMemoryException(
        cdr::exception::NotEnoughMemoryException::NOT_ENOUGH_MEMORY_MESSAGE_DEFAULT);
  }
  const std::size_t rowBytes = sizeof(double) * dim;
  into.reserve(n / dim);
  for (std::uint32_t k = 0; k < n / dim; ++k) {
    Eigen::VectorXd row(static_cast<Eigen::Index>(dim));
    char* bytes = reinterpret_cast<char*>(row.data());
    std::memcpy(bytes, numbers + k * rowBytes, rowBytes);
    for (std::size_t c = 0; swap && c < dim; ++c) std::reverse(bytes + 8 * c, bytes + 8 * c + 8);
    into.push_back(std::move(row));
  }
}

}  // namespace

struct ResultReceiver::Partial {
  explicit Partial(const msg::ResultPart& first) : sequence(first) {}

  PartSequence sequence;
  std::vector<std::uint8_t> bytes;    // reserved in full at part 0, so it never moves
  std::optional<cdr::Cdr::state> at;  // where decoding stopped (points into `bytes`)
  enum class Stage { Header, Trajectories, Trailer, Done } stage = Stage::Header;
  std::uint32_t trajectories = 0;  // announced
  std::uint32_t decoded = 0;       // trajectories read (kept, or skipped after an error)
  ReceivedResult out;
  std::string typeName;  // reused for every trajectory
  bool swap = false;     // the sender's byte order is not ours

  // Decodes whatever the bytes so far complete; true when the result is done.
  bool decode();

 private:
  // A trajectory's numbers as its lengths announce them, and where it ends.
  struct Extent {
    std::uint32_t stateDim = 0;
    std::uint32_t states = 0;
    std::uint32_t stateNumbers = 0;
    std::uint32_t controlDim = 0;
    std::uint32_t controlNumbers = 0;
    std::optional<cdr::Cdr::state> end;
  };
  void header(cdr::Cdr& in);
  bool measure(cdr::Cdr& in, Extent& extent);
  void trajectory(cdr::Cdr& in, Extent& extent);
  void trailer(cdr::Cdr& in);
  const char* body() const { return reinterpret_cast<const char*>(bytes.data()) + 4; }  // alignment origin
};

bool ResultReceiver::Partial::decode() {
  cdr::FastBuffer buffer(reinterpret_cast<char*>(bytes.data()), bytes.size());
  cdr::Cdr in(buffer, cdr::Cdr::DEFAULT_ENDIAN, cdr::Cdr::DDS_CDR);
  if (at) {
    in.setState(*at);
  } else {
    if (bytes.size() < 4) return false;
    in.read_encapsulation();
    swap = in.endianness() != cdr::Cdr::DEFAULT_ENDIAN;
  }
  while (stage != Stage::Done) {
    cdr::Cdr::state before(in);
    try {
      if (stage == Stage::Header) {
        header(in);
        stage = Stage::Trajectories;
      } else if (stage == Stage::Trajectories && decoded == trajectories) {
        stage = Stage::Trailer;
      } else if (stage == Stage::Trajectories) {
        Extent extent;
        if (!measure(in, extent)) break;
        if (out.error.empty()) {
          trajectory(in, extent);
        } else {
          in.setState(*extent.end);  // refused already: skip the rest
        }
        ++decoded;
      } else {
        trailer(in);
        stage = Stage::Done;
      }
    } catch (const cdr::exception::NotEnoughMemoryException&) {
      in.setState(before);
      break;
    }
  }
  at.emplace(in);
  return stage == Stage::Done;
}

void ResultReceiver::Partial::header(cdr::Cdr& in) {
  msg::Result& h = out.header;
  in >> h.client_id();
  in >> h.goal_id();
  in >> h.server_id();
  std::uint32_t value = 0;
  in >> value;
  h.status(static_cast<msg::GoalStatus>(value));
  in >> value;
  h.error_code(static_cast<msg::ErrorCode>(value));
  in >> h.error_field();
  in >> h.error_robot();
  in >> h.message();
  in >> h.planner();
  in >> h.planning_time_s();
  in >> h.dt();
  if (const std::string why = malformation(h); !why.empty()) throw std::runtime_error(why);
  in >> trajectories;
  // A trajectory takes at least 24 bytes: a corrupt count must not reserve gigabytes.
  if (trajectories > sequence.totalBytes / 24) {
    throw std::runtime_error(fmt::format("{} trajectories in {} bytes", trajectories, sequence.totalBytes));
  }
  out.plan.result.reserve(trajectories);
}

// Reads the next trajectory's lengths, jumping over its numbers; true (and `in` back at the
// trajectory's start) when all of it is in.
bool ResultReceiver::Partial::measure(cdr::Cdr& in, Extent& extent) {
  cdr::Cdr::state start(in);
  in >> typeName;
  in >> extent.stateDim;
  bool all = jumpNumbers(in, body(), extent.states) && jumpNumbers(in, body(), extent.stateNumbers);
  if (all) {
    in >> extent.controlDim;
    all = jumpNumbers(in, body(), extent.controlNumbers);
  }
  if (all) extent.end.emplace(in);
  in.setState(start);
  return all;
}

void ResultReceiver::Partial::trajectory(cdr::Cdr& in, Extent& extent) {
  try {
    checkTrajectory(static_cast<int>(decoded), typeName, extent.stateDim, extent.states, extent.stateNumbers,
                    extent.controlDim, extent.controlNumbers);
  } catch (const InputError& e) {
    out.error = e.what();
    out.plan.result.clear();
    out.robotTypes.clear();
    in.setState(*extent.end);
    return;
  }
  // The fields of RobotTrajectory::deserialize, the numbers read row by row into the plan.
  Trajectory trajectory;
  std::uint32_t value = 0;
  in >> typeName;
  in >> value;
  jumpNumbers(in, body(), value);  // t[k] = k * dt: the plan's own time base, not kept
  readRows(in, body(), swap, trajectory.states, extent.stateDim);
  in >> value;
  readRows(in, body(), swap, trajectory.actions, extent.controlDim);
  out.plan.result.push_back(std::move(trajectory));
  out.robotTypes.push_back(typeName);
}

void ResultReceiver::Partial::trailer(cdr::Cdr& in) {
  msg::Result& h = out.header;
  in >> h.makespan_s();
  in >> h.sum_of_costs();
  in >> h.feedback_count();
  in >> h.stats();
  in >> h.stamp_ns();
  in >> h.has_dependencies();
  in >> h.dependencies();
  in >> h.couplings();
  in >> h.replan();
}

ResultReceiver::~ResultReceiver() = default;

ResultReceiver::ResultReceiver() = default;
ResultReceiver::ResultReceiver(Limits limits) : limits_(limits) {}

std::size_t ResultReceiver::bufferedBytes() const {
  std::size_t total = 0;
  for (const auto& [goal, p] : partial_) total += p->sequence.totalBytes;
  return total;
}

std::optional<ReceivedResult> ResultReceiver::add(const msg::ResultPart& part) {
  const GoalIdBytes goal = part.goal_id().uuid();
  if (part.part() == 0) {
    // Bounded before anything is reserved: per result, and over every partial result.
    partial_.erase(goal);
    if (part.total_bytes() > limits_.maxResultBytes) {
      throw std::runtime_error(fmt::format("result of goal {} announces {} bytes, over the limit of {}",
                                           toString(goal), part.total_bytes(), limits_.maxResultBytes));
    }
    if (bufferedBytes() + part.total_bytes() > limits_.maxBufferedBytes) {
      throw std::runtime_error(
          fmt::format("result of goal {} ({} bytes) would exceed the {} bytes buffered for partial results",
                      toString(goal), part.total_bytes(), limits_.maxBufferedBytes));
    }
    auto fresh = std::make_unique<Partial>(part);
    fresh->bytes = std::move(spare_);  // warm memory from the last result
    fresh->bytes.clear();
    fresh->bytes.reserve(part.total_bytes());
    partial_[goal] = std::move(fresh);
  }
  auto it = partial_.find(goal);
  const auto forget = [&] {
    if (it != partial_.end()) partial_.erase(it);
  };
  takeNext(it == partial_.end() ? nullptr : &it->second->sequence, part,
           it == partial_.end() ? 0 : it->second->bytes.size(), forget);
  Partial& p = *it->second;
  p.bytes.insert(p.bytes.end(), part.data().begin(), part.data().end());
  bool done = false;
  try {
    done = p.decode();
  } catch (const std::exception& e) {
    forget();
    throw std::runtime_error(
        fmt::format("result of goal {} cannot be decoded: {}", toString(goal), e.what()));
  }
  if (p.sequence.next < p.sequence.parts) return std::nullopt;
  if (!done) {
    forget();
    throw std::runtime_error(fmt::format("result of goal {} ends before its last field", toString(goal)));
  }
  ReceivedResult out = std::move(p.out);
  fillPlanHeader(out.plan, out.header);
  if (!out.error.empty()) {
    out.plan.result.clear();
    out.robotTypes.clear();
  }
  spare_ = std::move(p.bytes);
  partial_.erase(it);
  return out;
}

void ResultReceiver::drop(const GoalIdBytes& goal) {
  partial_.erase(goal);
}

std::string checkAgainstRequest(const ReceivedResult& result, const std::vector<RobotTypePtr>& types) {
  const std::vector<Trajectory>& trajectories = result.plan.result;
  if (result.plan.status == PlanStatus::Solved && trajectories.size() != types.size()) {
    return fmt::format("the result has {} trajectories for {} robots", trajectories.size(), types.size());
  }
  for (std::size_t i = 0; i < trajectories.size() && i < types.size(); ++i) {
    const RobotType* type = types[i].get();
    if (type == nullptr) continue;
    const std::string& named = i < result.robotTypes.size() ? result.robotTypes[i] : std::string();
    if (named != type->name) {
      return fmt::format("robot {}: the result trajectory is of type '{}', the robot of type '{}'", i, named,
                         type->name);
    }
    for (std::size_t k = 0; k < trajectories[i].states.size(); ++k) {
      if (trajectories[i].states[k].size() != type->stateDim) {
        return fmt::format("robot {}: result state {} has {} numbers ({} has {})", i, k,
                           trajectories[i].states[k].size(), type->name, type->stateDim);
      }
    }
  }
  return checkDependencies(result.plan);
}

std::string checkDependencies(const Plan& plan) {
  if (!plan.execution) return {};
  const std::size_t n = plan.result.size();
  const auto robot = [&](int r) { return r >= 0 && static_cast<std::size_t>(r) < n; };
  const auto states = [&](int r) { return plan.result[static_cast<std::size_t>(r)].states.size(); };
  // Robot r's steps are 0 .. states(r) - 2 (step k: state k -> k + 1); a robot never takes a step
  // past its last state, nor is it ever at a state past it: a wait for either would never end.
  const auto noStep = [&](int r, std::size_t step) { return step + 1 >= states(r); };
  for (const Dependency& d : plan.execution->dependencies) {
    const std::string entry = fmt::format("dependency [{}, {}, {}, {}]", d.robot, d.step, d.after, d.reached);
    if (!robot(d.robot) || !robot(d.after) || d.robot == d.after) {
      return fmt::format(
          "{} names robots {} and {}: the plan has robots 0 to {}, and a robot does not wait "
          "for itself",
          entry, d.robot, d.after, static_cast<long long>(n) - 1);
    }
    if (noStep(d.robot, d.step)) {
      return fmt::format("{}: robot {} has no step {} (its trajectory has {} states)", entry, d.robot, d.step,
                         states(d.robot));
    }
    if (d.reached >= states(d.after)) {
      return fmt::format("{}: robot {} has no state {} to reach (its trajectory has {} states)", entry,
                         d.after, d.reached, states(d.after));
    }
  }
  for (const Coupling& c : plan.execution->couplings) {
    const std::string entry = fmt::format("coupling [{}, {}, {}]", c.a, c.b, c.step);
    if (!robot(c.a) || !robot(c.b) || c.a == c.b) {
      return fmt::format(
          "{} names robots {} and {}: the plan has robots 0 to {}, and a robot is not coupled "
          "to itself",
          entry, c.a, c.b, static_cast<long long>(n) - 1);
    }
    for (const int r : {c.a, c.b}) {
      if (noStep(r, c.step)) {
        return fmt::format("{}: robot {} has no step {} (its trajectory has {} states)", entry, r, c.step,
                           states(r));
      }
    }
  }
  return {};
}

}  // namespace cipher::protocol
