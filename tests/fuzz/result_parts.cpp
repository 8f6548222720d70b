// ResultPart reassembly (server -> client; the input format is in result_parts_input.hpp):
//  - whole: the bytes as one Result encoding, decoded by decodeResult (+ malformation) and, cut
//    into parts, by a ResultReceiver; when both accept it, they must give the same plan;
//  - parts: a sequence of ResultPart samples decoded as the client's result reader does and
//    added to one ResultReceiver (small limits: 16 MB per result, 32 MB buffered).
// A refusal is std::runtime_error (ResultReceiver::add, decodeResult) or cipher::InputError
// (planOf: a trajectory that does not check out); any other exception, crash or sanitizer report
// is a finding.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <vector>

#include "cipher/model/errors.hpp"
#include "cipher/protocol/convert.hpp"
#include "cipher/protocol/result_parts.hpp"
#include "result_parts_input.hpp"
#include "wire.hpp"

namespace {

using namespace cipher;

protocol::ResultReceiver::Limits smallLimits() {
  protocol::ResultReceiver::Limits limits;
  limits.maxResultBytes = std::size_t{16} << 20;
  limits.maxBufferedBytes = std::size_t{32} << 20;
  return limits;
}

bool sameNumbers(const std::vector<Eigen::VectorXd>& a, const std::vector<Eigen::VectorXd>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t k = 0; k < a.size(); ++k) {
    if (a[k].size() != b[k].size()) return false;
    const auto bytes = sizeof(double) * static_cast<std::size_t>(a[k].size());
    if (bytes != 0 && std::memcmp(a[k].data(), b[k].data(), bytes) != 0) return false;
  }
  return true;
}

// The plan decodeResult + planOf give, nullopt when either refuses.
std::optional<Plan> throughWireTypes(const std::uint8_t* data, std::size_t size) {
  std::vector<std::uint8_t> bytes(data, data + size);
  try {
    const msg::Result result = protocol::decodeResult(bytes);
    if (!protocol::malformation(result).empty()) return std::nullopt;
    return protocol::planOf(result);
  } catch (const std::runtime_error&) {  // InputError too
    return std::nullopt;
  }
}

void whole(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return;
  const std::size_t cut = 1 + 8 * std::size_t{data[0]};
  data += 1;
  size -= 1;
  const std::optional<Plan> reference = throughWireTypes(data, size);

  protocol::ResultReceiver receiver(smallLimits());
  msg::ResultPart part;
  part.goal_id().uuid().fill(7);
  part.server_id("cipher-server-1");
  part.total_bytes(static_cast<std::uint32_t>(size));
  part.parts(static_cast<std::uint32_t>(std::max<std::size_t>(1, (size + cut - 1) / cut)));
  std::optional<protocol::ReceivedResult> received;
  try {
    for (std::uint32_t k = 0; k < part.parts(); ++k) {
      part.part(k);
      const std::size_t from = k * cut;
      part.data().assign(data + from, data + std::min(size, from + cut));
      received = receiver.add(part);
      if (received && k + 1 != part.parts()) std::abort();  // done before its last part
    }
  } catch (const std::runtime_error&) {
    return;
  }
  if (!received) std::abort();  // every part added, no result and no refusal
  if (reference && received->error.empty()) {
    const Plan& plan = received->plan;
    if (plan.result.size() != reference->result.size()) std::abort();
    for (std::size_t i = 0; i < plan.result.size(); ++i) {
      if (!sameNumbers(plan.result[i].states, reference->result[i].states) ||
          !sameNumbers(plan.result[i].actions, reference->result[i].actions)) {
        std::abort();
      }
    }
  }
}

void parts(const std::uint8_t* data, std::size_t size) {
  protocol::ResultReceiver receiver(smallLimits());
  const std::uint8_t* end = data + size;
  while (data < end) {
    const std::uint8_t* next =
        std::search(data, end, std::begin(fuzzing::kSeparator), std::end(fuzzing::kSeparator));
    msg::ResultPart part;
    if (fuzzing::decode<msg::ResultPartPubSubType>(data, static_cast<std::size_t>(next - data), part)) {
      try {
        (void)receiver.add(part);
      } catch (const std::runtime_error&) {
      }
      if (receiver.bufferedBytes() > smallLimits().maxBufferedBytes) std::abort();
    }
    data = next == end ? end : next + sizeof(fuzzing::kSeparator);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  if ((data[0] & 1) == fuzzing::kWholeResult) {
    whole(data + 1, size - 1);
  } else {
    parts(data + 1, size - 1);
  }
  return 0;
}
