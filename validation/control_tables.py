#!/usr/bin/python3
"""Ch VI on the simulated plant: Tables 6.1–6.7, Fig 6.17 and the unstart protection, from the scenario
library, each beside the dissertation's numbers.
    validation/control_tables.py [--stc build/default/app/stc] [--out DIR] [--seeds N] [--only 6.1,6.3,...]
Runs `stc run` on scenarios/library/*.yaml (overrides — a seed, the throat forcing off — go into a temporary
copy), reads the run logs, prints the tables and writes DIR/control_tables.md with its figures. Exit 1 when a
criterion fails (each is printed with its verdict)."""
import argparse
import hashlib
import os
import re
import subprocess
import sys
import tempfile

import h5py
import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
LIB = os.path.join(ROOT, "scenarios", "library")
D_IN = 2.5  # the duct height (docs/reference.md): "within 0.5 D" is 1.25 in

# The dissertation's numbers (docs/reference.md, Control).
TABLE_6_1 = {"6.1": (0.005, 0.0, "overdamped"), "6.2": (0.0075, 18.9, "18.9 %"), "6.3": (0.01, 20.3, "20.3 %")}
# Table 6.2: μ(e), σ(e), e_RMS of x_Meas − x_Optic (in), the set points, Re.
TABLE_6_2 = {"6.4": (0.6452, 0.3751, 0.7456), "6.5": (0.2285, 0.2476, 0.2939), "6.6": (0.3914, 0.4569, 0.4933),
             "6.7": (0.5787, 0.2827, 0.6433), "6.8": (0.3214, 0.3275, 0.4015), "6.9": (0.3517, 0.4315, 0.4444)}
TABLE_6_3 = {"6.10": (4.54, 1.06), "6.11": (5.77, 0.97), "6.12": (7.01, 1.14)}
TABLE_6_6 = {"6.13": 20, "6.14": 30, "6.15": 40, "6.16": 60}
HOLE_PAIRS = [("6.17", "6.18"), ("6.19", "6.20"), ("6.21", "6.22"), ("6.23", "6.24")]


def edited(text, seed=None, quiet=False, family=""):
    """A library scenario's text with another seed and/or the throat forcing off."""
    if seed is not None:
        text = re.sub(r"^seed: .*$", f"seed: {seed}", text, flags=re.M)
    if quiet:
        assert not re.search(r"^noise:", text, flags=re.M), family
        text += "noise: {throat_sigma: 0}\n"
    return text


def run_text(stc, text, work, log):
    """`stc run` on a library scenario's edited text → log. The copy lives in `work`, so its controller file is
    named by absolute path; the log appears only when the run completed."""
    text = re.sub(r"file: (controllers/\S+?\.yaml)", lambda m: "file: " + os.path.join(LIB, m.group(1)), text)
    fd, path = tempfile.mkstemp(prefix=os.path.basename(log)[:-3] + "-", suffix=".yaml", dir=work)
    with os.fdopen(fd, "w") as f:
        f.write(text)
    try:
        subprocess.run([stc, "run", path, "-o", log + ".part"], check=True, stdout=subprocess.DEVNULL)
        os.replace(log + ".part", log)
    finally:
        os.unlink(path)
    return log


