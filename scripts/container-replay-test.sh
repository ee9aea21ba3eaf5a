#!/usr/bin/env bash
# Builds the replay-test image (docker/Dockerfile, target replay-test) and runs the replay tests in
# it, timing each step. On these machines there is no Docker engine or Docker Hub; what works is
# podman as root with the runc runtime and the process limits capped (crun fails on this cgroup
# layout), on a Debian 12 base image made by debootstrap (scripts/container-base-image.sh).
#
#   sudo nice -n 19 scripts/container-replay-test.sh        # exit 0 = tests passed
#
# Environment:
#   CONTAINER_JOBS        compile jobs in the build stage (default: every core)
#   MINDER_BASE_IMAGE     the debootstrap base image to use or make (localhost/minder-bookworm:base)
#   MINDER_TEST_IMAGE     the image to build (localhost/minder-replay-test:latest)
#   MINDER_CONTAINER_CCACHE  a ccache directory mounted at /ccache while building (default: the
#                         host's own cache, `ccache -k cache_dir`); "none" compiles cold
#   MINDER_CONTAINER_APT_CACHE  "none" to download every package; by default the host's
#                         /var/cache/apt/archives is hard-linked into a scratch directory mounted
#                         as the image's apt cache, so packages the host already has are not fetched
#                         again (the host's cache itself is never written)
#
# Exits 77 (ctest's "skipped") when podman, runc or debootstrap is missing or not run as root.
set -euo pipefail
cd "$(dirname "$0")/.."
for tool in podman runc debootstrap; do
  command -v "$tool" >/dev/null || { echo "SKIP: $tool is not installed (scripts/setup.sh --container)"; exit 77; }
done
[[ $(id -u) -eq 0 ]] || { echo "SKIP: podman needs root here"; exit 77; }

# runc sets the container's limits from inside conmon, whose own process limit podman caps at
# 32768: asking for more (podman's default 1048576, or the host's) fails with "error setting rlimit
# type 6: operation not permitted", and the same holds for open files above the hard limit.
nproc_limit=$(ulimit -Hu)
[[ $nproc_limit == unlimited || $nproc_limit -gt 32768 ]] && nproc_limit=32768
limits=(--runtime runc --ulimit "nofile=$(ulimit -Hn)" --ulimit "nproc=$nproc_limit")

scratch=$(mktemp -d /var/tmp/minder-container.XXXXXX)
trap 'rm -rf "$scratch"' EXIT
mounts=()
ccache_dir=${MINDER_CONTAINER_CCACHE:-$(command -v ccache >/dev/null && ccache -k cache_dir || echo none)}
if [[ $ccache_dir != none ]]; then
  mkdir -p "$ccache_dir"
  mounts+=(-v "$ccache_dir:/ccache")
fi
if [[ ${MINDER_CONTAINER_APT_CACHE:-} != none && -d /var/cache/apt/archives ]]; then
  # Hard links: instant, no extra space, and apt in the image can only add or unlink files here.
  mkdir -p "$scratch/apt/partial"
  find /var/cache/apt/archives -maxdepth 1 -name '*.deb' -exec ln -t "$scratch/apt" {} + 2>/dev/null ||
    find /var/cache/apt/archives -maxdepth 1 -name '*.deb' -exec cp -t "$scratch/apt" {} +
  mounts+=(-v "$scratch/apt:/var/cache/apt/archives")
fi

image=${MINDER_TEST_IMAGE:-localhost/minder-replay-test:latest}
build=(podman build "${limits[@]}" "${mounts[@]}" -f docker/Dockerfile --build-arg JOBS="${CONTAINER_JOBS:-}")
t0=$(date +%s)
base=$(bash scripts/container-base-image.sh "${MINDER_BASE_IMAGE:-localhost/minder-bookworm:base}")
t1=$(date +%s)
"${build[@]}" --build-arg BUILD_IMAGE="$base" --target build -t "$image-build" .
t2=$(date +%s)
"${build[@]}" --build-arg BUILD_IMAGE="$base" --build-arg BASE_IMAGE="$base" --target replay-test -t "$image" .
t3=$(date +%s)
status=0
podman run --rm "${limits[@]}" "$image" || status=$?
t4=$(date +%s)
echo "container-replay-test: base image $((t1 - t0)) s, build stage $((t2 - t1)) s," \
  "runtime stage $((t3 - t2)) s, replay run $((t4 - t3)) s, status $status"
exit $status
