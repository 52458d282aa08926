#include "core/experiment/method_table.hpp"

#include <algorithm>
#include <cmath>

#include "core/cl/agem.hpp"
#include "core/cl/agem_sac.hpp"
#include "core/cl/behaviour_cloning.hpp"
#include "core/cl/ewc.hpp"
#include "core/cl/l2.hpp"
#include "core/cl/l2_init.hpp"
#include "core/cl/mas.hpp"
#include "core/cl/packnet.hpp"
#include "core/cl/si.hpp"
#include "core/common/errors.hpp"
#include "core/common/format.hpp"
#include "core/experiment/config.hpp"
#include "core/experiment/config_check.hpp"
#include "core/experiment/controller_run.hpp"
#include "core/experiment/protocol.hpp"

namespace otec {
namespace {

void require_strength(const ConfigCheck& check, const char* key, double value) {
  check.require(value >= 0, key, "must not be negative, got " + format_double(value));
}

void require_fraction(const ConfigCheck& check, const char* key, double value) {
  check.require(value >= 0 && value <= 1, key, "must lie in [0, 1]");
}

// What a method estimates importance on or remembers (cl.task_sample), for run `s`.
TaskSampleMode task_sampling(const Config& c) { return parse_task_sample_mode(c.cl.task_sample); }
TaskSample importance_sample(const RunSpec& s, const Config& c) {
  return {task_sampling(c), c.cl.importance_sample, static_cast<std::uint64_t>(s.seed)};
}

void validate_controllers(const Config& c, const ConfigCheck& check) {
  check.require(c.controllers.esc_step > 0 && c.controllers.esc_step < 1, "controllers.esc_step",
                "must lie in (0, 1), got " + format_double(c.controllers.esc_step));
  check.require(c.controllers.model_error >= 0 && c.controllers.model_error < 1, "controllers.model_error",
                "must lie in [0, 1), got " + format_double(c.controllers.model_error));
  check.require(std::isfinite(c.controllers.cleaning_days) && c.controllers.cleaning_days >= 0,
                "controllers.cleaning_days", "must be ≥ 0, got " + format_double(c.controllers.cleaning_days));
  check.require(c.controllers.rls_forgetting > 0 && c.controllers.rls_forgetting <= 1, "controllers.rls_forgetting",
                "must lie in (0, 1], got " + format_double(c.controllers.rls_forgetting));
}

// EWC and online EWC: the penalty weighted by the policy's Fisher.
std::vector<MethodInfo> fisher_methods() {
  return {
      {.name = "ppo_ewc",
       .display = "PPO+EWC",
       .section = "ewc",
       .settings = method_section<EwcConfig>("Elastic Weight Consolidation"),
       .meaning = "λ·Σ F(θ − θ*)², F the diagonal Fisher (paper Eq. 11-12)",
       .strength = [](const Config& c) { return settings<EwcConfig>(c, "ewc").lambda; },
       .hooks = [](const RunSpec& s, const Config& c) -> std::unique_ptr<MethodHooks> {
         return std::make_unique<Ewc>(s.lambda, settings<EwcConfig>(c, "ewc"), importance_sample(s, c));
       },
       .validate =
           [](const Config& c, const ConfigCheck& check) {
             require_strength(check, "ewc.lambda", settings<EwcConfig>(c, "ewc").lambda);
             require_fraction(check, "ewc.online_decay", settings<EwcConfig>(c, "ewc").online_decay);
           }},
      {.name = "ppo_online_ewc",
       .display = "PPO+online EWC",
       .section = "online_ewc",
       .settings = method_section<OnlineEwcConfig>("online EWC (ppo_online_ewc)"),
       .meaning = "EWC with one running Fisher F ← γF + F_k",
       .strength = [](const Config& c) { return settings<OnlineEwcConfig>(c, "online_ewc").lambda; },
       .hooks = [](const RunSpec& s, const Config& c) -> std::unique_ptr<MethodHooks> {
         EwcConfig online;
         online.fisher = "online";
         online.online_decay = settings<OnlineEwcConfig>(c, "online_ewc").decay;
         online.regularize_critic = settings<OnlineEwcConfig>(c, "online_ewc").regularize_critic;
         online.estimate = settings<OnlineEwcConfig>(c, "online_ewc").estimate;
         return std::make_unique<Ewc>(s.lambda, online, importance_sample(s, c));
       },
       .validate =
           [](const Config& c, const ConfigCheck& check) {
             require_strength(check, "online_ewc.lambda", settings<OnlineEwcConfig>(c, "online_ewc").lambda);
             require_fraction(check, "online_ewc.decay", settings<OnlineEwcConfig>(c, "online_ewc").decay);
           }},
  };
}

// L2, L2-init, MAS and SI: the penalty weighted by an importance of their own.
std::vector<MethodInfo> quadratic_methods() {
  return {
      {.name = "ppo_l2",
       .display = "PPO+L2",
       .section = "l2",
       .settings = method_section<L2Config>("L2 toward the latest task's parameters (ppo_l2)"),
       .meaning = "λ·Σ(θ − θ*)² toward the parameters after the latest task",
       .strength = [](const Config& c) { return settings<L2Config>(c, "l2").lambda; },
       .hooks = [](const RunSpec& s, const Config& c) -> std::unique_ptr<MethodHooks> {
         return std::make_unique<L2>(s.lambda, settings<L2Config>(c, "l2"));
       },
       .validate =
           [](const Config& c, const ConfigCheck& check) {
             require_strength(check, "l2.lambda", settings<L2Config>(c, "l2").lambda);
           }},
      {.name = "ppo_l2_init",
       .display = "PPO+L2-init",
       .section = "l2_init",
       .settings = method_section<L2InitConfig>("L2 toward the initial parameters (ppo_l2_init)"),
       .meaning = "λ·Σ(θ − θ₀)² toward the initial parameters, from the first task",
       .strength = [](const Config& c) { return settings<L2InitConfig>(c, "l2_init").lambda; },
       .hooks = [](const RunSpec& s, const Config& c) -> std::unique_ptr<MethodHooks> {
         return std::make_unique<L2Init>(s.lambda, settings<L2InitConfig>(c, "l2_init"));
       },
       .validate =
           [](const Config& c, const ConfigCheck& check) {
             require_strength(check, "l2_init.lambda", settings<L2InitConfig>(c, "l2_init").lambda);
           }},
      {.name = "ppo_mas",
       .display = "PPO+MAS",
       .section = "mas",
       .settings = method_section<MasConfig>("Memory Aware Synapses (ppo_mas)"),
       .meaning = "λ·Σ Ω(θ − θ*)², Ω = mean |∂(‖μ‖² + ‖log σ‖²)/∂θ|, summed over tasks",
       .strength = [](const Config& c) { return settings<MasConfig>(c, "mas").lambda; },
       .hooks = [](const RunSpec& s, const Config& c) -> std::unique_ptr<MethodHooks> {
         return std::make_unique<Mas>(s.lambda, settings<MasConfig>(c, "mas"), importance_sample(s, c));
       },
       .validate =
           [](const Config& c, const ConfigCheck& check) {
             require_strength(check, "mas.lambda", settings<MasConfig>(c, "mas").lambda);
           }},
      {.name = "ppo_si",
       .display = "PPO+SI",
       .section = "si",
       .settings = method_section<SiConfig>("Synaptic Intelligence (ppo_si)"),
       .meaning = "λ·Σ Ω(θ − θ*)², Ω from the path integral −Σ g·Δθ of each task",
       .strength = [](const Config& c) { return settings<SiConfig>(c, "si").lambda; },
       .hooks = [](const RunSpec& s, const Config& c) -> std::unique_ptr<MethodHooks> {
         return std::make_unique<Si>(s.lambda, settings<SiConfig>(c, "si"));
       },
       .validate =
           [](const Config& c, const ConfigCheck& check) {
             require_strength(check, "si.lambda", settings<SiConfig>(c, "si").lambda);
             check.require(settings<SiConfig>(c, "si").damping > 0, "si.damping",
                           "must be positive, got " + format_double(settings<SiConfig>(c, "si").damping));
           }},
  };
}

// The methods that add a quadratic penalty λ·Σ Ω(θ − θ̄)² to PPO's loss, each anchored anew at
// every consolidation cl.consolidate calls for.
std::vector<MethodInfo> penalty_methods() {
  std::vector<MethodInfo> methods = fisher_methods();
  for (MethodInfo& m : quadratic_methods()) methods.push_back(std::move(m));
  for (MethodInfo& m : methods) m.consolidates = true;
  return methods;
}

// The three methods that act on the policy's outputs, its gradient or its weights.
std::vector<MethodInfo> other_methods() {
  return {
      {.name = "ppo_bc",
       .display = "PPO+BC",
       .section = "bc",
       .settings = method_section<BcConfig>("behaviour-cloning replay (ppo_bc)"),
       .meaning = "λ·mean ‖μ(s) − μ*(s)‖² + ‖log σ − log σ*‖² on a memory minibatch of past states",
       .strength = [](const Config& c) { return settings<BcConfig>(c, "bc").lambda; },
       .hooks = [](const RunSpec& s, const Config& c) -> std::unique_ptr<MethodHooks> {
         return std::make_unique<BehaviourCloning>(s.lambda, settings<BcConfig>(c, "bc"),
                                                   static_cast<std::uint64_t>(s.seed), c.ppo.batch_size,
                                                   task_sampling(c));
       },
       .validate =
           [](const Config& c, const ConfigCheck& check) {
             require_strength(check, "bc.lambda", settings<BcConfig>(c, "bc").lambda);
             check.require(settings<BcConfig>(c, "bc").memory_per_task >= 1, "bc.memory_per_task",
                           "must be at least 1");
           },
       .consolidates = true},
      {.name = "ppo_agem",
       .display = "PPO+A-GEM",
       .section = "agem",
       .settings = method_section<AgemConfig>("A-GEM gradient projection (ppo_agem)"),
       .meaning = "PPO gradient projected not to raise the actor's loss on past transitions",
       .hooks = [](const RunSpec& s, const Config& c) -> std::unique_ptr<MethodHooks> {
         return std::make_unique<Agem>(settings<AgemConfig>(c, "agem"), c.ppo, static_cast<std::uint64_t>(s.seed),
                                       task_sampling(c));
       },
       .validate =
           [](const Config& c, const ConfigCheck& check) {
             check.require(settings<AgemConfig>(c, "agem").memory_per_task >= 1, "agem.memory_per_task",
                           "must be at least 1");
           },
       .consolidates = true},
      {.name = "ppo_packnet",
       .display = "PPO+PackNet",
       .section = "packnet",
       .settings = method_section<PackNetConfig>("PackNet's masks (ppo_packnet)"),
       .meaning = "actor weights shared out by magnitude pruning, frozen per task; each task evaluated with its mask "
                  "(task-aware)",
       .hooks = [](const RunSpec& /*s*/, const Config& c) -> std::unique_ptr<MethodHooks> {
         return std::make_unique<PackNet>(settings<PackNetConfig>(c, "packnet"), protocol_of(c).steps_per_task);
       },
       .validate =
           [](const Config& c, const ConfigCheck& check) {
             require_fraction(check, "packnet.retrain_fraction",
                              settings<PackNetConfig>(c, "packnet").retrain_fraction);
             check.require(settings<PackNetConfig>(c, "packnet").retrain_fraction < 1, "packnet.retrain_fraction",
                           "must be below 1");
             const auto& m = c.experiment.methods;
             for (const char* packnet : {"ppo_packnet", "sac_packnet"}) {
               check.require(c.cl.at_boundaries() || std::find(m.begin(), m.end(), packnet) == m.end(),
                             "cl.consolidate",
                             std::string("must be boundary for ") + packnet + ": it packs one task per known boundary");
             }
           },
       .task_aware = true},
  };
}

// The methods on Soft Actor-Critic, the off-policy base learner (docs/sac.md): fine-tuning, and
// the family as on PPO — the same config section, strength and settings — run as Continual World
// runs it on SAC: the penalties on the actor (with regularize_critic, the critics too), SI's path
// integral over SAC's gradient steps, EWC's Fisher, MAS's importance and BC's and A-GEM's memories
// on transitions drawn from the replay buffer at a task's end, A-GEM's reference gradient from
// SAC's own losses, PackNet's masks on the actor.
std::vector<MethodInfo> sac_methods() {
  std::vector<MethodInfo> methods = {
      {.name = "sac",
       .display = "SAC",
       .section = "sac",
       .meaning = "fine-tuning on SAC: Soft Actor-Critic carried from task to task, its replay buffer by sac.replay",
       .learner = LearnerKind::sac}};
  std::vector<MethodInfo> on_ppo = penalty_methods();
  for (MethodInfo& m : other_methods()) on_ppo.push_back(std::move(m));
  for (const MethodInfo& m : on_ppo) {
    MethodInfo on_sac = m;
    on_sac.name = "sac" + m.name.substr(3);        // sac_l2, ...
    on_sac.display = "SAC" + m.display.substr(3);  // SAC+L2, ...
    on_sac.meaning = m.meaning + ", on SAC";
    on_sac.learner = LearnerKind::sac;
    if (m.name == "ppo_bc") {
      // Each SAC minibatch is joined by a memory minibatch of its size.
      on_sac.hooks = [](const RunSpec& s, const Config& c) -> std::unique_ptr<MethodHooks> {
        return std::make_unique<BehaviourCloning>(s.lambda, settings<BcConfig>(c, "bc"),
                                                  static_cast<std::uint64_t>(s.seed), c.sac.batch_size,
                                                  task_sampling(c));
      };
    }
    if (m.name == "ppo_agem") {
      // The reference gradient is SAC's own loss on remembered transitions.
      on_sac.meaning = "SAC gradient (actor and critics) projected not to raise SAC's loss on past transitions";
      on_sac.hooks = [](const RunSpec& s, const Config& c) -> std::unique_ptr<MethodHooks> {
        return std::make_unique<SacAgem>(settings<AgemConfig>(c, "agem"), c.sac.batch_size,
                                         static_cast<std::uint64_t>(s.seed));
      };
    }
    methods.push_back(std::move(on_sac));
  }
  return methods;
}

// The references, bounds for the learners, and the classical controllers of a physical plant.
std::vector<MethodInfo> reference_and_controller_methods() {
  return {
      {.name = "single_task",
       .display = "single-task",
       .meaning = "reference: a fresh PPO agent (same seed) trained on each task alone",
       .kind = MethodKind::reference,
       .strategy = single_task_reference,
       .one_agent = false,
       .role = MethodRole::per_task_reference},
      {.name = "multitask",
       .display = "multitask",
       .meaning = "reference: one PPO agent, K·N steps of rollouts over all regimes in turn",
       .kind = MethodKind::reference,
       .strategy = multitask_reference,
       .role = MethodRole::joint_reference},
      {.name = "design_point",
       .display = "design point",
       .section = "controllers",
       .meaning = "controller: constant controls optimised for each regime's mean train conditions (a physical plant)",
       .kind = MethodKind::controller,
       .controller = run_controller,
       .validate = validate_controllers},
      {.name = "extremum_seeking",
       .display = "extremum seeking",
       .section = "controllers",
       .meaning = "controller: perturb-and-observe on the measured reward, one control per sample (a physical plant)",
       .kind = MethodKind::controller,
       .controller = run_controller,
       .validate = validate_controllers},
      {.name = "model_based",
       .display = "model-based",
       .section = "controllers",
       .meaning =
           "controller: the optimum per sample of a plant model off by controllers.model_error (a physical plant)",
       .kind = MethodKind::controller,
       .controller = run_controller,
       .validate = validate_controllers},
  };
}

// The table, in the order of --help and of the report's columns.
std::vector<MethodInfo> method_table() {
  std::vector<MethodInfo> methods = {{.name = "ppo",
                                      .display = "PPO",
                                      .meaning = "fine-tuning: PPO carried from task to task, nothing added",
                                      .role = MethodRole::baseline}};
  for (auto group : {penalty_methods(), other_methods(), sac_methods(), reference_and_controller_methods()}) {
    methods.insert(methods.end(), std::make_move_iterator(group.begin()), std::make_move_iterator(group.end()));
  }
  return methods;
}

}  // namespace

const std::vector<MethodInfo>& known_methods() {
  static const std::vector<MethodInfo> methods = method_table();
  return methods;
}

std::string known_method_names() {
  std::string names;
  for (const auto& m : known_methods()) names += (names.empty() ? "" : ", ") + m.name;
  return names;
}

const MethodInfo& method_info(const std::string& name) {
  for (const auto& m : known_methods()) {
    if (m.name == name) return m;
  }
  throw InputError("unknown method '" + name + "' (" + known_method_names() + ")");
}

const MethodInfo* method_with_role(MethodRole role) {
  for (const auto& m : known_methods()) {
    if (m.role == role) return &m;
  }
  return nullptr;
}

bool has_role(const std::string& method, MethodRole role) { return method_info(method).role == role; }

bool has_strength(const std::string& method) { return method_info(method).strength != nullptr; }

double method_strength(const Config& config, const std::string& method) {
  const MethodInfo& info = method_info(method);
  return info.strength != nullptr ? info.strength(config) : 0.0;
}

std::string methods_markdown() {
  const Config defaults;
  std::string out = "| method | kind | section | default λ | what it is |\n|---|---|---|---|---|\n";
  for (const MethodInfo& m : known_methods()) {
    const char* kind = m.kind == MethodKind::learner     ? "learner"
                       : m.kind == MethodKind::reference ? "reference"
                                                         : "controller";
    const std::string section = m.section.empty() ? "—" : "`" + m.section + "`";
    const std::string strength = m.strength != nullptr ? format_double(m.strength(defaults)) : "—";
    std::string meaning;
    for (char c : m.meaning) meaning += c == '|' ? std::string("\\|") : std::string(1, c);  // a cell holds no bare |
    for (const std::string& cell : {"`" + m.name + "`", std::string(kind), section, strength, meaning}) {
      out.append("| ").append(cell).append(" ");
    }
    out += "|\n";
  }
  return out;
}

std::unique_ptr<MethodHooks> make_method_hooks(const RunSpec& spec, const Config& config) {
  const MethodInfo& info = method_info(spec.method);
  return info.hooks != nullptr ? info.hooks(spec, config) : nullptr;
}

}  // namespace otec
