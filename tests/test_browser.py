"""The class summary and a student report in a real browser (headless Chromium).

`grader grade` writes a small class into ``tmp_path``; Chromium loads the pages from disk
and is driven over the DevTools protocol on a pipe (``--remote-debugging-pipe``, standard
library only). Checked: no console error, uncaught exception or error log entry; the SVG
charts are in the DOM and laid out with a size; the student table is sortable by clicking
a heading; the page does not overflow a phone's width; printing works; and a 1200×1600
screenshot, decoded here with zlib, is not one flat colour.

Skipped only when there is no ``chromium`` on the PATH (CI installs it: ``.ci/run``).
"""

from __future__ import annotations

import base64
import fcntl
import json
import os
import select
import shutil
import signal
import struct
import subprocess
import sys
import time
import zlib
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest

ROOT = Path(__file__).resolve().parent.parent
BANK = ROOT / "tests" / "data" / "bank"
CHROMIUM = shutil.which("chromium")
TIMEOUT = 30.0          # seconds for any one browser step
HOSTILE = '<img src=x onerror="boom()">'

pytestmark = pytest.mark.skipif(CHROMIUM is None,
                                reason="no chromium binary on the PATH (Debian package "
                                       "'chromium'; .ci/run installs it)")

FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync",
         "--disable-extensions", "--hide-scrollbars", "--mute-audio",
         "--enable-logging=stderr", "--v=0"]


# --- a small DevTools-protocol client over a pipe --------------------------------------------

class BrowserError(AssertionError):
    pass


