#!/usr/bin/env bash
# Builds the replay-test image (docker/Dockerfile, target replay-test) and runs the replay tests in
# it, timing each step. Two engines:
#   podman  (these machines: no Docker engine, no Docker Hub) as root with the runc runtime and the
#           process limits capped (crun fails on this cgroup layout), on a Debian 12 base image
#           made by debootstrap (scripts/container-base-image.sh);
#   docker  (a user's machine) with the Dockerfile's default Debian images from Docker Hub.
#
#   sudo nice -n 19 scripts/container-replay-test.sh        # exit 0 = tests passed
#   MINDER_CONTAINER_ENGINE=docker scripts/container-replay-test.sh
#
# Environment:
#   MINDER_CONTAINER_ENGINE  podman | docker | auto (default: podman when it, runc and debootstrap
#                         are installed and this runs as root, else docker when its daemon answers)
#   CONTAINER_JOBS        compile jobs in the build stage (default: every core)
#   MINDER_TEST_IMAGE     the image to build (localhost/minder-replay-test:latest)
# podman only:
#   MINDER_BASE_IMAGE     the debootstrap base image to use or make (localhost/minder-bookworm:base)
#   MINDER_CONTAINER_CCACHE  a ccache directory mounted at /ccache while building, so a rebuild
#                         after a source change recompiles only what changed (default: the host's
#                         own cache, `ccache -k cache_dir`); "none" compiles cold
#
# Exits 77 (ctest's "skipped") when neither engine is usable.
set -euo pipefail
cd "$(dirname "$0")/.."

podman_usable() {
  command -v podman >/dev/null && command -v runc >/dev/null && command -v debootstrap >/dev/null && [[ $(id -u) -eq 0 ]]
}
docker_usable() { command -v docker >/dev/null && docker info >/dev/null 2>&1; }
engine=${MINDER_CONTAINER_ENGINE:-auto}
if [[ $engine == auto ]]; then
  if podman_usable; then engine=podman
  elif docker_usable; then engine=docker
  else
    echo "SKIP: no container engine: podman needs root, runc and debootstrap (scripts/setup.sh --container);" \
      "docker needs a running daemon"
    exit 77
  fi
fi
image=${MINDER_TEST_IMAGE:-localhost/minder-replay-test:latest}
jobs=(--build-arg JOBS="${CONTAINER_JOBS:-}")

t0=$(date +%s)
if [[ $engine == docker ]]; then
  t1=$t0
  docker build -f docker/Dockerfile "${jobs[@]}" --target build -t "$image-build" .
  t2=$(date +%s)
  docker build -f docker/Dockerfile "${jobs[@]}" --target replay-test -t "$image" .
  t3=$(date +%s)
  status=0
  docker run --rm "$image" || status=$?
else
  # runc sets the container's limits from inside conmon, whose own process limit podman caps at
  # 32768: asking for more (podman's default 1048576, or the host's) fails with "error setting
  # rlimit type 6: operation not permitted", and the same holds for open files above the hard limit.
  nproc_limit=$(ulimit -Hu)
  [[ $nproc_limit == unlimited || $nproc_limit -gt 32768 ]] && nproc_limit=32768
  limits=(--runtime runc --ulimit "nofile=$(ulimit -Hn)" --ulimit "nproc=$nproc_limit")

  mounts=()
  ccache_dir=${MINDER_CONTAINER_CCACHE:-$(command -v ccache >/dev/null && ccache -k cache_dir || echo none)}
  if [[ $ccache_dir != none ]]; then
    mkdir -p "$ccache_dir"
    mounts+=(-v "$ccache_dir:/ccache")
  fi
  build=(podman build "${limits[@]}" "${mounts[@]}" -f docker/Dockerfile "${jobs[@]}")
  base=$(bash scripts/container-base-image.sh "${MINDER_BASE_IMAGE:-localhost/minder-bookworm:base}")
  t1=$(date +%s)
  "${build[@]}" --build-arg BUILD_IMAGE="$base" --target build -t "$image-build" .
  t2=$(date +%s)
  "${build[@]}" --build-arg BUILD_IMAGE="$base" --build-arg BASE_IMAGE="$base" --target replay-test -t "$image" .
  t3=$(date +%s)
  status=0
  podman run --rm "${limits[@]}" "$image" || status=$?
fi
t4=$(date +%s)
echo "container-replay-test ($engine): base image $((t1 - t0)) s, build stage $((t2 - t1)) s," \
  "runtime stage $((t3 - t2)) s, replay run $((t4 - t3)) s, status $status"
exit $status
