// validate(FlowConfig) (sim/flow/flow_config.hpp): every parameter finite and in its range, checked group by group; the
// first that is not throws stc::InputError naming it.
#include "sim/flow/flow_config.hpp"

#include <cmath>
#include <cstdio>
#include <string>

#include "core/error.hpp"

namespace stc::sim {
namespace {

/// Every value must be finite, and satisfy `ok`.
void require(bool ok, const char* key, double value, const char* expected) {
  require_param(ok && std::isfinite(value), key, value, expected);
}

}  // namespace

void validate(const FlowConfig& c) {
  const auto& g = c.geometry;
  require(g.width_in > 0, "width_in", g.width_in, "a positive width");
  require(g.height_in > 0, "height_in", g.height_in, "a positive height");
  require(g.inlet_area_ratio > g.throat_area_ratio, "inlet_area_ratio", g.inlet_area_ratio,
          "an entry area larger than the throat");
  require(g.throat_area_ratio > 0 && g.throat_area_ratio < 1, "throat_area_ratio", g.throat_area_ratio,
          "0 < A*/A_T < 1");
  require(g.x_inlet_in < g.x_throat_in && g.x_throat_in < 0, "x_throat_in", g.x_throat_in,
          "x_inlet_in < x_throat_in < 0");
  require(g.x_hinge_in > 18.2 && g.x_hinge_in <= 24, "x_hinge_in", g.x_hinge_in,
          "18.2 < x_hinge_in <= 24 (downstream of the P_BP station at 18.01 in)");
  const auto& r = c.ramp;
  require(r.cd > 0 && r.cd <= 1.2, "cd", r.cd, "0 < cd <= 1.2");
  require(r.chord_in >= 0 && r.chord_in < g.height_in, "chord_in", r.chord_in, "0 <= chord_in < height");
  require(r.k2_per_deg2 >= 0, "k2_per_deg2", r.k2_per_deg2, "k2 >= 0");
  require(r.phi_min_deg >= 0 && r.phi_min_deg < r.phi_max_deg && r.phi_max_deg <= 45, "phi_max_deg",
          r.phi_max_deg, "0 <= phi_min_deg < phi_max_deg <= 45");
  require(r.phi_form_deg >= r.phi_min_deg && r.phi_form_deg <= r.phi_max_deg, "phi_form_deg",
          r.phi_form_deg, "a formation angle inside the actuator range");
  require(c.friction.cf_ref >= 0 && c.friction.cf_ref < 0.05, "cf_ref", c.friction.cf_ref, "0 <= cf_ref < 0.05");
  require(c.friction.subsonic_factor > 0 && c.friction.subsonic_factor <= 10, "subsonic_factor",
          c.friction.subsonic_factor, "0 < subsonic_factor <= 10");
  require(c.friction.re_ref_per_ft > 0, "re_ref_per_ft", c.friction.re_ref_per_ft, "> 0");
  require(c.dispersion.nu0_m2_s >= 0, "nu0_m2_s", c.dispersion.nu0_m2_s, "nu0 >= 0");
  require(c.dispersion.mach_width > 0, "mach_width", c.dispersion.mach_width, "> 0");
  require(c.dispersion.onset_in >= 0 && c.dispersion.end_margin_in >= 0, "end_margin_in",
          c.dispersion.end_margin_in, ">= 0");
  require(c.bleed.diameter_in >= 0 && c.bleed.diameter_in < 1.0, "diameter_in", c.bleed.diameter_in,
          "0 <= hole diameter < 1 in");
  require(c.bleed.x_in > 0 && c.bleed.x_in < g.x_hinge_in, "x_in", c.bleed.x_in, "a hole inside the duct");
  require(c.volumes.chamber_m3 > 0, "chamber_m3", c.volumes.chamber_m3, "a positive chamber volume");
  require(c.volumes.tank_m3 >= 0, "tank_m3", c.volumes.tank_m3, ">= 0 (0 = infinite)");
  require(c.volumes.tank_p_initial_psia > 0, "tank_p_initial_psia", c.volumes.tank_p_initial_psia, "> 0");
  require(c.grid.cells >= GridConfig::kMinCells && c.grid.cells <= GridConfig::kMaxCells, "cells",
          c.grid.cells, "40 <= cells <= 4000");
  require(c.grid.nozzle_refinement >= 1 && c.grid.nozzle_refinement <= 10, "nozzle_refinement",
          c.grid.nozzle_refinement, "1 <= nozzle_refinement <= 10");
  const auto& f = c.fitted;
  require(f.cells >= FittedConfig::kMinCells && f.cells <= FittedConfig::kMaxCells, "fitted.cells", f.cells,
          "10 <= fitted.cells <= 2000");
  require(f.rtol > 0 && f.rtol < 0.1, "fitted.rtol", f.rtol, "0 < rtol < 0.1");
  require(f.m_plus < 1.0, "m_plus", f.m_plus, "m_plus < 1 (<= 0: the full jump)");
  require(f.swallow_offset_in > 0 && f.form_offset_in > f.swallow_offset_in && f.form_offset_in < 10,
          "form_offset_in", f.form_offset_in, "swallow_offset_in < form_offset_in < 10 in, both > 0");
  require(c.gamma > 1 && c.gamma <= 1.7, "gamma", c.gamma, "1 < gamma <= 1.7");
  require(c.rtol > 0 && c.rtol < 0.1, "rtol", c.rtol, "0 < rtol < 0.1");
  require(c.max_step_s >= 0 && c.max_step_s <= 1.0, "max_step_s", c.max_step_s, "0 <= max_step_s <= 1 (0: no cap)");
  require(c.atol > 0, "atol", c.atol, "> 0");
}

}  // namespace stc::sim
