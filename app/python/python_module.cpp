// The Python front-end's native part (`otec_crl._core`, docs/python.md): the C++ environment,
// the regimes and the checkpoints, moved to numpy. The Gymnasium wrapper, the spaces and
// the checkpoint's policy are Python (app/python/otec_crl/__init__.py); this file only
// carries data across, as read-only views of the C++ arrays where their layout allows.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/common/errors.hpp"
#include "core/common/format.hpp"
#include "core/experiment/checkpoint.hpp"
#include "core/experiment/config.hpp"
#include "core/experiment/life_protocol.hpp"
#include "core/experiment/life_setup.hpp"
#include "core/experiment/protocol.hpp"
#include "core/sst/cf_time.hpp"

namespace py = pybind11;

namespace otec::python {
namespace {

// A config and the regimes it builds; environments and array views keep it alive.
struct Experiment {
  Config config;
  ExperimentData data;
};
using ExperimentPtr = std::shared_ptr<const Experiment>;

std::shared_ptr<Experiment> make_experiment(Config config) {
  auto experiment = std::make_shared<Experiment>();
  experiment->config = std::move(config);
  experiment->data = prepare_experiment(experiment->config);
  return experiment;
}

Split parse_split(const std::string& name) {
  if (name == "train") return Split::train;
  if (name == "eval") return Split::eval;
  throw InputError("split: '" + name + "' is not train or eval");
}

const RegimeSplit& split_of(const Experiment& e, std::size_t regime, Split split) {
  return split == Split::train ? e.data.train[regime] : e.data.eval[regime];
}
const std::vector<Sample>& samples_of(const Experiment& e, std::size_t regime, Split split) {
  return split == Split::train ? e.data.regimes[regime].train : e.data.regimes[regime].eval;
}

// A read-only numpy array over `data`, which `owner` keeps alive (no copy).
template <typename T>
py::array view(const ExperimentPtr& owner, const T* data, std::vector<py::ssize_t> shape,
               std::vector<py::ssize_t> strides) {
  py::capsule base(new ExperimentPtr(owner), [](void* p) { delete static_cast<ExperimentPtr*>(p); });
  py::array out(py::dtype::of<T>(), std::move(shape), std::move(strides), data, base);
  out.attr("setflags")(py::arg("write") = false);
  return out;
}

// One member of every Sample of a split, as a strided view into the vector of samples.
template <typename T>
py::array sample_member(const ExperimentPtr& owner, const std::vector<Sample>& samples, const T* first_member,
                        py::ssize_t columns = 0) {
  const auto n = static_cast<py::ssize_t>(samples.size());
  const auto stride = static_cast<py::ssize_t>(sizeof(Sample));
  if (columns == 0) return view(owner, first_member, {n}, {stride});
  return view(owner, first_member, {n, columns}, {stride, static_cast<py::ssize_t>(sizeof(T))});
}

py::array_t<double> owned(const std::vector<double>& values) {
  py::array_t<double> out(static_cast<py::ssize_t>(values.size()));
  if (!values.empty()) std::memcpy(out.mutable_data(), values.data(), values.size() * sizeof(double));
  return out;
}

py::dict split_arrays(const ExperimentPtr& e, std::size_t regime, Split kind) {
  const RegimeSplit& split = split_of(*e, regime, kind);
  const std::vector<Sample>& samples = samples_of(*e, regime, kind);
  const auto n = static_cast<py::ssize_t>(samples.size());
  const auto rows = static_cast<py::ssize_t>(split.observations.rows());
  py::dict d;
  d["size"] = n;
  // Eigen's features × samples column-major is numpy's samples × features row-major.
  d["observations"] =
      view(e, split.observations.data(), {n, rows}, {rows * static_cast<py::ssize_t>(sizeof(float)), sizeof(float)});
  d["dt_hat"] = view(e, split.dt_hat.data(), {n}, {sizeof(double)});
  d["warm"] = view(e, split.warm.data(), {n}, {sizeof(double)});
  d["cold"] = view(e, split.cold.data(), {n}, {sizeof(double)});
  if (n > 0) {
    const Sample& first = samples.front();
    d["features"] = sample_member(e, samples, first.raw.data(), static_cast<py::ssize_t>(kFeatureCount));
    d["lat"] = sample_member(e, samples, &first.lat);
    d["lon"] = sample_member(e, samples, &first.lon);
  }
  std::vector<std::string> dates;
  dates.reserve(samples.size());
  for (const auto& s : samples) dates.push_back(to_iso(s.time));
  d["dates"] = py::array(py::cast(dates));
  const EnvConfig& env = e->config.env;
  const std::vector<double> oracle = oracle_rewards(split, env), random = random_rewards(split, env);
  d["oracle_rewards"] = owned(oracle);
  d["random_rewards"] = owned(random);
  d["oracle"] = mean_of(oracle);
  d["random"] = mean_of(random);
  return d;
}

py::dict regime_arrays(const ExperimentPtr& e, std::size_t k) {
  const Regime& regime = e->data.regimes[k];
  const Standardization& z = regime.standardization;
  const RegimeStats& s = regime.stats;
  py::dict standardization;
  standardization["mean"] = view(e, z.mean.data(), {kFeatureCount}, {sizeof(double)});
  standardization["std"] = view(e, z.std.data(), {kFeatureCount}, {sizeof(double)});
  standardization["cold_mean"] = z.cold_mean;
  standardization["cold_std"] = z.cold_std;
  py::dict stats;
  stats["valid_cells"] = s.valid_cells, stats["mu_sst"] = s.mu_sst, stats["sigma_sst"] = s.sigma_sst;
  stats["min_sst"] = s.min_sst, stats["max_sst"] = s.max_sst, stats["dt_hat_mean"] = s.dt_hat_mean;
  stats["windows"] = s.windows, stats["windows_dropped"] = s.windows_dropped;
  stats["windows_no_deep_water"] = s.windows_no_deep_water, stats["t_cold_mean"] = s.t_cold_mean;
  stats["delta_t_mean"] = s.delta_t_mean;
  py::dict d;
  d["name"] = regime.config.name;
  d["description"] = regime.config.description;
  d["flow_penalty"] = regime.config.reward.flow_penalty;
  d["pressure_penalty"] = regime.config.reward.pressure_penalty;
  d["standardization"] = standardization;
  d["stats"] = stats;
  d["train"] = split_arrays(e, k, Split::train);
  d["eval"] = split_arrays(e, k, Split::eval);
  return d;
}

// Actions as numpy gives them: (n, 3) row-major is Eigen's 3 × n column-major.
using ActionArray = py::array_t<float, py::array::c_style | py::array::forcecast>;

Eigen::Map<const Eigen::MatrixXf> action_matrix(const ActionArray& actions, py::ssize_t size) {
  if (actions.ndim() != 2 || actions.shape(1) != size) {
    throw InputError("actions: expected an (n, " + std::to_string(size) + ") array");
  }
  return {actions.data(), size, actions.shape(0)};
}

class Env {
 public:
  Env(const ExperimentPtr& experiment, const std::string& regime, const std::string& split)
      : Env(experiment, experiment->data.index_of(regime), parse_split(split)) {}

