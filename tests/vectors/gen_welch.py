#!/usr/bin/python3
"""Reference vectors for controller/measure/welch: scipy.signal.welch with MATLAB pwelch's defaults, as
App H.4 calls it (pwelch(x, [], [], [], fs, 'onesided')): for an N-sample record, segments of L = fix(N/4.5)
with a symmetric Hamming window (MATLAB's hamming(L); scipy's default 'hamming' is the periodic one), noverlap =
fix(L/2), nfft = max(256, 2^nextpow2(L)), no detrending (scipy's default removes the mean; pwelch does not),
one-sided density. The layout is computed here independently of the C++ and written into each file's header.

Each case writes welch_<name>_x.csv (the record, one value a line, 17 significant digits) and
welch_<name>_psd.csv (header comments with the parameters; then "f_hz,psd" rows).
Regenerate: /usr/bin/python3 tests/vectors/gen_welch.py   (writes next to this script; deterministic)"""
import math
import os

import numpy as np
import scipy
import scipy.signal as sig

HERE = os.path.dirname(os.path.abspath(__file__))


def matlab_layout(n):
    L = int(math.floor(n / 4.5))
    nover = int(math.floor(L / 2))
    k = (n - nover) // (L - nover)
    nfft = max(256, 2 ** int(math.ceil(math.log2(L))))
    return L, nover, k, nfft


def case(name, x, fs):
    n = len(x)
    L, nover, k, nfft = matlab_layout(n)
    w = sig.windows.hamming(L, sym=True)
    f, p = sig.welch(x, fs=fs, window=w, nperseg=L, noverlap=nover, nfft=nfft, detrend=False,
                     return_onesided=True, scaling="density", average="mean")
    with open(os.path.join(HERE, f"welch_{name}_x.csv"), "w") as fh:
        fh.write("".join(f"{v:.17g}\n" for v in x))
    with open(os.path.join(HERE, f"welch_{name}_psd.csv"), "w") as fh:
        fh.write(f"# scipy {scipy.__version__} signal.welch, MATLAB pwelch defaults\n")
        fh.write(f"# n={n} fs_hz={fs:.17g} segment={L} overlap={nover} segments={k} nfft={nfft} "
                 f"bins={len(p)} psd_rms={np.sqrt(np.mean(p ** 2)):.17g}\n")
        fh.write("f_hz,psd\n")
        fh.write("".join(f"{a:.17g},{b:.17g}\n" for a, b in zip(f, p)))


rng = np.random.default_rng(20110401)
t = np.arange(512) / 10000.0
# A station downstream of the LE at 10 kHz: a mean well above the tare, a tone and broadband noise.
case("n512_fs10000", 12.0 + 0.4 * np.sin(2 * np.pi * 1230.0 * t) + 0.3 * rng.standard_normal(512), 10000.0)
# The same length at the loop's 1 kHz, a tare-like mean with coloured noise (no mean removal: DC dominates).
e = rng.standard_normal(512)
case("n512_fs1000", 4.1 + 0.05 * sig.lfilter([1.0], [1.0, -0.9], e), 1000.0)
# Another record length: L = 455, nfft = 512, and the flooring leaves 7 segments and 227 unused samples.
case("n2050_fs1000", 1.0 + rng.standard_normal(2050), 1000.0)
