# The rig file of stc-rig (comedi backend): NI PXI-6259 (ni_pcimio) — 14 transducers, P0, T0 and the ramp
# feedback on AI 0-16 (±10 V, differential), the ramp command on AO 0 (0.4 V/deg: 25 deg = 10 V).
# Calibration: Table G.1 (slope psia/V, intercept psia) for channels 0-14; T0 and phi conditioners.
device: /dev/comedi0
sample_rate_hz: 1000
analog_input:
  subdevice: -1      # the first analog-input subdevice
  aref: diff
  channels:
    - {channel: 0, range: 0, slope: 4.7394, intercept: 0.0676}
    - {channel: 1, range: 0, slope: 4.9021, intercept: -1.1905}
    - {channel: 2, range: 0, slope: 5.7951, intercept: 1.9487}
    - {channel: 3, range: 0, slope: 4.3487, intercept: 1.2576}
    - {channel: 4, range: 0, slope: 6.2412, intercept: -0.7847}
    - {channel: 5, range: 0, slope: 5.1196, intercept: -0.6420}
    - {channel: 6, range: 0, slope: 3.5097, intercept: -0.3441}
    - {channel: 7, range: 0, slope: 3.7868, intercept: -0.3241}
    - {channel: 8, range: 0, slope: 3.8929, intercept: 0.9003}
    - {channel: 9, range: 0, slope: 4.2829, intercept: 0.2102}
    - {channel: 10, range: 0, slope: 3.5510, intercept: 0.1951}
    - {channel: 11, range: 0, slope: 6.3234, intercept: 2.7777}
    - {channel: 12, range: 0, slope: 4.6602, intercept: 0.7994}
    - {channel: 13, range: 0, slope: 5.2613, intercept: 1.9285}
    - {channel: 14, range: 0, slope: 5.6273, intercept: -1.2128}
    - {channel: 15, range: 0, slope: 100.0, intercept: 459.67}
    - {channel: 16, range: 0, slope: 3.0, intercept: 0.0}
analog_output:
  subdevice: -1
  channel: 0
  range: 0
  volts_per_deg: 0.4
  volts_at_zero_deg: 0.0
