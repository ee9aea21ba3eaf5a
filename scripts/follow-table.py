#!/usr/bin/env python3
"""The tables of docs/evaluation.md's "Following from behind" section, from minder-eval follow runs.

  follow-table.py run --eval BIN --out DIR [--seeds 1-5] [--duration 60] [--config JSON]
                          every scenario x seed x follower, one run at a time, written to
                          DIR/SCENARIO-SEED-FOLLOWER.json (a file already there is kept);
                          --config is merged under each follower's own setting
  follow-table.py tables DIR
                          the per-run table and the summary, as Markdown, from DIR/*.json

Followers: person (the default config), clothes (people.body_appearance on), face (control.
follow_person off). Targets (the section's): time in band >= 0.90, 0 s on anyone else, target lost
<= 5 % of the run, 0 collisions; a run that never names the master meets none. Standard library only.
"""
import argparse
import json
import pathlib
import shlex
import subprocess
import sys

SCENARIOS = ["behind", "corridor", "follow", "crowd"]
FOLLOWERS = {
    "person": ("person", None),
    "clothes": ("person + clothes", {"people": {"body_appearance": True}}),
    "face": ("face only", {"control": {"follow_person": False}}),
}


def seeds_of(text):
    first, _, last = text.partition("-")
    return list(range(int(first), int(last or first) + 1))


def merged(base, over):
    """`over` merged into a copy of `base`, object by object."""
    out = dict(base)
    for key, value in over.items():
        out[key] = merged(out[key], value) if isinstance(value, dict) and isinstance(out.get(key), dict) else value
    return out


def run(binary, out_dir, seeds, duration, base_config):
    out_dir.mkdir(parents=True, exist_ok=True)
    for follower, (_, config) in FOLLOWERS.items():
        for scenario in SCENARIOS:
            for seed in seeds:
                out = out_dir / f"{scenario}-{seed}-{follower}.json"
                if out.exists():
                    continue
                args = [binary, "follow", "--scenario", scenario, "--seed", str(seed), "--duration", str(duration)]
                config_json = merged(base_config, config or {})
                if config_json:
                    args += ["--config", json.dumps(config_json, separators=(",", ":"))]
                print(shlex.join(args), file=sys.stderr)
                result = subprocess.run(args, check=True, capture_output=True, text=True)
                out.write_text(result.stdout)


def named(r):
    return r.get("time_to_first_identity_ms") is not None


def lost_percent(r):
    return 100.0 * r["target_lost_s"] / r["duration_s"]


def meets_targets(r):
    return (named(r) and r["time_in_band"] >= 0.90 and r["followed_wrong_person_s"] == 0.0
            and lost_percent(r) <= 5.0 and r["collisions"] == 0)


def load(out_dir):
    runs = {}
    for path in sorted(out_dir.glob("*.json")):
        scenario, seed, follower = path.stem.rsplit("-", 2)
        runs[(scenario, int(seed), follower)] = json.loads(path.read_text())
    return runs


def tables(out_dir):
    runs = load(out_dir)
    if not runs:
        sys.exit(f"no runs in {out_dir}")
    lines = ["| scenario | seed | follower | time in band | on anyone else (s) | target lost (% of run) | collisions "
             "| master facing the robot |", "|---|---|---|---|---|---|---|---|"]
    for scenario in SCENARIOS:
        for seed in sorted({s for (sc, s, _) in runs if sc == scenario}):
            for follower, (label, _) in FOLLOWERS.items():
                r = runs.get((scenario, seed, follower))
                if r is None:
                    continue
                band = f"{r['time_in_band']:.3f}" if named(r) else "no identity"
                facing = f"{r['master_facing_share']:.2f}" if named(r) else "–"
                lines.append(f"| {scenario} | {seed} | {label} | {band} | {r['followed_wrong_person_s']:.2f} "
                             f"| {lost_percent(r):.1f} | {r['collisions']} | {facing} |")
    lines += ["", "| scenario | follower | seeds meeting every target | band (min–max) | lost % (max) "
              "| on anyone else s (max) | collisions (total) |", "|---|---|---|---|---|---|---|"]
    for scenario in SCENARIOS:
        for follower, (label, _) in FOLLOWERS.items():
            rs = [r for (sc, _, f), r in sorted(runs.items()) if sc == scenario and f == follower]
            if not rs:
                continue
            bands = [r["time_in_band"] for r in rs if named(r)]
            band = f"{min(bands):.2f}–{max(bands):.2f}" if bands else "–"
            lines.append(f"| {scenario} | {label} | {sum(map(meets_targets, rs))} of {len(rs)} | {band} "
                         f"| {max(map(lost_percent, rs)):.1f} | {max(r['followed_wrong_person_s'] for r in rs):.2f} "
                         f"| {sum(r['collisions'] for r in rs)} |")
    print("\n".join(lines))


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(dest="command", required=True)
    p = sub.add_parser("run")
    p.add_argument("--eval", required=True)
    p.add_argument("--out", required=True, type=pathlib.Path)
    p.add_argument("--seeds", default="1-5")
    p.add_argument("--duration", default="60")
    p.add_argument("--config", default="{}", type=json.loads, help="a config merged under every run's")
    p = sub.add_parser("tables")
    p.add_argument("dir", type=pathlib.Path)
    args = parser.parse_args()
    if args.command == "run":
        run(args.eval, args.out, seeds_of(args.seeds), args.duration, args.config)
    else:
        tables(args.dir)


if __name__ == "__main__":
    main()
