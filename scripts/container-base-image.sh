#!/usr/bin/env bash
# Makes a Debian 12 base image without Docker Hub: `debootstrap --variant=minbase bookworm` into a
# temporary directory, then `podman import` as IMAGE (default localhost/minder-bookworm:base).
# Run as root; needs debootstrap and podman. Prints the image name on stdout.
set -euo pipefail
image=${1:-localhost/minder-bookworm:base}
mirror=${DEBIAN_MIRROR:-http://deb.debian.org/debian}
if podman image exists "$image"; then echo "$image"; exit 0; fi
root=$(mktemp -d /var/tmp/minder-rootfs.XXXXXX)
trap 'rm -rf "$root"' EXIT
debootstrap --variant=minbase bookworm "$root" "$mirror" >&2
# The security and update suites, as in the official image.
cat > "$root/etc/apt/sources.list" <<SOURCES
deb $mirror bookworm main
deb $mirror bookworm-updates main
deb http://deb.debian.org/debian-security bookworm-security main
SOURCES
rm -rf "$root"/var/cache/apt/archives/*.deb "$root"/var/lib/apt/lists/*
tar -C "$root" -c . | podman import --change 'CMD ["/bin/bash"]' - "$image" >&2
echo "$image"
