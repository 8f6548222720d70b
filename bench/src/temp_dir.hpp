#pragma once

#include <filesystem>
#include <string>

namespace bench {

/// A fresh private directory under the system temp folder, removed with everything in it when the
/// object goes away.
class TempDir {
 public:
  /// Creates `<tmp>/<prefix>XXXXXX`; throws std::runtime_error if it cannot.
  explicit TempDir(const std::string& prefix);
  ~TempDir();

  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  TempDir(TempDir&&) = delete;
  TempDir& operator=(TempDir&&) = delete;

  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace bench
