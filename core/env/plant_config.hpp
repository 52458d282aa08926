#pragma once
// `plant`: the open-cycle (Claude) OTEC plant of DESIGN §9, used when env.plant is open_cycle.
// Defaults: a pilot plant of Keahole's 210 kW-gross class.
#include "core/common/config_schema.hpp"

namespace otec {

struct PlantConfig {
  double warm_flow_max = 1.0;            // Q_w,max, m³/s of warm surface water at f = 1
  double cold_flow_max = 0.7;            // Q_c,max, m³/s of cold deep water at q = 1
  double warm_pipe_length = 50.0;        // L_w, m
  double warm_pipe_diameter = 0.6;       // D_w, m
  double warm_static_head = 1.0;         // H_w, m
  double cold_pipe_length = 2000.0;      // L_c, m
  double cold_pipe_diameter = 0.5;       // D_c, m
  double cold_static_head = 3.0;         // H_c, m (density difference of the cold column)
  double friction_factor = 0.015;        // f_D, Darcy–Weisbach
  double turbine_efficiency = 0.75;      // η_tg, turbine and generator
  double pump_efficiency = 0.80;         // η_p
  double flash_effectiveness = 0.9;      // ε_f of the flash evaporator
  double condenser_effectiveness = 0.9;  // ε_c of the direct-contact condenser
  double vacuum_loss = 0.03;             // vacuum and degassing, fraction of gross
  double density = 1025.0;               // ρ of seawater, kg/m³
  double specific_heat = 4.0;            // c_p of seawater, kJ/(kg K)
  double gravity = 9.81;                 // g, m/s²
  double reward_scale_kw = 100.0;        // r = P_net / scale − α f − β p
};

inline void describe(ConfigVisitor& v, PlantConfig& c) {
  v.field({"warm_flow_max", &c.warm_flow_max, "Q_w,max: warm-water flow at f = 1, m³/s, > 0"});
  v.field({"cold_flow_max", &c.cold_flow_max, "Q_c,max: cold-water flow at q = 1, m³/s, > 0"});
  v.field({"warm_pipe_length", &c.warm_pipe_length, "warm-water pipe length L_w, m, ≥ 0"});
  v.field({"warm_pipe_diameter", &c.warm_pipe_diameter, "warm-water pipe diameter D_w, m, > 0"});
  v.field({"warm_static_head", &c.warm_static_head, "warm-water static head H_w, m, ≥ 0"});
  v.field({"cold_pipe_length", &c.cold_pipe_length, "cold-water pipe length L_c, m, ≥ 0"});
  v.field({"cold_pipe_diameter", &c.cold_pipe_diameter, "cold-water pipe diameter D_c, m, > 0"});
  v.field({"cold_static_head", &c.cold_static_head, "cold-water static head H_c, m, ≥ 0"});
  v.field({"friction_factor", &c.friction_factor, "Darcy–Weisbach friction factor f_D of both pipes, ≥ 0"});
  v.field({"turbine_efficiency", &c.turbine_efficiency, "η_tg: turbine-generator efficiency, in (0, 1]"});
  v.field({"pump_efficiency", &c.pump_efficiency, "η_p: pump efficiency, in (0, 1]"});
  v.field({"flash_effectiveness", &c.flash_effectiveness, "ε_f: flash-evaporator effectiveness, in (0, 1]"});
  v.field({"condenser_effectiveness", &c.condenser_effectiveness,
           "ε_c: direct-contact condenser effectiveness, in (0, 1]"});
  v.field({"vacuum_loss", &c.vacuum_loss, "vacuum and degassing power, fraction of gross, in [0, 1)"});
  v.field({"density", &c.density, "seawater density ρ, kg/m³, > 0"});
  v.field({"specific_heat", &c.specific_heat, "seawater specific heat c_p, kJ/(kg K), > 0"});
  v.field({"gravity", &c.gravity, "gravitational acceleration g, m/s², > 0"});
  v.field({"reward_scale_kw", &c.reward_scale_kw, "reward r = P_net / reward_scale_kw − α f − β p; kW, > 0"});
}

}  // namespace otec
