#!/usr/bin/python3
"""Ch V on the simulated plant: Tables 5.2, 5.3, (5.4 summary), 5.5–5.11 with `stc identify`, each beside the
dissertation's numbers.
    validation/report/ch5_tables.py [--stc build/default/app/stc] [--out DIR]
Runs scenarios/library/4.10–4.14 and 5.9–5.23, decimates each log to 1 kHz (the LabVIEW loop's rate) into a CSV
(t_s, phi_meas, p_bp, p_bp_over_p0, x_meas = the rise-50 % estimate, x_true), fits with
`stc identify --data CSV --input ... --output x_meas`, and computes the real-time one-step predictions from the
model's terms against the plant's LE at 500 frames/s (the shadowgraph stand-in). Writes DIR/ch5_tables.md."""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import common as C  # noqa: E402

TABLE_5_2 = [  # (label, zero, pole, K, bias, e_rms)
    ("K/(s+p)", None, 55.89, 56.1, 0.18, 2.69),
    ("K(s+z)/(s+p)", 774.0, 51.67, 0.067, 0.19, 2.38),
    ("K(s+z)/(s(s+p))", 1.31e-3, 61.15, 54.79, 1.19, 0.55),
]
TABLE_5_3 = np.array([[0.56, 0.52, 0.52, 0.54, 0.55], [0.56, 0.52, 0.53, 0.54, 0.56], [0.62, 0.57, 0.55, 0.57, 0.58],
                      [0.61, 0.56, 0.55, 0.55, 0.56], [0.64, 0.59, 0.58, 0.58, 0.58]])
TABLE_5_5 = {"continuous": 0.420, "ARX": 0.338, "NARX": 0.309}
TABLE_5_6 = {"4.12": 0.438, "4.13": 0.577, "4.14": 0.338}
TABLE_5_7 = {"4.12": 0.308, "4.13": 0.389, "4.14": 0.380}
TABLE_5_8 = {"5.21": 0.485, "5.22": 0.564, "5.23": 0.347}
TABLE_5_9 = {"5.21": 0.317, "5.22": 0.310, "5.23": 0.330}
TABLE_5_10 = {"5.12": 0.8263, "5.20": 0.7874, "5.16": 0.7543}
TABLE_5_11 = {"5.21": 0.3076, "5.22": 0.2521, "5.23": 0.2529}
# Estimation runs by Re band (Table 5.1): low 4.49e6, mid 5.85e6, high 7.1e6.
EST = {"low": ["5.9", "5.10", "5.11"], "mid": ["5.17", "5.18", "5.19"], "high": ["5.13", "5.14", "5.15"]}
VAL_BAND = {"4.12": ("high", ["4.10"]), "4.13": ("mid", EST["mid"]), "4.14": ("low", EST["low"]),
            "5.21": "low", "5.22": "mid", "5.23": "high", "5.12": "low", "5.20": "mid", "5.16": "high"}


def sweep_p_bp(ctx):
    """Tables 5.2–5.4: `stc identify --sweep` of the P_BP models estimated on 4.10 and simulated on 4.11."""
    ctx.run(["4.10", "4.11"])
    return ctx.memoized("sweep_p_bp", lambda: ctx.identify([ctx.csv("4.10")[0]], "p_bp",
                                                           validate=[ctx.csv("4.11")[0]], sweep=True))


def arx_grid(sw):
    """Table 5.3's 5 × 5 grid of ARX simulation e_RMS (n_a rows, n_b columns) from a sweep."""
    grid = np.full((5, 5), np.nan)
    for o in sw["arx_orders"]:
        grid[o["na"] - 1, o["nb"] - 1] = o["sim_rms"]
    return grid


def phi_free_run(ctx, run):
    """Table 5.10: the φ_Meas Hammerstein ARX from the run's Re band's estimation runs, simulated free on RUN."""
    est = EST[VAL_BAND[run]]
    ctx.run(est + [run])
    return ctx.memoized(("phi_free_run", run), lambda: ctx.identify([ctx.csv(e)[0] for e in est], "phi_meas",
                                                                    validate=[ctx.csv(run)[0]]))


def onestep_rms(model, d, inp):
    k, pred = C.one_step(model, d[inp], d["x_meas"])
    return C.e_rms_frames(d["t_s"], k, pred, d["x_true"])


def onestep_vs_meas(model, d, inp):
    k, pred = C.one_step(model, d[inp], d["x_meas"])
    e = pred - d["x_meas"][k]
    return float(np.sqrt(np.mean(e ** 2)))


def cont_onestep(cm, d, inp, model):
    """Table 5.5's discretised continuous model, one step (Eq 5.14 form): ZOH of K(s+z)/(s(s+p)) at 1 kHz."""
    from scipy.signal import cont2discrete
    K, p, z = cm["gain"], cm["pole_per_s"], cm["zero_per_s"]
    num, den, _ = cont2discrete(([K, K * z], [1.0, p, 0.0]), 1e-3, method="zoh")
    b = np.ravel(num)[1:]
    a = np.ravel(den)
    u = C.static_eval(model, d[inp])
    y = d["x_meas"]
    k = np.arange(3, len(y))
    pred = -a[1] * y[k - 1] - a[2] * y[k - 2] + b[0] * u[k - 1] + b[1] * u[k - 2]
    e = pred - y[k]
    return float(np.sqrt(np.mean(e ** 2)))


