#include "app/command.hpp"

namespace otec::app {

void add_set_option(CLI::App& sub, std::vector<std::string>& overrides) {
  sub.add_option("--set", overrides,
                 "override a config key: key.path=value (repeatable), e.g. "
                 "--set features.window.lat_cells=5 --set regimes.T2.reward.flow_penalty=0.3")
      ->allow_extra_args(false);
}

}  // namespace otec::app
