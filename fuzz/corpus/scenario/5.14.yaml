# Run 5.14 (Table 5.1). APRBS for identification (App D); 1 kHz.
# Generated once from the dissertation's tables; edit freely (stc run --schema lists every key).
name: run-5.14
family: "5.14"
description: "APRBS 16-20 deg, Table 5.1"
seed: 514
duration_s: 14.0
operating_point: {p0_psia: 23.41, t0_R: 512}
run_sequence: {tare_s: 2.0, tare_deg: 0}
ramp_program:
  type: aprbs
  levels_deg: [16, 17, 18, 19, 20]
  hold_s: 0.1
measurement: {method: rise_50}
