#!/usr/bin/env bash
# Installs the Debian 12 packages wavetank needs (the list in the design's "Dependencies").
# Idempotent: packages already present are not fetched again. Runs as root, or through sudo.
#
#   scripts/install-deps.sh            # everything, tracking (OpenCV) included
#   WAVETANK_WITH_TRACKING=OFF scripts/install-deps.sh   # no OpenCV/FFmpeg
#   WAVETANK_WITH_PYTHON=OFF scripts/install-deps.sh     # no Python module (pybind11, numpy...)
set -euo pipefail

pkgs=(build-essential cmake ninja-build pkg-config git
      libeigen3-dev libfftw3-dev libfccp-dev libgtest-dev libgmock-dev googletest
      libbenchmark-dev libpugixml-dev nlohmann-json3-dev libtomlplusplus-dev libcli11-dev libfmt-dev
      gnuplot-nox zlib1g-dev clang clang-format libclang-rt-14-dev)
if [ "${WAVETANK_WITH_TRACKING:-ON}" != "OFF" ]; then
  pkgs+=(libopencv-dev ffmpeg)
fi
if [ "${WAVETANK_WITH_PYTHON:-ON}" != "OFF" ]; then
  # The Python module (python/) for Debian's /usr/bin/python3: pybind11, NumPy, pytest for its
  # tests, pandas (optional at import: TimeSeries.to_dataframe), matplotlib for examples/,
  # setuptools and pip for `pip install --no-build-isolation .`.
  pkgs+=(pybind11-dev python3-dev python3-numpy python3-pytest python3-pandas python3-matplotlib
         python3-setuptools python3-pip)
fi
if [ "${WAVETANK_WITH_BROWSER:-ON}" != "OFF" ]; then
  pkgs+=(chromium)
fi

missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#pkgs[@]} packages present"
  exit 0
fi

sudo=""
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "install-deps: need root (or sudo) to install: ${missing[*]}" >&2; exit 1; }
  sudo=sudo
fi
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "install-deps: done"
