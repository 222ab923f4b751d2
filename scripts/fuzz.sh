#!/usr/bin/env bash
# Builds the libFuzzer targets of tests/fuzz with clang (-fsanitize=fuzzer,address,undefined)
# in build-fuzz and runs each for SECONDS, one after the other, from its seed corpus
# (tests/fuzz/corpus/NAME, copied to build-fuzz/corpus/NAME, which keeps what the fuzzer adds),
# with the dictionary build-fuzz/tests/fuzz/NAME.dict where the build writes one (fuzz_case_xml:
# tests/fuzz/fuzz_case_xml.dict and the case reader's parameter keys, tests/fuzz/CMakeLists.txt).
# Exits non-zero when a target finds a crash, a leak, a timeout or an out-of-memory; the
# reproducer is left in build-fuzz/findings/NAME/.
#
#   scripts/fuzz.sh [SECONDS] [TARGET...]      # default 20 s each, every target
#   scripts/fuzz.sh 900 fuzz_case_xml          # one target for 15 minutes
#
# Environment: WAVETANK_JOBS (build jobs, default nproc), FUZZ_BUILD_DIR (default build-fuzz),
# FUZZ_NICE (nice level of the runs, default 0), FUZZ_LOG (append one summary line per target),
# FUZZ_KEEP_GOING=1 (long runs: -fork=1 -ignore_crashes=1, so that a finding is saved and the
# run goes on to its full time; the exit status is still non-zero when anything was found).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-20}
shift || true
jobs=${WAVETANK_JOBS:-$(nproc)}
build=${FUZZ_BUILD_DIR:-build-fuzz}
all_targets=(fuzz_expression fuzz_case_xml fuzz_csv fuzz_dualsphysics fuzz_dat)
[ -f pipeline/src/campaign.cpp ] && all_targets+=(fuzz_campaign)
targets=("$@")
[ ${#targets[@]} -eq 0 ] && targets=("${all_targets[@]}")

cc=$(command -v clang || command -v clang-14)
cxx=$(command -v clang++ || command -v clang++-14)
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER="$cc" \
        -DCMAKE_CXX_COMPILER="$cxx" -DWAVETANK_FUZZ=ON -DWAVETANK_UNIT_TESTS_ONLY=ON \
        -DWAVETANK_BUILD_BENCH=OFF -DWAVETANK_WITH_CUDA=OFF -DWAVETANK_WITH_TRACKING=OFF \
        "-DCMAKE_CXX_FLAGS=-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer" \
        >/dev/null
fi
cmake --build "$build" -j "$jobs" --target "${targets[@]}"

status=0
for t in "${targets[@]}"; do
  corpus="$build/corpus/$t"
  findings="$build/findings/$t"
  mkdir -p "$corpus" "$findings"
  cp -n tests/fuzz/corpus/"$t"/* "$corpus"/ 2>/dev/null || true
  log="$build/$t.log"
  echo "== $t: ${seconds} s =="
  rc=0
  extra=()
  [ "${FUZZ_KEEP_GOING:-0}" = "1" ] && extra=(-fork=1 -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1)
  dict="$build/tests/fuzz/$t.dict"
  [ -f "$dict" ] && extra+=(-dict="$dict")
  # -timeout: one input over 10 s is a hang; -rss_limit_mb: a 2 GB allocation is a finding.
  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 ASAN_OPTIONS=detect_leaks=1 \
    nice -n "${FUZZ_NICE:-0}" "$build/tests/fuzz/$t" -max_total_time="$seconds" -timeout=10 \
    -rss_limit_mb=2048 -max_len=65536 -print_final_stats=1 -artifact_prefix="$findings/" \
    "${extra[@]}" "$corpus" >"$log" 2>&1 || rc=$?
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  # fork mode prints "#RUNS: cov: ..." per job instead of the final stats
  [ -z "$runs" ] && runs=$(grep -o '^#[0-9]*' "$log" | tail -1 | tr -d '#')
  # slow-unit-* files are inputs over -report_slow_units (10 s) that still finished: reported in
  # the log, not failures; crash-, leak-, timeout- and oom- files are.
  found=$(ls "$findings" | grep -vc '^slow-unit-' || true)
  [ "$found" -gt 0 ] && [ "$rc" -eq 0 ] && rc=1
  cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1 || true)
  line="$t: ${seconds} s, ${runs:-?} executions, ${cov:-cov: ?}, corpus $(ls "$corpus" | wc -l) files, $found findings, exit $rc"
  echo "$line"
  [ -n "${FUZZ_LOG:-}" ] && echo "$(date -u +%FT%TZ) $line" >>"$FUZZ_LOG"
  if [ "$rc" -ne 0 ]; then
    echo "!! $t found a problem (exit $rc); reproducer in $findings/, log $log:" >&2
    grep -A25 -m1 'ERROR\|==[0-9]*==\|runtime error\|deadly signal' "$log" >&2 || tail -40 "$log" >&2
    status=1
  fi
done
exit $status
