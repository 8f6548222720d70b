#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace cipher {

/// A planner's declared parameters: each has a name, a default, a range and a description, and
/// can be set from a string (a YAML config value or a DDS option). Modelled on OMPL's
/// ParamSet, without its raw pointers.
class ParameterSet {
 public:
  struct Spec {
    std::string name;
    std::string description;
    std::string defaultValue;
    std::string range;
    std::function<bool(const std::string&)> set;
    std::function<std::string()> get;
  };

  /// Declares a double parameter bound to `target`, which must outlive this set.
  void declare(const std::string& name, double& target, double lo, double hi, const std::string& description);
  void declare(const std::string& name, int& target, int lo, int hi, const std::string& description);
  void declare(const std::string& name, bool& target, const std::string& description);
  /// Declares a text parameter bound to `target` that takes one of `choices`.
  void declare(const std::string& name, std::string& target, std::vector<std::string> choices,
               const std::string& description);

  /// Sets a parameter from text. Throws InputError(InvalidOption) naming the option if the name is
  /// unknown or the value is out of range.
  void set(const std::string& name, const std::string& value);
  void setAll(const std::map<std::string, std::string>& options);

  bool has(const std::string& name) const;
  const std::vector<Spec>& specs() const { return specs_; }

 private:
  std::vector<Spec> specs_;
};

}  // namespace cipher
