#!/usr/bin/python3
"""`sixmat serve` keeps its limits for real: `pause` also stops the steps
that `step N` queued; a page that stops reading has its socket closed by the
server within the write timeout, so slow pages cannot hold sockets past the
16-page cap; out of descriptors, accept() waits and says so once instead of
spinning and logging each try."""

import argparse
import os
import re
import signal
import socket
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import webtools  # noqa: E402

failures = []


def check(ok, what):
    print(("ok    " if ok else "FAIL  ") + what, flush=True)
    if not ok:
        failures.append(what)


def latest_step(ws, seconds):
    """The step of the last status or frame seen while reading for `seconds`."""
    step = None
    deadline = time.monotonic() + seconds
    ws.sock.settimeout(0.2)
    while time.monotonic() < deadline:
        try:
            op, payload = ws.recv()
        except (socket.timeout, TimeoutError):
            continue
        if op == 1:
            m = re.search(rb'"step":(\d+)', payload)
            if m:
                step = int(m.group(1))
    return step


def sockets_of(pid):
    n = 0
    for fd in os.listdir(f"/proc/{pid}/fd"):
        try:
            n += os.readlink(f"/proc/{pid}/fd/{fd}").startswith("socket:")
        except OSError:
            pass
    return n


def stop(proc):
    proc.send_signal(signal.SIGINT)
    try:
        return proc.wait(timeout=15)
    except subprocess.TimeoutExpired:
        proc.kill()
        return "hung"


def pause_clears_queued_steps(sixmat, world):
    proc, port = webtools.start_serve(sixmat, world, ["--threads", "1"], log_file=subprocess.DEVNULL)
    try:
        ws = webtools.WebSocket("127.0.0.1", port)
        ws.send_text("pause")
        for _ in range(1000):
            ws.send_text("step 1000")  # 10^6 steps queued (the most): many seconds of work
        time.sleep(0.5)
        ws.send_text("pause")
        first = latest_step(ws, 1.0)
        ws.send_text("speed 200")  # a status now tells the step (and steps none: paused)
        second = latest_step(ws, 1.0)
        check(first is not None and 0 < first < 1000000 and second == first,
              f"pause stops the steps queued by step N (step {first}, then {second})")
        ws.close()
    finally:
        stop(proc)


CROWD = """[simulation]
time_step = 0.01
steps = 1000000
threads = 1

[[entity]]
name = "worm"
plugin = "inchworm"
replicate = { count = [10, 1, 10], offset = [40.0, 0.0, 25.0] }

[[terrain]]
plugin = "terrain"
shape = "flat"
size = [420, 270]
origin = [-10.0, -20.0]
"""


def slow_pages_lose_their_sockets(sixmat, folder):
    # 6,200 moving particles: frames of 74 KB fill a page's socket buffers within a second or two.
    world = os.path.join(folder, "crowd.toml")
    with open(world, "w") as f:
        f.write(CROWD)
    log = open(os.path.join(os.environ.get("TMPDIR", "/tmp"), f"sixmat_serve_slow_{os.getpid()}.log"), "w+")
    proc, port = webtools.start_serve(sixmat, world, ["--threads", "1", "--speed", "max"], log_file=log)
    try:
        base = sockets_of(proc.pid)
        slow = []
        for _ in range(12):
            s = socket.socket()
            s.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 1024)  # and never read
            s.connect(("127.0.0.1", port))
            s.sendall(b"GET /ws HTTP/1.1\r\nHost: localhost\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
                      b"Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Version: 13\r\n\r\n")
            slow.append(s)
        driver = webtools.WebSocket("127.0.0.1", port)
        for _ in range(150):  # each command's status goes to every page: the slow ones' queues overflow
            driver.send_text("speed max")
            time.sleep(0.01)
        held = sockets_of(proc.pid) - base
        deadline = time.monotonic() + 30
        while time.monotonic() < deadline and sockets_of(proc.pid) - base > 1:
            time.sleep(0.25)
        left = sockets_of(proc.pid) - base
        check(left <= 1, f"pages that do not read lose their sockets ({held} held, {left} left after the timeout)")
        for s in slow:
            s.close()
        driver.close()
        check(proc.poll() is None, "sixmat serve is still running")
    finally:
        stop(proc)


def accept_backs_off_at_the_descriptor_limit(sixmat, world):
    log = open(os.path.join(os.environ.get("TMPDIR", "/tmp"), f"sixmat_serve_limits_{os.getpid()}.log"), "w+")
    cmd = ["prlimit", "--nofile=40", sixmat, "serve", world, "--port", "0", "--threads", "1"]
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=log, text=True)
    line = proc.stdout.readline()
    port = int(line.split("http://", 1)[1].split("/", 1)[0].rsplit(":", 1)[1])
    held = []
    try:
        for _ in range(60):
            try:
                held.append(socket.create_connection(("127.0.0.1", port), timeout=2))
            except OSError:
                break
        time.sleep(1.5)
        check(proc.poll() is None, "sixmat serve runs on at its descriptor limit")
    finally:
        for s in held:
            s.close()
        code = stop(proc)
    log.seek(0)
    lines = [x for x in log.read().splitlines() if "accept:" in x]
    log.close()
    check(1 <= len(lines) <= 5, f"accept() at the descriptor limit is logged once, not in a loop ({len(lines)} lines)")
    check(code == 0, f"SIGINT stops it with status 0 (got {code})")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--sixmat", required=True)
    ap.add_argument("--source", required=True)
    ap.add_argument("--sanitized", action="store_true",
                    help="the program is built with ASan/UBSan: their runtime needs descriptors of its own "
                         "(UBSan tests memory through a pipe), so the descriptor-limit case is left to the "
                         "plain build")
    args = ap.parse_args()
    # The Inchworm walks on for as long as it is stepped (the Roller leaves its road).
    pause_clears_queued_steps(args.sixmat, os.path.join(args.source, "worlds", "inchworm_flat.toml"))
    world = os.path.join(args.source, "worlds", "roller_flat.toml")
    slow_pages_lose_their_sockets(args.sixmat, os.environ.get("TMPDIR", "/tmp"))
    if args.sanitized:
        print("skip  the descriptor limit (a sanitizer build: its runtime cannot check at that limit)")
    else:
        accept_backs_off_at_the_descriptor_limit(args.sixmat, world)
    if failures:
        print(f"{len(failures)} failure(s)")
        return 1
    print("all as expected")
    return 0


if __name__ == "__main__":
    sys.exit(main())
