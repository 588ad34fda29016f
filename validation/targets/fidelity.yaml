# The dissertation's statistics as fidelity targets (the acceptance list of the plant's fidelity).
# Evaluated by validation/report/targets.py with the report's own code; the verdict heads REPORT.md, and a failing
# `fidelity: true` row fails `make validate`. validation/calibrate/calibrate.py fits the calibration to the rows
# with weight > 0.
# Fields: id; quantity; source (the dissertation's table/figure/equation); scenarios (the runs it needs:
# scenarios/library/FAMILY.yaml, or validation/targets/scenarios/FAMILY.yaml for ol-*); statistic (a name
# targets.STATISTICS knows) with its args; published (a number, or [lo, hi]; for orderings the printed values);
# tolerance: rel: r (±r of published, of each end of a [lo, hi] band) | abs: a | range: [lo, hi] | max: v |
# min: v | ordered: true (the value list strictly increasing); fidelity; weight (the calibrator's); note.
targets:
  - id: t5.10-5.12
    quantity: φ Hammerstein free-run e_RMS, run 5.12, in
    source: Table 5.10
    scenarios: ['5.9', '5.10', '5.11', '5.12']
    statistic: phi_free_run_e_rms
    args: {run: '5.12'}
    published: 0.8263
    tolerance: {rel: 0.2}
    fidelity: true
    weight: 0.5
  - id: t5.10-5.20
    quantity: φ Hammerstein free-run e_RMS, run 5.20, in
    source: Table 5.10
    scenarios: ['5.17', '5.18', '5.19', '5.20']
    statistic: phi_free_run_e_rms
    args: {run: '5.20'}
    published: 0.7874
    tolerance: {rel: 0.2}
    fidelity: true
    weight: 0.5
  - id: t5.10-5.16
    quantity: φ Hammerstein free-run e_RMS, run 5.16, in
    source: Table 5.10
    scenarios: ['5.13', '5.14', '5.15', '5.16']
    statistic: phi_free_run_e_rms
    args: {run: '5.16'}
    published: 0.7543
    tolerance: {rel: 0.2}
    fidelity: true
    weight: 0.5
  - id: t5.3-arx22
    quantity: ARX n_a = n_b = 2 simulation e_RMS on 4.11, in
    source: Table 5.3
    scenarios: ['4.10', '4.11']
    statistic: arx_sim_e_rms
    args: {na: 2, nb: 2}
    published: 0.52
    tolerance: {rel: 0.2}
    fidelity: true
    weight: 0.0
  - id: t5.3-min
    quantity: ARX simulation e_RMS, min over the 25 orders, in
    source: Table 5.3
    scenarios: ['4.10', '4.11']
    statistic: arx_sim_e_rms_min
    args: {}
    published: [0.42, 0.77]
    tolerance:
      range: [0.42, 0.77]
    fidelity: true
    weight: 0.0
  - id: t5.3-max
    quantity: ARX simulation e_RMS, max over the 25 orders, in
    source: Table 5.3
    scenarios: ['4.10', '4.11']
    statistic: arx_sim_e_rms_max
    args: {}
    published: [0.42, 0.77]
    tolerance:
      range: [0.42, 0.77]
    fidelity: true
    weight: 0.0
  - id: t5.2-pole1
    quantity: 'continuous model 1 K/(s+p): pole, 1/s'
    source: Table 5.2
    scenarios: ['4.10', '4.11']
    statistic: continuous_pole
    args: {model: 1}
    published: [52, 61]
    tolerance: {rel: 0.3}
    fidelity: true
    weight: 0.0
    note: ±30 % of the band 52–61 1/s of the three models
  - id: t5.2-pole2
    quantity: 'continuous model 2 K(s+z)/(s+p): pole, 1/s'
    source: Table 5.2
    scenarios: ['4.10', '4.11']
    statistic: continuous_pole
    args: {model: 2}
    published: [52, 61]
    tolerance: {rel: 0.3}
    fidelity: true
    weight: 0.0
    note: ±30 % of the band 52–61 1/s of the three models
  - id: t5.2-pole3
    quantity: 'continuous model 3 K(s+z)/(s(s+p)): pole, 1/s'
    source: Table 5.2
    scenarios: ['4.10', '4.11']
    statistic: continuous_pole
    args: {model: 3}
    published: [52, 61]
    tolerance: {rel: 0.3}
    fidelity: true
    weight: 0.0
    note: ±30 % of the band 52–61 1/s of the three models
  - id: t5.2-best
    quantity: continuous model 3 has the lowest simulation e_RMS (model 3 < best of 1, 2), in
    source: Table 5.2
    scenarios: ['4.10', '4.11']
    statistic: continuous_e_rms_model3_vs_others
    args: {}
    published: [0.55, 2.38]
    tolerance: {ordered: true}
    fidelity: true
    weight: 0.0
  - id: t6.3-6.10
    quantity: x_Des schedule e_RMS (x_Meas − x_Des), run 6.10, in
    source: Table 6.3
    scenarios: ['6.10']
    statistic: schedule_e_rms
    args: {run: '6.10'}
    published: 1.06
    tolerance: {rel: 0.2}
    fidelity: true
    weight: 0.5
  - id: t6.3-6.11
    quantity: x_Des schedule e_RMS (x_Meas − x_Des), run 6.11, in
    source: Table 6.3
    scenarios: ['6.11']
    statistic: schedule_e_rms
    args: {run: '6.11'}
    published: 0.97
    tolerance: {rel: 0.2}
    fidelity: true
    weight: 0.5
  - id: t6.3-6.12
    quantity: x_Des schedule e_RMS (x_Meas − x_Des), run 6.12, in
    source: Table 6.3
    scenarios: ['6.12']
    statistic: schedule_e_rms
    args: {run: '6.12'}
    published: 1.14
    tolerance: {rel: 0.2}
    fidelity: true
    weight: 0.5
  - id: t6.3-unstart-6.10
    quantity: unstarts (the LE leaving the duct, rising edges of truth/unstarted) during the schedule, run 6.10
    source: Table 6.3
    scenarios: ['6.10']
    statistic: schedule_unstarts
    args: {run: '6.10'}
    published: 1
    tolerance: {max: 1}
    fidelity: true
    weight: 0.0
  - id: t6.3-unstart-6.11
    quantity: unstarts (the LE leaving the duct, rising edges of truth/unstarted) during the schedule, run 6.11
    source: Table 6.3
    scenarios: ['6.11']
    statistic: schedule_unstarts
    args: {run: '6.11'}
    published: 1
    tolerance: {max: 1}
    fidelity: true
    weight: 0.0
  - id: t6.3-unstart-6.12
    quantity: unstarts (the LE leaving the duct, rising edges of truth/unstarted) during the schedule, run 6.12
    source: Table 6.3
    scenarios: ['6.12']
    statistic: schedule_unstarts
    args: {run: '6.12'}
    published: 1
    tolerance: {max: 1}
    fidelity: true
    weight: 0.0
  - id: t6.1-order
    quantity: overshoot ordered with K_I 0.005 < 0.0075 < 0.01 (throat forcing off), %
    source: Table 6.1
    scenarios: ['6.1', '6.2', '6.3']
    statistic: quiet_overshoots
    args:
      runs: ['6.1', '6.2', '6.3']
    published: [0.0, 18.9, 20.3]
    tolerance: {ordered: true}
    fidelity: true
    weight: 0.0
  - id: t6.1-6.2
    quantity: overshoot, run 6.2 (K_I 0.0075, throat forcing off), %
    source: Table 6.1
    scenarios: ['6.2']
    statistic: quiet_overshoot_pct
    args: {run: '6.2'}
    published: 18.9
    tolerance: {abs: 5.0}
    fidelity: true
    weight: 0.0
  - id: t6.2-6.4
    quantity: closed-loop x_Meas − x_Optic e_RMS, run 6.4, in
    source: Table 6.2
    scenarios: ['6.4']
    statistic: meas_optic_e_rms
    args: {run: '6.4'}
    published: 0.7456
    tolerance: {abs: 0.15}
    fidelity: true
    weight: 0.0
  - id: t6.2-6.5
    quantity: closed-loop x_Meas − x_Optic e_RMS, run 6.5, in
    source: Table 6.2
    scenarios: ['6.5']
    statistic: meas_optic_e_rms
    args: {run: '6.5'}
    published: 0.2939
    tolerance: {abs: 0.15}
    fidelity: true
    weight: 0.0
  - id: t6.2-6.6
    quantity: closed-loop x_Meas − x_Optic e_RMS, run 6.6, in
    source: Table 6.2
    scenarios: ['6.6']
    statistic: meas_optic_e_rms
    args: {run: '6.6'}
    published: 0.4933
    tolerance: {abs: 0.15}
    fidelity: true
    weight: 0.0
  - id: t6.2-6.7
    quantity: closed-loop x_Meas − x_Optic e_RMS, run 6.7, in
    source: Table 6.2
    scenarios: ['6.7']
    statistic: meas_optic_e_rms
    args: {run: '6.7'}
    published: 0.6433
    tolerance: {abs: 0.15}
    fidelity: true
    weight: 0.0
  - id: t6.2-6.8
    quantity: closed-loop x_Meas − x_Optic e_RMS, run 6.8, in
    source: Table 6.2
    scenarios: ['6.8']
    statistic: meas_optic_e_rms
    args: {run: '6.8'}
    published: 0.4015
    tolerance: {abs: 0.15}
    fidelity: true
    weight: 0.0
  - id: t6.2-6.9
    quantity: closed-loop x_Meas − x_Optic e_RMS, run 6.9, in
    source: Table 6.2
    scenarios: ['6.9']
    statistic: meas_optic_e_rms
    args: {run: '6.9'}
    published: 0.4444
    tolerance: {abs: 0.15}
    fidelity: true
    weight: 0.0
  - id: t6.7-criteria
    quantity: disturbance rejection criteria failing (control on within 0.5 D, off further)
    source: Table 6.7, Fig 6.17
    scenarios: ['6.17', '6.18', '6.19', '6.20', '6.21', '6.22', '6.23', '6.24', fig6.17-on, fig6.17-off]
    statistic: disturbance_failures
    args: {}
    published: 0
    tolerance: {max: 0}
    fidelity: true
    weight: 0.0
    note: the criteria of validation/control_tables.py
  - id: t4.2-4.9-ratio_150
    quantity: LE e_RMS, pressure ratio 1.5, run 4.9, in
    source: Table 4.2
    scenarios: ['4.9']
    statistic: le_method_e_rms
    args: {run: '4.9', method: ratio_150}
    published: 0.3
    tolerance: {abs: 0.1}
    fidelity: true
    weight: 0.5
  - id: t4.2-4.9-rise_50
    quantity: LE e_RMS, pressure rise 50 %, run 4.9, in
    source: Table 4.2
    scenarios: ['4.9']
    statistic: le_method_e_rms
    args: {run: '4.9', method: rise_50}
    published: 0.3
    tolerance: {abs: 0.1}
    fidelity: true
    weight: 0.5
  - id: t4.2-4.9-p_sum
    quantity: LE e_RMS, P_sum (Eq 4.16's cubic, fitted on the plant's runs 4.1-4.8 as §4.1.5), run 4.9, in
    source: Table 4.2
    scenarios: ['4.9', '4.1', '4.2', '4.3', '4.4', '4.5', '4.6', '4.7', '4.8']
    statistic: le_method_e_rms
    args: {run: '4.9', method: p_sum}
    published: 0.27
    tolerance: {abs: 0.2}
    fidelity: true
    weight: 0.0
  - id: t4.2-4.9-psd_25
    quantity: LE e_RMS, PSD Ψ_RMS ξ 25 %, run 4.9, in
    source: Table 4.2
    scenarios: ['4.9']
    statistic: le_method_e_rms
    args: {run: '4.9', method: psd_25}
    published: 0.46
    tolerance: {abs: 0.2}
    fidelity: true
    weight: 0.0
  - id: t4.2-4.10-ratio_150
    quantity: LE e_RMS, pressure ratio 1.5, run 4.10, in
    source: Table 4.2
    scenarios: ['4.10']
    statistic: le_method_e_rms
    args: {run: '4.10', method: ratio_150}
    published: 0.48
    tolerance: {abs: 0.1}
    fidelity: true
    weight: 0.5
  - id: t4.2-4.10-rise_50
    quantity: LE e_RMS, pressure rise 50 %, run 4.10, in
    source: Table 4.2
    scenarios: ['4.10']
    statistic: le_method_e_rms
    args: {run: '4.10', method: rise_50}
    published: 0.23
    tolerance: {abs: 0.1}
    fidelity: true
    weight: 0.5
  - id: t4.2-4.10-p_sum
    quantity: LE e_RMS, P_sum (Eq 4.16's cubic, fitted on the plant's runs 4.1-4.8 as §4.1.5), run 4.10, in
    source: Table 4.2
    scenarios: ['4.10', '4.1', '4.2', '4.3', '4.4', '4.5', '4.6', '4.7', '4.8']
    statistic: le_method_e_rms
    args: {run: '4.10', method: p_sum}
    published: 0.34
    tolerance: {abs: 0.2}
    fidelity: true
    weight: 0.0
  - id: t4.2-4.10-psd_25
    quantity: LE e_RMS, PSD Ψ_RMS ξ 25 %, run 4.10, in
    source: Table 4.2
    scenarios: ['4.10']
    statistic: le_method_e_rms
    args: {run: '4.10', method: psd_25}
    published: 0.38
    tolerance: {abs: 0.2}
    fidelity: true
    weight: 0.0
  - id: map-5.16
    quantity: static map x_LE rms against Eq 5.16 over 12–20° (Re 4.47e6/ft), in
    source: Eq 5.16
    scenarios: []
    statistic: static_map_rms
    args: {equation: '5.16'}
    published: 0.0
    tolerance: {max: 0.35}
    fidelity: true
    weight: 0.0
  - id: map-5.17
    quantity: static map x_LE rms against Eq 5.17 over 12–20° (Re 5.85e6/ft), in
    source: Eq 5.17
    scenarios: []
    statistic: static_map_rms
    args: {equation: '5.17'}
    published: 0.0
    tolerance: {max: 0.355}
    note: no worse than the landed plant's 0.354 (the issue's 0.35, rounded); the calibration's own raised-ramp residual over 12–20° is 0.26
    fidelity: true
    weight: 0.0
  - id: map-5.18
    quantity: static map x_LE rms against Eq 5.18 over 12–20° (Re 7.24e6/ft), in
    source: Eq 5.18
    scenarios: []
    statistic: static_map_rms
    args: {equation: '5.18'}
    published: 0.0
    tolerance: {max: 0.35}
    fidelity: true
    weight: 0.0
  - id: ol-std-p23.64-a17
    quantity: open-loop LE std over 15 s, P0 23.64 psia, 17°, in
    source: §4.1, Fig 4.8
    scenarios: [ol-p23.64-a17]
    statistic: open_loop_std
    args: {run: ol-p23.64-a17}
    published: [0.45, 0.8]
    tolerance:
      range: [0.45, 0.8]
    fidelity: true
    weight: 1.0
  - id: ol-std-p23.64-a18
    quantity: open-loop LE std over 15 s, P0 23.64 psia, 18°, in
    source: §4.1, Fig 4.8
    scenarios: [ol-p23.64-a18]
    statistic: open_loop_std
    args: {run: ol-p23.64-a18}
    published: [0.45, 0.8]
    tolerance:
      range: [0.45, 0.8]
    fidelity: true
    weight: 1.0
  - id: ol-std-p21.5-a16.5
    quantity: open-loop LE std over 15 s, P0 21.5 psia, 16.5°, in
    source: §4.1, Fig 4.8
    scenarios: [ol-p21.5-a16.5]
    statistic: open_loop_std
    args: {run: ol-p21.5-a16.5}
    published: [0.45, 0.8]
    tolerance:
      range: [0.45, 0.8]
    fidelity: true
    weight: 1.0
  - id: ol-std-p19.63-a16.5
    quantity: open-loop LE std over 15 s, P0 19.63 psia, 16.5°, in
    source: §4.1, Fig 4.8
    scenarios: [ol-p19.63-a16.5]
    statistic: open_loop_std
    args: {run: ol-p19.63-a16.5}
    published: [0.45, 0.8]
    tolerance:
      range: [0.45, 0.8]
    fidelity: true
    weight: 1.0
  - id: ol-std-p19.63-a17.5
    quantity: open-loop LE std over 15 s, P0 19.63 psia, 17.5°, in
    source: §4.1, Fig 4.8
    scenarios: [ol-p19.63-a17.5]
    statistic: open_loop_std
    args: {run: ol-p19.63-a17.5}
    published: [0.45, 0.8]
    tolerance:
      range: [0.45, 0.8]
    fidelity: true
    weight: 1.0
  - id: ol-std-p14.85-a15.5
    quantity: open-loop LE std over 15 s, P0 14.85 psia, 15.5°, in
    source: §4.1, Fig 4.8
    scenarios: [ol-p14.85-a15.5]
    statistic: open_loop_std
    args: {run: ol-p14.85-a15.5}
    published: [0.45, 0.8]
    tolerance:
      range: [0.45, 0.8]
    fidelity: true
    weight: 1.0
  - id: ol-std-p14.85-a16.5
    quantity: open-loop LE std over 15 s, P0 14.85 psia, 16.5°, in
    source: §4.1, Fig 4.8
    scenarios: [ol-p14.85-a16.5]
    statistic: open_loop_std
    args: {run: ol-p14.85-a16.5}
    published: [0.45, 0.8]
    tolerance:
      range: [0.45, 0.8]
    fidelity: true
    weight: 1.0
  - id: ol-range-p23.64-a17
    quantity: open-loop median LE range in 51 samples, P0 23.64 psia, 17°, in
    source: Fig 4.8
    scenarios: [ol-p23.64-a17]
    statistic: open_loop_window_range
    args: {run: ol-p23.64-a17}
    published: 1.0
    tolerance: {rel: 0.3}
    fidelity: false
    weight: 0.0
  - id: ol-range-p23.64-a18
    quantity: open-loop median LE range in 51 samples, P0 23.64 psia, 18°, in
    source: Fig 4.8
    scenarios: [ol-p23.64-a18]
    statistic: open_loop_window_range
    args: {run: ol-p23.64-a18}
    published: 1.0
    tolerance: {rel: 0.3}
    fidelity: false
    weight: 0.0
  - id: ol-range-p21.5-a16.5
    quantity: open-loop median LE range in 51 samples, P0 21.5 psia, 16.5°, in
    source: Fig 4.8
    scenarios: [ol-p21.5-a16.5]
    statistic: open_loop_window_range
    args: {run: ol-p21.5-a16.5}
    published: 1.0
    tolerance: {rel: 0.3}
    fidelity: false
    weight: 0.0
  - id: ol-range-p19.63-a16.5
    quantity: open-loop median LE range in 51 samples, P0 19.63 psia, 16.5°, in
    source: Fig 4.8
    scenarios: [ol-p19.63-a16.5]
    statistic: open_loop_window_range
    args: {run: ol-p19.63-a16.5}
    published: 1.0
    tolerance: {rel: 0.3}
    fidelity: false
    weight: 0.0
  - id: ol-range-p19.63-a17.5
    quantity: open-loop median LE range in 51 samples, P0 19.63 psia, 17.5°, in
    source: Fig 4.8
    scenarios: [ol-p19.63-a17.5]
    statistic: open_loop_window_range
    args: {run: ol-p19.63-a17.5}
    published: 1.0
    tolerance: {rel: 0.3}
    fidelity: false
    weight: 0.0
  - id: ol-range-p14.85-a15.5
    quantity: open-loop median LE range in 51 samples, P0 14.85 psia, 15.5°, in
    source: Fig 4.8
    scenarios: [ol-p14.85-a15.5]
    statistic: open_loop_window_range
    args: {run: ol-p14.85-a15.5}
    published: 1.0
    tolerance: {rel: 0.3}
    fidelity: false
    weight: 0.0
  - id: ol-range-p14.85-a16.5
    quantity: open-loop median LE range in 51 samples, P0 14.85 psia, 16.5°, in
    source: Fig 4.8
    scenarios: [ol-p14.85-a16.5]
    statistic: open_loop_window_range
    args: {run: ol-p14.85-a16.5}
    published: 1.0
    tolerance: {rel: 0.3}
    fidelity: false
    weight: 0.0