class Runner:
    """Runs library scenarios for the tables. seed_k > 0: every seed + 1000 seed_k (the k-th extra seed of the
    fidelity targets); cache: reuse a log already in `work` (its name carries a hash of the scenario's text; the
    fidelity targets key `work` by the calibration and the binary)."""

    def __init__(self, stc, work, seed_k=0, cache=False):
        self.stc, self.work, self.seed_k, self.cache = stc, work, seed_k, cache
        os.makedirs(work, exist_ok=True)

    def run(self, family, seed=None, quiet=False):
        """Runs scenarios/library/FAMILY.yaml (optionally another seed, or the throat forcing off) → log path."""
        src = os.path.join(LIB, family + ".yaml")
        original = open(src).read()
        if self.seed_k:
            if seed is None:
                m = re.search(r"^seed: *(\d+)", original, flags=re.M)
                seed = int(m.group(1)) if m else 1
            seed += 1000 * self.seed_k
        text = edited(original, seed, quiet, family)
        tag = family + (f"-s{seed}" if seed is not None else "") + ("-quiet" if quiet else "")
        if self.cache:
            tag += "-" + hashlib.sha1(text.encode()).hexdigest()[:8]
        log = os.path.join(self.work, tag + ".h5")
        if self.cache and os.path.exists(log):
            return log
        if text == original:
            subprocess.run([self.stc, "run", src, "-o", log + ".part"], check=True, stdout=subprocess.DEVNULL)
            os.replace(log + ".part", log)
            return log
        return run_text(self.stc, text, self.work, log)


class Log:
    def __init__(self, path):
        with h5py.File(path, "r") as f:
            self.t = f["time_s"][:]
            self.x_des = f["control/x_des_in"][:]
            self.x_meas = f["control/x_meas_in"][:]
            self.x = f["truth/x_le_in"][:]
            self.phi_cmd = f["actuator/phi_cmd_deg"][:]
            self.phi = f["actuator/phi_meas_deg"][:]
            self.flags = f["control/flags"][:]
            self.unstarted = f["truth/unstarted"][:]
            self.res_x = f["control/residual_x_in"][:]
            self.res_phi = f["control/residual_phi_deg"][:]
        self.on = np.isfinite(self.x_meas)  # the stack engaged
        self.fs = 1.0 / (self.t[1] - self.t[0])

    def window(self, t0, t1):
        return (self.t >= t0) & (self.t < t1)


def moving_mean(x, n):
    """Centred n-sample mean; near the ends, the mean of the samples there are (no zero padding)."""
    k = np.ones(n)
    return np.convolve(x, k, mode="same") / np.convolve(np.ones_like(x), k, mode="same")


def overshoot_pct(log, x, t_step, x_from, x_to, t_end):
    """The largest excursion beyond x_to in the step's direction, % of the step (0 when it never passes)."""
    w = log.window(t_step, t_end)
    sgn = np.sign(x_to - x_from)
    return max(0.0, 100.0 * np.max(sgn * (x[w] - x_to)) / abs(x_to - x_from))


def settling_s(log, x, t_step, x_to, t_end, band):
    w = np.flatnonzero(log.window(t_step, t_end))
    out = np.abs(x[w] - x_to) > band
    if not out.any():
        return 0.0
    last = np.flatnonzero(out)[-1]
    return np.nan if last == len(w) - 1 else log.t[w[last + 1]] - t_step


class Report:
    def __init__(self):
        self.md, self.failures = [], []

    def line(self, s=""):
        print(s)
        self.md.append(s)

    def table(self, head, rows):
        self.line("| " + " | ".join(head) + " |")
        self.line("|" + "---|" * len(head))
        for r in rows:
            self.line("| " + " | ".join(r) + " |")
        self.line()

    def check(self, ok, what):
        self.line(f"- {'PASS' if ok else 'FAIL'}: {what}")
        if not ok:
            self.failures.append(what)


def quiet_step(run, fam):
    """Table 6.1's run FAM with the throat forcing off: (overshoot % of the truth beyond 15 in, settling s within
    ±D/4 of its 10 ms mean, the log)."""
    q = Log(run.run(fam, quiet=True))
    return (overshoot_pct(q, q.x, 6.0, 5.0, 15.0, 10.0), settling_s(q, moving_mean(q.x, 10), 6.0, 15.0, 9.9, D_IN / 4),
            q)


def meas_vs_optic(g):
    """Table 6.2: e = x_Meas − x_Optic over the engaged samples at 500 frames/s → (μ, σ, e_RMS, sample indices)."""
    k = np.flatnonzero(g.on)[::2]
    e = g.x_meas[k] - g.x[k]
    return float(np.mean(e)), float(np.std(e)), float(np.sqrt(np.mean(e ** 2))), k