  py::ssize_t length() const { return split_.length(); }
  py::ssize_t observation_size() const { return split_.observations.rows(); }
  const PlantInfo& plant() const { return plant_of(experiment_->config.env); }
  std::string plant_name() const { return plant().name; }
  std::vector<std::string> action_names() const { return plant().actions; }
  py::ssize_t action_size() const { return static_cast<py::ssize_t>(plant().action_count()); }

  py::tuple reset(Eigen::Index position) {
    if (position < 0 || position >= split_.length()) {
      throw InputError("options.position: " + std::to_string(position) + " is outside the split's samples 0.." +
                       std::to_string(split_.length() - 1));
    }
    return py::make_tuple(observation(env_.seek(position)), sample_info(position));
  }

  py::tuple step(const py::array_t<float, py::array::c_style | py::array::forcecast>& action) {
    if (action.size() != action_size()) {
      throw InputError("action: expected " + std::to_string(action_size()) + " values, got " +
                       std::to_string(action.size()));
    }
    const float* a = action.data();
    for (py::ssize_t i = 0; i < action_size(); ++i) {
      if (!std::isfinite(a[i])) throw InputError("action: component " + std::to_string(i) + " is not finite");
    }
    const Eigen::Index t = env_.position();
    const StepResult r = env_.step(a);
    py::dict info = sample_info(t);
    // The plant's controls and quantities by name (docs/plant.md), and the water a physical plant takes.
    const PlantInfo& p = plant();
    for (std::size_t i = 0; i < p.action_count(); ++i) info[p.actions[i].c_str()] = r.info.controls[i];
    for (std::size_t q = 0; q < p.quantities.size(); ++q) info[p.quantities[q].name.c_str()] = r.info.plant[q];
    if (p.physical()) {
      info["warm"] = split_.warm[static_cast<std::size_t>(t)], info["cold"] = split_.cold[static_cast<std::size_t>(t)];
    }
    info["dt_hat"] = r.info.dt_hat;
    return py::make_tuple(observation(r.observation), r.reward, r.terminated, r.truncated, info);
  }

