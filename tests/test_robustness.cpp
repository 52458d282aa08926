// Interrupt and resume, failed runs, output that cannot be written, bad command lines:
// nothing computed is lost and nothing half-written is left.
#include <catch2/catch.hpp>
#include <chrono>
#include <filesystem>
#include <map>
#include <set>

#include "core/common/rng.hpp"
#include "tests/cli_runner.hpp"
#include "tests/synthetic_netcdf.hpp"

using otec::test::expect_input_error;
using otec::test::interrupt_when;
using otec::test::lines;
using otec::test::run_cli;
using otec::test::run_shell;
using otec::test::slurp;
using otec::test::TempDir;

namespace {

namespace fs = std::filesystem;

const std::string kSource = OTEC_SOURCE_DIR;
const std::string kSmoke = kSource + "/configs/smoke.yaml";
const std::string kBin = OTEC_CRL_BIN;
// Every file below `dir` (relative path → bytes).
std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    if (entry.is_regular_file()) files[fs::relative(entry.path(), dir).string()] = slurp(entry.path());
  }
  return files;
}

}  // namespace

TEST_CASE("an interrupted sweep resumes to the bytes of an uninterrupted one", "[robustness][resume]") {
  TempDir dir;
  // Long enough (about a second and a half on two threads) to be stopped in the middle.
  const std::string flags = " --set experiment.timesteps_per_task=30000 --set network.hidden=[64,64] --threads 2";
  const auto whole = run_cli("-q train " + kSmoke + flags + " --out " + dir.file("whole"));
  REQUIRE(whole.status == 0);

  const std::string cut = dir.file("cut");
  const auto first = interrupt_when("-q train " + kSmoke + flags + " --out " + cut,
                                    cut + "/.checkpoints.partial/ppo_l0_s1/after_T1.nc", "INT");
  INFO(first.err);
  REQUIRE(first.status == 130);
  CHECK(first.err.find("interrupted by SIGINT") != std::string::npos);
  CHECK(first.err.find("otec-crl train " + kSmoke + " --out " + cut + " --resume --set") != std::string::npos);
  const auto status = lines(slurp(fs::path(cut) / "runs.csv"));
  REQUIRE(status.size() == 1 + 4);
  CHECK(status[1].find(",interrupted,") != std::string::npos);
  CHECK(fs::exists(fs::path(cut) / "checkpoints/ppo_l0_s1/after_T1.nc"));
  CHECK_FALSE(fs::exists(fs::path(cut) / ".checkpoints.partial"));

  // Stop the resumed sweep again, this time with SIGTERM, then let it finish.
  const auto second = interrupt_when("-q train " + kSmoke + flags + " --out " + cut + " --resume",
                                     cut + "/.checkpoints.partial/ppo_l0_s1/after_T3.nc", "TERM");
  INFO(second.err);
  REQUIRE((second.status == 130 || second.status == 0));
  const auto last = run_cli("-q train " + kSmoke + flags + " --out " + cut + " --resume");
  INFO(last.err);
  REQUIRE(last.status == 0);
  otec::test::check_same_outputs(cut, dir.path() / "whole");
  std::set<std::string> a, b;
  for (const auto& [name, bytes] : snapshot(dir.path() / "whole/checkpoints")) a.insert(name);
  for (const auto& [name, bytes] : snapshot(fs::path(cut) / "checkpoints")) b.insert(name);
  CHECK(a == b);
  CHECK(a.size() == 4 * 4);

  SECTION("--resume with other flags, without checkpoints, or with --force is refused") {
    const auto other = run_cli("-q train " + kSmoke + " --out " + cut + " --resume");
    CHECK(other.status == 2);
    CHECK(other.err.find("differs from this command's config and flags") != std::string::npos);
    const auto none = run_cli("-q train " + kSmoke + " --out " + dir.file("empty") + " --resume");
    CHECK(none.status == 2);
    CHECK(none.err.find("holds no checkpoints to resume from") != std::string::npos);
    CHECK(run_cli("-q train " + kSmoke + " --out " + cut + " --resume --force").status == 2);
  }
}

