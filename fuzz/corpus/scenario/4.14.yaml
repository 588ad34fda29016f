# Run 4.14 (Table 4.1). Five-level APRBS (App D: c = [1, -1, 1, 2], 0.1 s per level) after the tare; 10 kHz.
# Generated once from the dissertation's tables; edit freely (stc run --schema lists every key).
# APRBS levels 2 deg below App D's 16-20: at this P0 the plant's LE reaches the entry (x_LE 2.5 in) at
# 19.3 deg (stc plant static-map), so 20 deg unstarts it.
name: run-4.14
family: "4.14"
description: "APRBS 14-18 deg at 10 kHz, Table 4.1"
seed: 414
duration_s: 12.0
sample_rate_hz: 10000
operating_point: {p0_psia: 15.84, t0_R: 530}
run_sequence: {tare_s: 2.0, tare_deg: 0}
ramp_program:
  type: aprbs
  levels_deg: [14, 15, 16, 17, 18]
  hold_s: 0.1
measurement: {method: rise_50}
