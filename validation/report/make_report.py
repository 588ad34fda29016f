#!/usr/bin/python3
"""Builds validation/report/REPORT.md: Ch IV and Ch V tables (ch4_tables.py, ch5_tables.py), the errata with
their evidence (errata.py), the plant calibration residuals (calibration.py) and Ch VI
(validation/control_tables.py, its markdown and figures under control/), with PNG figures beside REPORT.md,
headed by the fidelity verdict: every target of validation/targets/fidelity.yaml (targets.py) judged.
    /usr/bin/python3 validation/report/make_report.py --stc build/default/app/stc [--out validation/report] [--fresh]
        [--seeds N] [--targets FILE]
Run logs go to build/default/validation/report/runs/cache/<calibration+binary hash>/s<k> (reused unless --fresh).
--seeds N: the targets over the shipped seeds and N − 1 more (seed + 1000 k); the tables use the shipped seeds.
Exit 1 when a `fidelity: true` target fails (its ids on stderr); the report is written regardless."""
import os
import re
import shutil
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import common as C  # noqa: E402
import calibration  # noqa: E402
import ch4_tables  # noqa: E402
import ch5_tables  # noqa: E402
import errata  # noqa: E402
import targets as T  # noqa: E402


def main():
    a = C.parse_args(__doc__, lambda ap: (ap.set_defaults(out=C.HERE),
                                          ap.add_argument("--fresh", action="store_true", help="rerun every scenario"),
                                          ap.add_argument("--skip-control", action="store_true"),
                                          ap.add_argument("--seeds", type=int, default=1,
                                                          help="seeds of the fidelity verdict (1: as shipped)"),
                                          ap.add_argument("--targets", default=T.DEFAULT_TARGETS)))
    runs = os.path.join(C.DEFAULT_WORK, "runs")
    if a.fresh and os.path.isdir(runs):
        shutil.rmtree(runs)
    ev = T.Evaluator(a.stc, runs, a.jobs, out=a.out)
    t0 = time.time()
    parts, times = {}, {}
    rows = T.evaluate(T.load(a.targets), ev, range(max(1, a.seeds)))  # runs the scenarios the tables share
    ctx = ev.ctx(0)
    times["targets"] = time.time() - t0
    print(f"targets: {times['targets']:.0f} s", file=sys.stderr)
    parts["verdict"] = T.verdict_markdown(rows)
    for name, fn in (("ch4", ch4_tables.build), ("ch5", lambda c: ch5_tables.build(c)[0]),
                     ("errata", errata.build), ("calibration", calibration.build)):
        t = time.time()
        parts[name] = fn(ctx)
        times[name] = time.time() - t
        print(f"{name}: {times[name]:.0f} s", file=sys.stderr)
    control_md = "Ch VI skipped (--skip-control).\n"
    if not a.skip_control:
        t = time.time()
        cdir = os.path.join(a.out, "control")  # markdown + PNGs; its run logs stay under build/
        bdir = os.path.join(C.DEFAULT_WORK, "control")
        p = subprocess.run([sys.executable, os.path.join(C.ROOT, "validation", "control_tables.py"), "--stc", a.stc,
                            "--out", bdir], capture_output=True, text=True)
        os.makedirs(cdir, exist_ok=True)
        for fn in os.listdir(bdir):
            if fn.endswith((".png", ".md")):
                shutil.copy(os.path.join(bdir, fn), os.path.join(cdir, fn))
        times["control"] = time.time() - t
        path = os.path.join(cdir, "control_tables.md")
        if os.path.exists(path):
            control_md = open(path).read()
            control_md = re.sub(r"\A# .*\n", "", control_md)  # its title: the section heading below replaces it
            control_md = re.sub(r"!\[([^\]]*)\]\((?!https?:|/)([^)]+)\)", r"![\1](control/\2)", control_md)
            control_md = re.sub(r"^(#+) ", r"#\1 ", control_md, flags=re.M)  # one level down
        else:
            control_md = "control_tables.py wrote nothing.\n"
        control_md += (f"\n`validation/control_tables.py` exit code {p.returncode} "
                       f"({'all criteria pass' if p.returncode == 0 else 'a criterion failed; see its verdicts'}).\n")
    total = time.time() - t0
    head = ["# Validation report: Ch IV–VI tables reproduced on the simulated plant\n",
            f"Built by `/usr/bin/python3 validation/report/make_report.py --stc {os.path.relpath(a.stc, C.ROOT)}` "
            f"in {total:.0f} s ({', '.join(f'{k} {v:.0f} s' for k, v in times.items())}). Dissertation: Hutzler, AFIT "
            "2011; reference numbers from `docs/reference.md`. Each table lists quantity, dissertation, ours and "
            "their difference. \"Truth\"/\"optical\" is the plant's LE (`truth/x_le_in`) at 500 frames/s. The "
            "library's scenarios are run as they are (`scenarios/library/*.yaml`).\n",
            "Contents: [Fidelity verdict](#fidelity-verdict) · [Ch IV](#ch-iv--leading-edge-measurement) · [Ch V](#ch-v--system-identification) · "
            "[Errata](#errata-of-docsreferencemd-with-evidence) · [Calibration](#plant-calibration-residuals-static-maps-φ--x_le) · "
            "[Ch VI](#ch-vi-control)\n"]
    body = head + [parts["verdict"], parts["ch4"], parts["ch5"], NOTES_CH5, parts["errata"], parts["calibration"],
                   "## Ch VI (control)\n", control_md]
    with open(os.path.join(a.out, "REPORT.md"), "w") as f:
        f.write("\n".join(body))
    print(f"wrote {os.path.join(a.out, 'REPORT.md')} in {total:.0f} s", file=sys.stderr)
    fails = [r["id"] for r in rows if r["fidelity"] and not r["pass"]]
    if fails:
        print(f"fidelity verdict FAIL ({len(fails)} of {sum(r['fidelity'] for r in rows)} fidelity targets): "
              + ", ".join(fails), file=sys.stderr)
        return 1
    print("fidelity verdict PASS", file=sys.stderr)
    return 0


