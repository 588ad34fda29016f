#!/usr/bin/python3
"""The campaign live view (`stc sweep --live`) driven in headless Chromium, through the DevTools protocol.

    tests/app/sweep_live_view.py STC CAMPAIGN

Opens headless Chromium, then runs `stc sweep CAMPAIGN --live 127.0.0.1:0 --live-hold-s 6 -o R.h5` (a
reduced-plant campaign: its runs take milliseconds) and loads the page as soon as the address is printed.
Checks, in the DOM:
  - the page names the campaign, and once the campaign ends its table has a row per run (the campaign's size)
    and the progress says N / N;
  - the summary table appears with a row per column when the `end` event arrives;
and beside it: a second client that connects after the end still gets every row; `stc sweep` exits 0; the
results file is the same, row for row and bit for bit (`stc sweep diff`), as a sweep without --live. Then the
campaign resumed from a file holding half its runs: the page shows all of them, those marked, the progress
counting the rest, and the file ends up the same as one sweep's. Prints
what it measured; exit status 1 on a failure. The screenshot is kept as sweep_live_view.png in the working folder.
"""
import base64
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
import urllib.request

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import live_view  # noqa: E402  (Page, start_chromium, check: the run's live view test's DevTools helpers)
from live_view import Page, check, start_chromium  # noqa: E402


def rows_in_stream(url):
    """A late client: the `row` events it gets until the stream's end."""
    n = 0
    with urllib.request.urlopen(url + "stream", timeout=10) as r:
        for line in r:
            if line.startswith(b"event: row"):
                n += 1
            if line.startswith(b"event: end"):
                break
    return n


def wait_for(page, expr, timeout_s):
    deadline = time.time() + timeout_s
    while time.time() < deadline and not page.js(expr):
        time.sleep(0.05)
    return page.js(expr)


def resumed_view(stc, campaign, work, page, size):
    """A campaign resumed from a results file holding half its runs (shard 0/2): the page shows those rows too,
    marked, beside the ones this sweep runs, whose progress alone the bar counts; the file ends up whole."""
    part = os.path.join(work, "resumed.h5")
    subprocess.run([stc, "sweep", campaign, "-o", part, "--quiet", "--shard", "0/2"], stdout=subprocess.DEVNULL,
                   check=True)
    sweep = subprocess.Popen([stc, "sweep", campaign, "-o", part, "--quiet", "--live", "127.0.0.1:0",
                              "--live-hold-s", "4"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    m = re.search(r"live view: (http://\S+)", sweep.stderr.readline())
    check(m is not None, "the resumed stc sweep printed the live view's address")
    if not m:
        sweep.kill()
        return
    page.call("Page.navigate", url=m.group(1))
    ended = wait_for(page, "document.getElementById('status').textContent === 'ended'", 20)
    check(ended, "the resumed campaign's page says ended")
    n = page.js("document.getElementById('results').tBodies[0].rows.length")
    resumed = page.js("document.querySelectorAll('#results tr.resumed').length")
    done = page.js("+document.getElementById('done').textContent")
    total = page.js("+document.getElementById('total').textContent")
    present = (size + 1) // 2  # indexes 0, 2, 4, ...
    print(f"     resumed: {n} rows, {resumed} of them already in the file; progress {done} / {total}")
    check(n == size and resumed == present, f"the resumed view shows every run, {present} marked resumed: {n}, {resumed}")
    check(done == total == size - present, f"its progress counts this sweep's runs: {done} / {total}")
    check(sweep.wait(timeout=30) == 0, "the resumed stc sweep --live exited 0")


def main():
    stc, campaign = sys.argv[1], sys.argv[2]
    work = tempfile.mkdtemp(prefix="stc_sweep_live_")
    chrome, ws = start_chromium(os.path.join(work, "profile"))
    size = None
    try:
        page = Page(ws)
        page.call("Page.enable")
        t0 = time.time()
        sweep = subprocess.Popen([stc, "sweep", campaign, "-o", os.path.join(work, "live.h5"), "--quiet",
                                  "--live", "127.0.0.1:0", "--live-hold-s", "6"],
                                 stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        m = re.search(r"live view: (http://\S+)", sweep.stderr.readline())
        check(m is not None, "stc sweep printed the live view's address")
        if not m:
            sweep.kill()
            return 1
        url = m.group(1)
        page.call("Page.navigate", url=url)
        first = wait_for(page, "document.getElementById('results').tBodies[0].rows.length", 10) or 0
        name = page.js("document.getElementById('name').textContent")
        check(bool(name) and name != "stc sweep", f"the page names the campaign: {name}")
        ended = wait_for(page, "document.getElementById('status').textContent === 'ended'", 20)
        check(ended, "the page says ended once the campaign is done")
        n = page.js("document.getElementById('results').tBodies[0].rows.length")
        size = page.js("+document.getElementById('total').textContent")
        done = page.js("+document.getElementById('done').textContent")
        print(f"     rows in the table at the first look {first}, at the end {n}; {time.time() - t0:.2f} s from the start")
        check(n == size and size > 0 and done == size, f"the table has a row per run: {n} rows, progress {done} / {size}")
        summary = page.js("document.getElementById('summary').style.display === 'block' && "
                          "document.getElementById('summary_table').tBodies[0].rows.length")
        cols = page.js("columns.length")
        check(summary == cols and cols > 0, f"the summary table is shown, a row per column: {summary} of {cols}")
        failed = page.js("document.querySelectorAll('#results tr.failed').length")
        check(failed == 0, f"no run is marked failed: {failed}")
        shot = base64.b64decode(page.call("Page.captureScreenshot", format="png")["data"])
        with open("sweep_live_view.png", "wb") as f:
            f.write(shot)
        late = rows_in_stream(url)
        check(late == size, f"a client connecting after the end gets every row: {late}")
        rc = sweep.wait(timeout=30)
        check(rc == 0, f"stc sweep --live exited {rc}")
        resumed_view(stc, campaign, work, page, size)
    finally:
        chrome.kill()
        chrome.wait()
    subprocess.run([stc, "sweep", campaign, "-o", os.path.join(work, "plain.h5"), "--quiet"],
                   stdout=subprocess.DEVNULL, check=True)
    diff = subprocess.run([stc, "sweep", "diff", os.path.join(work, "live.h5"), os.path.join(work, "plain.h5")],
                          capture_output=True, text=True)
    show = subprocess.run([stc, "sweep", "show", os.path.join(work, "live.h5"), "--json"], capture_output=True, text=True)
    m = re.search(r'"campaign_runs": (\d+)', show.stdout)
    check(m is not None and int(m.group(1)) == size, f"the campaign has {m.group(1) if m else '?'} runs, the page showed {size}")
    check(diff.returncode == 0, f"the results file is that of a sweep without --live: {diff.stdout.strip()}")
    diff = subprocess.run([stc, "sweep", "diff", os.path.join(work, "resumed.h5"), os.path.join(work, "plain.h5")],
                          capture_output=True, text=True)
    check(diff.returncode == 0, f"the resumed results file is that of one sweep: {diff.stdout.strip()}")
    shutil.rmtree(work, ignore_errors=True)
    fails = live_view.FAIL
    print("FAILED: " + "; ".join(fails) if fails else "all checks passed")
    return 1 if fails else 0


if __name__ == "__main__":
    sys.exit(main())
