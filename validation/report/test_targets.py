#!/usr/bin/python3
"""The fidelity targets' tolerance logic (targets.judge / interval / load) on synthetic values; no simulation.
Exit 1 on a mismatch. CTest `python.targets` (part of `make test`, under a second)."""
import math
import os
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import targets as T  # noqa: E402

failures = 0


def check(name, got, want):
    global failures
    ok = got == want if not isinstance(want, float) else (abs(got - want) <= 1e-9 or (math.isinf(want) and got == want))
    failures += not ok
    print(f"{'PASS' if ok else 'FAIL'}: {name}: {got!r} (want {want!r})")


def j(v, pub, tol):
    return T.judge(v, pub, tol)


# rel: ±20 % of 0.8263 → [0.66104, 0.99156]; the residual is (v − pub) / (0.2 pub).
check("rel inside", j(0.95, 0.8263, {"rel": 0.2})[0], True)
check("rel outside", j(1.0, 0.8263, {"rel": 0.2})[0], False)
check("rel lower edge passes", j(0.8263 * 0.8, 0.8263, {"rel": 0.2})[0], True)
check("rel residual", j(0.8263 * 1.1, 0.8263, {"rel": 0.2})[1], 0.5)
# rel on a band: ±30 % of 52–61 → [36.4, 79.3].
lo, hi = T.interval([52, 61], {"rel": 0.3})
check("band lo", round(lo, 6), 36.4)
check("band hi", round(hi, 6), 79.3)
check("band 190 fails", j(190.0, [52, 61], {"rel": 0.3})[0], False)
check("band 40 passes", j(40.0, [52, 61], {"rel": 0.3})[0], True)
check("band residual at hi", j(79.3, [52, 61], {"rel": 0.3})[1], 1.0)
# abs: 0.1 in of 0.30.
check("abs inside", j(0.39, 0.30, {"abs": 0.1})[0], True)
check("abs outside", j(0.41, 0.30, {"abs": 0.1})[0], False)
check("abs residual", j(0.25, 0.30, {"abs": 0.1})[1], -0.5)
# range.
check("range inside", j(0.6, [0.45, 0.8], {"range": [0.45, 0.8]})[0], True)
check("range below", j(0.44, [0.45, 0.8], {"range": [0.45, 0.8]})[0], False)
check("range residual centre", j(0.625, [0.45, 0.8], {"range": [0.45, 0.8]})[1], 0.0)
check("range residual above", j(0.975, [0.45, 0.8], {"range": [0.45, 0.8]})[1], 2.0)
# max / min: one-sided, residual 0 while passing.
check("max pass", j(1.0, 1, {"max": 1}), (True, 0.0, "≤ 1"))
check("max fail", j(3.0, 1, {"max": 1})[:2], (False, 2.0))
check("max 0 fail", j(2.0, 0, {"max": 0})[:2], (False, 2.0))
check("min pass", j(0.5, 0.42, {"min": 0.42})[:2], (True, 0.0))
check("min fail", j(0.21, 0.42, {"min": 0.42})[:2], (False, 0.5))
# ordered.
check("ordered pass", j([0.0, 18.9, 20.3], [0, 18.9, 20.3], {"ordered": True})[:2], (True, 0.0))
check("ordered tie fails", j([1.0, 1.0, 2.0], [0, 1, 2], {"ordered": True})[0], False)
check("ordered fail", j([3.0, 1.0, 2.0], [0, 1, 2], {"ordered": True})[0], False)
check("ordered fail residual > 1", j([3.0, 1.0, 2.0], [0, 1, 2], {"ordered": True})[1] > 1, True)
check("decreasing", j([3.0, 2.0, 1.0], [3, 2, 1], {"ordered": "decreasing"})[0], True)
# NaN fails.
check("nan fails", j(float("nan"), 0.5, {"abs": 0.1})[0], False)
check("nan list fails", j([float("nan"), 1.0], [0, 1], {"ordered": True})[0], False)
# The shipped targets file loads and names only known statistics; a bad tolerance is refused.
ts = T.load()
check("targets load", len(ts) > 30, True)
check("ids unique", len({t["id"] for t in ts}), len(ts))
with tempfile.NamedTemporaryFile("w", suffix=".yaml", delete=False) as f:
    f.write("targets:\n  - {id: a, quantity: q, source: s, statistic: open_loop_std, args: {run: x}, published: 1,"
            " tolerance: {rel: 0.1, abs: 0.2}}\n")
try:
    T.load(f.name)
    check("two tolerances refused", False, True)
except ValueError:
    check("two tolerances refused", True, True)
finally:
    os.unlink(f.name)
# verdict_markdown on synthetic rows: one failing fidelity row is named.
rows = [{"id": "a", "quantity": "q", "source": "s", "published": 1.0, "tolerance_text": "±10 %", "value": 1.5,
         "spread": 0.1, "seeds": 2, "pass": False, "fidelity": True},
        {"id": "b", "quantity": "q", "source": "s", "published": [0, 1], "tolerance_text": "increasing",
         "value": [0.0, 1.0], "spread": [0, 0], "seeds": 2, "pass": True, "fidelity": False}]
md = T.verdict_markdown(rows)
check("verdict names the failing id", "failing fidelity rows: a." in md, True)
check("verdict info row", "pass (info)" in md, True)
print(f"{failures} failed" if failures else "all pass")
sys.exit(1 if failures else 0)
