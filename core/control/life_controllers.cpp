#include "core/control/life_controllers.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/control/supervisory_control.hpp"
#include "core/env/control_search.hpp"

namespace otec {

namespace {

double model_net(const ClosedCycleConfig& plant, double warm, double cold, double fouling,
                 const ClosedCycleControls& u) {
  return evaluate_closed_cycle(plant, warm, cold, u, fouling).net_kw;
}

ClosedCycleControls clamp_controls(const ClosedCycleControls& u) {
  return {std::clamp(u.warm_flow, 0.0, 1.0), std::clamp(u.cold_flow, 0.0, 1.0),
          std::clamp(u.evaporator_pressure, 0.0, 1.0)};
}

// The hour's action for setpoints u and a cleaning decision, in the policy's action space.
void write_action(const ClosedCycleControls& u, bool clean, const std::string& map, float* action) {
  action[0] = action_for_control(u.warm_flow, map);
  action[1] = action_for_control(u.cold_flow, map);
  action[2] = action_for_control(u.evaporator_pressure, map);
  action[3] = clean ? 1.0F : -1.0F;
}

double annual_mean(const std::array<double, 12>& monthly) {
  double sum = 0.0;
  for (double v : monthly) sum += v;
  return sum / 12.0;
}

// The fixed schedule: clean at the first decision hour once `days` have passed since the last.
struct Schedule {
  double days = 0.0;
  bool due(const ScadaReading& r) const {
    return r.decision && r.cleaning_left == 0 && static_cast<double>(r.hours_since_cleaning) >= days * 24.0 - 12.0;
  }
};

// The model's optimum at the site's annual-mean water and the design fouling.
ClosedCycleControls design_setpoints(const LifeDesign& d) {
  return best_setpoints(d.env.closed_cycle, annual_mean(d.site.warm), annual_mean(d.site.cold),
                        d.env.closed_cycle.fouling_resistance)
      .controls;
}

// (a) Constant setpoints, the fixed schedule.
class DesignSchedule final : public LifeController {
 public:
  explicit DesignSchedule(const LifeDesign& d)
      : map_(d.env.action_map), setpoints_(design_setpoints(d)), schedule_{schedule_days(d)} {}
  void act(const ScadaReading& r, float* action) override { write_action(setpoints_, schedule_.due(r), map_, action); }

 private:
  std::string map_;
  ClosedCycleControls setpoints_;
  Schedule schedule_;
};

// (b) Extremum seeking, one setpoint perturbed per hour: keep the direction while the measured
// net rises, reverse it when it falls (perturb and observe, as maximum-power-point trackers do),
// with a PI loop that takes the warm flow back when the gross runs into the turbine's rating;
// from the design point, and again after every restart; the fixed schedule.
class EscSchedule final : public LifeController {
 public:
  explicit EscSchedule(const LifeDesign& d)
      : map_(d.env.action_map),
        design_(design_setpoints(d)),
        rating_(d.env.closed_cycle.turbine_rating_kw),
        step_(d.controllers.esc_step),
        schedule_{schedule_days(d)} {
    setpoints_ = design_;
  }
  void act(const ScadaReading& r, float* action) override {
    if (r.cleaning_left > 0 || r.hours_since_cleaning == 0) {
      // Down, or the first hour after a cleaning: start again from the design point.
      setpoints_ = design_;
      last_net_ = -1e300;
    } else {
      if (r.net_kw < last_net_) direction_[axis_] = -direction_[axis_];
      last_net_ = r.net_kw;
      axis_ = (axis_ + 1) % 3;
      double* u[3] = {&setpoints_.warm_flow, &setpoints_.cold_flow, &setpoints_.evaporator_pressure};
      *u[axis_] += direction_[axis_] * step_;
      if (rating_ > 0.0) {
        // PI on the gross at the rating: proportional on this hour's excess, integral over the hours.
        const double excess = (r.gross_kw - 0.98 * rating_) / rating_;
        integral_ = std::max(0.0, integral_ + excess);
        if (excess > 0.0) setpoints_.warm_flow -= 0.2 * excess + 0.02 * integral_;
      }
      setpoints_ = clamp_controls(setpoints_);
    }
    write_action(setpoints_, schedule_.due(r), map_, action);
  }

