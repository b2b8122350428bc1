#!/usr/bin/env python3
"""The viewer page in a real browser: Debian's chromium, headless, loads
VIEW.html at #t=0&paused and #t=0.5&paused (one run each, DOM and
screenshot together), and the test checks that the
page reports no error (window errors and console.error, which the page
collects in <body data-errors>), that it finished drawing (data-status
"ready"), that the canvas is not blank, and that the two screenshots differ
where the legs are (the page writes the legs' screen box in data-legs).

usage: browser_test.py VIEW.html [--max-seconds S] [--max-bytes N] [--keep DIR]
Exits 77 (ctest's SKIP_RETURN_CODE) where chromium is not installed.
Standard library only (PNG decoded with zlib)."""
import argparse
import html.parser
import os
import shutil
import struct
import subprocess
import sys
import tempfile
import time
import zlib

FLAGS = ["--headless=new", "--no-sandbox", "--use-gl=angle", "--use-angle=swiftshader",
         "--enable-unsafe-swiftshader", "--disable-gpu-sandbox", "--hide-scrollbars",
         "--no-first-run", "--no-default-browser-check", "--window-size=900,600"]
BACKGROUND = (0xf4, 0xf4, 0xf0)


def find_chromium():
    for name in ("chromium", "chromium-browser"):
        path = shutil.which(name)
        if path:
            return path
    return None


def run_chromium(chromium, profile, url, extra):
    cmd = [chromium] + FLAGS + ["--user-data-dir=" + profile, "--virtual-time-budget=1500"] + extra + [url]
    # No session bus here: chromium would wait for one.
    env = dict(os.environ, DBUS_SESSION_BUS_ADDRESS="disabled:")
    # Headless chromium has been seen to hang now and then on a loaded
    # machine: one retry after a time-out, then a failure that says so.
    for attempt in (1, 2):
        start = time.monotonic()
        try:
            done = subprocess.run(cmd, capture_output=True, text=True, timeout=150, env=env)
            return done, time.monotonic() - start
        except subprocess.TimeoutExpired:
            print(f"browser_test: chromium did not finish {url} within 150 s (attempt {attempt})")
    raise SystemExit("browser_test: FAIL: chromium hung twice on " + url)


class BodyAttributes(html.parser.HTMLParser):
    def __init__(self):
        super().__init__()
        self.body = None

    def handle_starttag(self, tag, attrs):
        if tag == "body" and self.body is None:
            self.body = dict(attrs)


