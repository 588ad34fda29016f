#!/usr/bin/python3
"""The input mutation campaign: bad inputs of every kind stc reads, generated from the shipped files, run through
`stc`, and the contract of docs/formats/scenario.md (Validation) checked on each.

The inputs are mutated from the library's scenarios (scenarios/library/), a CONTROLLER.yaml (validation/regress/),
a MODEL.yaml, the plant calibration, the reduced plant and the LE template (data/), the campaigns
(scenarios/campaigns/), an
identification CSV (tests/vectors/) and argument lists of every subcommand: numbers replaced by -1, 0, nan, inf,
1e300, 1e17, wrong types, huge strings, tags, quotes; keys deleted and duplicated; [lo, hi] pairs reversed; files
truncated, given a second document, garbage bytes, 2 MiB of padding, or a directory in their place.

Each case must end with exit code 0, 1 or 2 (no signal, no hang past the timeout); a refusal (1 or 2) is one line
on stderr that names a file:line:column, an option (`--name`) or the argument and the file; a refused command wrote
nothing (its -o path is absent). Cases that the documentation says are refused (the ones a review found accepted
or crashing, and every NaN or infinity given as a number) must exit 2. Seeded and deterministic: the same seed
gives the same cases in the same order. Prints the cases and failures per category; exit status 1 on a failure.
"""
import argparse
import concurrent.futures
import os
import random
import re
import shutil
import subprocess
import sys
import time

LOCATED = re.compile(r"\S+:\d+:\d+: ")  # file:line:column:
OPTION = re.compile(r"(^|\s)--?[a-zA-Z][\w-]*\b")  # --duration, -o
BAD_NUMBERS = ["-1", "0", "nan", "inf", "-inf", ".nan", ".inf", "1e300", "-1e300", "1e17"]
NOT_FINITE = {"nan", "inf", "-inf", ".nan", ".inf"}
BAD_VALUES = ["x" * 5000, "[1, 2]", "{a: 1}", "!!str 4.0", "'4.0'", "!custom 3", "true", "~", "\"unterminated"]
NUMBER = re.compile(r"(?<![\w.\-+])-?\d+(?:\.\d+)?(?:[eE][-+]?\d+)?(?![\w.])")


class Case:
    """One run of stc: its category, arguments, the file it may write, and whether it must be refused (exit 2)."""

    def __init__(self, category, argv, out=None, refuse=False, name=""):
        self.category, self.argv, self.out, self.refuse, self.name = category, argv, out, refuse, name


# --- text mutations of a YAML file -------------------------------------------------------------------------------

def value_spans(text):
    """Numbers outside comments and quoted strings: (start, end) of each."""
    spans, pos = [], 0
    for line in text.splitlines(keepends=True):
        body = re.sub(r"\"[^\"]*\"|'[^']*'", lambda m: " " * len(m.group(0)), line).split("#", 1)[0]
        spans += [(pos + m.start(), pos + m.end()) for m in NUMBER.finditer(body)]
        pos += len(line)
    return spans


def key_lines(text):
    """Indices of lines that hold a key (`key: ...`), comments and blanks excluded."""
    lines = text.splitlines(keepends=True)
    return lines, [i for i, l in enumerate(lines) if re.match(r"^\s*[\w.]+\s*:", l)]


def replace_number(text, rng, values):
    spans = value_spans(text)
    if not spans:
        return None, ""
    a, b = rng.choice(spans)
    v = rng.choice(values)
    return text[:a] + v + text[b:], v


