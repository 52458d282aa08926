#pragma once
// The methods a run can use, one table entry each: its name in experiment.methods, --methods
// and every CSV, what it adds to PPO, and how a run builds it — its strength λ, its
// hooks, the strategy its agent meets the tasks with, the checks of its config
// section. Construction, defaults, validation, --help, the list in docs/methods.md and the tests all
// read this table (docs/methods.md: adding a method).
#include <memory>
#include <string>
#include <vector>

#include "core/experiment/method_settings.hpp"
#include "core/experiment/task_strategy.hpp"

namespace otec {

struct Config;
struct RunSpec;
class ConfigCheck;
class MethodHooks;

enum class MethodKind {
  learner,     // PPO or SAC with or without a continual-learning method, trained task after task
  reference,   // single_task, multitask: bounds for the learners, with no forgetting of their own
  controller,  // a classical controller of a physical plant: no agent, nothing learned
};

// What a method is to the others of a comparison, so reports find their baseline and references
// by what they are rather than by name.
enum class MethodRole {
  none,
  baseline,            // the learner every other is tested against: fine-tuning, PPO with nothing added
  per_task_reference,  // a fresh agent per task: the reference of forward transfer
  joint_reference,     // one agent over all tasks at once (multitask)
};

struct MethodInfo {
  std::string name{};     // as in the CSVs: ppo, ppo_ewc, ...
  std::string display{};  // in tables: PPO, PPO+EWC, ...
  std::string section{};  // the config section of its strength and parameters ("" for none)
  // That section's settings type and title, on the first entry of a method's own section (its
  // other entries, as sac_ewc beside ppo_ewc, share it); empty for the sections Config holds
  // itself (sac, controllers).
  SectionSpec settings{};
  std::string meaning{};  // one line, for --help and docs/methods.md
  MethodKind kind = MethodKind::learner;
  // The base algorithm its agent runs (a learner's or a reference's).
  LearnerKind learner = LearnerKind::ppo;
  // λ when experiment.lambda is empty; nullptr: no strength (the method runs once, at λ = 0).
  double (*strength)(const Config&) = nullptr;
  // Its hooks at the run's λ; nullptr: PPO alone.
  std::unique_ptr<MethodHooks> (*hooks)(const RunSpec&, const Config&) = nullptr;
  // How its agent meets the tasks (learners and references).
  TaskStrategyFactory strategy = sequential_tasks;
  // Its run when it is a controller.
  RunResult (*controller)(const Config&, const ExperimentData&, const RunSpec&,
                          const std::vector<std::size_t>&) = nullptr;
  // The range checks of its config section, run on every config whether or not it lists the method.
  void (*validate)(const Config&, const ConfigCheck&) = nullptr;
  // Whether one agent trains through every task (single_task: one per task), so the
  // columns of the final agent (forgetting, Table IV's retention) mean something.
  bool one_agent = true;
  // Whether it is evaluated on each task with what it kept for that task (PackNet's masks): it
  // knows the task where a learner without a task input does not, so it ranks among the
  // task-aware alone unless every learner is told the task (life.task_input).
  bool task_aware = false;
  MethodRole role = MethodRole::none;
  // Whether it consolidates whenever cl.consolidate says (at task ends or at detected shifts),
  // so that its count of consolidations means something (PackNet packs once per known task).
  bool consolidates = false;
};

const std::vector<MethodInfo>& known_methods();
// Throws InputError listing the known names when `name` is not one.
const MethodInfo& method_info(const std::string& name);
// "ppo, ppo_ewc, ..." for messages.
std::string known_method_names();
// Whether the method has a strength λ (PPO, A-GEM and the references run at λ = 0).
bool has_strength(const std::string& method);
// The strength λ of `method` when experiment.lambda is empty (0 for one without a strength).
double method_strength(const Config& config, const std::string& method);
// The table as Markdown: name, kind, config section, default strength, meaning (docs/methods.md).
std::string methods_markdown();
// The method of that role (the first in the table), or nullptr when none has it.
const MethodInfo* method_with_role(MethodRole role);
// Whether `method` has that role.
bool has_role(const std::string& method, MethodRole role);
// The hooks a method needs, at the run's λ (nullptr for PPO alone).
std::unique_ptr<MethodHooks> make_method_hooks(const RunSpec& spec, const Config& config);

}  // namespace otec
