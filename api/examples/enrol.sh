#!/bin/sh
# The REST part with curl: create a person, upload photos, make them the master, show the result
# and the newest events.
#
#   sh api/examples/enrol.sh URL NAME PHOTO...      (MINDER_TOKEN in the environment if set)
#   sh api/examples/enrol.sh http://127.0.0.1:8080 Ada photos/ada1.jpg photos/ada2.jpg
#
# Stops at the first request the server refuses, printing its JSON error; exit status 1.
set -eu
[ $# -ge 3 ] || { echo "usage: $0 URL NAME PHOTO..." >&2; exit 2; }
url=${1%/}; name=$2; shift 2

# curl with the token when there is one; --fail-with-body keeps the server's error on stdout.
api() {
  if [ -n "${MINDER_TOKEN:-}" ]; then
    curl -sS --fail-with-body -H "Authorization: Bearer $MINDER_TOKEN" "$@"
  else
    curl -sS --fail-with-body "$@"
  fi
}

curl -sS --fail-with-body "$url/api/v1/health"; echo

# The person's JSON; names are sent as JSON strings, so quotes and backslashes are escaped.
json_name=$(printf '%s' "$name" | sed 's/\\/\\\\/g; s/"/\\"/g')
person=$(api -X POST -H 'Content-Type: application/json' -d "{\"name\":\"$json_name\"}" "$url/api/v1/people") || {
  echo "$person" >&2; exit 1; }
id=$(printf '%s' "$person" | sed -n 's/.*"id":\([0-9][0-9]*\).*/\1/p')
echo "created person $id: $person"

for photo in "$@"; do
  case $photo in
    *.png) type=image/png ;;
    *) type=image/jpeg ;;
  esac
  sample=$(api -X POST -H "Content-Type: $type" --data-binary "@$photo" "$url/api/v1/people/$id/samples") || {
    echo "$photo: $sample" >&2; exit 1; }
  echo "sample from $photo: $sample"
done

master=$(api -X PUT -H 'Content-Type: application/json' -d "{\"person_id\":$id}" "$url/api/v1/master") || {
  echo "$master" >&2; exit 1; }
echo "master: $master"
api "$url/api/v1/people/$id"; echo
api "$url/api/v1/events?since=0"; echo