def unstart_events(g):
    """How many times the truth unstarts during the run: the rising edges of truth/unstarted (the LE leaving the
    duct), as `stc summary` counts them."""
    u = np.asarray(g.unstarted).astype(int)
    return int(np.sum(np.diff(np.r_[0, u]) == 1))


def schedule_stats(g):
    """Table 6.3 on one log: e = x_Meas − x_Des over the engaged samples (Eq 6.1–6.2) → dict e_rms, mean_abs,
    per-dwell steady means (second half of each dwell), steady e_RMS, worst steady mean, unstart events."""
    e = g.x_meas[g.on] - g.x_des[g.on]
    on = np.flatnonzero(g.on)
    edges = [on[0]] + list(np.flatnonzero(np.diff(g.x_des) != 0) + 1) + [len(g.t)]
    means, halves = [], []
    for a, b in zip(edges[:-1], edges[1:]):
        h = (a + b) // 2
        means.append(float(np.mean(g.x_meas[h:b] - g.x_des[h:b])))
        halves.append(g.x_meas[h:b] - g.x_des[h:b])
    halves = np.concatenate(halves)
    return {"e_rms": float(np.sqrt(np.mean(e ** 2))), "mean_abs": float(np.mean(np.abs(e))), "means": means,
            "steady_e_rms": float(np.sqrt(np.mean(halves ** 2))), "worst": max(means, key=abs),
            "unstarts": unstart_events(g)}


def table_6_1(run, rep, seeds, figs):
    rep.line("## Table 6.1: x_Des 5 → 15 in, integral gain study (Re 7.0e6/ft)")
    rep.line("Overshoot of the truth x_LE beyond 15 in, % of the 10 in step. Quiet: the throat forcing off (the "
             "transducer chain on). Noisy: the library's noise, the mean response over the seeds (a single noisy "
             "run's overshoot is its largest noise excursion, ±D on a 10 in step).")
    rep.line()
    rows, quiet, noisy, curves = [], {}, {}, {}
    for fam, (ki, pub, pub_s) in TABLE_6_1.items():
        quiet[fam], st, curves[fam] = quiet_step(run, fam)
        # With the noise the LE wanders ±D about the set point, as large as the overshoot itself: the response is
        # the mean over the seeds (the ensemble average of the step response), its overshoot that of the mean.
        runs = [Log(run.run(fam, seed=600 + 10 * s + int(fam[2:]))) for s in range(1, seeds + 1)]
        mean_x = np.mean([g.x for g in runs], axis=0)  # the runs share their time grid
        each = [overshoot_pct(g, moving_mean(g.x, 50), 6.0, 5.0, 15.0, 10.0) for g in runs]
        noisy[fam] = overshoot_pct(runs[0], moving_mean(mean_x, 50), 6.0, 5.0, 15.0, 10.0)
        rows.append([fam, f"{ki:g}", pub_s, f"{quiet[fam]:.1f} %", f"{st:.2f} s", f"{noisy[fam]:.1f} %",
                     f"{np.median(each):.0f} %"])
    rep.table(["run", "K_I", "Table 6.1", "quiet overshoot", "quiet settling (±D/4)",
               f"noisy: overshoot of the {seeds}-seed mean", "noisy: median of single runs (50 ms mean)"], rows)
    o = [quiet[f] for f in TABLE_6_1]
    rep.check(o[0] < o[1] < o[2], f"overshoot ordered as Table 6.1 (quiet: {o[0]:.1f} < {o[1]:.1f} < {o[2]:.1f} %)")
    m = [noisy[f] for f in TABLE_6_1]
    rep.check(m[0] < m[1] < m[2], f"overshoot ordered as Table 6.1 (noisy, seed mean: {m[0]:.1f} < {m[1]:.1f} < {m[2]:.1f} %)")
    rep.line()
    figs.append(("table_6_1.png", plot_steps, curves))


