#!/usr/bin/env python3
"""`myospace interactive` against a WebSocket client (tests/view/ws_client.py).

Runs the planar-arm reach (data/scenarios/reach.xml) and checks:
  - the first line printed is the URL; the listening socket is 127.0.0.1 only (/proc/net/tcp);
  - GET / serves the live page (no external URL); a foreign Origin is refused (403);
  - after the scenario's own reach (t > 1.2 s) the hand target is moved to (0.14, 0.57) m by
    a 0.3 s goal move; the streamed hand position gets within 5 mm of it within 1.0 s of
    simulated time after the command (the servo: kx = 100 1/s^2, kv = 20 1/s, critically
    damped at 10 rad/s: a 0.3 s minimum-jerk move is tracked to a few mm and the rest decays
    as (1 + 10 t) e^(-10 t), under 5 mm of a 5 cm move within ~0.5 s after the move ends;
    1.0 s leaves room for the muscles' activation lag);
  - malformed messages (not JSON, an unknown task, a 2-vector force, an unknown type, a
    binary frame) each get an error back, and the simulation goes on streaming;
  - a push shows its force in the frames;
  - the live page in headless chromium (DevTools protocol, cdp_client.py) draws the frames;
    a mouse drag of the green target moves the goal, a click on the forearm pushes it;
  - SIGINT ends the process within 1 s with status 0.
Usage: interactive_test.py MYOSPACE_CLI SOURCE_ROOT
"""
import json
import math
import os
import shutil
import signal
import subprocess
import sys
import time
import urllib.request

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from ws_client import WebSocket  # noqa: E402

failures = []


def check(condition, what):
    print(("ok    " if condition else "FAIL  ") + what, flush=True)
    if not condition:
        failures.append(what)


def listening_addresses(port):
    """Local addresses (hex ip, state) of TCP sockets on `port` in LISTEN state (0A)."""
    out = []
    for table in ("/proc/net/tcp", "/proc/net/tcp6"):
        try:
            lines = open(table).read().splitlines()[1:]
        except OSError:
            continue
        for line in lines:
            fields = line.split()
            ip, p = fields[1].split(":")
            if int(p, 16) == port and fields[3] == "0A":
                out.append((table, ip))
    return out


def frames_until(ws, predicate, limit_s=20):
    """Reads messages until predicate(frame_message) is true; returns it (and the others seen)."""
    seen = []
    deadline = time.time() + limit_s
    while time.time() < deadline:
        m = ws.recv_json()
        seen.append(m)
        if m.get("type") == "frame" and predicate(m):
            return m, seen
    raise TimeoutError("no such frame within %g s of wall time" % limit_s)


def browser_part(port, ws, hand_of):
    """The live page in headless chromium: it draws the streamed frames; a mouse drag of the
    green target moves the task goal; a click on the forearm pushes it (the page's 20 N)."""
    if shutil.which("chromium") is None:
        if os.environ.get("CI") == "true":
            check(False, "chromium is installed under CI=true (.ci/run installs it)")
        else:
            print("SKIPPED: chromium is not installed; the live page was not driven (apt-get install chromium)")
        return
    from cdp_client import Chromium
    browser = Chromium("http://127.0.0.1:%d/" % port)
    try:
        deadline = time.time() + 60
        state = None
        while time.time() < deadline and state != "ready":
            state = browser.evaluate("document.body.getAttribute('data-state')")
            time.sleep(0.2)
        check(state == "ready", "the live page connects and draws (data-state %s)" % state)
        time.sleep(0.5)  # a few frames drawn
        check(browser.evaluate("document.body.getAttribute('data-error')") is None, "no script error on the live page")
        clock = browser.evaluate("document.getElementById('clock').textContent")
        check(clock is not None and clock != "t = 0.000 s", "the page shows the streamed time: " + str(clock))
        start = None
        while start is None and time.time() < deadline:
            start = browser.evaluate("window.myospaceViewer.targetOnScreen(0)")
        check(start is not None, "the page draws the hand target")
        if start is None:
            return
        m, _ = frames_until(ws, lambda m: True)
        before = m["frame"]["g"][0][:2]
        # drag the target 40 px right and 30 px up (screen y down)
        x, y = start["x"], start["y"]
        browser.mouse("mousePressed", x, y)
        for k in range(1, 9):
            browser.mouse("mouseMoved", x + 5 * k, y - 3.75 * k)
            time.sleep(0.06)
        browser.mouse("mouseReleased", x + 40, y - 30)
        m, _ = frames_until(ws, lambda m: math.dist(m["frame"]["g"][0][:2], before) > 0.01, limit_s=10)
        after = m["frame"]["g"][0][:2]
        print("dragged target: %s -> %s" % (before, after))
        check(after[0] > before[0] and after[1] > before[1], "a drag on the page moves the task goal right and up")
        forearm = browser.evaluate("window.myospaceViewer.bodyOnScreen(2)")
        browser.mouse("mousePressed", forearm["x"], forearm["y"])
        browser.mouse("mouseReleased", forearm["x"], forearm["y"])
        m, _ = frames_until(ws, lambda m: len(m["frame"]["f"]) > 0, limit_s=10)
        check(abs(m["frame"]["f"][0][3] - 20) < 1e-9, "a click on the forearm pushes it with the page's 20 N")
    finally:
        browser.close()