TEST_CASE("a diverging run fails alone with one line naming run, task and steps, the others finish", "[robustness]") {
  TempDir dir;
  // With this absurd learning rate seeds 1 and 3 diverge in a later task and seeds 2 and 4 do not.
  const auto r =
      run_cli("-q train " + kSmoke + " --methods ppo --seeds 1-4 --set ppo.learning_rate=4 --out " + dir.file("o"));
  INFO(r.err);
  CHECK(r.status == 1);
  const auto runs = lines(slurp(dir.path() / "o/runs.csv"));
  REQUIRE(runs.size() == 1 + 4);
  std::set<std::string> failed, complete;
  for (std::size_t i = 1; i < runs.size(); ++i) {
    const std::string seed = runs[i].substr(6, 1);
    (runs[i].find(",failed,") != std::string::npos ? failed : complete).insert(seed);
  }
  REQUIRE_FALSE(failed.empty());
  REQUIRE_FALSE(complete.empty());
  std::size_t error_lines = 0;
  for (const auto& line : r.err_lines()) {
    if (line.rfind("error: run failed: ppo seed ", 0) != 0) continue;
    ++error_lines;
    CHECK(line.find(": task T") != std::string::npos);
    CHECK(line.find("env steps ") != std::string::npos);
    CHECK(line.find("non-finite") != std::string::npos);
  }
  CHECK(error_lines == failed.size());
  CHECK(r.err.find(std::to_string(failed.size()) + " of 4 runs failed") != std::string::npos);
  // The CSVs hold the complete runs only; runs.csv marks the failed ones.
  std::set<std::string> seeds_in_rewards;
  for (const auto& row : lines(slurp(dir.path() / "o/rewards.csv"))) {
    if (row.rfind("ppo,0,", 0) == 0) seeds_in_rewards.insert(row.substr(6, 1));
  }
  CHECK(seeds_in_rewards == complete);
  CHECK(slurp(dir.path() / "o/rewards.csv").find("nan") == std::string::npos);
  CHECK(lines(slurp(dir.path() / "o/rewards.csv")).size() == 1 + complete.size() * 16);
}

TEST_CASE("output that cannot be written: status 1 naming the path, earlier results untouched", "[robustness]") {
  TempDir dir;
  const std::string out = dir.file("o");
  REQUIRE(run_cli("-q train " + kSmoke + " --seeds 1 --out " + out).status == 0);
  const auto before = snapshot(out);
  // A file-size limit makes every write past 8 KiB fail (EFBIG), as a full disk would (ENOSPC).
  const auto r = run_shell("ulimit -f 8; " + kBin + " -q train " + kSmoke + " --seeds 2 --force --out " + out);
  CHECK(r.status == 1);
  CHECK(r.err_lines().size() == 1);
  CHECK(r.err.find("otec-crl: error: cannot write " + out) != std::string::npos);
  CHECK(r.err.find("File too large") != std::string::npos);
  CHECK(snapshot(out) == before);  // no temporary file, no staging area, the old bytes

  const auto unwritable = run_cli("-q train " + kSmoke + " --seeds 1 --out /proc/otec-crl-results");
  CHECK(unwritable.status == 1);
  CHECK(unwritable.err.find("/proc/otec-crl-results") != std::string::npos);
}

namespace {

// A tmpfs of `size` mounted on `dir` for the life of the object (needs root: CI runs as root).
class SmallDisk {
 public:
  SmallDisk(const std::string& dir, const std::string& size) : dir_(dir) {
    fs::create_directories(dir_);
    mounted_ = run_shell("mount -t tmpfs -o size=" + size + " otec-crl-test " + dir_).status == 0;
  }
  ~SmallDisk() {
    if (mounted_) run_shell("umount " + dir_);
  }
  SmallDisk(const SmallDisk&) = delete;
  SmallDisk& operator=(const SmallDisk&) = delete;
  bool mounted() const { return mounted_; }
  bool grow(const std::string& size) const {
    return run_shell("mount -o remount,size=" + size + " " + dir_).status == 0;
  }

 private:
  std::string dir_;
  bool mounted_ = false;
};

}  // namespace