def mutate(text, rng, kind):
    """The text with one mutation of `kind`; the value written, for the case's name; None when it does not apply."""
    if kind == "number":
        return replace_number(text, rng, BAD_NUMBERS)
    if kind == "type":
        return replace_number(text, rng, BAD_VALUES)
    lines, keys = key_lines(text)
    if kind in ("delete_key", "duplicate_key") and keys:
        i = rng.choice(keys)
        if kind == "delete_key":
            return "".join(lines[:i] + lines[i + 1:]), lines[i].strip()[:20]
        return "".join(lines[: i + 1] + [lines[i]] + lines[i + 1:]), lines[i].strip()[:20]
    if kind == "reverse_range":
        pairs = list(re.finditer(r"\[\s*(-?[\d.]+)\s*,\s*(-?[\d.]+)\s*\]", text))
        pairs = [m for m in pairs if float(m.group(1)) != float(m.group(2))]
        if not pairs:
            return None, ""
        m = rng.choice(pairs)
        return text[: m.start()] + f"[{m.group(2)}, {m.group(1)}]" + text[m.end():], m.group(0)
    if kind == "truncate":
        cut = rng.randrange(1, max(2, len(text) - 1))
        return text[:cut], str(cut)
    if kind == "second_document":
        return text + "\n---\nname: second\n", ""
    if kind == "tag" and keys:
        i = rng.choice(keys)
        tag = rng.choice(["!!str ", "!custom ", "!!float "])
        lines[i] = re.sub(r":\s*", ": " + tag, lines[i], count=1)
        return "".join(lines), tag.strip()
    if kind == "quote" and keys:
        i = rng.choice(keys)
        lines[i] = re.sub(r":\s*", ': "', lines[i], count=1)
        return "".join(lines), lines[i].strip()[:20]
    if kind == "garbage":
        at = rng.randrange(0, len(text))
        junk = "".join(chr(rng.randrange(0, 256)) for _ in range(rng.randrange(1, 40)))
        return text[:at] + junk + text[at:], str(at)
    return None, ""


TEXT_KINDS = ["number", "number", "type", "delete_key", "duplicate_key", "reverse_range", "truncate",
              "second_document", "tag", "quote", "garbage"]
# Kinds that no valid file survives: the reader must refuse them.
ALWAYS_REFUSED = {"second_document", "tag"}


def write(path, text):
    with open(path, "wb") as f:
        f.write(text.encode("utf-8", "surrogatepass"))


# --- the inputs --------------------------------------------------------------------------------------------------

