// libFuzzer target: bytes → the YAML config loader → a validated Config or a clean InputError.
// Anything else (a crash, a sanitizer report, another exception) is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/common/errors.hpp"
#include "core/experiment/config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const otec::Config config = otec::load_config_text(text, "fuzz.yaml");
    (void)otec::resolved_config_yaml(config);
  } catch (const otec::InputError&) {
  }
  return 0;
}