  // The rewards of `actions` from the split's first sample, stepped in C++ alone: what a
  // Python loop over step() must reproduce bit for bit.
  py::array_t<double> rollout(const ActionArray& actions) {
    const auto a = action_matrix(actions, action_size());
    OtecEnv env(split_, experiment_->config.env);
    env.reset();
    std::vector<double> rewards;
    for (Eigen::Index t = 0; t < a.cols(); ++t) {
      const StepResult r = env.step(a.col(t).data());
      rewards.push_back(r.reward);
      if (r.truncated) break;
    }
    return owned(rewards);
  }

  // eval's number: the mean reward of one action per sample (Eq. 15), summed in order.
  double mean_reward(const ActionArray& actions) const {
    const auto a = action_matrix(actions, action_size());
    if (a.cols() != split_.length()) {
      throw InputError("actions: expected " + std::to_string(split_.length()) + " rows (one per sample), got " +
                       std::to_string(a.cols()));
    }
    return otec::mean_reward(split_, a, experiment_->config.env);
  }

 private:
  py::array_t<float> observation(const float* values) const {
    py::array_t<float> out(observation_size());
    std::memcpy(out.mutable_data(), values, static_cast<std::size_t>(observation_size()) * sizeof(float));
    return out;
  }

  py::dict sample_info(Eigen::Index t) const {
    const Sample& s = samples_[static_cast<std::size_t>(t)];
    py::dict info;
    info["regime"] = split_.regime;
    info["position"] = t;
    info["date"] = to_iso(s.time);
    info["lat"] = s.lat, info["lon"] = s.lon;
    return info;
  }

  Env(ExperimentPtr experiment, std::size_t regime, Split split)
      : experiment_(std::move(experiment)),
        split_(split_of(*experiment_, regime, split)),
        samples_(samples_of(*experiment_, regime, split)),
        env_(split_, experiment_->config.env) {}

  ExperimentPtr experiment_;
  const RegimeSplit& split_;
  const std::vector<Sample>& samples_;
  OtecEnv env_;
};

// The plant's life (docs/plant_life.md) as Python steps it. A seed is a life: reset with a seed
// draws that seed's evaluation sea and sensor (the ones `otec-crl life` evaluates every method
// of the seed on) and starts a freshly cleaned plant; reset without one starts the next episode
// of the same life, the plant as it stands. `task` "" runs the whole evaluation year(s), each
// hour under its season's conditions; a task's name runs that task's season alone under its
// conditions (the task's evaluation season).
class LifeEnvironment {
 public:
  LifeEnvironment(Config config, std::string task)
      : config_(std::move(config)), task_(std::move(task)), data_(life_tasks(config_)) {
    const auto at = std::find(data_.names.begin(), data_.names.end(), task_);
    if (at != data_.names.end()) task_index_ = static_cast<std::size_t>(at - data_.names.begin());
    if (!task_.empty() && !task_index_) {
      throw InputError("task: '" + task_ + "' is not one of life.tasks (" + join(data_.names, ", ") + ")");
    }
    if (data_.per_site && !task_index_) {
      throw InputError("task: a life at several sites (life.sites) has no one year; name a task (" +
                       join(data_.names, ", ") + ")");
    }
  }