class Browser:
    """Chromium with ``--remote-debugging-pipe``: it reads commands on fd 3 and writes
    replies and events on fd 4, each a JSON object ended by a NUL byte."""

    def __init__(self, profile: Path, log: Path) -> None:
        to_child_r, self._to_child = os.pipe()
        self._from_child, from_child_w = os.pipe()
        # copies above 10, so that the dup2s onto 3 and 4 cannot clobber each other
        src_r = fcntl.fcntl(to_child_r, fcntl.F_DUPFD_CLOEXEC, 10)
        src_w = fcntl.fcntl(from_child_w, fcntl.F_DUPFD_CLOEXEC, 10)
        self._log = open(log, "wb")  # noqa: SIM115 - closed in close()
        devnull = os.open(os.devnull, os.O_RDONLY)
        actions = [(os.POSIX_SPAWN_DUP2, devnull, 0),
                   (os.POSIX_SPAWN_DUP2, self._log.fileno(), 1),
                   (os.POSIX_SPAWN_DUP2, self._log.fileno(), 2),
                   (os.POSIX_SPAWN_DUP2, src_r, 3),
                   (os.POSIX_SPAWN_DUP2, src_w, 4)]
        args = [str(CHROMIUM), *FLAGS, f"--user-data-dir={profile}",
                "--remote-debugging-pipe", "about:blank"]
        try:
            self.pid = os.posix_spawn(str(CHROMIUM), args, dict(os.environ),
                                      file_actions=actions, setsid=True)
        finally:
            for fd in (to_child_r, from_child_w, src_r, src_w, devnull):
                os.close(fd)
        self._buffer = b""
        self._next = 0
        self.events: list[dict[str, Any]] = []
        self.session = ""

    # wire
    def _send(self, message: dict[str, Any]) -> None:
        data = json.dumps(message).encode() + b"\0"
        deadline = time.monotonic() + TIMEOUT
        while data:
            if time.monotonic() > deadline:
                raise BrowserError("timed out writing to chromium")
            _, ready, _ = select.select([], [self._to_child], [], 1.0)
            if ready:
                data = data[os.write(self._to_child, data):]

    def _receive(self, deadline: float) -> dict[str, Any]:
        while b"\0" not in self._buffer:
            left = deadline - time.monotonic()
            if left <= 0:
                raise BrowserError("timed out waiting for chromium")
            ready, _, _ = select.select([self._from_child], [], [], min(left, 1.0))
            if ready:
                chunk = os.read(self._from_child, 1 << 20)
                if not chunk:
                    raise BrowserError("chromium closed the pipe (crashed?)")
                self._buffer += chunk
        message, self._buffer = self._buffer.split(b"\0", 1)
        return json.loads(message)

    def call(self, method: str, params: dict[str, Any] | None = None, *,
             session: bool = True) -> dict[str, Any]:
        self._next += 1
        message: dict[str, Any] = {"id": self._next, "method": method, "params": params or {}}
        if session and self.session:
            message["sessionId"] = self.session
        self._send(message)
        deadline = time.monotonic() + TIMEOUT
        while True:
            reply = self._receive(deadline)
            if reply.get("id") == self._next:
                if "error" in reply:
                    raise BrowserError(f"{method}: {reply['error']}")
                return reply.get("result", {})
            self.events.append(reply)

    def wait_for(self, method: str) -> dict[str, Any]:
        for i, event in enumerate(self.events):
            if event.get("method") == method:
                return self.events.pop(i)
        deadline = time.monotonic() + TIMEOUT
        while True:
            event = self._receive(deadline)
            if event.get("method") == method:
                return event
            self.events.append(event)

    # page
    def open_page(self) -> None:
        target = self.call("Target.createTarget", {"url": "about:blank"}, session=False)
        attached = self.call("Target.attachToTarget",
                             {"targetId": target["targetId"], "flatten": True}, session=False)
        self.session = attached["sessionId"]
        for domain in ("Page", "Runtime", "Log"):
            self.call(f"{domain}.enable")

    def load(self, path: Path, width: int = 1200, height: int = 1600, *,
             mobile: bool = False) -> None:
        self.call("Emulation.setDeviceMetricsOverride",
                  {"width": width, "height": height, "deviceScaleFactor": 1,
                   "mobile": mobile})
        self.events = [e for e in self.events if e.get("method") != "Page.loadEventFired"]
        self.call("Page.navigate", {"url": path.resolve().as_uri()})
        self.wait_for("Page.loadEventFired")

    def js(self, expression: str) -> Any:
        reply = self.call("Runtime.evaluate", {"expression": expression,
                                               "returnByValue": True, "awaitPromise": True})
        if "exceptionDetails" in reply:
            raise BrowserError(f"{expression[:60]}...: {reply['exceptionDetails']}")
        return reply["result"].get("value")

    def problems(self) -> list[str]:
        """Console errors, uncaught exceptions and error log entries seen so far."""
        self.call("Runtime.evaluate", {"expression": "0"})  # flush pending events
        found = []
        for e in self.events:
            method, params = e.get("method"), e.get("params", {})
            if method == "Runtime.exceptionThrown":
                found.append("exception: " + json.dumps(params.get("exceptionDetails"))[:300])
            elif method == "Runtime.consoleAPICalled" and params.get("type") in ("error",
                                                                                  "assert"):
                found.append("console.error: " + json.dumps(params.get("args"))[:300])
            elif method == "Log.entryAdded" and params.get("entry", {}).get("level") == "error":
                found.append("log: " + params["entry"].get("text", "")[:300])
        return found

    def screenshot(self) -> bytes:
        return base64.b64decode(self.call("Page.captureScreenshot", {"format": "png"})["data"])

    def close(self) -> None:
        try:
            self.call("Browser.close", session=False)
        except (BrowserError, OSError):
            pass
        deadline = time.monotonic() + 10
        while time.monotonic() < deadline:
            done, _ = os.waitpid(self.pid, os.WNOHANG)
            if done:
                break
            time.sleep(0.05)
        else:
            os.killpg(self.pid, signal.SIGKILL)  # its own session, started by us
            os.waitpid(self.pid, 0)
        for fd in (self._to_child, self._from_child):
            os.close(fd)
        self._log.close()


# --- PNG decoding, pure Python ----------------------------------------------------------------

def _add_bytes(line: bytes, above: bytes) -> bytes:
    """Bytewise (a + b) mod 256 of two equal-length strings, on whole integers at once."""
    n = len(line)
    low, high = int.from_bytes(b"\x7f" * n, "big"), int.from_bytes(b"\x80" * n, "big")
    a, b = int.from_bytes(line, "big"), int.from_bytes(above, "big")
    return (((a & low) + (b & low)) ^ ((a ^ b) & high)).to_bytes(n, "big")