def main():
    cli, root = sys.argv[1], sys.argv[2]
    scenario = os.path.join(root, "data", "scenarios", "reach.xml")
    proc = subprocess.Popen([cli, "interactive", scenario, "--port", "0"], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)
    try:
        line = proc.stdout.readline().strip()
        print("first line:", line)
        check(line.startswith("myospace interactive: http://127.0.0.1:"), "the first line prints the URL")
        port = int(line.split("http://127.0.0.1:")[1].split("/")[0])
        addresses = listening_addresses(port)
        check(addresses == [("/proc/net/tcp", "0100007F")], "bound to 127.0.0.1 only: %s" % addresses)

        page = urllib.request.urlopen("http://127.0.0.1:%d/" % port, timeout=10).read().decode()
        check('"mode":"live"' in page and "THREE" in page, "GET / serves the live page")
        check("ws://' + location.host" in page, "the page connects back to the server it came from")
        foreign = WebSocket(port, origin="http://example.com")
        check("403" in foreign.status and not foreign.accepted, "a foreign Origin is refused: " + foreign.status)
        foreign.sock.close()

        ws = WebSocket(port)
        check(ws.accepted, "the WebSocket handshake (Sec-WebSocket-Accept)")
        scene = ws.recv_json()
        check(scene.get("type") == "scene", "the scene comes first")
        hand = scene["scene"]["stations"].index("hand")

        def hand_of(m):
            s = m["frame"]["s"]
            return s[3 * hand], s[3 * hand + 1]

        m, _ = frames_until(ws, lambda m: m["frame"]["t"] > 1.2)
        goal = (0.14, 0.57)
        sent_at = m["frame"]["t"]
        ws.send_text(json.dumps({"type": "target", "task": "hand", "x": goal[0], "y": goal[1], "z": 0, "duration": 0.3}))
        m, _ = frames_until(ws, lambda m: math.dist(hand_of(m), goal) < 0.005 or m["frame"]["t"] > sent_at + 3)
        reached = m["frame"]["t"] - sent_at
        print("hand within 5 mm of the new target %.3f s (simulated) after the command; rtf %.2f" % (reached, m["rtf"]))
        check(math.dist(hand_of(m), goal) < 0.005 and reached <= 1.0,
              "the hand reaches the new target within 1.0 s (took %.3f s)" % reached)
        # once the 0.3 s goal move is over the target is the goal (to the 1e-4 m of the stream)
        m, _ = frames_until(ws, lambda m: m["frame"]["t"] >= sent_at + 0.35)
        target = m["frame"]["g"][0]
        check(abs(target[0] - goal[0]) <= 1e-4 and abs(target[1] - goal[1]) <= 1e-4,
              "the streamed target is the new goal after its move: %s" % target)
        check(math.dist(hand_of(m), goal) < 0.005, "the hand stays within 5 mm of it")

        bad = ['not json{', '{"type":"target","task":"elbow","x":1,"y":2}', '{"type":"push","body":"hand","force":[1,2]}',
               '{"type":"fly"}', '{"type":"target","task":"hand","x":1e999,"y":0}', '[1,2]']
        for text in bad:
            ws.send_text(text)
        ws.send_frame(0x2, b"\x00\x01")
        errors = []
        t_before = m["frame"]["t"]
        deadline = time.time() + 10
        last_t = t_before
        while len(errors) < len(bad) + 1 and time.time() < deadline:
            msg = ws.recv_json()
            if msg["type"] == "error":
                errors.append(msg["message"])
            elif msg["type"] == "frame":
                last_t = msg["frame"]["t"]
        for e in errors:
            print("  error:", e)
        check(len(errors) == len(bad) + 1, "each malformed message is answered with an error (%d of %d)" % (len(errors), len(bad) + 1))
        m, _ = frames_until(ws, lambda m: m["frame"]["t"] > last_t + 0.2)
        check(proc.poll() is None and m["frame"]["t"] > t_before, "the run goes on after them (t = %.3f s)" % m["frame"]["t"])

        ws.send_text(json.dumps({"type": "push", "body": "hand", "force": [5, 0, 0], "duration": 0.2}))
        m, _ = frames_until(ws, lambda m: len(m["frame"]["f"]) > 0, limit_s=5)
        check(abs(m["frame"]["f"][0][3] - 5) < 1e-9, "the push appears as a 5 N force in the frames")

        browser_part(port, ws, hand_of)

        ws.send_text('{"type":"pause"}')
        m, _ = frames_until(ws, lambda m: m.get("paused") is True, limit_s=5)
        paused_t = m["frame"]["t"]
        time.sleep(0.3)
        ws.send_text('{"type":"reset"}')
        m, _ = frames_until(ws, lambda m: m["frame"]["t"] < paused_t, limit_s=5)
        check(m["frame"]["t"] == 0, "reset goes back to t = 0")
        ws.close()

        start = time.time()
        proc.send_signal(signal.SIGINT)
        try:
            status = proc.wait(timeout=5)
        except subprocess.TimeoutExpired:
            status = None
        took = time.time() - start
        print("exit after SIGINT: %.3f s, status %s" % (took, status))
        check(status == 0 and took < 1.0, "SIGINT stops it within 1 s with status 0")
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
        err = proc.stderr.read()
        if err:
            print("stderr:\n" + err)
    if failures:
        print("%d check(s) failed" % len(failures))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