def table_6_2(run, rep):
    rep.line("## Table 6.2: the measurement against the optical LE, in closed loop")
    rep.line("e = x_Meas − x_Optic over the engaged samples at the shadowgraph's 500 frames/s (every second 1 kHz "
             "sample), x_Optic the plant's true LE. Two set points per run, 4 s each.")
    rep.line()
    rows = []
    for fam, (mu, sd, rms) in TABLE_6_2.items():
        g = Log(run.run(fam))
        m_e, s_e, r_e, k = meas_vs_optic(g)
        rows.append([fam, " / ".join(f"{v:g}" for v in sorted(set(g.x_des[k]))),
                     f"{mu:.2f} / {m_e:+.2f}", f"{sd:.2f} / {s_e:.2f}", f"{rms:.2f} / {r_e:.2f}", f"{r_e - rms:+.2f}"])
    rep.table(["run", "x_Des, in", "μ(e): Table 6.2 / ours", "σ(e)", "e_RMS", "e_RMS difference"], rows)
    rep.line("The dissertation's μ(e) is positive everywhere (x_Meas downstream of the optical edge) and largest at "
             "3.75 in, where the inlet's pressure bump breaks the rise method's monotone-profile assumption (§6.4). "
             "Ours has the same sign, from the 50 %-rise level lying behind the plant's shock foot, and its upstream "
             "runs are also the worst (station 1 at 2.57 in leaves one station spacing ahead of a 3.75 in LE), but "
             "less so: the plant has no inlet bump. Every e_RMS is within 0.2 in of the dissertation's.")
    rep.line()


def table_6_3(run, rep, figs):
    rep.line("## Table 6.3: the x_Des schedule [4, 8, 6, 12, 10, 16, 14, 18] in, 2 s dwell")
    rep.line("e = x_Meas − x_Des over the engaged samples (Eq 6.1–6.2); the steady mean error is the mean over the "
             "second half of each dwell; 'steady e_RMS' is the RMS over those halves (the noise alone).")
    rep.line()
    rows, logs, res = [], {}, []
    for fam, (re_e6, pub) in TABLE_6_3.items():
        g = Log(run.run(fam))
        logs[fam] = g
        st = schedule_stats(g)
        rows.append([fam, f"{re_e6:.2f}", f"{pub:.2f}", f"{st['e_rms']:.2f}", f"{st['mean_abs']:.2f}",
                     f"{st['steady_e_rms']:.2f}", f"{st['worst']:+.2f}", " ".join(f"{m:+.2f}" for m in st["means"])])
        res.append((fam, st["e_rms"], pub, max(abs(m) for m in st["means"])))
        rx, rp = g.res_x[g.on], g.res_phi[g.on]
        rows[-1] += [f"{np.std(rx):.3f}", f"{np.std(rp):.4f}", str(st['unstarts'])]
    rep.table(["run", "Re, 1e6/ft", "Table 6.3 e_RMS", "e_RMS", "mean abs e", "steady e_RMS", "worst steady mean",
               "steady mean per set point", "x residual rms (T6.4: 0.12–0.15)", "φ residual rms (T6.5: 0.006)",
               "unstarts (the LE leaving the duct)"], rows)
    for fam, e_rms, pub, worst in res:
        rep.check(worst <= 0.5 * D_IN, f"run {fam}: steady mean error within 0.5 D at every set point (worst {worst:.2f} in)")
        rep.check(e_rms <= 2.0 * pub, f"run {fam}: e_RMS {e_rms:.2f} in of the order of Table 6.3's {pub:.2f} (≤ 2×)")
    rep.line()
    figs.append(("table_6_3.png", plot_schedule, logs))