 private:
  std::string map_;
  ClosedCycleControls design_, setpoints_;
  double rating_, step_;
  Schedule schedule_;
  std::array<double, 3> direction_{1.0, 1.0, 1.0};
  int axis_ = 2;
  double last_net_ = -1e300, integral_ = 0.0;
};

// (c) The model's optimum on a grid of measured warm (0.5 K) and deep (0.5 K) water at the
// design fouling, interpolated bilinearly; the fixed schedule.
class GainScheduled final : public LifeController {
 public:
  explicit GainScheduled(const LifeDesign& d) : map_(d.env.action_map), schedule_{schedule_days(d)} {
    const auto [lo_w, hi_w] = std::minmax_element(d.site.warm.begin(), d.site.warm.end());
    const auto [lo_c, hi_c] = std::minmax_element(d.site.cold.begin(), d.site.cold.end());
    warm0_ = std::floor(*lo_w) - 2.0;
    cold0_ = std::floor(*lo_c) - 1.0;
    warm_n_ = static_cast<int>((std::ceil(*hi_w) + 2.0 - warm0_) / kStep) + 1;
    cold_n_ = static_cast<int>((std::ceil(*hi_c) + 1.0 - cold0_) / kStep) + 1;
    for (int c = 0; c < cold_n_; ++c) {
      for (int w = 0; w < warm_n_; ++w) {
        table_.push_back(best_setpoints(d.env.closed_cycle, warm0_ + kStep * w, cold0_ + kStep * c,
                                        d.env.closed_cycle.fouling_resistance)
                             .controls);
      }
    }
  }
  void act(const ScadaReading& r, float* action) override {
    const double x = std::clamp((r.warm - warm0_) / kStep, 0.0, warm_n_ - 1.0);
    const double y = std::clamp((r.cold - cold0_) / kStep, 0.0, cold_n_ - 1.0);
    const int w = std::min(static_cast<int>(x), warm_n_ - 2), c = std::min(static_cast<int>(y), cold_n_ - 2);
    const double fx = x - w, fy = y - c;
    const auto at = [&](int i, int j) {
      return table_[static_cast<std::size_t>(j) * static_cast<std::size_t>(warm_n_) + static_cast<std::size_t>(i)];
    };
    const auto mix = [&](double ClosedCycleControls::*m) {
      return (1 - fy) * ((1 - fx) * at(w, c).*m + fx * at(w + 1, c).*m) +
             fy * ((1 - fx) * at(w, c + 1).*m + fx * at(w + 1, c + 1).*m);
    };
    const ClosedCycleControls u{mix(&ClosedCycleControls::warm_flow), mix(&ClosedCycleControls::cold_flow),
                                mix(&ClosedCycleControls::evaporator_pressure)};
    write_action(u, schedule_.due(r), map_, action);
  }

