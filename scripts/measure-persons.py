#!/usr/bin/env python3
"""Measures the laser people service in a running minderd on the simulated robot.

Starts `minderd --source sim` on 127.0.0.1 with a fresh data directory (and the given sim
scenario), polls GET /api/v1/persons for DURATION seconds and prints one JSON line: the scans
seen, the server's time per scan (`tracker_ms`: tracker, pairing with the faces and the message;
mean, p50, p95, max), the mean persons and leg detections per scan, and on how many scans a
laser person carried the master's identity.

    python3 scripts/measure-persons.py --minderd build/bin/minderd --scenario crowd --duration 60
"""
import argparse
import json
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
import urllib.request


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--minderd", default="build/bin/minderd")
    ap.add_argument("--scenario", default="follow")
    ap.add_argument("--duration", type=float, default=60.0)
    args = ap.parse_args()

    data = tempfile.mkdtemp(prefix="minder-persons-")
    config = f"{data}/config.json"
    with open(config, "w") as f:
        json.dump({"sim": {"scenario": args.scenario}}, f)
    server = subprocess.Popen([args.minderd, "--listen", "127.0.0.1:0", "--data-dir", data, "--source", "sim",
                               "--config", config, "--log-level", "info"], stderr=subprocess.PIPE, text=True)
    try:
        port = None
        while port is None:
            line = server.stderr.readline()
            if not line and server.poll() is not None:
                sys.exit(f"minderd exited with {server.returncode}")
            m = re.search(r"listening on http://[^\s]+:(\d+)", line)
            port = int(m.group(1)) if m else None
        scans = {}
        end = time.time() + args.duration
        while time.time() < end:
            with urllib.request.urlopen(f"http://127.0.0.1:{port}/api/v1/persons", timeout=5) as r:
                b = json.load(r)
            seq = b["scan"]["seq"] if b["scan"] else 0
            if seq and seq not in scans:
                master = any(p["identity"] and p["identity"]["role"] == "master" for p in b["persons"])
                scans[seq] = (b["tracker_ms"], len(b["persons"]), len(b["legs"]), master)
            time.sleep(0.03)  # several polls per scan of the 10 Hz URG-04LX: every scan is seen
    finally:
        server.terminate()
        server.wait()
        shutil.rmtree(data, ignore_errors=True)
    if not scans:
        sys.exit("no scan was tracked")
    ms = sorted(v[0] for v in scans.values())
    n = len(ms)
    print(json.dumps({"scenario": args.scenario, "scans": n, "mean_ms": round(statistics.mean(ms), 3),
                      "p50_ms": round(ms[n // 2], 3), "p95_ms": round(ms[int(n * 0.95)], 3), "max_ms": round(ms[-1], 3),
                      "persons_per_scan": round(statistics.mean(v[1] for v in scans.values()), 2),
                      "legs_per_scan": round(statistics.mean(v[2] for v in scans.values()), 2),
                      "scans_with_master": sum(1 for v in scans.values() if v[3])}))


if __name__ == "__main__":
    main()
