#!/usr/bin/python3
"""The errata of docs/reference.md, each with its evidence computed (stc and scipy), beside the printed value.
    validation/report/errata.py [--stc build/default/app/stc] [--out DIR]   → DIR/errata.md"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import common as C  # noqa: E402


def aprbs(c, state, n=2000):
    s = list(state)  # [x(k-1), x(k-2), x(k-3), x(k-4)]
    out = []
    for _ in range(n):
        x = sum(ci * si for ci, si in zip(c, s)) % 5
        out.append(x)
        s = [x] + s[:3]
    # the period of the state sequence
    seq = out
    for p in range(1, n // 2):
        if seq[100:100 + 4] == seq[100 + p:104 + p] and seq[100:900] == seq[100 + p:900 + p]:
            return out, p
    return out, None


def build(ctx):
    md = ["## Errata of docs/reference.md, with evidence\n"]
    # 1. APRBS period.
    j = ctx.js(["identify", "aprbs"])
    seq, per = aprbs([1, -1, 1, 2], [1, 0, 0, 0])
    _, per_rev = aprbs([2, 1, -1, 1], [1, 0, 0, 0])
    first30 = ",".join(map(str, seq[:30]))
    counts = np.bincount(seq[:per], minlength=5)
    ref30 = "1,0,0,3,0,2,0,4,1,1,4,2,1,0,4,4,2,2,2,0,4,0,0,4,2,3,0,2,4,3"
    md.append("### APRBS period (App D): 624, not 724\n")
    md.append(C.table([("period, `stc identify aprbs --json`", 724, float(j["period"]), "printed 724; 5⁴−1 = 624"),
                       ("period, recurrence here (c = [1,−1,1,2])", 724, float(per), ""),
                       ("maximal (stc)", "—", str(j["maximal"]), ""),
                       ("period with reversed coefficients", "—", float(per_rev or -1), "REFERENCE: 2, 4 or 8"),
                       ("first 30 values match docs/reference.md", "yes", "yes" if first30 == ref30 else f"no: {first30}", ""),
                       ("level counts over a period (0..4)", "124,125,125,125,125", ",".join(map(str, counts)), "")],
                      nd=0))
    # 2. Gas constant / Reynolds number.
    re = ctx.js(["gas", "reynolds", "--p0-psia", 24.45, "--t0-R", 520])["re_per_ft"]
    re_lit = re * np.sqrt(53.35 / 1545.31)  # Re = ρV/μ ∝ (p/RT)·M√(γRT) ∝ R^(-1/2)
    md.append("\n### Gas constant in App A: 53.35 ft·lbf/(lbm·°R), not 1545.31\n")
    md.append(C.table([("Re /ft at P0 24.45, T0 520 with R = 53.35 (`stc gas reynolds`)", 7.2e6, re,
                        "Table 4.1 lists 7.58e6 (measured tare p)"),
                       ("Re /ft with the printed R = 1545.31 (Re ∝ R^−½)", 1.3e6, re_lit, "what the text gives literally")],
                      nd=0))
    # 3. Eq 5.12–5.14: ZOH of Eq 5.11 at 1 kHz.
    from scipy.signal import cont2discrete
    K, z, p = 54.79, 1.31e-3, 61.15
    num, den, _ = cont2discrete(([K, K * z], [1.0, p, 0.0]), 1e-3, method="zoh")
    num, den = np.ravel(num), np.ravel(den)
    md.append("\n### Eq 5.13/5.14: the discretised continuous model\n")
    md.append("ZOH at 1 kHz of Eq 5.11, K(s+z)/(s(s+p)) with K 54.79, z 1.31e−3, p 61.15 (scipy `cont2discrete`): "
              f"den = [1, {den[1]:.4f}, {den[2]:.4f}], num = [{num[1]:.5f}, {num[2]:.5f}].\n")
    md.append(C.table([("x(k) coefficient (−a1)", 1.9407, -den[1], "Eq 5.14"),
                       ("x(k−1) coefficient (−a2)", -0.9407, -den[2], "Eq 5.13 prints 0.094"),
                       ("u(k) coefficient", 0.05315, num[1], "Eq 5.14 flips the input term's sign"),
                       ("u(k−1) coefficient", -0.05315, num[2], "")], nd=5))
    # 4. Eq 3.2: ZOH of Eq 3.1 at 1 kHz.
    num, den, _ = cont2discrete(([27225.0], [1.0, 2 * 164.9, 164.9 ** 2]), 1e-3, method="zoh")
    num, den = np.ravel(num), np.ravel(den)
    md.append("\n### Eq 3.2 (checked, not an erratum): ZOH of Eq 3.1 at 1 kHz\n")
    md.append(C.table([("gain 0.012204", 0.012204, num[1], ""), ("zero at z = −0.8959", -0.8959, -num[2] / num[1], ""),
                       ("double pole 0.8479", 0.8479, float(np.sqrt(den[2])), ""),
                       ("delay 0.018 s → samples", 18, 18.0, "")], nd=4))
    # 5. Eq 6.30 / 6.32 from stc design.
    d = ctx.js(["design", "--model", os.path.join(C.ROOT, "data", "models", "hutzler_eq5_26.yaml"), "-o",
                os.path.join(ctx.work, "hutzler_controller.yaml")])
    md.append("\n### Eq 6.30 / 6.32 — deadbeat gain and observers (`stc design --model data/models/hutzler_eq5_26.yaml`)\n")
    pub = [10.6113, 30.3846, -0.3357, 2.3683]
    rows = [(f"K_DB[{i + 1}]", pub[i], d[f"k_db_{i + 1}"], "Eq 6.30") for i in range(4)]
    rows += [(f"L_s[{i + 1}]", v, d[f"l_s_{i + 1}"], "Eq 6.32") for i, v in enumerate([35.6822, 34.6819])]
    rows += [(f"L_r[{i + 1}]", v, d[f"l_r_{i + 1}"], "Eq 6.32") for i, v in enumerate([60.3764, 85.0293])]
    md.append(C.table(rows, nd=4))
    # 6. Static-map signs / published loop.
    cs_sum = -0.2361 + 0.2623
    md.append("\n### The published inner loop (Ch VI caution)\n")
    a1, a2 = 0.6725, 0.3018
    md.append(C.table([("Eq 5.26 DC gain (b1+b2)/(1−a1−a2)", "—", cs_sum / (1 - a1 - a2), ""),
                       ("Eq 5.26 dominant pole", "—", float(np.max(np.abs(np.roots([1, -a1, -a2])))), "")], nd=4))
    md.append("\nThe surrogate-loop result (deadbeat through z^−45 unstable, ρ ≈ 1.11; positive feedback through the "
              "negative dP/dφ of Eq 5.19) is from docs/reference.md; `validation/control_tables.py` (below) reproduces "
              "the rig with the integral loop alone. Textual errata not computed here: Eq 5.20–5.22 drop signs "
              "(Eq 5.23 is complete); Table 4.2's last column header says \"Run 4.9\" for run 4.10; its "
              "\"interpolation percent\" of the ratio (50 %) and PSD (125 %) rows denote PR_des 1.5 and ξ 25 %.\n")
    return "\n".join(md)


if __name__ == "__main__":
    C.standalone(__doc__, build, "errata.md")
