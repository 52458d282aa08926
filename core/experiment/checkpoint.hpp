#pragma once
// Checkpoints: one NetCDF-4 file per run and task (DESIGN §7), readable by ncdump and
// xarray: the flat parameter vector with the layer shapes as attributes, log σ, Adam's
// moments and step, EWC's Fishers and anchors, per-regime standardization, the random
// generators' states, the resolved config as text and a format version.
#include <Eigen/Dense>
#include <cstdint>
#include <filesystem>
#include <mutex>
#include <string>
#include <vector>

#include "core/cl/ewc.hpp"
#include "core/experiment/protocol.hpp"

namespace otec {

constexpr int kCheckpointFormatVersion = 1;

struct Checkpoint {
  int format_version = kCheckpointFormatVersion;
  std::string method;
  double lambda = 0.0;
  int seed = 0;
  int task_index = 0;           // 0-based position in training order
  std::string trained_through;  // the regime just trained
  int observation_size = 0;
  int action_size = 0;
  NetworkConfig network;
  Eigen::VectorXf parameters;
  Eigen::VectorXf adam_m, adam_v;
  std::int64_t adam_step = 0;
  std::vector<EwcAnchor> anchors;  // empty for PPO
  std::vector<std::string> regime_names;
  std::vector<Standardization> standardization;
  std::string rng_action, rng_minibatch, rng_fisher;
  std::string config_yaml;
};

// "<method>_l<λ>_s<seed>", the run's checkpoint directory name.
std::string run_directory_name(const RunSpec& spec);

Checkpoint make_checkpoint(const TaskSnapshot& snapshot, const ExperimentData& data, const std::string& config_yaml);

// Written to a temporary name and renamed. netCDF-C is not thread-safe: callers that write
// from several threads share one CheckpointWriter, which serializes the library calls.
class CheckpointWriter {
 public:
  explicit CheckpointWriter(std::filesystem::path directory) : directory_(std::move(directory)) {}
  std::filesystem::path write(const Checkpoint& checkpoint);

 private:
  std::filesystem::path directory_;
  std::mutex mutex_;
};

void write_checkpoint(const std::filesystem::path& path, const Checkpoint& checkpoint);
// Throws InputError naming the file for anything that is not a checkpoint of this format.
Checkpoint read_checkpoint(const std::filesystem::path& path);

}  // namespace otec
