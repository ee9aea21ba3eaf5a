#!/usr/bin/env python3
"""Enrol a person from photos, make them the master, and print identity and attention events.

Uses only the Python standard library (urllib) and Debian's python3-websockets.

    python3 api/examples/enrol_and_watch.py --url http://127.0.0.1:8080 --name Ada \
        photos/ada1.jpg photos/ada2.jpg [--token TOKEN] [--seconds 30] [--events N]

Each event is printed on stdout as one JSON line. The person is created if no one has that name
yet (otherwise the existing person gets the photos). Exit status: 0 on success; 1 when the server
refuses something (its error is printed on stderr); 2 for bad arguments.
"""

import argparse
import asyncio
import json
import mimetypes
import os
import sys
import urllib.error
import urllib.parse
import urllib.request

import websockets


class ApiError(Exception):
    def __init__(self, status, body):
        try:
            err = json.loads(body)["error"]
            text = f"{status} {err['code']}: {err['message']}"
        except (ValueError, KeyError, TypeError):
            text = f"{status}: {body[:200]!r}"
        super().__init__(text)
        self.status = status


class Client:
    def __init__(self, url, token=None):
        self.url = url.rstrip("/")
        self.token = token

    def request(self, method, path, body=None, content_type="application/json"):
        data = None
        headers = {"Accept": "application/json"}
        if self.token:
            headers["Authorization"] = f"Bearer {self.token}"
        if body is not None:
            data = body if isinstance(body, bytes) else json.dumps(body).encode()
            headers["Content-Type"] = content_type
        req = urllib.request.Request(self.url + path, data=data, method=method, headers=headers)
        try:
            with urllib.request.urlopen(req, timeout=30) as res:
                payload = res.read()
                return json.loads(payload) if payload else None
        except urllib.error.HTTPError as e:
            raise ApiError(e.code, e.read().decode(errors="replace")) from None

    def person_named(self, name):
        for p in self.request("GET", "/api/v1/people")["people"]:
            if p["name"] == name:
                return p
        return None


def enrol(client, name, photos):
    try:
        person = client.request("POST", "/api/v1/people", {"name": name})
    except ApiError as e:
        if e.status != 409:
            raise
        person = client.person_named(name)
    for photo in photos:
        content_type = mimetypes.guess_type(photo)[0] or "application/octet-stream"
        with open(photo, "rb") as f:
            sample = client.request("POST", f"/api/v1/people/{person['id']}/samples", f.read(), content_type)
        print(f"sample {sample['id']} from {os.path.basename(photo)}", file=sys.stderr)
    master = client.request("PUT", "/api/v1/master", {"person_id": person["id"]})
    print(f"master: {master['person']['name']} (id {master['person']['id']})", file=sys.stderr)
    return person


async def watch(url, token, seconds, max_events):
    parts = urllib.parse.urlsplit(url)
    scheme = "wss" if parts.scheme == "https" else "ws"
    headers = {"Authorization": f"Bearer {token}"} if token else {}
    printed = 0
    async with websockets.connect(f"{scheme}://{parts.netloc}/api/v1/stream", extra_headers=headers,
                                  max_size=None) as ws:
        hello = json.loads(await ws.recv())
        print(f"connected to minderd {hello.get('version')}", file=sys.stderr)
        await ws.send(json.dumps({"subscribe": ["identities", "attention", "events"]}))
        loop = asyncio.get_running_loop()
        end = loop.time() + seconds
        while max_events is None or printed < max_events:
            remaining = end - loop.time()
            if remaining <= 0:
                break
            try:
                message = await asyncio.wait_for(ws.recv(), remaining)
            except asyncio.TimeoutError:
                break
            if isinstance(message, bytes):
                continue
            m = json.loads(message)
            if m.get("type") == "error":
                raise ApiError("stream", json.dumps({"error": m["error"]}))
            if m.get("type") in ("identity", "attention", "event"):
                print(json.dumps(m), flush=True)
                printed += 1
    return printed


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--url", default="http://127.0.0.1:8080")
    ap.add_argument("--token", default=os.environ.get("MINDER_TOKEN"))
    ap.add_argument("--name", required=True)
    ap.add_argument("--seconds", type=float, default=30, help="how long to watch the stream")
    ap.add_argument("--events", type=int, default=None, help="stop after this many events")
    ap.add_argument("photos", nargs="+")
    args = ap.parse_args()
    client = Client(args.url, args.token)
    try:
        enrol(client, args.name, args.photos)
        n = asyncio.run(watch(args.url, args.token, args.seconds, args.events))
    except (ApiError, OSError, websockets.exceptions.WebSocketException) as e:
        print(f"error: {e}", file=sys.stderr)
        return 1
    print(f"{n} events", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