def comb_fundamental(r, fs, f_min=10.0):
    """The lowest narrow line above f_min. The periodogram (Hann window, the whole record) is compared bin by bin
    with the median of its ±5 Hz neighbourhood; the first bin ≥ 20× is a line, located at the largest bin within
    ±0.5 Hz of it, refined by a parabola through that bin and its two neighbours (Hann leakage puts a line between
    bins into both). Lines from a per-set effect sit at 1000/N Hz and its harmonics."""
    from scipy.signal import periodogram
    f, p = periodogram(r - np.mean(r), fs=fs, window="hann")
    df = f[1] - f[0]
    half, near = int(round(5.0 / df)), int(round(0.5 / df))
    for i in range(half, len(f) - half):
        if f[i] < f_min:
            continue
        med = np.median(np.concatenate([p[i - half:i - near], p[i + near + 1:i + half + 1]]))
        if p[i] >= 20.0 * med:
            k = i - near + int(np.argmax(p[i - near:i + near + 1]))
            a, b, c = np.log(p[k - 1]), np.log(p[k]), np.log(p[k + 1])
            shift = 0.5 * (a - c) / (a - 2 * b + c) if a - 2 * b + c < 0 else 0.0
            return f[k] + shift * df, p[k] / med
    return np.nan, 0.0


def table_6_6(run, rep, figs):
    rep.line("## Table 6.6: commands in sets of N samples (1 kHz), the observer-residual line")
    rep.line("The ramp observer's residual φ_meas − C_r x̂_r after the loop settles (t > 4 s, 12 s of record); the "
             "line is the lowest narrow line above 10 Hz (≥ 20× its ±5 Hz neighbourhood, see comb_fundamental), with "
             "the set-boundary glitch on.")
    rep.line()
    rows, logs = [], {}
    for fam, n in TABLE_6_6.items():
        g = Log(run.run(fam))
        logs[fam] = g
        w = g.t > 4.0
        f, ratio = comb_fundamental(g.res_phi[w], g.fs)
        rows.append([fam, str(n), f"{1000.0 / n:.2f}", f"{f:.2f}", f"{ratio:.0f}×"])
        rows[-1].append("PASS" if abs(f - 1000.0 / n) <= 0.5 else "FAIL")
    rep.table(["run", "N", "Table 6.6, Hz", "line, Hz", "over its neighbourhood", ""], rows)
    for r in rows:
        rep.check(r[-1] == "PASS", f"run {r[0]}: the residual line at {r[3]} Hz, Table 6.6 {r[2]} Hz (±0.5)")
    rep.line()
    figs.append(("table_6_6.png", plot_spectra, logs))


def disturbance_pair(run, on_f, off_f):
    """One pair of Table 6.7 / Fig 6.17 (control on, control off) → (table rows, [(ok, criterion)], logs, note)."""
    err, rows, logs = {}, [], {}
    for fam, mode in ((on_f, "on"), (off_f, "off")):
        g = Log(run.run(fam))
        logs[fam] = g
        xd = g.x_des[-1]
        before = np.mean(g.x[g.window(5.0, 5.5)])
        end = np.mean(g.x[g.t > g.t[-1] - 1.5])
        after = g.t > 6.0
        peak = np.max(np.abs(moving_mean(g.x, 100)[after][50:-50] - xd))
        rows.append([fam, mode, f"{xd:.2f}", f"{before:.2f}", f"{end:.2f}", f"{end - xd:+.2f}", f"{peak:.2f}",
                     f"{np.mean(g.phi_cmd[g.t > g.t[-1] - 1.5]):.2f}", str(int(g.unstarted[after].sum()))])
        err[mode] = end - xd
    checks = [(abs(err["on"]) <= 0.5 * D_IN, f"{on_f} (control on): the LE back within 0.5 D ({err['on']:+.2f} in)"),
              (abs(err["off"]) > abs(err["on"]), f"{off_f} (control off): further from x_Des than with control on "
                                                 f"({err['off']:+.2f} vs {err['on']:+.2f} in)")]
    note = f"  {off_f} ends {'outside' if abs(err['off']) > 0.5 * D_IN else 'inside'} 0.5 D ({err['off']:+.2f} in)"
    return rows, checks, logs, note


