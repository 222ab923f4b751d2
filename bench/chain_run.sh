#!/usr/bin/env bash
# A GPU run longer than one device call, chained over calls on one warm machine: builds the
# CLI in build-gpu/ (ignored, so it stays between calls on a warm machine and ninja only
# rebuilds what changed), then runs CASE to TMAX into build-gpu/chain/NAME, resuming from its
# checkpoint when one is there, and stops it with SIGINT at LIMIT s so that the checkpoint and
# the outputs so far are written. The run's CSV files and run_status.json come back packed in
# $OUT/chain_NAME.tgz (OUT: the device call's, else build-gpu/chain_out; the checkpoint and
# the mooring lines' folder stay on the machine).
#
#   bash bench/chain_run.sh CASE NAME [TMAX_S] [LIMIT_S]     (defaults: 12 s, 540 s)
#
# From the repository root on the device machine, with .devdeps carried
# (../shared/device/pack-deps.sh). Call it again, within the machine's idle release, until
# run_status.json says "completed"; a fresh machine starts the run again from t = 0.
set -u
[ $# -ge 2 ] || { sed -n 2,13p "$0"; exit 2; }
case_xml=$1 name=$2 tmax=${3:-12} limit=${4:-540}
OUT=${OUT:-build-gpu/chain_out}  # the device call sets OUT; elsewhere inside the ignored build folder
mkdir -p "$OUT"
export WT_DEPS=$PWD/.devdeps/usr
export LD_LIBRARY_PATH=$WT_DEPS/lib/x86_64-linux-gnu:${LD_LIBRARY_PATH:-}
log=$OUT/chain_$name.log
nvidia-smi --query-gpu=name,driver_version --format=csv,noheader | tee -a "$log"
{ cmake -S . -B build-gpu -G Ninja -DCMAKE_PREFIX_PATH="$WT_DEPS" -DCMAKE_BUILD_TYPE=Release \
    -DWAVETANK_WITH_TRACKING=OFF -DWAVETANK_REQUIRE_CUDA=ON \
    -DWAVETANK_CUDA_ARCHS=${WAVETANK_CUDA_ARCHS:-native} -DWAVETANK_BUILD_TESTS=OFF &&
  ninja -C build-gpu -j"$(nproc)" wavetank; } >"$OUT/chain_build.log" 2>&1 ||
  { grep -m5 -A10 error "$OUT/chain_build.log"; exit 1; }
echo "built at $SECONDS s" | tee -a "$log"
d=build-gpu/chain/$name
mkdir -p build-gpu/chain
if [ -f "$d/checkpoint.bin" ]; then from=(--resume "$d"); else from=(-o "$d"); fi
left=$((limit - SECONDS))
((left > 10)) || { echo "no time left for the run" | tee -a "$log"; exit 1; }
echo "$(date -u +%FT%TZ) $case_xml ${from[*]} to $tmax s within $left s" | tee -a "$log"
timeout -s INT "$left" build-gpu/cli/wavetank run "$case_xml" "${from[@]}" --device cuda \
  --no-snapshots --tmax "$tmax" --checkpoint-every 3 >>"$log" 2>&1
echo "rc=$? at $SECONDS s" | tee -a "$log"
tail -3 "$log"
cat "$d/run_status.json" 2>/dev/null
tar -czf "$OUT/chain_$name.tgz" --exclude=checkpoint.bin --exclude='checkpoint.bin.tmp' \
  --exclude=moorings -C build-gpu/chain "$name"
