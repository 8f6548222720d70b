#include "cipher/planning/parameters.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "cipher/model/errors.hpp"

namespace cipher {

namespace {
bool parseDouble(const std::string& text, double& out) {
  if (text.empty()) return false;
  char* end = nullptr;
  out = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size() && std::isfinite(out);
}
}  // namespace

void ParameterSet::declare(const std::string& name, double& target, double lo, double hi,
                           const std::string& description) {
  specs_.push_back({name, description, fmt::format("{}", target), fmt::format("[{}, {}]", lo, hi),
                    [&target, lo, hi](const std::string& text) {
                      double v = 0.0;
                      if (!parseDouble(text, v) || v < lo || v > hi) return false;
                      target = v;
                      return true;
                    },
                    [&target] { return fmt::format("{}", target); }});
}

void ParameterSet::declare(const std::string& name, int& target, int lo, int hi,
                           const std::string& description) {
  specs_.push_back({name, description, fmt::format("{}", target), fmt::format("[{}, {}]", lo, hi),
                    [&target, lo, hi](const std::string& text) {
                      double v = 0.0;
                      if (!parseDouble(text, v) || v != std::floor(v) || v < lo || v > hi) return false;
                      target = static_cast<int>(v);
                      return true;
                    },
                    [&target] { return fmt::format("{}", target); }});
}

void ParameterSet::declare(const std::string& name, bool& target, const std::string& description) {
  specs_.push_back({name, description, target ? "true" : "false", "true|false",
                    [&target](const std::string& text) {
                      if (text == "true" || text == "1") {
                        target = true;
                      } else if (text == "false" || text == "0") {
                        target = false;
                      } else {
                        return false;
                      }
                      return true;
                    },
                    [&target] { return std::string(target ? "true" : "false"); }});
}

void ParameterSet::declare(const std::string& name, std::string& target, std::vector<std::string> choices,
                           const std::string& description) {
  std::string range;
  for (const std::string& c : choices) range += (range.empty() ? "" : "|") + c;
  specs_.push_back({name, description, target, range,
                    [&target, choices = std::move(choices)](const std::string& text) {
                      if (std::find(choices.begin(), choices.end(), text) == choices.end()) return false;
                      target = text;
                      return true;
                    },
                    [&target] { return target; }});
}

void ParameterSet::set(const std::string& name, const std::string& value) {
  auto it = std::find_if(specs_.begin(), specs_.end(), [&](const Spec& s) { return s.name == name; });
  if (it == specs_.end()) {
    std::string known;
    for (const Spec& s : specs_) known += (known.empty() ? "" : ", ") + s.name;
    throw InputError(InputErrorCode::InvalidOption, name, -1,
                     fmt::format("unknown planner option (known: {})", known.empty() ? "none" : known));
  }
  if (!it->set(value)) {
    throw InputError(InputErrorCode::InvalidOption, name, -1,
                     fmt::format("value '{}' is not in the range {}", value, it->range));
  }
}

void ParameterSet::setAll(const std::map<std::string, std::string>& options) {
  for (const auto& [name, value] : options) set(name, value);
}

bool ParameterSet::has(const std::string& name) const {
  return std::any_of(specs_.begin(), specs_.end(), [&](const Spec& s) { return s.name == name; });
}

}  // namespace cipher
