#include "core/env/open_cycle_plant.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <tuple>

#include "core/common/format.hpp"

namespace otec {

double saturation_pressure_kpa(double celsius) { return 0.61094 * std::exp(17.625 * celsius / (celsius + 243.04)); }

double pipe_loss_coefficient(double length, double diameter, double friction_factor, double gravity) {
  const double area = std::numbers::pi * diameter * diameter / 4.0;
  // Darcy–Weisbach friction plus 1.5 velocity heads of entrance, bends and exit.
  return (friction_factor * length / diameter + 1.5) / (2.0 * gravity * area * area);
}

PlantState evaluate_plant(const PlantConfig& plant, double warm, double cold, const PlantControls& u) {
  PlantState s;
  s.warm_flow_m3s = u.warm_flow * plant.warm_flow_max;
  s.cold_flow_m3s = u.cold_flow * plant.cold_flow_max;
  const double delta_t = warm - cold;
  s.flash_temperature = warm - u.flash_depth * delta_t;
  s.latent_heat = latent_heat(s.flash_temperature);
  const double warm_capacity = plant.density * s.warm_flow_m3s * plant.specific_heat;  // kW/K
  // No flash without a temperature drop (warm water colder than the deep water: ΔT ≤ 0).
  s.steam_kg_s = plant.flash_effectiveness * warm_capacity * std::max(warm - s.flash_temperature, 0.0) / s.latent_heat;
  // The condenser warms the cold water by the steam's latent heat; with no cold flow there is
  // no condensation, and the turbine gets no pressure drop.
  const double cold_capacity = plant.condenser_effectiveness * plant.density * s.cold_flow_m3s * plant.specific_heat;
  s.condensing_temperature = cold_capacity > 0.0 ? cold + s.steam_kg_s * s.latent_heat / cold_capacity
                                                 : (s.steam_kg_s > 0.0 ? s.flash_temperature : cold);
  // Saturated vapour expanding from T_e to T_k: the Carnot fraction of the latent heat.
  s.enthalpy_drop =
      s.latent_heat * std::max(s.flash_temperature - s.condensing_temperature, 0.0) / (s.flash_temperature + 273.15);
  s.gross_kw = plant.turbine_efficiency * s.steam_kg_s * s.enthalpy_drop;
  const double k_warm =
      pipe_loss_coefficient(plant.warm_pipe_length, plant.warm_pipe_diameter, plant.friction_factor, plant.gravity);
  const double k_cold =
      pipe_loss_coefficient(plant.cold_pipe_length, plant.cold_pipe_diameter, plant.friction_factor, plant.gravity);
  const double qw = s.warm_flow_m3s, qc = s.cold_flow_m3s;
  const double watts =
      plant.density * plant.gravity *
      (qw * (plant.warm_static_head + k_warm * qw * qw) + qc * (plant.cold_static_head + k_cold * qc * qc)) /
      plant.pump_efficiency;
  s.pumping_kw = watts / 1000.0;
  s.net_kw = s.gross_kw * (1.0 - plant.vacuum_loss) - s.pumping_kw;
  // The condensate is the fresh water (1 t ≈ 1 m³); steam that finds no pressure drop to the
  // condenser does not flow, and none is made.
  s.fresh_water_m3_per_day = s.enthalpy_drop > 0.0 ? s.steam_kg_s / 1000.0 * 86400.0 : 0.0;
  return s;
}

std::optional<std::pair<std::string, std::string>> plant_problem(const PlantConfig& p) {
  enum class Range { positive, non_negative, fraction, below_one };
  const std::tuple<const char*, double, Range> fields[] = {
      {"warm_flow_max", p.warm_flow_max, Range::positive},
      {"cold_flow_max", p.cold_flow_max, Range::positive},
      {"warm_pipe_length", p.warm_pipe_length, Range::non_negative},
      {"warm_pipe_diameter", p.warm_pipe_diameter, Range::positive},
      {"warm_static_head", p.warm_static_head, Range::non_negative},
      {"cold_pipe_length", p.cold_pipe_length, Range::non_negative},
      {"cold_pipe_diameter", p.cold_pipe_diameter, Range::positive},
      {"cold_static_head", p.cold_static_head, Range::non_negative},
      {"friction_factor", p.friction_factor, Range::non_negative},
      {"turbine_efficiency", p.turbine_efficiency, Range::fraction},
      {"pump_efficiency", p.pump_efficiency, Range::fraction},
      {"flash_effectiveness", p.flash_effectiveness, Range::fraction},
      {"condenser_effectiveness", p.condenser_effectiveness, Range::fraction},
      {"vacuum_loss", p.vacuum_loss, Range::below_one},
      {"density", p.density, Range::positive},
      {"specific_heat", p.specific_heat, Range::positive},
      {"gravity", p.gravity, Range::positive},
      {"reward_scale_kw", p.reward_scale_kw, Range::positive}};
  for (const auto& [key, v, range] : fields) {
    const bool finite = std::isfinite(v);
    switch (range) {
      case Range::positive:
        if (!finite || v <= 0.0) return std::pair{std::string(key), "must be > 0, got " + format_double(v)};
        break;
      case Range::non_negative:
        if (!finite || v < 0.0) return std::pair{std::string(key), "must be ≥ 0, got " + format_double(v)};
        break;
      case Range::fraction:
        if (!(v > 0.0 && v <= 1.0)) return std::pair{std::string(key), "must be in (0, 1], got " + format_double(v)};
        break;
      case Range::below_one:
        if (!(v >= 0.0 && v < 1.0)) return std::pair{std::string(key), "must be in [0, 1), got " + format_double(v)};
        break;
    }
  }
  return std::nullopt;
}

}  // namespace otec