 private:
  static constexpr double kStep = 0.5;
  std::string map_;
  Schedule schedule_;
  double warm0_ = 0.0, cold0_ = 0.0;
  int warm_n_ = 0, cold_n_ = 0;
  std::vector<ClosedCycleControls> table_;  // [cold][warm]
};

// (d) The model (its constants off by controllers.model_error) at the fouling estimated online:
// each running hour the fouling that makes the model's gross at the measured water and the
// setpoints in force equal the measured gross (a secant solve), fitted as R_f = a + b·t (t the
// hours since cleaning) by recursive least squares with forgetting; the setpoints are the
// model's optimum at that estimate, searched from the last ones. It cleans at a decision hour
// once the energy the fouling has cost since the last cleaning (the model's optimum clean less
// at the estimate, summed over the hours) reaches the energy a cleaning's downtime costs now —
// the rule that is optimal for fouling growing at a steady rate.
class RlsModel final : public LifeController {
 public:
  explicit RlsModel(const LifeDesign& d)
      : map_(d.env.action_map),
        model_(model_of_plant(d.env, d.controllers.model_error, d.seed).closed_cycle),
        cleaned_(d.life.fouling.cleaned_resistance),
        cleaning_hours_(d.life.fouling.cleaning_hours),
        forgetting_(d.controllers.rls_forgetting) {
    setpoints_ = best_setpoints(model_, annual_mean(d.site.warm), annual_mean(d.site.cold), cleaned_).controls;
    design_ = setpoints_;
    restart();
  }
  void act(const ScadaReading& r, float* action) override {
    if (r.cleaning_left > 0 || r.hours_since_cleaning == 0) {
      restart();
      write_action(design_, false, map_, action);
      setpoints_ = design_;
      return;
    }
    // The fit in units of 1e-5 m² K/W and days, where a unit measurement variance is plausible.
    const double t = static_cast<double>(r.hours_since_cleaning) / 24.0;
    if (r.gross_kw > 0.0 && !r.tripped) update(t, fouling_from_gross(r) / kUnit);
    // The fit's intercept is the plant just after the cleaning as this model sees it (the
    // model's own error goes into it), its slope the fouling since.
    const double clean = std::max(0.0, theta_[0] * kUnit);
    const double estimate = std::max(clean, (theta_[0] + theta_[1] * t) * kUnit);
    const SetpointOptimum now = best_setpoints(model_, r.warm, r.cold, estimate, setpoints_, kSearch);
    setpoints_ = now.controls;
    const double clean_kw = model_net(model_, r.warm, r.cold, clean, setpoints_);
    lost_kwh_ += std::max(0.0, clean_kw - now.net_kw);
    // A plant that would not make power clean gains nothing from a cleaning.
    const bool due = r.decision && clean_kw > 0.0 && lost_kwh_ >= clean_kw * cleaning_hours_;
    write_action(setpoints_, due, map_, action);
  }

 private:
  void restart() {
    theta_ = {cleaned_ / kUnit, 0.0};
    covariance_ = {100.0, 0.0, 0.0, 1.0};  // prior spread: 1e-4 m² K/W on a, 1e-5 per day on b
    lost_kwh_ = 0.0;
  }
  // The fouling at which the model's gross at the reading equals the measured one.
  double fouling_from_gross(const ScadaReading& r) const {
    const auto gap = [&](double rf) {
      return evaluate_closed_cycle(model_, r.warm, r.cold, r.applied, rf).gross_kw - r.gross_kw;
    };
    double a = 0.0, b = 1e-3, fa = gap(a), fb = gap(b);
    if (fa <= 0.0) return 0.0;  // cleaner than clean: the model's gross falls short
    if (fb >= 0.0) return b;
    for (int i = 0; i < 30 && b - a > 1e-7; ++i) {
      const double m = (a * fb - b * fa) / (fb - fa);
      const double fm = gap(m);
      if (fm > 0.0) {
        a = m, fa = fm;
      } else {
        b = m, fb = fm;
      }
    }
    return (a + b) / 2.0;
  }
  // One RLS step with forgetting λ for y = a + b t (unit measurement variance): K = P φ / (λ + φᵀ P φ), θ += K (y − φᵀ
  // θ), P = (P − K φᵀ P) / λ.
  void update(double t, double y) {
    const double p00 = covariance_[0], p01 = covariance_[1], p10 = covariance_[2], p11 = covariance_[3];
    const double pf0 = p00 + p01 * t, pf1 = p10 + p11 * t;  // P φ
    const double denominator = forgetting_ + pf0 + t * pf1;
    const double k0 = pf0 / denominator, k1 = pf1 / denominator;
    const double error = y - (theta_[0] + theta_[1] * t);
    theta_[0] += k0 * error;
    theta_[1] += k1 * error;
    const double fp0 = p00 + t * p10, fp1 = p01 + t * p11;  // φᵀ P
    covariance_ = {(p00 - k0 * fp0) / forgetting_, (p01 - k0 * fp1) / forgetting_, (p10 - k1 * fp0) / forgetting_,
                   (p11 - k1 * fp1) / forgetting_};
  }