def read_png(path):
    """(width, height, rows of RGB tuples) of an 8-bit RGB or RGBA PNG."""
    data = open(path, "rb").read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError(path + ": not a PNG")
    pos, idat, width = 8, b"", None
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        chunk = data[pos + 8:pos + 8 + length]
        pos += 12 + length
        if kind == b"IHDR":
            width, height, depth, colour, _, _, interlace = struct.unpack(">IIBBBBB", chunk)
            if depth != 8 or colour not in (2, 6) or interlace:
                raise ValueError(path + ": only 8-bit RGB/RGBA non-interlaced PNGs are read")
            channels = 3 if colour == 2 else 4
        elif kind == b"IDAT":
            idat += chunk
    raw = zlib.decompress(idat)
    stride = width * channels
    rows, previous = [], bytearray(stride)
    for y in range(height):
        filt = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - channels] if i >= channels else 0
            b = previous[i]
            c = previous[i - channels] if i >= channels else 0
            if filt == 1:
                line[i] = (line[i] + a) & 0xff
            elif filt == 2:
                line[i] = (line[i] + b) & 0xff
            elif filt == 3:
                line[i] = (line[i] + (a + b) // 2) & 0xff
            elif filt == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 0xff
        rows.append([tuple(line[x * channels:x * channels + 3]) for x in range(width)])
        previous = line
    return width, height, rows


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("page")
    ap.add_argument("--max-seconds", type=float, default=0.0, help="fail if a screenshot takes longer")
    ap.add_argument("--max-bytes", type=int, default=2 * 1024 * 1024)
    ap.add_argument("--keep", help="copy the screenshots here")
    args = ap.parse_args()
    chromium = find_chromium()
    if not chromium:
        print("browser_test: SKIPPED: chromium is not installed (apt-get install chromium)")
        return 77
    page = os.path.abspath(args.page)
    size = os.path.getsize(page)
    print(f"browser_test: {page}: {size} bytes")
    if size >= args.max_bytes:
        print(f"browser_test: FAIL: the page is {size} bytes, not under {args.max_bytes}")
        return 1
    failures = []
    shots = {}
    with tempfile.TemporaryDirectory(prefix="predgait_browser_") as tmp:
        # Chromium's own start-up (slow on a loaded machine) measured on an
        # empty page, so that the page's rendering time is what remains.
        baseline = 0.0
        if args.max_seconds:
            _, baseline = run_chromium(chromium, os.path.join(tmp, "profile-blank"), "about:blank", ["--dump-dom"])
            print(f"browser_test: chromium start-up (about:blank): {baseline:.1f} s")
        for label, fragment in (("t0", "#t=0&paused"), ("t05", "#t=0.5&paused")):
            url = "file://" + page + fragment
            png = os.path.join(tmp, label + ".png")
            run, seconds = run_chromium(chromium, os.path.join(tmp, "profile-" + label), url,
                                        ["--dump-dom", "--screenshot=" + png])
            parser = BodyAttributes()
            parser.feed(run.stdout)
            body = parser.body or {}
            status, errors, legs = body.get("data-status"), body.get("data-errors", ""), body.get("data-legs", "")
            print(f"browser_test: {fragment}: status {status!r}, errors {errors!r}, legs {legs!r}, "
                  f"{seconds:.1f} s in chromium")
            if status != "ready":
                failures.append(f"{fragment}: the page did not report ready (status {status!r}); "
                                f"chromium said: {run.stderr.strip()[-800:]}")
            if errors:
                failures.append(f"{fragment}: the page logged errors: {errors}")
            if args.max_seconds and seconds - baseline > args.max_seconds:
                failures.append(f"{fragment}: rendering took {seconds - baseline:.1f} s beyond chromium's start-up, "
                                f"more than {args.max_seconds} s")
            if not os.path.exists(png):
                failures.append(f"{fragment}: no screenshot; chromium said: {run.stderr.strip()[-800:]}")
                continue
            if args.keep:
                os.makedirs(args.keep, exist_ok=True)
                shutil.copy(png, os.path.join(args.keep, label + ".png"))
            shots[label] = (read_png(png), [int(v) for v in legs.split(",")] if legs else None)
    if len(shots) == 2:
        (w, h, a), box0 = shots["t0"]
        (_, _, b), box1 = shots["t05"]
        drawn = sum(1 for row in a for p in row if max(abs(p[i] - BACKGROUND[i]) for i in range(3)) > 12)
        print(f"browser_test: {drawn} of {w * h} pixels differ from the background at t=0")
        if drawn < 0.01 * w * h:
            failures.append(f"the canvas is blank ({drawn} drawn pixels)")
        if not box0 or not box1:
            failures.append("the page reported no leg box")
        else:
            x0, y0 = max(0, min(box0[0], box1[0])), max(0, min(box0[1], box1[1]))
            x1, y1 = min(w - 1, max(box0[2], box1[2])), min(h - 1, max(box0[3], box1[3]))
            area = max(1, (x1 - x0 + 1) * (y1 - y0 + 1))
            changed = sum(1 for y in range(y0, y1 + 1) for x in range(x0, x1 + 1)
                          if max(abs(a[y][x][i] - b[y][x][i]) for i in range(3)) > 24)
            print(f"browser_test: legs box {x0},{y0}-{x1},{y1}: {changed} of {area} pixels differ "
                  "between t=0 and t=0.5")
            if changed < 0.02 * area:
                failures.append(f"the legs look the same at t=0 and t=0.5 ({changed} of {area} pixels differ)")
    for f in failures:
        print("browser_test: FAIL: " + f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
