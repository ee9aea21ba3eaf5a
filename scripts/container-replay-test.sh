#!/usr/bin/env bash
# Builds the replay-test image (docker/Dockerfile, target replay-test) and runs the replay tests in
# it, timing both steps. On these machines there is no Docker engine or Docker Hub; what works is
# podman as root with the runc runtime and the open-file limit capped (crun fails on this cgroup
# layout), on a Debian 12 base image made by debootstrap (scripts/container-base-image.sh).
#
#   sudo scripts/container-replay-test.sh            # exit 0 = tests passed
#   CONTAINER_JOBS=4 sudo scripts/container-replay-test.sh
#
# Exits 77 (ctest's "skipped") when podman, runc or debootstrap is missing or not run as root.
set -euo pipefail
cd "$(dirname "$0")/.."
for tool in podman runc debootstrap; do
  command -v "$tool" >/dev/null || { echo "SKIP: $tool is not installed (apt-get install podman runc debootstrap)"; exit 77; }
done
[[ $(id -u) -eq 0 ]] || { echo "SKIP: podman needs root here"; exit 77; }

limits=(--runtime runc --ulimit "nofile=$(ulimit -Hn)")
image=${MINDER_TEST_IMAGE:-localhost/minder-replay-test:latest}
t0=$(date +%s)
base=$(bash scripts/container-base-image.sh)
t1=$(date +%s)
podman build "${limits[@]}" -f docker/Dockerfile --target replay-test \
  --build-arg BUILD_IMAGE="$base" --build-arg BASE_IMAGE="$base" --build-arg JOBS="${CONTAINER_JOBS:-2}" \
  -t "$image" .
t2=$(date +%s)
status=0
podman run --rm "${limits[@]}" "$image" || status=$?
t3=$(date +%s)
echo "container-replay-test: base image $((t1 - t0)) s, build $((t2 - t1)) s, run $((t3 - t2)) s, status $status"
exit $status
