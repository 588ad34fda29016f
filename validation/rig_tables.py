"""The rig's tables the validation scripts share (the C++ holds the same in sim/transducers/): Table G.1's
calibration (pressure = slope × volts + intercept, channels 1–15) and the 14 station positions (docs/reference.md)."""
import numpy as np

SLOPE = [4.7394, 4.9021, 5.7951, 4.3487, 6.2412, 5.1196, 3.5097, 3.7868, 3.8929, 4.2829, 3.5510, 6.3234, 4.6602,
         5.2613, 5.6273]
ICPT = [0.0676, -1.1905, 1.9487, 1.2576, -0.7847, -0.6420, -0.3441, -0.3241, 0.9003, 0.2102, 0.1951, 2.7777,
        0.7994, 1.9285, -1.2128]
X_IN = np.array([2.566 + 1.188 * i for i in range(14)])


def station_psia(volts):
    """The 14 stations' pressures from the DAQ's volts (rows × ≥ 14 channels), as the rig's LabVIEW did."""
    return np.column_stack([SLOPE[i] * volts[:, i] + ICPT[i] for i in range(14)])
