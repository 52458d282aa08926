#pragma once
// Checkpoints: one NetCDF-4 file per run and task (docs/commands.md), readable by ncdump and
// xarray: the flat parameter vector with the layer shapes as attributes, log σ (PPO), the
// learner's state (Adam's moments and step; SAC's targets and replay buffer), EWC's Fishers and anchors, the other
// methods' state vectors (cl_<name>: importance, anchor, SI's path integral and start), per-regime standardization, the
// random generators' states, the run's results so far (R rows, learning curve: for --resume), the resolved config as
// text and a format version.
#include <Eigen/Dense>
#include <cstdint>
#include <filesystem>
#include <mutex>
#include <string>
#include <vector>

#include "core/experiment/protocol.hpp"

namespace otec {

constexpr int kCheckpointFormatVersion = 2;

struct Checkpoint {
  int format_version = kCheckpointFormatVersion;
  std::string method;
  double lambda = 0.0;
  int seed = 0;
  int task_index = 0;           // 0-based position in training order
  std::string trained_through;  // the regime just trained
  std::size_t cycle = 0;        // under `cyclic`: the cycle of task_index (attribute `cycle`; names the file)
  int observation_size = 0;
  int action_size = 0;
  LearnerKind learner = LearnerKind::ppo;  // the base algorithm (attribute `learner`)
  NetworkConfig network;
  Eigen::VectorXf parameters;
  // The learner's state() (PPO: Adam's moments and step, three random streams; SAC: the targets,
  // log α, three Adams, the replay buffer, the task's step count, three streams).
  LearnerState learner_state;
  // The method hooks' state(): EWC's (fisher, anchor) pairs, the other methods' importance,
  // anchor, SI's ω, memories...
  std::vector<NamedVector> method_state;
  std::vector<std::string> regime_names;
  std::vector<Standardization> standardization;
  std::string config_yaml;
  // The run so far: the training order by regime name, and the results the file keeps of it —
  // R's rows, the plant's output beside them (quantities `plant_quantities`), the learning curve,
  // the update diagnostics (variables update_*) and the step counters; history.spec and
  // history.tasks are the resumed run's to set.
  std::vector<std::string> task_order;
  RunResult history;
  std::vector<std::string> plant_quantities;
  // > 0: a checkpoint within task task_index (experiment.checkpoint_every) after that many of its
  // env steps; history.rewards then ends with the task before (attribute within_task_steps).
  long task_steps = 0;
  std::string protocol_state;  // the training stream and the consolidation schedule (docs/experiments.md)
};

// "<method>_l<λ>_s<seed>", the run's checkpoint directory name.
std::string run_directory_name(const RunSpec& spec);
// The run's checkpoint within a task (one per run, replaced as the task goes on and removed at its end).
constexpr const char* kWithinTaskCheckpointName = "during.nc";

// "after_<regime>.nc", or under `cyclic` (cycle > 0) "after_<regime>_cycle<cycle>.nc": the
// checkpoint of one task position, in the run's directory.
std::string checkpoint_file_name(const std::string& regime, std::size_t cycle);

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

// The point a run resumes from: its results so far, and a restore of the agent (parameters,
// Adam, random streams) and of the method hooks' state. Throws InputError if the checkpoint does not
// belong to `spec` trained on `tasks` (regime indices of `data`).
ResumePoint resume_point(const Checkpoint& checkpoint, const RunSpec& spec, const std::vector<std::size_t>& tasks,
                         const ExperimentData& data, const std::string& origin);

}  // namespace otec
