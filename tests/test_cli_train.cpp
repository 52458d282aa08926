// `otec-crl train` end to end on the smoke config.
#include <catch2/catch.hpp>

#include "tests/cli_runner.hpp"

using otec::test::run_cli;

namespace {
const std::string kSmoke = std::string(OTEC_SOURCE_DIR) + "/configs/smoke.yaml";
}

TEST_CASE("train prints the reward on every regime after each task, beside oracle and random", "[cli][train]") {
  const auto r = run_cli("-q train " + kSmoke + " --seeds 3 --tasks T2,T1");
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK(r.out.find("[ppo seed 3] after task 1 (T2, 64 steps)") != std::string::npos);
  CHECK(r.out.find("[ppo seed 3] after task 2 (T1, 64 steps)") != std::string::npos);
  CHECK(r.out.find("oracle") != std::string::npos);
  CHECK(r.out.find("T4 ") != std::string::npos);
  // The same seed prints the same numbers (timings aside).
  const auto again = run_cli("-q train " + kSmoke + " --seeds 3 --tasks T2,T1");
  auto tables = [](const std::string& text) {
    std::string out;
    for (std::size_t at = 0; (at = text.find("eval on", at)) != std::string::npos; ++at) out += text.substr(at, 300);
    return out;
  };
  CHECK(tables(r.out) == tables(again.out));
}

TEST_CASE("train rejects bad flags with status 2 and one line", "[cli][train][errors]") {
  const std::pair<std::string, std::string> cases[] = {
      {"--tasks T9", "--tasks: no regime 'T9'"},
      {"--seeds 42-", "--seeds 42-: expected a range"},
      {"--seeds abc", "--seeds abc: expected a range"},
      {"--methods foo", "--methods: unknown method 'foo'"},
      {"--set ppo.n_steps=1", "ppo.n_steps: must be at least 2"},
      {"--set ppo.learning_rate=fast", "expected a number, got 'fast'"},
  };
  for (const auto& [flags, message] : cases) {
    INFO(flags);
    const auto r = run_cli("-q train " + kSmoke + " " + flags);
    CHECK(r.status == 2);
    CHECK(r.err_lines().size() == 1);
    CHECK(r.err.find(message) != std::string::npos);
  }
}