class Campaign:
    def __init__(self, stc, src, work, seed, per_file, timeout_s):
        self.stc, self.src, self.work, self.timeout_s = stc, src, work, timeout_s
        self.rng = random.Random(seed)
        self.per_file = per_file
        self.cases = []
        self.n = 0

    def path(self, sub, name):
        d = os.path.join(self.work, sub)
        os.makedirs(d, exist_ok=True)
        self.n += 1
        return os.path.join(d, f"{self.n:05d}-{name}")

    def add(self, category, argv, out=None, refuse=False, name=""):
        self.cases.append(Case(category, [self.stc] + argv, out, refuse, name))

    def mutant(self, category, sub, base_text, suffix, make_argv):
        """One mutant of base_text written under work/sub, run by make_argv(path) -> (argv, out)."""
        kind = self.rng.choice(TEXT_KINDS)
        text, what = mutate(base_text, self.rng, kind)
        if text is None:
            return
        p = self.path(sub, kind + suffix)
        write(p, text)
        argv, out = make_argv(p)
        refuse = kind in ALWAYS_REFUSED or (kind == "number" and what in NOT_FINITE)
        self.add(category, argv, out, refuse, f"{kind} {what!r}")

    def file_mutations(self, category, sub, base_text, suffix, make_argv, count):
        """`count` mutants of base_text, then the same input as a directory and padded beyond the size limit
        (both refused before parsing)."""
        for _ in range(count):
            self.mutant(category, sub, base_text, suffix, make_argv)
        d = self.path(sub, "dir" + suffix)
        os.makedirs(d, exist_ok=True)
        argv, out = make_argv(d)
        self.add(category, argv, out, True, "directory")
        p = self.path(sub, "huge" + suffix)
        write(p, base_text + ("#" + "x" * 1023 + "\n") * 2048)
        argv, out = make_argv(p)
        self.add(category, argv, out, True, "2 MiB")

    def beside(self, category, sub, base_text, scenario_text, placeholder, count):
        """Mutants of a file a scenario names: each beside its own scenario (whose `placeholder` becomes the
        mutant's name), validated by `stc run --check`."""
        def argv(p):
            s = self.path(sub, "scenario.yaml")
            write(s, scenario_text.replace(placeholder, os.path.basename(p)))
            return ["run", s, "--check"], None
        for _ in range(count):
            self.mutant(category, sub, base_text, ".yaml", argv)

    def read(self, rel):
        with open(os.path.join(self.src, rel), encoding="utf-8") as f:
            return f.read()

    def scenarios(self):
        lib = os.path.join(self.work, "library")
        os.makedirs(lib, exist_ok=True)
        link = os.path.join(lib, "controllers")
        if not os.path.exists(link):
            os.symlink(os.path.join(self.src, "scenarios/library/controllers"), link)
        names = sorted(f for f in os.listdir(os.path.join(self.src, "scenarios/library")) if f.endswith(".yaml"))
        for n in names:
            self.file_mutations("scenario", "library", self.read("scenarios/library/" + n), ".yaml",
                                lambda p: (["run", p, "--check"], None), self.per_file)
        # Written runs: the default scenario shortened, run for real; a refusal must leave no log.
        short = re.sub(r"duration_s: [\d.]+", "duration_s: 1.1", self.read("scenarios/library/default.yaml"))
        for _ in range(4 * self.per_file):
            out = self.path("runs", "run.h5")
            self.mutant("scenario_run", "runs", short, ".yaml", lambda p, o=out: (["run", p, "-o", o], o))

    def controller(self):
        # Its `design` map is for the record, never read (docs/formats/controller.md): left out of the mutants.
        ctl = self.read("validation/regress/controller.yaml").split("\ndesign:")[0] + "\n"
        self.beside("controller", "controller", ctl,
                    self.read("validation/regress/stack_step.yaml"), "controller.yaml", 6 * self.per_file)

    def model(self):
        def argv(p):
            o = self.path("model", "controller.yaml")
            return ["design", "--model", p, "-o", o], o
        self.file_mutations("model", "model", self.read("data/models/plant_re7.0.yaml"), ".yaml", argv,
                            6 * self.per_file)

    def calibration_and_reduced(self):
        # Its residual tables are the calibrators' record, declared and not read: left out of the mutants.
        cal = self.read("data/plant_calibration.yaml").split("\nresiduals:")[0] + "\n"
        self.beside("calibration", "calibration", cal,
                    "name: cal\nduration_s: 1.5\nplant: {calibration: CAL}\n", "CAL", 3 * self.per_file)
        self.beside("reduced_model", "reduced", self.read("data/reduced_plant.yaml"),
                    "name: red\nduration_s: 1.5\nplant: {model: reduced, reduced_model: RED}\n", "RED",
                    3 * self.per_file)
        # The template method's LE template (data/le_template_1khz.yaml), named by measurement.template.
        self.beside("le_template", "le_template", self.read("data/le_template_1khz.yaml"),
                    "name: tpl\nduration_s: 1.5\nmeasurement: {method: template, template: TPL}\n", "TPL",
                    3 * self.per_file)

    def campaigns(self):
        d = os.path.join(self.work, "campaign")
        os.makedirs(d, exist_ok=True)
        shutil.copy(os.path.join(self.src, "scenarios/campaigns/closed_loop_base.yaml"), d)
        for name in ("grid_gain.yaml", "mc100.yaml"):
            base = self.read("scenarios/campaigns/" + name)
            for _ in range(4 * self.per_file):
                out = self.path("campaign", "results.h5")
                self.mutant("campaign", "campaign", base, ".yaml",
                            lambda p, o=out: (["sweep", p, "-o", o, "--run", "0", "--quiet"], o))

    def csv(self):
        base = self.read("tests/vectors/sysid_arx.csv")
        kinds = ["number", "type", "delete_line", "truncate", "garbage", "short_row", "header"]
        for _ in range(4 * self.per_file):
            kind = self.rng.choice(kinds)
            lines = base.splitlines(keepends=True)
            i = self.rng.randrange(1, len(lines))
            what = ""
            if kind == "number":
                what = self.rng.choice(BAD_NUMBERS)
                lines[i] = re.sub(r"[^,\n]+", what, lines[i], count=1)
            elif kind == "type":
                what = self.rng.choice(["abc", "x" * 5000, "1,2,3,4"])
                lines[i] = lines[i].rstrip("\n") + "," + what + "\n" if what == "1,2,3,4" else what + "\n"
            elif kind == "delete_line":
                del lines[i]
            elif kind == "truncate":
                lines = lines[:i]
            elif kind == "garbage":
                lines[i] = "".join(chr(self.rng.randrange(0, 256)) for _ in range(20)) + "\n"
            elif kind == "short_row":
                lines[i] = lines[i].split(",")[0] + "\n"
            else:
                lines[0] = "t_s,,x_meas\n"
            p = self.path("csv", kind + ".csv")
            write(p, "".join(lines))
            o = self.path("csv", "model.yaml")
            refuse = kind in ("short_row", "header") or (kind == "number" and what in NOT_FINITE)
            self.add("csv", ["identify", "--data", p, "--input", "phi_meas", "--output", "x_meas", "-o", o], o,
                     refuse, f"{kind} {what[:12]!r}")
        d = self.path("csv", "dir.csv")
        os.makedirs(d, exist_ok=True)
        o = self.path("csv", "model.yaml")
        self.add("csv", ["identify", "--data", d, "--input", "phi_meas", "--output", "x_meas", "-o", o], o, True, "directory")

    def arguments(self):
        """Argument lists: each numeric argument of a working command replaced by the bad values."""
        csv = os.path.join(self.src, "tests/vectors/sysid_arx.csv")
        model = os.path.join(self.src, "data/models/plant_re7.0.yaml")
        camp = os.path.join(self.src, "scenarios/campaigns/mc100_reduced.yaml")
        o = "OUT"
        commands = [
            (["plant", "run", "--ramp-program", "0:17", "--duration", "0.05", "--seed", "3", "--rate-hz", "1000",
              "--hole-open-s", "0.01", "--hole-diameter-in", "0.2", "--max-step-ms", "0.5", "-o", o + ".h5"], o + ".h5"),
            (["identify", "--data", csv, "--input", "phi_meas", "--output", "x_meas", "--na", "2", "--nb", "2",
              "--nk", "1", "--static-order", "3", "--inverse-order", "3", "--t-start-s", "0.5", "-o", o + ".yaml"],
             o + ".yaml"),
            (["design", "--model", model, "--ki", "0.005", "--delay-samples", "1", "--samples-per-set", "1",
              "--phi-min-deg", "9", "--phi-max-deg", "21", "-o", o + ".yaml"], o + ".yaml"),
            (["sweep", camp, "--run", "0", "-j", "1", "--quiet", "-o", o + ".h5"], o + ".h5"),
            (["identify", "aprbs", "--hold-s", "0.1", "--duration-s", "2"], None),
            (["gas", "isentropic", "--mach", "1.8", "--gamma", "1.4"], None),
            (["gas", "reynolds", "--p0-psia", "24", "--t0-R", "520"], None),
            (["plant", "static-map", "--ramp-deg", "17", "--x-min-in", "2.5", "--max-time-s", "0.001"], None),
        ]
        for argv, out in commands:
            for i, a in enumerate(argv):
                if not NUMBER.fullmatch(a) or argv[i - 1] in ("-o", "--ramp-program", "--ramp-deg"):
                    continue
                for v in self.rng.sample(BAD_NUMBERS + ["abc", "x" * 5000, "1.5"], 5):
                    mut = list(argv)
                    mut[i] = v
                    p = self.path("args", "out") if out else None
                    if p:
                        mut[mut.index(out)] = p + os.path.splitext(out)[1]
                        p = p + os.path.splitext(out)[1]
                    refuse = v in NOT_FINITE or v in ("abc", "x" * 5000)
                    self.add("arguments", mut, p, refuse, f"{argv[i - 1]} {v[:12]}")
        self.known_refusals(csv, model)

    def known_refusals(self, csv, model):
        """The review's examples: each must be refused (exit 2)."""
        def out(ext):
            return self.path("known", "out" + ext)
        ident = ["identify", "--data", csv, "--input", "phi_meas", "--output", "x_meas"]
        for extra in (["--na", "-1"], ["--nb", "0"]):
            o = out(".yaml")
            self.add("known", ident + extra + ["-o", o], o, True, " ".join(extra))
        for d in ("-1", "nan"):
            o = out(".h5")
            self.add("known", ["plant", "run", "--ramp-program", "0:17", "--duration", d, "-o", o], o, True, "--duration " + d)
        o = out(".h5")
        self.add("known", ["plant", "run", "--ramp-program", "0:17", "--seed", "-1", "-o", o], o, True, "--seed -1")
        o = out(".h5")
        self.add("known", ["plant", "run", "--ramp-program", "0:17", "--p0-profile", "0:nan", "-o", o], o, True,
                 "--p0-profile 0:nan")
        o = out(".h5")
        self.add("known", ["plant", "run", "--ramp-program", "0:17,1e17:19", "-o", o], o, True, "step at 1e17 s")
        o = out(".yaml")
        self.add("known", ["design", "--model", model, "--phi-max-deg", "nan", "-o", o], o, True, "--phi-max-deg nan")
        o = out(".h5")
        camp = os.path.join(self.src, "scenarios/campaigns/mc100_reduced.yaml")
        self.add("known", ["sweep", camp, "--run", "-1", "-o", o], o, True, "--run -1")
        self.add("known", ["plant", "static-map", "--ramp-deg", "9:21:1e-9"], None, True, "9:21:1e-9")
        base = self.read("data/models/plant_re7.0.yaml")
        for name, text in (("na -1", re.sub(r"na: \d+", "na: -1", base)),
                           ("nk 100000", re.sub(r"nk: \d+", "nk: 100000", base)),
                           ("duplicate key", base.replace("  na: 2\n", "  na: 2\n  na: 2\n")),
                           ("input_range [21, 9]", re.sub(r"input_range: \[[^]]*\]", "input_range: [21, 9]", base)),
                           ("na on narx", base.replace("type: arx", "type: narx"))):
            p = self.path("known", "model.yaml")
            write(p, text)
            o = out(".yaml")
            self.add("known", ["design", "--model", p, "-o", o], o, True, "model " + name)
        default = self.read("scenarios/library/default.yaml")
        for name, text in (("x_des at 1e17", default + "x_des: {steps: [[0, 12], [1e17, 14]]}\n"),
                           ("ramp step at 1e18", default.replace("[2, 17.5]", "[1e18, 17.5]")),
                           ("second document", default + "---\nname: two\n"),
                           ("!!str number", default.replace("seed: 1", "seed: !!str 4")),
                           ("unknown tag", default.replace("seed: 1", "seed: !big 4")),
                           ("unterminated quote", default.replace('x_Meas logged"', "x_Meas logged"))):
            p = self.path("known", "scenario.yaml")
            write(p, text)
            o = out(".h5")
            self.add("known", ["run", p, "-o", o], o, True, name)
        big = "[" + ", ".join(str(1 + 1e-3 * i) for i in range(2000)) + "]"
        p = self.path("campaign", "grid.yaml")
        write(p, f"name: g\nbase: closed_loop_base.yaml\ngrid:\n  seed: {big}\n  duration_s: {big}\n  controller.ki_deg_per_in_s: {big}\n")
        o = out(".h5")
        self.add("known", ["sweep", p, "--run", "5", "-o", o], o, True, "a grid of 8e9 runs")
        d = self.path("known", "dir.h5")
        os.makedirs(d, exist_ok=True)
        for argv in (["summary", d], ["measure", d], ["export", d, "--csv", d + "-csv"], ["sweep", "show", d]):
            self.add("known", argv, None, True, argv[0] + " of a directory")
        stack = self.read("validation/regress/stack_step.yaml").replace("start_s: 0.8", "start_s: 0.2")
        stack = stack.replace("controller.yaml", os.path.join(self.src, "validation/regress/controller.yaml"))
        p = self.path("known", "scenario.yaml")
        write(p, stack)
        self.add("known", ["run", p, "--check"], None, True, "start_s inside the tare")

    def generate(self):
        self.scenarios()
        self.controller()
        self.model()
        self.calibration_and_reduced()
        self.campaigns()
        self.csv()
        self.arguments()