NOTES_CH5 = """
### Where Ch V differs, and what is not reproduced

- **Not reproduced exactly.**
  - *Table 5.4 row by row.* Its 54 rows are not transcribed in docs/reference.md; only model 43 and the range are shown.
  - *The printed continuous parameters of Table 5.2.* Ours are fitted to the plant's dynamics, which are faster
    than the rig's: poles ≈ 190 1/s against 52–61 1/s.
  - *Table 5.5's and 5.6's "real-time LabVIEW" runs.* They are emulated offline from the logs: a one-step
    prediction from the measured lags, which is what the LabVIEW routine computed.
  - *The dissertation's static maps.* Eq 5.4–5.6 were fitted on runs 4.1–4.8 and 5.1–5.2; we re-identify
    the static map and the ARX together on APRBS runs at the matching Re (two-stage). The models are the
    plant's, not the rig's Eq 5.9/5.24–5.26.
- **APRBS levels and unstarts.** App D's levels 16–20° unstart this plant at low and mid P0: its static map
  puts the LE at the entry (2.5 in) at 19.3° (P0 14.8) and 19.9° (P0 18.8). The library's low-P0 runs
  (4.14, 5.9–5.12, 5.21) therefore use 14–18° and the mid-P0 runs (4.13, 5.17–5.20, 5.22) 15–19°. The
  high-P0 runs keep 16–20°, whose top level still takes the LE to ≈ 2 in (the truth's "unstarted" flag is
  station 1 behind the LE, docs/physics.md §7: see the LE range line above). With 16–20° everywhere, the low-Re rows
  were 1.2–1.9 in (Tables 5.8–5.11) and are now 0.37–0.87 in.
- **Bias.** Ours is +0.3 to +0.9 in against the optical truth. The rise-50 % x_Meas sits ≈ 0.3 in behind the
  plant's shock (Table 4.2's bias column), and a one-step model predicts x_Meas, not x_Optic. The dissertation
  saw ≈ 0.25 in.
- **Simulation vs one-step.** Table 5.3's and 5.10's free-run e_RMS (0.74–1.7 in) exceed the dissertation's
  0.52–0.83 in. The plant's LE has more fast wander (its throat forcing) than a 2-pole ARX driven by P_BP or φ
  can predict without the measured lags.
"""

if __name__ == "__main__":
    sys.exit(main())