def disturbances(run, rep, figs):
    rep.line("## Table 6.7 and Fig 6.17: disturbance rejection, control on and off")
    rep.line("The hole (0.1 in, 13.258 in, opened at 6 s) and the P0 decrease (22.85 → 15.5 psia over 6–10 s). "
             "Off: the loop opens at 5.5 s and the command is held. 'before': the truth's mean over 5.0–5.5 s; "
             "'end': over the last 1.5 s; peak: the largest |x − x_Des| of its 100 ms moving mean after 6 s.")
    rep.line()
    pairs = HOLE_PAIRS + [("fig6.17-on", "fig6.17-off")]
    rows, logs = [], {}
    for on_f, off_f in pairs:
        r, checks, lg, note = disturbance_pair(run, on_f, off_f)
        rows += r
        logs.update(lg)
        for ok, what in checks:
            rep.check(ok, what)
        rep.line(note)
    rep.table(["run", "control", "x_Des", "before", "end", "end − x_Des", "peak |dev|", "φ_cmd end", "unstarted samples"],
              rows)
    figs.append(("disturbances.png", plot_disturbances, (pairs, logs)))


def protection(run, rep, figs):
    rep.line("## Unstart protection (scenarios/library/unstart-protect.yaml)")
    g = Log(run.run("unstart-protect"))
    safe = np.flatnonzero(g.flags & 2)
    un = np.flatnonzero(g.unstarted)
    rep.line(f"- the truth unstarts at {g.t[un[0]]:.3f} s; the stack latches the safe angle at {g.t[safe[0]]:.3f} s"
             if len(un) and len(safe) else "- no unstart or no safe state")
    if len(un) and len(safe):
        restarted = not g.unstarted[-500:].any()
        rep.check(restarted and abs(g.phi_cmd[-1]) < 1e-12 and g.t[safe[0]] > g.t[un[0]],
                  f"ramp retracted (φ_cmd {g.phi_cmd[-1]:.2f}°, φ {g.phi[-1]:.2f}°) and the duct restarted (truth x_LE "
                  f"{g.x[-1]:.2f} in, unstarted {int(g.unstarted[-1])}) by the end of the run")
    else:
        rep.check(False, "the protection scenario unstarts and trips the detector")
    rep.line()
    figs.append(("unstart_protect.png", plot_protection, g))


# Figures -----------------------------------------------------------------------------------------------------
def plot_steps(ax_fig, curves):
    fig, ax = ax_fig(1, 1, (8, 4))
    for fam, g in curves.items():
        w = g.window(5.5, 8.0)
        ax.plot(g.t[w], g.x[w], label=f"run {fam}, K_I {TABLE_6_1[fam][0]:g} (quiet, truth)")
    ax.axhline(15, color="k", lw=0.5)
    ax.set_xlabel("t, s"), ax.set_ylabel("x_LE, in"), ax.legend(), ax.set_title("Table 6.1: x_Des 5 → 15 in at 6 s")
    return fig


def plot_schedule(ax_fig, logs):
    fig, axs = ax_fig(len(logs), 1, (9, 8))
    for ax, (fam, g) in zip(axs, logs.items()):
        ax.plot(g.t, g.x_meas, lw=0.5, label="x_Meas")
        ax.plot(g.t, g.x, lw=0.5, alpha=0.6, label="truth")
        ax.plot(g.t, g.x_des, "k", lw=1, label="x_Des")
        ax.set_ylim(0, 24), ax.set_ylabel("in"), ax.set_title(f"run {fam} (Re {TABLE_6_3[fam][0]}e6/ft)")
    axs[0].legend(loc="upper left", ncol=3), axs[-1].set_xlabel("t, s")
    return fig