def plot_onestep(ctx, rows, png, title):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axs = plt.subplots(len(rows), 1, figsize=(9, 2.3 * len(rows)), sharex=False)
    for ax, (name, model, d, inp) in zip(np.atleast_1d(axs), rows):
        k, pred = C.one_step(model, d[inp], d["x_meas"])
        t = d["t_s"][k]
        ax.plot(t, d["x_true"][k], "k", lw=1, label="truth (optical)")
        ax.plot(t, pred, lw=0.6, label="one-step x_Model")
        ax.set_ylabel("x, in")
        ax.set_title(name, fontsize=9)
        ax.set_xlim(t[0], min(t[-1], t[0] + 4))
        ax.legend(fontsize=7)
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(os.path.join(ctx.out, png), dpi=110)
    plt.close(fig)


def build(ctx):
    fams = ["4.10", "4.11", "4.12", "4.13", "4.14"] + [f"5.{i}" for i in range(9, 24)]
    ctx.run(fams)
    csv, dat = {}, {}
    for f in fams:
        csv[f], dat[f] = ctx.csv(f)
    md = ["## Ch V — system identification\n",
          "Each log is decimated to 1 kHz. Its x_Meas is the run's logged rise-50 % estimate (`control/x_meas_in`). "
          "Fits use `stc identify --data CSV ... --input p_bp|p_bp_over_p0|phi_meas --output x_meas` "
          "(ARX(2,2,1) = Eq 5.9's n_a = n_b = 2). \"One-step\" (real time) is computed here from the model's terms "
          "and the measured lags, and scored against the plant's LE at 500 frames/s, as Tables 5.6–5.11 compare "
          "x_Model(k+1) with x_Optic. e_RMS in inches.\n"]

    # Tables 5.2–5.4: P_BP model estimated on 4.10, validated on 4.11 (simulation), --sweep.
    sw = sweep_p_bp(ctx)
    md.append("### Table 5.2 — continuous models (P_BP → x, estimated on 4.10, simulated on 4.11)\n")
    rows = []
    for (lab, z, p, K, bias, e), cm in zip(TABLE_5_2, sw["continuous"]):
        rows += [(f"{lab}: pole, 1/s", p, cm["pole_per_s"]), (f"{lab}: zero, 1/s", z if z is not None else "N/A",
                                                             cm["zero_per_s"]),
                 (f"{lab}: K", K, cm["gain"]), (f"{lab}: bias, in", bias, cm["bias"]),
                 (f"{lab}: e_RMS, in", e, cm["e_rms"])]
    md.append(C.table(rows, nd=3))
    md.append("\n### Table 5.3 — ARX simulation e_RMS on 4.11, n_a × n_b\n")
    grid = arx_grid(sw)
    hdr = "| n_a \\ n_b | " + " | ".join(f"{j} (diss. / ours)" for j in range(1, 6)) + " |\n|" + "---|" * 6 + "\n"
    body = "".join(f"| {i + 1} | " + " | ".join(f"{TABLE_5_3[i, j]:.2f} / {grid[i, j]:.2f}" for j in range(5))
                   + " |\n" for i in range(5))
    md.append(hdr + body)
    md.append(C.table([("range over the 25 orders, min", TABLE_5_3.min(), np.nanmin(grid)),
                       ("range over the 25 orders, max", TABLE_5_3.max(), np.nanmax(grid)),
                       ("n_a = n_b = 2 (chosen)", TABLE_5_3[1, 1], grid[1, 1])]))
    n43 = sw["narx_structures"][42]
    sims = [s["sim_rms"] for s in sw["narx_structures"]]
    md.append("\n### Table 5.4 (summary) — 54 NARX structures, simulation e_RMS on 4.11\n")
    md.append(C.table([("model 43 (chosen), in", "≈0.5 (Table 5.4)", n43["sim_rms"]),
                       ("best of 54, in", "—", float(np.min(sims))), ("worst of 54, in", "—", float(np.max(sims)))]))
    md.append("\nTable 5.4's 54 rows are not transcribed in docs/reference.md, so only the chosen model is compared.\n")

    # Table 5.5: one-step on 4.12 of the 4.10 models vs x_Meas.
    arx = ctx.identify([csv["4.10"]], "p_bp", validate=[csv["4.12"]], sweep=True)
    narx_terms = arx["narx_structures"][42]
    cont = cont_onestep(arx["continuous"][2], dat["4.12"], "p_bp", arx)
    md.append("\n### Table 5.5 — one-step on run 4.12 vs x_Meas (models from 4.10)\n")
    md.append(C.table([("discretised continuous (model 3, ZOH 1 kHz)", TABLE_5_5["continuous"], cont),
                       ("ARX(2,2)", TABLE_5_5["ARX"], onestep_vs_meas(arx, dat["4.12"], "p_bp")),
                       ("NARX model 43", TABLE_5_5["NARX"], narx_terms["one_step_rms"])], nd=3))
    md.append("\n(`stc identify`'s own `validation_one_step_e_rms` for the ARX: "
              f"{arx['validation_one_step_e_rms']:.3f} in.)\n")

    # Table 5.6 / 5.7: P_BP (Re-matched) and P_BP/P0 (one model, all Re) one-step vs optical on 4.12–4.14.
    rows6, rows7, plots = [], [], []
    allre = ctx.identify([csv["4.10"], csv["5.17"], csv["5.9"]], "p_bp_over_p0")
    for run in ("4.12", "4.13", "4.14"):
        band, est = VAL_BAND[run]
        m = ctx.identify([csv[e] for e in est], "p_bp")
        e6, b6 = onestep_rms(m, dat[run], "p_bp")
        e7, b7 = onestep_rms(allre, dat[run], "p_bp_over_p0")
        rows6.append((f"run {run} (model from {', '.join(est)})", TABLE_5_6[run], e6, f"bias {b6:+.2f}"))
        rows7.append((f"run {run}", TABLE_5_7[run], e7, f"bias {b7:+.2f}"))
        if run == "4.12":
            plots.append((f"run {run}, P_BP ARX", m, dat[run], "p_bp"))
    md.append("\n### Table 5.6 — P_BP Hammerstein, one-step vs optical (Re-matched models)\n")
    md.append(C.table(rows6, nd=3))
    md.append("\n### Table 5.7 — P_BP/P0 Hammerstein (one model from 4.10 + 5.17 + 5.9), one-step vs optical\n")
    md.append(C.table(rows7, nd=3))

    # Tables 5.8 / 5.9: half / full array x_Meas; model per Re band, one-step vs optical on 5.21–5.23.
    rows8, rows9 = [], []
    for run in ("5.21", "5.22", "5.23"):
        band = VAL_BAND[run]
        for stations, rows, ref in (("odd", rows8, TABLE_5_8), ("all", rows9, TABLE_5_9)):
            est = [ctx.csv(e, "measure", stations)[0] for e in EST[band]]
            m = ctx.identify(est, "p_bp")
            _, dv = ctx.csv(run, "measure", stations)
            e, b = onestep_rms(m, dv, "p_bp")
            rows.append((f"run {run} (model from {', '.join(EST[band])})", ref[run], e, f"bias {b:+.2f}"))
    md.append("\n### Table 5.8 — ARX, every other transducer (95 % D), one-step vs optical\n")
    md.append(C.table(rows8, nd=3))
    md.append("\n### Table 5.9 — ARX, all transducers (47.6 % D), one-step vs optical\n")
    md.append(C.table(rows9, nd=3))

    # Tables 5.10 / 5.11: ramp input.
    rows10, rows11 = [], []
    for run in ("5.12", "5.20", "5.16"):
        m = phi_free_run(ctx, run)
        rows10.append((f"run {run} (model from {', '.join(EST[VAL_BAND[run]])})", TABLE_5_10[run],
                       m["validation_simulation_e_rms"], f"bias {m['validation_simulation_bias']:+.2f}"))
    for run in ("5.21", "5.22", "5.23"):
        m = ctx.identify([csv[e] for e in EST[VAL_BAND[run]]], "phi_meas")
        e, b = onestep_rms(m, dat[run], "phi_meas")
        rows11.append((f"run {run}", TABLE_5_11[run], e, f"bias {b:+.2f}"))
        if run == "5.23":
            plots.append((f"run {run}, φ ARX", m, dat[run], "phi_meas"))
    md.append("\n### Table 5.10 — φ_Meas Hammerstein, free-run simulation vs x_Meas\n")
    md.append(C.table(rows10, nd=3))
    md.append("\n### Table 5.11 — φ_Meas Hammerstein, one-step vs optical\n")
    md.append(C.table(rows11, nd=3))
    plot_onestep(ctx, plots, "ch5_onestep.png", "one-step predictions vs the plant's LE")
    md.append("\n![one-step predictions](ch5_onestep.png)\n")
    unst = {f: int(np.max(dat[f]["unstarted"])) for f in fams}
    lows = {f: (float(np.min(dat[f]["x_true"])), float(np.max(dat[f]["x_true"]))) for f in fams}
    md.append("\nLE range of the runs (truth, in) and unstarts: " + ", ".join(
        f"{f}: {lo:.1f}–{hi:.1f}{' UNSTART' if unst[f] else ''}" for f, (lo, hi) in lows.items()) + ".\n")
    return "\n".join(md), sw


if __name__ == "__main__":
    C.standalone(__doc__, build, "ch5_tables.md")