  py::ssize_t observation_size() const { return life_observation_size(config_.life, data_.task_inputs); }
  std::vector<std::string> task_names() const { return data_.names; }
  std::string config_yaml() const { return resolved_config_yaml(config_); }

  py::tuple reset(std::optional<std::uint64_t> seed) {
    if (seed || !life_.env) life_ = new_life(seed.value_or(0));
    py::array_t<float> first = observation(life_.env->reset());  // before the reading: reset observes
    return py::make_tuple(first, reading_info());
  }

  py::tuple step(const py::array_t<float, py::array::c_style | py::array::forcecast>& action) {
    if (!life_.env) throw InputError("step() before reset()");
    if (action.size() != kLifeActionSize) {
      throw InputError("action: expected " + std::to_string(kLifeActionSize) + " values, got " +
                       std::to_string(action.size()));
    }
    const float* a = action.data();
    for (py::ssize_t i = 0; i < kLifeActionSize; ++i) {
      if (!std::isfinite(a[i])) throw InputError("action: component " + std::to_string(i) + " is not finite");
    }
    const StepResult r = step_life(life_, a);
    py::dict info = reading_info();
    const LifeHour& h = life_.env->last_hour();
    const HourOutcome& o = h.outcome;
    // The hour just run, as it truly was (the observation shows only what was measured).
    info["warm"] = h.warm, info["cold"] = h.cold, info["measured_warm"] = h.measured_warm;
    info["fouling"] = o.fouling, info["sensor_bias"] = o.sensor_bias;
    info["warm_flow"] = o.mean.warm_flow, info["cold_flow"] = o.mean.cold_flow;
    info["evaporator_pressure"] = o.mean.evaporator_pressure;
    info["net_kwh"] = o.net_kwh, info["gross_kwh"] = o.gross_kwh;
    info["down"] = o.down, info["began_cleaning"] = o.began_cleaning, info["tripped"] = o.tripped;
    return py::make_tuple(observation(r.observation), r.reward, false, r.truncated, info);
  }

  // The rewards of `actions` (n, 4) from a fresh life of `seed`, stepped in C++ alone: what a
  // Python loop over step() must reproduce bit for bit.
  py::array_t<double> rollout(const ActionArray& actions, std::uint64_t seed) {
    const auto a = action_matrix(actions, kLifeActionSize);
    Life life = new_life(seed);
    life.env->reset();
    std::vector<double> rewards;
    for (Eigen::Index t = 0; t < a.cols(); ++t) {
      const StepResult r = step_life(life, a.col(t).data());
      rewards.push_back(r.reward);
      if (r.truncated) life.env->reset();
    }
    return owned(rewards);
  }

 private:
  struct Life {
    std::unique_ptr<HourlySea> sea;  // on the heap: the env refers to it
    std::unique_ptr<LifeEnv> env;
  };

  // One hour, under the conditions of the hour's season when the env runs the whole year.
  StepResult step_life(Life& life, const float* action) const {
    if (!task_index_) {
      const long hour = life.sea->hour[static_cast<std::size_t>(life.env->hours()) % life.sea->hours()];
      const std::size_t task = task_at(config_, hour);
      life.env->set_conditions(data_.conditions[task]);
      if (data_.task_inputs > 0) life.env->set_task(task);
    }
    return life.env->step(action);
  }