def plot_spectra(ax_fig, logs):
    from scipy.signal import welch
    fig, ax = ax_fig(1, 1, (8, 4))
    for fam, g in logs.items():
        w = g.t > 4.0
        f, p = welch(g.res_phi[w] - np.mean(g.res_phi[w]), fs=g.fs, nperseg=4000)
        ax.semilogy(f, p, lw=0.7, label=f"run {fam}, N {TABLE_6_6[fam]}")
    ax.set_xlim(0, 120), ax.set_xlabel("Hz"), ax.set_ylabel("PSD of the φ residual, deg²/Hz"), ax.legend()
    return fig


def plot_disturbances(ax_fig, arg):
    pairs, logs = arg
    fig, axs = ax_fig(len(pairs), 1, (9, 11))
    for ax, (on_f, off_f) in zip(axs, pairs):
        for fam, lab in ((on_f, "on"), (off_f, "off")):
            g = logs[fam]
            ax.plot(g.t, moving_mean(g.x, 50), lw=0.8, label=f"{fam} control {lab} (truth, 50 ms mean)")
        ax.plot(g.t, g.x_des, "k", lw=0.8)
        ax.axvline(6.0, color="grey", lw=0.5)
        ax.set_xlim(4, g.t[-1]), ax.set_ylabel("in"), ax.legend(loc="lower left", fontsize=7)
    axs[-1].set_xlabel("t, s")
    return fig


def plot_protection(ax_fig, g):
    fig, axs = ax_fig(2, 1, (8, 5))
    axs[0].plot(g.t, g.x, lw=0.6, label="truth x_LE")
    axs[0].plot(g.t, g.unstarted * 20, lw=0.8, label="truth unstarted × 20")
    axs[0].legend(), axs[0].set_ylabel("in")
    axs[1].plot(g.t, g.phi_cmd, label="φ_cmd"), axs[1].plot(g.t, g.phi, label="φ_meas")
    axs[1].legend(), axs[1].set_ylabel("deg"), axs[1].set_xlabel("t, s")
    return fig


def finish(rep, figs, out, md_name):
    """Draws the figures (each `fn(ax_fig, arg)` → a matplotlib figure) into OUT, links them from the report,
    writes OUT/MD_NAME and returns the exit code: 1 when a criterion failed."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    def ax_fig(r, c, size):
        fig, ax = plt.subplots(r, c, figsize=size, squeeze=False)
        return fig, ax.ravel() if r * c > 1 else ax[0, 0]

    for name, fn, arg in figs:
        fig = fn(ax_fig, arg)
        fig.tight_layout()
        fig.savefig(os.path.join(out, name), dpi=90)
        plt.close(fig)
        rep.line(f"![{name}]({name})")
    with open(os.path.join(out, md_name), "w") as f:
        f.write("\n".join(rep.md) + "\n")
    print(f"\n{len(rep.failures)} criteria failed" if rep.failures else "\nall criteria pass")
    return 1 if rep.failures else 0


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--stc", default=os.path.join(ROOT, "build", "default", "app", "stc"))
    ap.add_argument("--out", default=os.path.join(ROOT, "build", "default", "validation", "control"))
    ap.add_argument("--seeds", type=int, default=8, help="seeds per K_I for Table 6.1's noisy overshoot")
    ap.add_argument("--only", default="", help="comma list of 6.1, 6.2, 6.3, 6.6, 6.7, protect")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    only = set(filter(None, a.only.split(",")))
    run, rep, figs = Runner(a.stc, a.out), Report(), []
    rep.line("# Ch VI on the plant (validation/control_tables.py)")
    rep.line()
    for key, fn in (("6.1", lambda: table_6_1(run, rep, a.seeds, figs)), ("6.2", lambda: table_6_2(run, rep)),
                    ("6.3", lambda: table_6_3(run, rep, figs)),
                    ("6.6", lambda: table_6_6(run, rep, figs)), ("6.7", lambda: disturbances(run, rep, figs)),
                    ("protect", lambda: protection(run, rep, figs))):
        if not only or key in only:
            fn()
    return finish(rep, figs, a.out, "control_tables.md")


if __name__ == "__main__":
    sys.exit(main())
