"""Headless chromium driven over the DevTools protocol (a WebSocket, ws_client.py): load a
page, evaluate JavaScript, dispatch mouse events. For the interactive-mode test."""
import json
import shutil
import subprocess
import tempfile
import threading
import time
import urllib.request

from ws_client import WebSocket


class Chromium:
    def __init__(self, url, width=1200, height=700):
        self.profile = tempfile.mkdtemp(prefix="myospace_cdp_")
        self.proc = subprocess.Popen(
            ["chromium", "--headless", "--no-sandbox", "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
             "--disable-background-networking", "--disable-component-update", "--disable-sync", "--no-first-run",
             "--user-data-dir=" + self.profile, "--remote-debugging-port=0", "--window-size=%d,%d" % (width, height), url],
            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        port = None
        deadline = time.time() + 60
        while port is None and time.time() < deadline:
            line = self.proc.stderr.readline()
            if not line:
                break
            if "DevTools listening on ws://127.0.0.1:" in line:
                port = int(line.split("ws://127.0.0.1:")[1].split("/")[0])
        if port is None:
            self.close()
            raise RuntimeError("chromium did not start its DevTools server")
        # keep reading its stderr: a full pipe would block chromium
        threading.Thread(target=lambda: [None for _ in self.proc.stderr], daemon=True).start()
        targets = json.load(urllib.request.urlopen("http://127.0.0.1:%d/json/list" % port, timeout=30))
        page = [t for t in targets if t["type"] == "page"][0]
        self.ws = WebSocket(port, path=page["webSocketDebuggerUrl"].split(str(port), 1)[1], timeout=90)
        self.next_id = 0

    def call(self, method, params=None):
        self.next_id += 1
        self.ws.send_text(json.dumps({"id": self.next_id, "method": method, "params": params or {}}))
        while True:
            m = self.ws.recv_json()
            if m.get("id") == self.next_id:
                if "error" in m:
                    raise RuntimeError("%s: %s" % (method, m["error"]))
                return m.get("result", {})

    def evaluate(self, expression):
        r = self.call("Runtime.evaluate", {"expression": expression, "returnByValue": True})
        return r.get("result", {}).get("value")

    def mouse(self, kind, x, y):
        self.call("Input.dispatchMouseEvent", {"type": kind, "x": x, "y": y, "button": "left",
                                               "buttons": 1 if kind != "mouseReleased" else 0, "clickCount": 1})

    def close(self):
        try:
            self.ws.close()
        except Exception:
            pass
        self.proc.terminate()
        try:
            self.proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait()
        shutil.rmtree(self.profile, ignore_errors=True)