TEST_CASE("a full disk keeps the finished checkpoints, and --resume then completes to the uninterrupted bytes",
          "[robustness][disk]") {
  TempDir dir;
  const std::string flags = " --methods ppo,ppo_ewc --seeds 1,2 --threads 2";
  REQUIRE(run_cli("-q train " + kSmoke + flags + " --out " + dir.file("whole")).status == 0);
  const SmallDisk disk(dir.file("disk"), "700k");  // room for about 9 of the 16 checkpoints
  if (!disk.mounted()) {
    WARN("cannot mount a tmpfs (not root): the full-disk test needs root, as CI runs it");
    return;
  }
  const std::string out = dir.file("disk") + "/out";
  const auto full = run_cli("-q train " + kSmoke + flags + " --out " + out);
  CHECK(full.status == 1);
  REQUIRE(full.err_lines().size() == 1);
  CHECK(full.err.find("otec-crl: error: cannot write " + out + "/.checkpoints.partial/") != std::string::npos);
  CHECK(full.err.find("No space left on device") != std::string::npos);
  CHECK(full.err.find("rerun the same command with --resume") != std::string::npos);
  // What finished is there, whole (each one reads), and nothing else: no temporary file.
  std::size_t kept = 0;
  for (const auto& entry : fs::recursive_directory_iterator(out)) {
    if (!entry.is_regular_file()) continue;
    INFO(entry.path().string());
    CHECK(entry.path().extension() == ".nc");
    CHECK(entry.path().parent_path().parent_path().filename() == ".checkpoints.partial");
    ++kept;
  }
  CHECK(kept >= 2);
  CHECK(kept < 16);
  CHECK(full.err.find(std::to_string(kept) + " finished task checkpoint(s) are kept") != std::string::npos);
  const auto ev = run_cli("-q eval --all --checkpoints " + out + "/.checkpoints.partial --out " + dir.file("ev"));
  CHECK(ev.status == 0);  // every kept checkpoint reads: one R row per regime each
  CHECK(lines(slurp(dir.path() / "ev/rewards.csv")).size() == 1 + 4 * kept);

  REQUIRE(disk.grow("32m"));
  const auto resumed = run_cli("-q train " + kSmoke + flags + " --out " + out + " --resume");
  INFO(resumed.err);
  REQUIRE(resumed.status == 0);
  for (const char* file : otec::test::kResultFiles) {
    INFO(file);
    CHECK(slurp(fs::path(out) / file) == slurp(dir.path() / "whole" / file));
  }
}

TEST_CASE("one writer per output directory: a second is refused with the first's PID, SIGKILL leaves no lock",
          "[robustness][lock]") {
  TempDir dir;
  const std::string out = dir.file("o"), paper = std::string(OTEC_SOURCE_DIR) + "/configs/paper.yaml";
  // The first writer holds the lock from before its staging area exists until it ends.
  const std::string script = kBin + " -q train " + paper + " --methods ppo --seeds 42 --out " + out +
                             " >/dev/null 2>&1 & first=$!\n"
                             "for i in $(seq 600); do [ -d " +
                             out +
                             "/.checkpoints.partial ] && break; sleep 0.1; done\n"
                             "echo first=$first\n" +
                             kBin + " -q train " + kSmoke + " --seeds 1 --force --out " + out +
                             "; echo second=$?\n"
                             "kill -9 $first; wait $first\n" +
                             kBin + " -q train " + kSmoke + " --seeds 1 --force --out " + out +
                             " >/dev/null; echo third=$?\n";
  const auto r = run_shell(script);
  INFO(r.out << r.err);
  const auto first = r.out.find("first="), second = r.out.find("second=");
  REQUIRE(first != std::string::npos);
  REQUIRE(second != std::string::npos);
  const std::string pid = r.out.substr(first + 6, r.out.find('\n', first) - first - 6);
  CHECK(r.out.substr(second, 8) == "second=2");
  CHECK(r.err.find("otec-crl: error: " + out + " is in use by PID " + pid + " (") != std::string::npos);
  CHECK(r.err.find("configs/paper.yaml --methods ppo --seeds 42 --out " + out + ")") != std::string::npos);
  CHECK(r.out.find("third=0") != std::string::npos);  // the kernel released the killed writer's lock
}

TEST_CASE("SIGKILL at 8 seeded moments of a run, then --resume: the uninterrupted bytes every time",
          "[robustness][crash]") {
  TempDir dir;
  const std::string flags =
      " --methods ppo,ppo_ewc --seeds 1,2 --threads 2 --set experiment.timesteps_per_task=3000 --out ";
  const auto started = std::chrono::steady_clock::now();
  REQUIRE(run_cli("-q train " + kSmoke + flags + dir.file("whole")).status == 0);
  const double whole = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  otec::Rng moments(2024);
  std::size_t with_checkpoints = 0;
  for (int k = 0; k < 8; ++k) {
    // Counted from the start of training (the staging area exists), the k-th eighth of a
    // span a little shorter than the run, at a seeded point inside it.
    const double at = 0.8 * whole * (k + moments.uniform()) / 8.0;
    const std::string out = dir.file("cut" + std::to_string(k));
    INFO("killed " << at << " s into the training of a " << whole << " s run");
    const auto killed = run_shell(kBin + " -q train " + kSmoke + flags + out + " >/dev/null 2>&1 & pid=$!; " +
                                  "for i in $(seq 3000); do [ -d " + out +
                                  "/.checkpoints.partial ] && break; sleep 0.01; done; sleep " + std::to_string(at) +
                                  "; kill -KILL $pid 2>/dev/null; wait $pid; echo $?");
    CHECK((killed.out == "137\n" || killed.out == "0\n"));  // killed, or done before the signal
    for (const auto& entry : fs::recursive_directory_iterator(out)) {
      if (entry.path().extension() == ".nc") {
        ++with_checkpoints;
        break;
      }
    }
    const auto resumed = run_cli("-q train " + kSmoke + flags + out + " --resume");
    INFO(resumed.err);
    REQUIRE(resumed.status == 0);
    for (const char* file : otec::test::kResultFiles) {
      INFO(file);
      CHECK(slurp(fs::path(out) / file) == slurp(dir.path() / "whole" / file));
    }
  }
  CHECK(with_checkpoints >= 4);  // most moments fall after a task's checkpoint
}

