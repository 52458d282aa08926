#pragma once
// A config validation step: a failed requirement throws InputError naming the key, and the
// file, line and column it was set at.
#include <string>

#include "core/common/errors.hpp"
#include "core/common/yaml_config.hpp"

namespace otec {

class ConfigCheck {
 public:
  explicit ConfigCheck(const ConfigMarks& marks) : marks_(marks) {}
  void require(bool ok, const std::string& path, const std::string& message) const {
    if (!ok) throw InputError(marks_.where(path) + path + ": " + message);
  }

 private:
  const ConfigMarks& marks_;
};

}  // namespace otec
