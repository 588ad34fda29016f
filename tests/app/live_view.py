#!/usr/bin/python3
"""The live view driven in headless Chromium (Debian's `chromium`), through the DevTools protocol.

    tests/app/live_view.py STC_RIG SCENARIO

Runs `stc-rig SCENARIO --no-rt --live 127.0.0.1:0` (the sim backend, paced by the clock), opens the page in
headless Chromium and checks, while the run goes:
  - the page loads, says "running", and its frame count grows between two looks (the stream updates);
  - a screenshot shows the plots with data: in the x_LE canvas the estimate's blue, in the ramp canvas the
    command's orange, in the bars canvas the stations' blue, counted by pixels of the PNG, not by the DOM;
and after the loop stops:
  - the safe-state banner is shown, no later than 200 ms after the loop stopped (the loop's stop time, on this
    machine's clock, comes with the `stopped` event; the page records when it showed the banner);
  - the end event's table is there, and stc-rig exits 0.
Then `stc view` serves the run's log: the page gets every frame (one per 20 ms of the run), ends, and its time
slider moves the plots' window. A second client reads the event stream at the same time (two viewers attached). Prints what it measured; exit
status 1 on a failure. The screenshot is kept as live_view.png in the working folder.
"""
import base64
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import threading
import time
import urllib.request

import matplotlib.image as mpimg
import numpy as np
import websocket

FAIL = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        FAIL.append(what)


class Page:
    """One Chromium tab over the DevTools protocol: send a command, wait for its answer."""

    def __init__(self, ws_url):
        self.ws = websocket.create_connection(ws_url, timeout=20)
        self.n = 0

    def call(self, method, **params):
        self.n += 1
        self.ws.send(json.dumps({"id": self.n, "method": method, "params": params}))
        while True:
            msg = json.loads(self.ws.recv())
            if msg.get("id") == self.n:
                if "error" in msg:
                    raise RuntimeError(f"{method}: {msg['error']}")
                return msg.get("result", {})

    def js(self, expr):
        r = self.call("Runtime.evaluate", expression=expr, returnByValue=True)
        return r.get("result", {}).get("value")


