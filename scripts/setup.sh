#!/usr/bin/env bash
# Installs minder's build, run and test dependencies from Debian 12 packages.
# Idempotent: only packages that are missing are installed, and apt's index is
# refreshed only when something has to be installed. Run as root or with sudo.
#
#   scripts/setup.sh               # build, run and test dependencies
#   scripts/setup.sh --container   # also podman, runc and debootstrap, for the containerised
#                                  # replay test (scripts/container-replay-test.sh)
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  cmake g++ make pkg-config
  libboost1.81-dev
  libopencv-dev libopencv-contrib-dev opencv-data
  libeigen3-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libsqlite3-dev libssl-dev
  libdlib-dev libdlib-data
  prometheus-cpp-dev
  libmosquitto-dev mosquitto mosquitto-clients openssl
  python3 python3-websockets curl
  clang libclang-rt-14-dev  # the libFuzzer targets (scripts/fuzz.sh)
)
case ${1:-} in
  --container) packages+=(podman runc debootstrap) ;;
  "") ;;
  *) echo "usage: $0 [--container]" >&2; exit 2 ;;
esac
if [[ "${MINDER_SETUP_WEB:-1}" == "1" ]]; then
  packages+=(chromium)
  # A machine may already carry Node.js from another packager (whose nodejs
  # bundles npm and conflicts with Debian's npm): accept any working node+npm.
  command -v node >/dev/null && command -v npm >/dev/null || packages+=(nodejs npm)
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if ((${#missing[@]})); then
  sudo_cmd=()
  [[ $(id -u) -eq 0 ]] || sudo_cmd=(sudo)
  echo "setup: installing ${missing[*]}" >&2
  "${sudo_cmd[@]}" apt-get update -q
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
else
  echo "setup: all Debian packages present" >&2
fi

# The generic background cohort of recognition (recognition.cohort): the 100 LFW face crops that
# Debian's python3-skimage ships in lfw_subset.npy. Only that file is taken out of the package
# (installing python3-skimage would pull in a second Boost), with apt's own download.
cohort=/usr/local/share/minder/lfw_subset.npy
if [[ ! -s $cohort ]]; then
  echo "setup: extracting the recognition cohort from python3-skimage" >&2
  tmp=$(mktemp -d)
  chmod 755 "$tmp"  # apt downloads as its own user
  sudo_cmd=()
  [[ $(id -u) -eq 0 ]] || sudo_cmd=(sudo)
  # apt's index may be empty when every package above was already installed: refresh it once then.
  (cd "$tmp" && apt-get download -q python3-skimage >/dev/null 2>&1) ||
    { "${sudo_cmd[@]}" apt-get update -q && (cd "$tmp" && apt-get download -q python3-skimage >/dev/null); }
  "${sudo_cmd[@]}" mkdir -p "$(dirname "$cohort")"
  dpkg-deb --fsys-tarfile "$tmp"/python3-skimage_*.deb |
    tar -xO ./usr/lib/python3/dist-packages/skimage/data/lfw_subset.npy | "${sudo_cmd[@]}" tee "$cohort" >/dev/null
  rm -rf "$tmp"
fi

# The dashboard's browser tests drive Debian's chromium through playwright-core (npm, locked in
# tests/web/package-lock.json). Never a browser download: playwright-core ships none.
if [[ "${MINDER_SETUP_WEB:-1}" == "1" && ! -d tests/web/node_modules/playwright-core ]]; then
  echo "setup: installing the dashboard test tooling (npm ci)" >&2
  npm ci --prefix tests/web --no-audit --no-fund
fi