TEST_CASE("bad command lines: status 2 and one line each", "[robustness][cli][errors]") {
  TempDir dir;
  const std::pair<std::string, std::string> cases[] = {
      {"train " + kSmoke + " --bogus", "--bogus"},
      {"frobnicate " + kSmoke, "unknown command 'frobnicate'"},
      {"train " + kSmoke + " --seeds 42-", "--seeds 42-: expected a range"},
      {"train " + kSmoke + " --lambda abc", "--lambda abc: expected a list of numbers >= 0"},
      {"train " + kSmoke + " --lambda -1", "--lambda -1: expected a list of numbers >= 0"},
      {"train " + kSmoke + " --threads 0", "--threads: expected a whole number of threads >= 1, got '0'"},
      {"train " + kSmoke + " --threads two", "--threads: expected a whole number of threads >= 1, got 'two'"},
      {"train " + kSmoke + " --shard 3/2", "--shard 3/2: expected K/N with 1 <= K <= N"},
      {"ablate " + kSmoke + " --shard 0/2", "--shard 0/2: expected K/N"},
      {"train " + dir.file("missing.yaml"), dir.file("missing.yaml") + ": config file not found"},
      {"ablate " + dir.file("missing.yaml"), dir.file("missing.yaml") + ": config file not found"},
      {"train", "config is required"},
      {"report " + dir.file("none"), "config.resolved.yaml: cannot open"},
      {"merge " + dir.file("m"), "shards is required"},
  };
  for (const auto& [command, message] : cases) {
    INFO(command);
    expect_input_error(run_cli("-q " + command), message);
  }
  CHECK(fs::is_empty(dir.path()));
}

TEST_CASE("every rename is followed by an fsync of the directory that holds the new name", "[robustness][durability]") {
#if defined(__SANITIZE_ADDRESS__)
  WARN("skipped under AddressSanitizer: its runtime must be the first library loaded, the fsync spy cannot be");
  return;
#endif
  // An interposed rename and fsync log what happens in order. A file's new name lives in its
  // directory, so each output file (and the checkpoint folder renamed into place) must see
  // its directory synced after its last rename, or a power loss could take the name back.
  TempDir dir;
  const std::string log = dir.file("fsyncs.log");
  const auto r = run_shell("LD_PRELOAD=" + std::string(OTEC_FSYNC_SPY) + " FSYNC_SPY_LOG=" + log + " " + kBin +
                           " -q train " + kSmoke + " --methods ppo --seeds 1 --out " + dir.file("out"));
  INFO(r.err);
  REQUIRE(r.status == 0);
  const std::vector<std::string> events = lines(slurp(log));
  const auto canonical = [](const std::string& p) { return fs::weakly_canonical(p).string(); };
  // Whether `path` was renamed onto and its directory synced after the last such rename.
  const auto durable = [&](const fs::path& path) {
    const std::string name = canonical(path.string()), parent = canonical(path.parent_path().string());
    long renamed = -1, synced = -1;
    for (std::size_t e = 0; e < events.size(); ++e) {
      const bool rename = events[e].rfind("rename ", 0) == 0, fsync = events[e].rfind("fsync ", 0) == 0;
      if (rename && canonical(events[e].substr(7)) == name) renamed = static_cast<long>(e);
      if (fsync && canonical(events[e].substr(6)) == parent) synced = static_cast<long>(e);
    }
    return renamed >= 0 && synced > renamed;
  };
  const fs::path out = dir.path() / "out";
  std::size_t files = 0;
  for (const auto& entry : fs::recursive_directory_iterator(out)) {
    if (!entry.is_regular_file() || entry.path().filename().string().rfind('.', 0) == 0) continue;
    ++files;
    INFO(entry.path().string());
    // Checkpoints are renamed into place in the staging folder, which is then renamed to `checkpoints`.
    fs::path at_rename = entry.path();
    const fs::path relative = fs::relative(entry.path(), out);
    if (*relative.begin() == "checkpoints")
      at_rename = out / ".checkpoints.partial" / fs::relative(relative, "checkpoints");
    CHECK(durable(at_rename));
  }
  CHECK(files > 10);
  CHECK(durable(out / "checkpoints"));
}