def start_chromium(profile):
    exe = shutil.which("chromium") or shutil.which("chromium-browser")
    if not exe:
        print("FAIL no chromium (apt-get install chromium)")
        sys.exit(1)
    proc = subprocess.Popen([exe, "--headless=new", "--no-sandbox", "--disable-gpu", "--no-first-run",
                             "--remote-debugging-port=0", "--user-data-dir=" + profile, "--window-size=1280,900",
                             "about:blank"], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    port_file = os.path.join(profile, "DevToolsActivePort")
    for _ in range(300):
        if os.path.exists(port_file) and open(port_file).read().count("\n") >= 1:
            break
        time.sleep(0.05)
    port = int(open(port_file).read().split("\n")[0])
    for _ in range(100):
        try:
            tabs = json.load(urllib.request.urlopen(f"http://127.0.0.1:{port}/json/list", timeout=2))
            pages = [t for t in tabs if t.get("type") == "page"]
            if pages:
                return proc, pages[0]["webSocketDebuggerUrl"]
        except OSError:
            pass
        time.sleep(0.05)
    raise RuntimeError("Chromium opened no page")


def read_stream(url, out):
    """The second viewer: counts the frames events it receives until the stream ends."""
    n = 0
    try:
        with urllib.request.urlopen(url + "stream", timeout=30) as r:
            for line in r:
                if line.startswith(b"event: frames"):
                    n += 1
                if line.startswith(b"event: end"):
                    break
    except OSError as e:
        out["error"] = str(e)
    out["events"] = n


def colour_pixels(png, rect, rgb, tol=40):
    """How many pixels of the screenshot inside rect (CSS px, device scale 1) are within tol of rgb."""
    x, y, w, h = (int(round(v)) for v in rect)
    crop = png[y:y + h, x:x + w, :3]
    if crop.dtype != np.uint8:
        crop = (crop * 255).round()
    d = np.abs(crop.astype(int) - np.array(rgb)).max(axis=2)
    return int((d <= tol).sum())


def check_view(page, stc, log):
    """`stc view LOG`: every frame of the finished run, then the slider picks the window."""
    view = subprocess.Popen([stc, "view", log, "--live", "127.0.0.1:0", "--hold-s", "30"], stderr=subprocess.PIPE, text=True)
    try:
        m = re.search(r"(http://\S+)", view.stderr.readline())
        check(m is not None, "stc view printed its address")
        page.call("Page.navigate", url=m.group(1))
        deadline = time.time() + 10
        while time.time() < deadline and not (page.js("document.getElementById('status').textContent") or "").startswith("ended"):
            time.sleep(0.05)
        n = page.js("frames.length") or 0
        check(195 <= n <= 205, f"stc view sent every frame of the 4 s run: {n} (200 expected)")
        page.js("const s = document.getElementById('slider'); s.value = 2; s.dispatchEvent(new Event('input'));")
        time.sleep(0.2)
        tv = page.js("document.getElementById('tview').textContent")
        check(tv is not None and abs(float(tv) - 2.0) <= 0.02, f"the slider moves the window's end to {tv} s (2 asked)")
    finally:
        view.terminate()
        check(view.wait(timeout=10) == 0, "stc view ends 0 on SIGTERM")


def main():
    stc_rig, scenario, stc = sys.argv[1], sys.argv[2], sys.argv[3]
    work = tempfile.mkdtemp(prefix="stc_live_")
    rig = subprocess.Popen([stc_rig, scenario, "--no-rt", "--live", "127.0.0.1:0", "--live-hold-s", "3",
                            "-o", os.path.join(work, "run.h5")], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    url = None
    for line in rig.stderr:
        m = re.search(r"live view: (http://\S+)", line)
        if m:
            url = m.group(1)
            break
    check(url is not None, "stc-rig printed the live view's address")
    if not url:
        rig.kill()
        return 1
    viewer = {}
    t = threading.Thread(target=read_stream, args=(url, viewer))
    t.start()
    chrome, ws = start_chromium(os.path.join(work, "profile"))
    try:
        page = Page(ws)
        page.call("Page.enable")
        page.call("Page.navigate", url=url)
        deadline = time.time() + 10
        while time.time() < deadline and (page.js("document.getElementById('status').textContent") or "") != "running":
            time.sleep(0.05)
        check(page.js("document.getElementById('status').textContent") == "running", "the page loads and says running")
        time.sleep(0.8)
        n1 = page.js("+document.getElementById('frames').textContent")
        time.sleep(0.5)
        n2 = page.js("+document.getElementById('frames').textContent")
        check(n2 is not None and n1 is not None and n2 > n1 > 0, f"the stream updates the page (frames {n1} -> {n2} in 0.5 s)")
        shot = base64.b64decode(page.call("Page.captureScreenshot", format="png")["data"])
        with open("live_view.png", "wb") as f:
            f.write(shot)
        png = mpimg.imread(os.path.abspath("live_view.png"), format="png")
        rects = page.js("Object.fromEntries(['le','ramp','bars'].map(id => { const r = document.getElementById(id)"
                        ".getBoundingClientRect(); return [id, [r.x, r.y, r.width, r.height]]; }))")
        running = page.js("document.getElementById('status').textContent") == "running"
        blue = colour_pixels(png, rects["le"], (34, 102, 204))
        orange = colour_pixels(png, rects["ramp"], (238, 136, 0))
        bars = colour_pixels(png, rects["bars"], (68, 119, 170))
        check(running, "the screenshot was taken while the run was going")
        check(blue > 200, f"x_LE plot has data: {blue} estimate-blue pixels")
        check(orange > 100, f"ramp plot has data: {orange} command-orange pixels")
        check(bars > 2000, f"station bars drawn: {bars} bar-blue pixels")
        deadline = time.time() + 30
        while time.time() < deadline and not page.js("document.getElementById('safe').dataset.shownEpochMs"):
            time.sleep(0.05)
        stop = page.js("+document.getElementById('safe').dataset.stopEpochMs")
        shown = page.js("+document.getElementById('safe').dataset.shownEpochMs")
        latency = shown - stop if stop and shown else None
        check(latency is not None and latency <= 200,
              f"the safe state shown {latency if latency is None else round(latency, 1)} ms after the loop stopped (<= 200)")
        check("SAFE STATE" in (page.js("document.getElementById('safe').textContent") or ""), "the banner says SAFE STATE")
        deadline = time.time() + 10
        while time.time() < deadline and (page.js("document.getElementById('summary').rows.length") or 0) < 5:
            time.sleep(0.05)
        check((page.js("document.getElementById('summary').rows.length") or 0) >= 5, "the run's end table is shown")
        rc = rig.wait(timeout=60)
        check(rc == 0, f"stc-rig exited {rc}")
        check_view(page, stc, os.path.join(work, "run.h5"))
    finally:
        chrome.kill()
        chrome.wait()
    t.join(timeout=30)
    check(viewer.get("events", 0) > 5 and "error" not in viewer,
          f"a second viewer got {viewer.get('events', 0)} frames events {viewer.get('error', '')}")
    shutil.rmtree(work, ignore_errors=True)
    print("FAILED: " + "; ".join(FAIL) if FAIL else "all checks passed")
    return 1 if FAIL else 0


if __name__ == "__main__":
    sys.exit(main())