# --- running and judging -----------------------------------------------------------------------------------------

def judge(case, timeout_s):
    """The contract's failures of one case (an empty list when it held)."""
    if case.out and os.path.exists(case.out):
        os.remove(case.out)
    t0 = time.monotonic()
    try:
        p = subprocess.run(case.argv, stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=timeout_s)
    except subprocess.TimeoutExpired:
        return [f"hung past {timeout_s} s"]
    wall = time.monotonic() - t0
    err = p.stderr.decode("utf-8", "replace").strip()
    bad = []
    if p.returncode < 0:
        bad.append(f"killed by signal {-p.returncode}")
    elif p.returncode not in (0, 1, 2):
        bad.append(f"exit code {p.returncode}")
    if case.refuse and p.returncode != 2:
        bad.append(f"expected a refusal (exit 2), got {p.returncode}")
    if p.returncode in (1, 2):
        lines = err.split("\n")  # newlines only: a C1 control character echoed from garbage is not one
        if len(lines) != 1:
            bad.append(f"{len(lines)} lines on stderr")
        elif p.returncode == 2 and not (LOCATED.search(err) or OPTION.search(err.split(": ", 1)[-1])):
            bad.append("the refusal names no file:line:column and no argument")
        if case.out and os.path.exists(case.out):
            bad.append(f"wrote {case.out} although refused")
    if p.returncode == 2 and wall > 5.0:
        bad.append(f"took {wall:.1f} s to refuse")
    return [f"{b} [stderr: {err[:300]}]" for b in bad]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--stc", required=True, help="the stc executable")
    ap.add_argument("--source", required=True, help="the source tree (its scenarios, data, tests/vectors)")
    ap.add_argument("--work", required=True, help="a scratch folder (emptied first)")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--per-file", type=int, default=2, help="mutants per library scenario (others scale with it)")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--timeout-s", type=float, default=60.0)
    a = ap.parse_args()
    if os.path.exists(a.work):
        shutil.rmtree(a.work)
    os.makedirs(a.work)
    c = Campaign(os.path.abspath(a.stc), os.path.abspath(a.source), os.path.abspath(a.work), a.seed, a.per_file,
                 a.timeout_s)
    c.generate()
    t0 = time.monotonic()
    with concurrent.futures.ThreadPoolExecutor(a.jobs) as ex:
        results = list(ex.map(lambda k: judge(k, a.timeout_s), c.cases))
    counts = {}
    failures = 0
    for case, bad in zip(c.cases, results):
        n = counts.setdefault(case.category, [0, 0, 0])
        n[0] += 1
        n[1] += int(case.refuse)
        if bad:
            n[2] += 1
            failures += 1
            print(f"FAIL {case.category} ({case.name}): {' '.join(x[:60] for x in case.argv[1:])}")
            for b in bad:
                print("     " + b)
    print(f"{'category':<14} {'cases':>6} {'must refuse':>12} {'failed':>7}")
    for k, (n, r, f) in counts.items():
        print(f"{k:<14} {n:>6} {r:>12} {f:>7}")
    print(f"{len(c.cases)} cases, {failures} failed, seed {a.seed}, {time.monotonic() - t0:.1f} s")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
