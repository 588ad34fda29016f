#pragma once
// Parameters of the quasi-1D flow model (docs/physics.md §2–§5). Rig units (in, psia, °R, deg) at this boundary,
// as the dissertation states them; the solver converts once, in Scales. Defaults are the starting point of
// docs/physics.md §4; the shipped values come from the calibration file (sim/flow/calibration).

namespace stc::sim {

/// The duct from the nozzle entry to the ramp hinge. x = 0 at the nozzle exit (test-section entry), on the
/// floor. Planar nozzle: the width W is constant, the height h(x) carries the contour.
struct GeometryConfig {
  double width_in = 2.5;          ///< W, the test section's width (and height): D = 2.5 in
  double height_in = 2.5;         ///< h of the test section
  double x_inlet_in = -4.0;       ///< nozzle entry, where the chamber's subsonic inflow enters
  double x_throat_in = -2.4;      ///< nozzle throat
  double inlet_area_ratio = 1.6;  ///< A(entry)/A_T: the contraction from the chamber
  double throat_area_ratio = 0.6949;  ///< A*/A_T: isentropic M 1.80 (§3.2.3)
  double x_hinge_in = 23.5;       ///< ramp hinge: the compact choked boundary. Not given by the text; 23.5 in
                                  ///< puts the swallow limit at A_t,eff ≈ 0.905 A (docs/physics.md §4)
};

/// A_t,eff / A = C_d ρ^m (1 − (L_r ρ^n / D) sin φ)(1 + n_A) − k₂ (φ − φ_ref)², ρ = Re/Re_ref (docs/physics.md §4;
/// Re_ref is friction.re_ref_per_ft). The exponents let the ramp's separation depend on the Reynolds number.
struct RampThroatConfig {
  double cd = 0.938;               ///< discharge coefficient of the ramp throat at Re_ref
  double cd_re_exponent = 0.0;     ///< m: C_d's Reynolds-number dependence (the ramp's boundary layer)
  double chord_in = 0.42;          ///< effective ramp chord L_r at Re_ref
  double chord_re_exponent = 0.0;  ///< n: the chord's Reynolds-number dependence
  double k2_per_deg2 = 2.0e-4;     ///< blockage growing with φ (2-D ramp separation)
  double phi_ref_deg = 17.0;
  double phi_form_deg = 9.0;       ///< formation angle: supersonic outflow below it (docs/physics.md §4)
  double phi_min_deg = 0.0;        ///< actuator range (the ramp lies flat at 0)
  double phi_max_deg = 25.0;
};

/// Fanning friction C_f = cf_ref (Re/re_ref)^re_exponent on the test-section walls (x > 0).
struct FrictionConfig {
  bool enabled = true;
  double cf_ref = 2.42e-3;
  double re_ref_per_ft = 7.24e6;
  double re_exponent = -0.2;
  bool cf_constant = false;        ///< true: C_f = cf_ref whatever the Reynolds number (verification)
  double subsonic_factor = 1.0;    ///< (calibration knob, 1 in the shipped fit) C_f multiplier behind the shock train's front (the same Mach switch as
                                   ///< the dispersion): the thick, separated boundary layer of the pseudo-shock
};

/// The Mach-switched axial dispersion flux of the pseudo-shock (docs/physics.md §2).
struct DispersionConfig {
  bool enabled = true;
  double nu0_m2_s = 60.0;
  double mach_switch = 0.75;       ///< below it the dispersion acts (the calibration's value; docs/physics.md had 0.95)
  double mach_width = 0.2;         ///< the switch must span a few cells: behind the captured jump M falls
                                   ///< ~0.1 per cell, and 0.08 made x_LE move 0.3 in between N and 2N
  double onset_in = 0.5;           ///< χ rises from 0 at x = 0 to 1 at x = onset_in
  double end_margin_in = 1.0;      ///< χ falls to 0 at the hinge over this length (keep it downstream of 18.01 in)
};

/// Bleed through the top-wall hole (disturbance I): an orifice source; off unless opened.
struct BleedConfig {
  double x_in = 13.258;
  double diameter_in = 0.0;        ///< 0: no hole
  double cd = 0.8;
  double p_ambient_psia = 14.4;
  double t_ambient_R = 530.0;
};

/// Lumped volumes at the ends of the state vector.
struct VolumesConfig {
  double chamber_m3 = 0.05;        ///< stagnation chamber V0 (not given; sets the P0 lag ≈ 65 ms)
  double tank_m3 = 0.0;            ///< vacuum tank V_t; 0 = infinite (the tank pressure stays put)
  double tank_p_initial_psia = 1.0;
};

struct GridConfig {
  int cells = 200;                 ///< over x_inlet..x_hinge (27.5 in): Δx ≈ 0.18 in in the duct, 0.06 in the nozzle
  /// Cells per inch in the nozzle relative to the test section. The LE sits where the ramp throat balances
  /// the nozzle's *discrete* sonic throat (one duct height per 0.3 % of their ratio), so the nozzle's
  /// resolution dominates the grid error: at 1, x_LE moved 0.14 in from N = 200 to 400; at 3, 0.02 in.
  double nozzle_refinement = 2.0;
  static constexpr int kMinCells = 40;
  static constexpr int kMaxCells = 4000;
};

/// Which solver computes the duct flow (docs/physics.md §8, §8b).
enum class SolverKind {
  fitted,    ///< the leading shock fitted (sim/flow/fitted_flow.hpp): smooth RHS, the default
  captured,  ///< the shock captured on a fixed grid (sim/flow/captured_flow.hpp): the reference
};

/// The shock-fitted solver (docs/physics.md §8b). Its upstream region is exact (no grid); only the subsonic
/// region between the shock and the hinge has cells.
struct FittedConfig {
  int cells = 60;                  ///< N_d, cells from the fitted shock to the hinge (ALE mesh)
  /// M⁺: the fitted discontinuity takes the flow only to this Mach number relative to the shock (mass and
  /// energy conserved); the dispersion downstream carries the rest of the compression, as in the captured
  /// solver, whose own jump is partial. ≤ 0: the full Rankine–Hugoniot jump.
  double m_plus = 0.99;
  double form_offset_in = 1.0;     ///< at formation the shock enters this far upstream of the hinge
  double swallow_offset_in = 0.25; ///< a shock that reaches this far from the hinge is swallowed
  /// CVODE's relative tolerance for this solver (FlowConfig::rtol is the captured solver's). Against a 1e-5
  /// reference on a noisy APRBS run, 1e-3 moves the LE trajectory by 0.018 in rms (0.1 in at most) and P_BP
  /// by 0.045 % rms; 1e-4 by 0.003 in and 0.007 %. With noise on, 1e-3 lets CVODE take the 1 ms sample as its
  /// step (≈ 1 step per sample instead of 4) and so runs as fast as without noise (BENCHMARKS.md).
  double rtol = 1e-3;
  static constexpr int kMinCells = 10;
  static constexpr int kMaxCells = 2000;
};

struct FlowConfig {
  SolverKind solver = SolverKind::fitted;
  FittedConfig fitted;
  GeometryConfig geometry;
  RampThroatConfig ramp;
  FrictionConfig friction;
  DispersionConfig dispersion;
  BleedConfig bleed;
  VolumesConfig volumes;
  GridConfig grid;
  double gamma = 1.4;
  double rtol = 1e-4;              ///< the captured solver's (the fitted one has fitted.rtol)
  /// Cap on CVODE's step, s (0: none). The flow's accuracy at its tolerance rests on steps of at most 1 ms (the
  /// error test bounds an RMS over every cell, in which the shock position is one component): uncapped, a steady
  /// state is approached with steps of ≈ 10 ms and the LE wanders ±0.1 in about it at noise off, so a static map
  /// point could miss the steadiness test for 5 s or pass it on a passing extreme. The plant sets its own cap
  /// when it samples by dense output (PlantConfig::dense_max_step_s).
  double max_step_s = 1e-3;
  double atol = 1e-6;              ///< of the reference scales (P0, ρ0, a0)
};

/// Refuses inconsistent or non-physical parameters with an InputError naming the key.
void validate(const FlowConfig& config);

}  // namespace stc::sim
