#!/usr/bin/env python3
"""Peak memory of concurrent predictions over large recordings (a measurement, not a test).

Usage: python3 benches/peak_rss.py [PATH_TO_PROFEASM_BINARY] [--samples N] [--iterations M]
                                   [--clients C]

Starts the binary (default target/release/profeasm) on a free port with a temporary database,
stores M iterations (default 10) of N samples (default 1,000,000) for each recording the
sequence A, B needs (single A, interpolation A->B, start_single B), resets the kernel's
peak-RSS counter of the server, sends C (default 8) identical prediction requests at once, and
prints the server's peak resident memory while they ran (VmHWM), with its RSS before. Linux
only (/proc). Standard library only.
"""
import argparse
import json
import os
import re
import subprocess
import sys
import tempfile
import threading
import time
import urllib.request


def request(base, method, path, body=None):
    data = None if body is None else json.dumps(body).encode()
    req = urllib.request.Request(base + path, data=data, method=method)
    if data is not None:
        req.add_header("Content-Type", "application/json")
    with urllib.request.urlopen(req, timeout=600) as answer:
        return answer.status, json.loads(answer.read() or b"null")


def status_kib(pid, field):
    with open(f"/proc/{pid}/status") as status:
        for line in status:
            if line.startswith(field + ":"):
                return int(line.split()[1])
    raise RuntimeError(f"no {field} in /proc/{pid}/status")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("binary", nargs="?", default="target/release/profeasm")
    parser.add_argument("--samples", type=int, default=1_000_000)
    parser.add_argument("--iterations", type=int, default=10)
    parser.add_argument("--clients", type=int, default=8)
    args = parser.parse_args()

    work = tempfile.mkdtemp(prefix="profeasm-rss-")
    server = subprocess.Popen(
        [args.binary, "serve", "--addr", "127.0.0.1:0", "--db", os.path.join(work, "rss.db"),
         "--max-body-bytes", str(64 * 1024 * 1024), "--simulation-workers", "0",
         "--max-iterations-per-key", str(max(100, args.iterations))],
        stderr=subprocess.PIPE, text=True, env={**os.environ, "NO_COLOR": "1"},
    )
    try:
        for line in server.stderr:
            found = re.search(r"addr=(\S+)", line)
            if found:
                base = "http://" + found.group(1)
                break
        threading.Thread(target=lambda: [None for _ in server.stderr], daemon=True).start()

        request(base, "POST", "/v1/robots",
                {"name": "nao", "model": "nao-h25", "sample_rate_hz": 100})
        for name in ["A", "B"]:
            request(base, "POST", "/v1/robots/nao/primitives", {"name": name})
        samples = [round(i * 1e-7, 7) for i in range(args.samples)]
        keys = [{"kind": "single", "primitive": "A"},
                {"kind": "interpolation", "from": "A", "to": "B"},
                {"kind": "start_single", "primitive": "B"}]
        started = time.time()
        for key in keys:
            for _ in range(args.iterations):
                request(base, "POST", "/v1/robots/nao/recordings",
                        {**key, "angle_x": samples, "angle_y": samples})
        print(f"stored {len(keys)} keys x {args.iterations} iterations x {args.samples} samples "
              f"in {time.time() - started:.0f} s")

        before = status_kib(server.pid, "VmRSS")
        with open(f"/proc/{server.pid}/clear_refs", "w") as clear:
            clear.write("5")  # resets VmHWM to the current RSS
        answers = []

        def predict():
            answers.append(request(base, "POST", "/v1/robots/nao/predictions",
                                   {"sequences": [["A", "B"]]})[0])

        started = time.time()
        clients = [threading.Thread(target=predict) for _ in range(args.clients)]
        for client in clients:
            client.start()
        for client in clients:
            client.join()
        peak = status_kib(server.pid, "VmHWM")
        print(f"{args.clients} concurrent predictions answered {sorted(answers)} "
              f"in {time.time() - started:.1f} s")
        print(f"server RSS before: {before / 1024:.0f} MiB; peak while predicting: "
              f"{peak / 1024:.0f} MiB")
    finally:
        server.terminate()
        server.wait(timeout=60)
        for name in os.listdir(work):
            os.remove(os.path.join(work, name))
        os.rmdir(work)


if __name__ == "__main__":
    sys.exit(main())
