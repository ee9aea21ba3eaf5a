#!/usr/bin/env python3
"""Listen to a robot's MQTT topics and react to its events: "the master came home", "a stranger
is in the hall", "the robot stopped".

Uses only the Python standard library and Debian's mosquitto-clients (mosquitto_sub).

    python3 api/examples/mqtt_watch.py --host 127.0.0.1 --port 1883 --robot hall-bot \
        [--prefix minder] [--on-master-home 'notify-send "Welcome home"'] [--count N]

Each event and each retained state change is printed on stdout as one line: a short sentence,
a tab, and the message's JSON. --on-master-home runs a shell command whenever a master_present
event arrives. --count stops after N lines (0 = run until interrupted). Exit status: 0 on
success, 1 when mosquitto_sub fails, 2 for bad arguments.
"""

import argparse
import json
import subprocess
import sys


def describe(topic_kind, msg):
    """A sentence for one message: topic_kind is "events" or "state"."""
    if topic_kind == "state":
        people = ", ".join(p.get("name") or "person %s" % p["person_id"] for p in msg.get("in_view", []))
        return "in view: %s; strangers: %d; master %s; mode %s" % (
            people or "nobody", msg.get("strangers", 0),
            "present" if msg.get("master_present") else "away", msg.get("mode"))
    kind = msg.get("kind")
    who = msg.get("name") or ("a stranger" if msg.get("role") == "stranger" else "someone")
    if kind == "master_present":
        return "the master (%s) came home" % who
    if kind == "master_gone":
        return "the master (%s) left" % who
    if kind == "identity":
        return "track %s is %s (%s)" % (msg.get("track_id"), who, msg.get("role"))
    if kind == "identity_left":
        return "%s left the view" % who
    if kind == "control":
        return "robot %s in mode %s (%s)" % (msg.get("state"), msg.get("mode"), msg.get("reason"))
    if kind in ("attention_start", "attention_end"):
        verb = "looks at" if kind == "attention_start" else "stopped looking at"
        return "track %s %s %s" % (msg.get("track_id"), verb, (msg.get("target") or {}).get("name"))
    return kind or "message"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--host", default="127.0.0.1")
    ap.add_argument("--port", type=int, default=1883)
    ap.add_argument("--robot", required=True, help="mqtt.robot_id of the robot")
    ap.add_argument("--prefix", default="minder", help="mqtt.prefix")
    ap.add_argument("--on-master-home", help="shell command run on every master_present event")
    ap.add_argument("--count", type=int, default=0, help="stop after this many lines (0 = never)")
    args = ap.parse_args()

    base = "%s/%s" % (args.prefix, args.robot)
    cmd = ["mosquitto_sub", "-h", args.host, "-p", str(args.port), "-v", "-q", "1",
           "-t", base + "/events", "-t", base + "/state"]
    try:
        sub = subprocess.Popen(cmd, stdout=subprocess.PIPE, text=True)
    except OSError as e:
        print("mqtt_watch: cannot run mosquitto_sub: %s" % e, file=sys.stderr)
        return 1
    printed = 0
    try:
        for line in sub.stdout:
            topic, _, payload = line.rstrip("\n").partition(" ")
            try:
                msg = json.loads(payload)
            except ValueError:
                continue  # an empty retained payload, or not ours
            kind = topic.rsplit("/", 1)[-1]
            print("%s\t%s" % (describe(kind, msg), json.dumps(msg, sort_keys=True)), flush=True)
            if kind == "events" and msg.get("kind") == "master_present" and args.on_master_home:
                subprocess.run(args.on_master_home, shell=True, check=False)
            printed += 1
            if args.count and printed >= args.count:
                break
    except KeyboardInterrupt:
        pass
    finally:
        sub.terminate()
        sub.wait()
    if not (args.count and printed >= args.count) and sub.returncode not in (0, -15):
        print("mqtt_watch: mosquitto_sub exited with %d" % sub.returncode, file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