def _unfilter(kind: int, line: bytearray, previous: bytes, bpp: int) -> bytes:
    """Undo one PNG scanline filter (RFC 2083, 6.)."""
    stride = len(line)
    if kind == 0:
        return bytes(line)
    if kind == 2:
        return _add_bytes(bytes(line), previous)
    if kind == 1:
        for i in range(bpp, stride):
            line[i] = (line[i] + line[i - bpp]) & 255
    elif kind == 3:
        for i in range(stride):
            line[i] = (line[i] + ((line[i - bpp] if i >= bpp else 0) + previous[i]) // 2) & 255
    elif kind == 4:
        for i in range(bpp):
            line[i] = (line[i] + previous[i]) & 255
        for i in range(bpp, stride):
            a, b, c = line[i - bpp], previous[i], previous[i - bpp]
            pa, pb, pc = abs(b - c), abs(a - c), abs(a + b - 2 * c)
            line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
    else:
        raise AssertionError(f"unknown PNG filter {kind}")
    return bytes(line)


def png_pixels(data: bytes) -> tuple[int, int, int, list[bytes]]:
    """Width, height, bytes per pixel and the unfiltered scanlines of an 8-bit PNG."""
    assert data[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG"
    pos, idat, header = 8, b"", None
    while pos < len(data):
        (length,), kind = struct.unpack(">I", data[pos:pos + 4]), data[pos + 4:pos + 8]
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    assert header is not None
    width, height, depth, colour_type, _, _, interlace = header
    assert depth == 8 and interlace == 0 and colour_type in (2, 6), header
    bpp = 3 if colour_type == 2 else 4
    raw = zlib.decompress(idat)
    stride = width * bpp
    assert len(raw) == height * (stride + 1), "truncated image data"
    lines, previous = [], bytes(stride)
    for y in range(height):
        start = y * (stride + 1)
        previous = _unfilter(raw[start], bytearray(raw[start + 1:start + 1 + stride]),
                             previous, bpp)
        lines.append(previous)
    return width, height, bpp, lines


def colours(data: bytes, step: int = 7) -> set[tuple[int, ...]]:
    """The distinct RGB colours of a PNG, sampled every ``step`` pixels."""
    width, height, bpp, lines = png_pixels(data)
    seen = set()
    for y in range(0, height, step):
        line = lines[y]
        for x in range(0, width, step):
            seen.add(tuple(line[x * bpp:x * bpp + 3]))
    return seen


# --- the class ----------------------------------------------------------------------------------

def _write_class(root: Path) -> None:
    from grader.problem import load_problem
    from grader.tables import render_csv

    q09 = load_problem(ROOT / "problems/unit1/u1-q09-bresenham-2-2-6-6.yaml")
    q13b = load_problem(ROOT / "problems/unit1/u1-q13b-bresenham-20-10-30-18.yaml")
    for name in ("alice", "bob"):
        (root / name).mkdir(parents=True)
        (root / name / f"{q09.id}.csv").write_text(render_csv(q09), encoding="utf-8")
        (root / name / f"{q13b.id}.csv").write_text(render_csv(q13b), encoding="utf-8")
    (root / HOSTILE).mkdir()
    (root / HOSTILE / f"{q13b.id}.csv").write_text(render_csv(q13b).replace("14,24,13",
                                                                            "13,24,13"),
                                                    encoding="utf-8")
    for path in sorted(BANK.iterdir()):     # the bank's own (flawed) tables: diagnoses
        folder = root / f"bank-{path.stem}"
        folder.mkdir()
        shutil.copy(path, folder / path.name)
    (root / "carol").mkdir()
    (root / "carol" / "notes.txt").write_text("not an answer", encoding="utf-8")


@pytest.fixture(scope="module")
def graded(tmp_path_factory: pytest.TempPathFactory) -> Path:
    base = tmp_path_factory.mktemp("browser")
    _write_class(base / "class")
    out = base / "out"
    run = subprocess.run([sys.executable, "-m", "grader", "grade", "--problems",
                          str(ROOT / "problems/unit1"), "--submissions", str(base / "class"),
                          "--out", str(out), "--jobs", "1"], capture_output=True, text=True,
                         timeout=120, cwd=ROOT)
    assert run.returncode == 0, run.stderr
    return out


@pytest.fixture(scope="module")
def browser(tmp_path_factory: pytest.TempPathFactory) -> Iterator[Browser]:
    base = tmp_path_factory.mktemp("chromium")
    b = Browser(base / "profile", base / "chromium.log")
    try:
        b.open_page()
        yield b
    finally:
        b.close()
    log = (base / "chromium.log").read_text("utf-8", "replace")
    assert "Uncaught" not in log, log[-2000:]


# --- the tests ----------------------------------------------------------------------------------

def test_index_renders_without_errors(browser: Browser, graded: Path) -> None:
    browser.events.clear()
    browser.load(graded / "index.html")
    assert browser.problems() == []
    charts = browser.js("""Array.from(document.querySelectorAll('svg.chart')).map(s => {
        const r = s.getBoundingClientRect();
        return [s.getAttribute('class'), Math.round(r.width), Math.round(r.height),
                s.querySelectorAll('rect').length];
    })""")
    kinds = [c[0] for c in charts]
    assert kinds.count("chart histogram") == 1, charts
    assert kinds.count("chart heatmap") >= 2, charts
    assert all(w > 100 and h > 50 and rects > 0 for _, w, h, rects in charts), charts
    bars = browser.js("Array.from(document.querySelectorAll('svg.histogram rect.bar'))"
                      ".map(r => r.getBoundingClientRect().height)")
    assert len(bars) == 10 and max(bars) > 20, bars
    # the hostile id is shown as text, not markup
    assert browser.js("document.querySelectorAll('main img').length") == 0
    assert HOSTILE in browser.js("document.getElementById('students').textContent")
    dom = browser.js("document.documentElement.outerHTML")
    assert 'class="steps sortable sort-ready"' in dom


def test_student_table_sorts_by_clicking(browser: Browser, graded: Path) -> None:
    browser.load(graded / "index.html")
    column = browser.js("""Array.from(document.querySelectorAll('#students thead th'))
        .findIndex(th => th.textContent.trim() === 'total')""")
    assert column > 0

    def totals() -> list[float]:
        return browser.js(f"""Array.from(document.querySelectorAll('#students tbody tr'))
            .map(tr => parseFloat(tr.cells[{column}].getAttribute('data-sort')))""")

    def ids() -> list[str]:
        return browser.js("Array.from(document.querySelectorAll('#students tbody tr'))"
                          ".map(tr => tr.cells[0].textContent)")

    first = ids()
    assert first == sorted(first)   # id order without any click (and without JS)
    assert len(set(totals())) > 2
    browser.js(f"document.querySelectorAll('#students thead th')[{column}]"
               ".querySelector('button').click()")
    assert totals() == sorted(totals())
    assert browser.js(f"document.querySelectorAll('#students thead th')[{column}]"
                      ".getAttribute('aria-sort')") == "ascending"
    browser.js(f"document.querySelectorAll('#students thead th')[{column}]"
               ".querySelector('button').click()")
    assert totals() == sorted(totals(), reverse=True)
    browser.js("document.querySelector('#students thead th button').click()")
    assert ids() == first           # a new column sorts ascending first
    browser.js("document.querySelector('#students thead th button').click()")
    assert ids() == first[::-1]
    assert browser.problems() == []


def test_screenshot_is_not_blank(browser: Browser, graded: Path) -> None:
    browser.load(graded / "index.html", 1200, 1600)
    shot = browser.screenshot()
    width, height, _, _ = png_pixels(shot)
    assert (width, height) == (1200, 1600)
    seen = colours(shot)
    assert len(seen) > 10, seen
    assert (9, 105, 218) in seen  # the histogram's bars (#0969da) are painted


def test_phone_width_and_print(browser: Browser, graded: Path) -> None:
    browser.load(graded / "index.html", 390, 844, mobile=True)
    overflow = browser.js("document.documentElement.scrollWidth - window.innerWidth")
    assert overflow <= 0, f"the page is {overflow}px wider than a phone"
    browser.call("Emulation.setEmulatedMedia", {"media": "print"})
    try:
        assert browser.js("getComputedStyle(document.querySelector('nav.toc')).display") \
            == "none"
        pdf = base64.b64decode(browser.call("Page.printToPDF", {})["data"])
        assert pdf.startswith(b"%PDF") and len(pdf) > 10_000
    finally:
        browser.call("Emulation.setEmulatedMedia", {"media": ""})
    assert browser.problems() == []


def test_student_report_and_links(browser: Browser, graded: Path) -> None:
    browser.load(graded / "index.html")
    links = browser.js("Array.from(document.querySelectorAll('#diagnoses a'))"
                       ".map(a => a.getAttribute('href'))")
    assert links, "no diagnosis links"
    report, anchor = links[0].split("#")
    browser.events.clear()
    browser.load(graded / report)
    assert browser.problems() == []
    assert browser.js(f"document.getElementById({json.dumps(anchor)}) !== null")
    assert browser.js("document.querySelectorAll('table').length") > 0
    for link in sorted(set(links)):
        page, fragment = link.split("#")
        assert (graded / page).is_file(), link
        assert f'id="{fragment}"' in (graded / page).read_text(encoding="utf-8"), link