  Life new_life(std::uint64_t seed) const {
    const long hours = static_cast<long>(config_.life.eval_years) * kHoursPerYear;
    Life life;
    const std::size_t first_task = task_index_ ? *task_index_ : task_at(config_, 0);
    const LifeSite& site = data_.site(first_task);
    auto year = std::make_unique<HourlySea>(life_sea(site, 0, hours, seed, kLifeEvalSea));
    life.sea = task_index_ ? std::make_unique<HourlySea>(season_of(*year, config_.life.tasks[*task_index_].months))
                           : std::move(year);
    if (life.sea->hours() == 0) throw InputError("task " + task_ + ": the sea has no hour in its months");
    const std::size_t task = task_index_ ? *task_index_ : task_at(config_, life.sea->hour.front());
    life.env = std::make_unique<LifeEnv>(*life.sea, site.life, site.env, data_.conditions[task],
                                         new_plant_state(site.life.fouling), seed, kLifeEvalSensor + site.stream,
                                         TaskIdentity{task, data_.task_inputs});
    return life;
  }

  py::array_t<float> observation(const float* values) const {
    py::array_t<float> out(observation_size());
    std::memcpy(out.mutable_data(), values, static_cast<std::size_t>(observation_size()) * sizeof(float));
    return out;
  }

  // What the SCADA shows at the start of the next hour, by name.
  py::dict reading_info() const {
    const ScadaReading& s = life_.env->scada();
    py::dict info;
    info["hour"] = s.hour, info["hour_of_day"] = s.hour_of_day, info["day_of_year"] = s.day_of_year;
    info["decision"] = s.decision;
    info["task"] = task_index_ ? task_ : data_.names[task_of_hour()];
    info["reading_warm"] = s.warm, info["reading_cold"] = s.cold;
    info["gross_kw"] = s.gross_kw, info["net_kw"] = s.net_kw;
    info["hours_since_cleaning"] = s.hours_since_cleaning, info["cleaning_left"] = s.cleaning_left;
    return info;
  }

  // The task whose months hold the next hour (the first for a month none holds).
  std::size_t task_of_hour() const {
    const long hour = life_.sea->hour[static_cast<std::size_t>(life_.env->hours()) % life_.sea->hours()];
    return task_at(config_, hour);
  }

  Config config_;
  std::string task_;
  std::optional<std::size_t> task_index_;
  LifeData data_;
  Life life_;
};

py::array_t<float> owned(const Eigen::VectorXf& values) {
  py::array_t<float> out(values.size());
  if (values.size() > 0)
    std::memcpy(out.mutable_data(), values.data(), static_cast<std::size_t>(values.size()) * sizeof(float));
  return out;
}

// A checkpoint's fields as Python values; the layers are cut from `parameters` in Python,
// by the layout docs/checkpoints.md documents.
py::dict checkpoint_fields(const std::string& path) {
  const Checkpoint c = read_checkpoint(path);
  py::dict d;
  d["path"] = path;
  d["format_version"] = c.format_version;
  d["method"] = c.method, d["lambda_"] = c.lambda, d["seed"] = c.seed;
  d["task_index"] = c.task_index, d["trained_through"] = c.trained_through, d["cycle"] = c.cycle;
  d["observation_size"] = c.observation_size, d["action_size"] = c.action_size;
  d["hidden"] = c.network.hidden, d["activation"] = c.network.activation;
  d["distribution"] = c.network.distribution;
  d["learner"] = learner_name(c.learner);
  d["parameters"] = owned(c.parameters);
  d["regimes"] = c.regime_names;
  py::list standardization;
  for (const auto& z : c.standardization) {
    py::dict s;
    s["mean"] = owned(std::vector<double>(z.mean.begin(), z.mean.end()));
    s["std"] = owned(std::vector<double>(z.std.begin(), z.std.end()));
    s["cold_mean"] = z.cold_mean, s["cold_std"] = z.cold_std;
    standardization.append(s);
  }
  d["standardization"] = standardization;
  d["config"] = c.config_yaml;
  d["task_order"] = c.task_order;
  d["rewards"] = c.history.rewards;
  return d;
}

}  // namespace
}  // namespace otec::python