  // The hourly search: from last hour's setpoints, steps 0.02 down to 0.0025 (the water moves
  // little in an hour; a full search each hour would cost ten times more).
  static constexpr SearchSteps kSearch{0.02, 0.0025};
  static constexpr double kUnit = 1e-5;  // m² K/W
  std::string map_;
  ClosedCycleConfig model_;
  double cleaned_, cleaning_hours_, forgetting_;
  ClosedCycleControls setpoints_{}, design_{};
  std::array<double, 2> theta_{};
  std::array<double, 4> covariance_{};
  double lost_kwh_ = 0.0;
};

template <class T>
std::unique_ptr<LifeController> make(const LifeDesign& d) {
  return std::make_unique<T>(d);
}

}  // namespace

SetpointOptimum best_setpoints(const ClosedCycleConfig& plant, double warm, double cold, double fouling,
                               const ClosedCycleControls& start, const SearchSteps& steps) {
  SetpointOptimum best{clamp_controls(start), 0.0};
  best.net_kw = model_net(plant, warm, cold, fouling, best.controls);
  // The step halves (exactly, in binary) from `first` while it is at least `last`.
  for (int level = 0;; ++level) {
    const double step = std::ldexp(steps.first, -level);
    if (step < steps.last) break;
    bool improved = true;
    while (improved) {
      improved = false;
      for (int dw = -1; dw <= 1; ++dw) {
        for (int dc = -1; dc <= 1; ++dc) {
          for (int de = -1; de <= 1; ++de) {
            if (dw == 0 && dc == 0 && de == 0) continue;
            const ClosedCycleControls u =
                clamp_controls({best.controls.warm_flow + dw * step, best.controls.cold_flow + dc * step,
                                best.controls.evaporator_pressure + de * step});
            const double net = model_net(plant, warm, cold, fouling, u);
            if (net > best.net_kw) {
              best = {u, net};
              improved = true;
            }
          }
        }
      }
    }
  }
  return best;
}

SetpointOptimum best_setpoints(const ClosedCycleConfig& plant, double warm, double cold, double fouling) {
  const PlantOptimum grid = search_optimum(
      [&](const ControlVector& u) {
        return model_net(plant, warm, cold, fouling, {u[0], u[1], u[2]});
      },
      3);
  return best_setpoints(plant, warm, cold, fouling, {grid.controls[0], grid.controls[1], grid.controls[2]});
}

double schedule_days(const LifeDesign& d) {
  if (d.controllers.cleaning_days > 0.0) return d.controllers.cleaning_days;
  // T* = √(2 D P / k) minimises (k T²/2 + D P) / T, the energy lost per day to fouling growing
  // the loss at k kW per day and to a cleaning of D days: at the annual-mean water.
  const ClosedCycleConfig& plant = d.env.closed_cycle;
  const double warm = annual_mean(d.site.warm), cold = annual_mean(d.site.cold);
  const double clean = d.life.fouling.cleaned_resistance;
  const SetpointOptimum p0 = best_setpoints(plant, warm, cold, clean);
  const double days = 30.0;
  const SetpointOptimum p1 = best_setpoints(plant, warm, cold, clean + d.life.fouling.rate * days, p0.controls);
  const double k = (p0.net_kw - p1.net_kw) / days;
  if (k <= 0.0 || p0.net_kw <= 0.0) return 365.0;
  return std::clamp(std::sqrt(2.0 * (d.life.fouling.cleaning_hours / 24.0) * p0.net_kw / k), 1.0, 365.0);
}

const std::vector<LifeControllerInfo>& life_controllers() {
  static const std::vector<LifeControllerInfo> table = {
      {"design_schedule", "Design point + schedule",
       "setpoints optimal at the annual-mean water and design fouling, held; cleaning every T* days",
       make<DesignSchedule>},
      {"esc_schedule", "PI + ESC + schedule",
       "extremum seeking on the net kW, one setpoint a step each hour, PI at the rating; cleaning every T* days",
       make<EscSchedule>},
      {"gain_scheduled", "Gain-scheduled + schedule",
       "the model's optimal setpoints tabulated over the measured warm and deep water; cleaning every T* days",
       make<GainScheduled>},
      {"rls_model", "RLS model-based",
       "the model's optimum at the fouling estimated online by RLS; cleans when fouling has cost a cleaning",
       make<RlsModel>},
  };
  return table;
}

const LifeControllerInfo* find_life_controller(const std::string& name) {
  for (const LifeControllerInfo& c : life_controllers()) {
    if (c.name == name) return &c;
  }
  return nullptr;
}

StepResult step_controller(LifeEnv& env, LifeController& controller) {
  float action[kLifeActionSize];
  controller.act(env.scada(), action);
  return env.step(action, action[3] > 0.0F);
}

}  // namespace otec
