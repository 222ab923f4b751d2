#!/usr/bin/env bash
# The main job on bundled data, from a fresh Debian 12 machine: installs what is missing,
# builds `wavetank`, and runs the nanoCIEM campaign (data/nanociem/campaign.toml) with
# `wavetank pipeline`: the wave theory of the three waves, our SPH flume for wave C (coarse,
# 4 s of physical time), the buoy tracked in the bundled synthetic clip, the synthetic
# experiment inputs aligned and compared, and one report, OUT/index.html (docs/pipeline.md).
#
#   scripts/quickstart.sh [OUT] [PROFILE]   (default OUT = out/nanociem, PROFILE = quick)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/nanociem}
profile=${2:-quick}

# Only what the main job needs (no test or developer tools: scripts/test.sh installs those).
scripts/install-deps.sh --run
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DWAVETANK_BUILD_TESTS=OFF \
      -DWAVETANK_BUILD_BENCH=OFF >/dev/null
cmake --build build -j "$(nproc)" --target wavetank

# A rerun skips the stages whose inputs are unchanged (the SPH run, the tracking).
build/cli/wavetank pipeline data/nanociem/campaign.toml -o "$out" --profile "$profile" \
  --threads "$(nproc)"
echo "quickstart: open $out/index.html (numbers in $out/summary.json)"