// What make_life_env() runs without a config: configs/plant_life.yaml's data and plant.
constexpr const char* kLifeDefaults =
    "data: {sst: {files: /usr/share/ferret-vis/data/coads_climatology.cdf, variable: SST}}\n"
    "env: {plant: closed_cycle}\n";

PYBIND11_MODULE(_core, m) {
  using otec::python::Env;
  using otec::python::Experiment;
  m.doc() = "otec-crl's C++ environment, regimes and checkpoints (use the otec_crl package)";
  // Python users see warnings (a variable without units), not each regime's build log.
  spdlog::set_level(spdlog::level::warn);
  // The CLI's one-line messages, as exceptions a caller can catch by kind.
  py::register_exception<otec::InputError>(m, "InputError", PyExc_ValueError);
  py::register_exception<otec::RunError>(m, "RunError", PyExc_RuntimeError);

  py::class_<Experiment, std::shared_ptr<Experiment>>(m, "Experiment")
      .def(py::init([](const std::string& file, const std::vector<std::string>& overrides) {
             return otec::python::make_experiment(otec::load_config(file, overrides));
           }),
           py::arg("config"), py::arg("overrides") = std::vector<std::string>{})
      // A checkpoint's stored config; `origin` names it in errors.
      .def_static(
          "from_text",
          [](const std::string& yaml, const std::string& origin) {
            return otec::python::make_experiment(otec::load_config_text(yaml, origin));
          },
          py::arg("yaml"), py::arg("origin"))
      .def_property_readonly("regime_names",
                             [](const Experiment& e) {
                               std::vector<std::string> names;
                               for (const auto& r : e.data.regimes) names.push_back(r.config.name);
                               return names;
                             })
      .def_property_readonly("config_yaml", [](const Experiment& e) { return otec::resolved_config_yaml(e.config); })
      .def_property_readonly("plant", [](const Experiment& e) { return e.config.env.plant; })
      .def("regime", [](const std::shared_ptr<Experiment>& e,
                        const std::string& name) { return otec::python::regime_arrays(e, e->data.index_of(name)); })
      .def("env", [](const std::shared_ptr<Experiment>& e, const std::string& regime, const std::string& split) {
        return Env(e, regime, split);
      });

  py::class_<Env>(m, "Env")
      .def_property_readonly("length", &Env::length)
      .def_property_readonly("observation_size", &Env::observation_size)
      .def_property_readonly("plant", &Env::plant_name)
      .def_property_readonly("action_names", &Env::action_names)
      .def_property_readonly("action_size", &Env::action_size)
      .def("reset", &Env::reset, py::arg("position") = 0)
      .def("step", &Env::step, py::arg("action"))
      .def("rollout", &Env::rollout, py::arg("actions"))
      .def("mean_reward", &Env::mean_reward, py::arg("actions"));

  py::class_<otec::python::LifeEnvironment>(m, "LifeEnv")
      .def(py::init([](const std::optional<std::string>& file, const std::vector<std::string>& overrides,
                       const std::string& task) {
             // Without a file: configs/plant_life.yaml's data and plant (what the env depends on).
             const otec::Config config =
                 file ? otec::load_config(*file, overrides)
                      : otec::load_config_text(kLifeDefaults, "(the plant life's defaults)", overrides);
             return otec::python::LifeEnvironment(config, task);
           }),
           py::arg("config"), py::arg("overrides") = std::vector<std::string>{}, py::arg("task") = "")
      .def_property_readonly("observation_size", &otec::python::LifeEnvironment::observation_size)
      .def_property_readonly("task_names", &otec::python::LifeEnvironment::task_names)
      .def_property_readonly("config_yaml", &otec::python::LifeEnvironment::config_yaml)
      .def("reset", &otec::python::LifeEnvironment::reset, py::arg("seed") = py::none())
      .def("step", &otec::python::LifeEnvironment::step, py::arg("action"))
      .def("rollout", &otec::python::LifeEnvironment::rollout, py::arg("actions"), py::arg("seed"));

  m.def("checkpoint_fields", &otec::python::checkpoint_fields, py::arg("path"));
}
