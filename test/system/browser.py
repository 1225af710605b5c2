#!/usr/bin/env python3
"""A headless Chromium driven over the DevTools protocol on a pipe (no
websocket library needed): load a page, wait until a JavaScript condition
holds, print what an expression returns, save a screenshot, and fail on any
error in the browser's console.

  browser.py URL --until 'JS BOOLEAN' --show 'JS VALUE' [--seconds 60] [--screenshot FILE]

Exit 0 when the condition held and the console had no error; 1 otherwise.
"""
import argparse
import base64
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time


class Chromium:
    def __init__(self):
        exe = shutil.which("chromium") or shutil.which("chromium-browser")
        if not exe:
            sys.exit("browser.py: no chromium (deploy/install-deps.sh installs it)")
        self.profile = tempfile.mkdtemp(prefix="lost-chromium-")
        to_browser_r, self.to_browser = os.pipe()
        self.from_browser, from_browser_w = os.pipe()
        # The protocol's pipe is fd 3 (commands in) and fd 4 (answers out).
        flags = ["--headless", "--no-sandbox", "--disable-gpu", "--no-first-run", "--no-default-browser-check",
                 "--disable-extensions", "--remote-debugging-pipe", "--user-data-dir=" + self.profile,
                 "--window-size=1400,1100", "about:blank"]
        self.proc = subprocess.Popen(
            ["sh", "-c", f'exec "$0" "$@" 3<&{to_browser_r} 4>&{from_browser_w}', exe] + flags,
            pass_fds=(to_browser_r, from_browser_w), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        os.close(to_browser_r)
        os.close(from_browser_w)
        os.set_blocking(self.from_browser, False)
        self.buffer = b""
        self.next_id = 0
        self.events = []

    def close(self):
        self.proc.kill()
        self.proc.wait()
        shutil.rmtree(self.profile, ignore_errors=True)

    def _messages(self, timeout):
        end = time.time() + timeout
        while time.time() < end:
            try:
                chunk = os.read(self.from_browser, 1 << 20)
            except BlockingIOError:
                chunk = None
            if chunk == b"":
                raise RuntimeError("chromium closed its pipe")
            if chunk:
                self.buffer += chunk
            while b"\0" in self.buffer:
                raw, self.buffer = self.buffer.split(b"\0", 1)
                yield json.loads(raw)
            if not chunk:
                time.sleep(0.02)

    def call(self, method, params=None, session=None, timeout=30):
        self.next_id += 1
        message = {"id": self.next_id, "method": method, "params": params or {}}
        if session:
            message["sessionId"] = session
        os.write(self.to_browser, json.dumps(message).encode() + b"\0")
        for m in self._messages(timeout):
            if m.get("id") == self.next_id:
                if "error" in m:
                    raise RuntimeError(f"{method}: {m['error']}")
                return m.get("result", {})
            if "method" in m:
                self.events.append(m)
        raise RuntimeError(f"{method}: no answer in {timeout} s")


def console_errors(events):
    errors = []
    for e in events:
        p = e.get("params", {})
        if e["method"] == "Runtime.exceptionThrown":
            d = p["exceptionDetails"]
            errors.append("exception: " + d.get("exception", {}).get("description", d.get("text", "")))
        elif e["method"] == "Runtime.consoleAPICalled" and p.get("type") in ("error", "assert"):
            errors.append("console.error: " + " ".join(str(a.get("value", a.get("description", ""))) for a in p["args"]))
        elif e["method"] == "Log.entryAdded" and p["entry"].get("level") == "error":
            errors.append("log: " + p["entry"].get("text", "") + " " + p["entry"].get("url", ""))
    return errors


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("url")
    ap.add_argument("--until", required=True, help="a JavaScript expression: done when true")
    ap.add_argument("--show", default="null", help="a JavaScript expression printed (as JSON) at the end")
    ap.add_argument("--seconds", type=float, default=60.0)
    ap.add_argument("--screenshot")
    args = ap.parse_args()
    browser = Chromium()
    try:
        target = browser.call("Target.getTargets")["targetInfos"]
        page = next(t for t in target if t["type"] == "page")
        session = browser.call("Target.attachToTarget", {"targetId": page["targetId"], "flatten": True})["sessionId"]
        for domain in ("Runtime.enable", "Log.enable", "Page.enable"):
            browser.call(domain, session=session)
        browser.call("Page.navigate", {"url": args.url}, session=session)
        held = False
        end = time.time() + args.seconds
        while time.time() < end:
            result = browser.call("Runtime.evaluate", {"expression": f"Boolean({args.until})", "returnByValue": True},
                                  session=session)
            if result.get("result", {}).get("value") is True:
                held = True
                break
            time.sleep(0.5)
        shown = browser.call("Runtime.evaluate", {"expression": f"JSON.stringify({args.show})", "returnByValue": True},
                             session=session)
        print("browser: " + str(shown.get("result", {}).get("value")))
        if args.screenshot:
            shot = browser.call("Page.captureScreenshot", {"format": "png"}, session=session)
            with open(args.screenshot, "wb") as f:
                f.write(base64.b64decode(shot["data"]))
        errors = console_errors(browser.events)
        for e in errors:
            print("browser console: " + e)
        if not held:
            print(f"browser: '{args.until}' did not hold within {args.seconds:.0f} s")
        return 0 if held and not errors else 1
    finally:
        browser.close()


if __name__ == "__main__":
    sys.exit(main())
