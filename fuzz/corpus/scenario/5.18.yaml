# Run 5.18 (Table 5.1). APRBS for identification (App D); 1 kHz.
# Generated once from the dissertation's tables; edit freely (stc run --schema lists every key).
# APRBS levels 1 deg below App D's 16-20: at this P0 the plant's LE reaches the entry (x_LE 2.5 in) at
# 19.9 deg (stc plant static-map), so 20 deg unstarts it.
name: run-5.18
family: "5.18"
description: "APRBS 15-19 deg, Table 5.1"
seed: 518
duration_s: 14.0
operating_point: {p0_psia: 19.27, t0_R: 512}
run_sequence: {tare_s: 2.0, tare_deg: 0}
ramp_program:
  type: aprbs
  levels_deg: [15, 16, 17, 18, 19]
  hold_s: 0.1
measurement: {method: rise_50}
