#!/usr/bin/env bash
# Compares a recorded wave C run (gauges.csv, probes.csv of `wavetank run`) with Stokes 2nd
# order and measures the flume's reflection. Usage, from the repository root:
#   bench/analyse_waveC.sh RUN_DIR [WAVETANK]   (e.g. a folder of runs.tgz from gpu_session.sh)
# Writes in that folder: stokes2.csv (wavetank wave --series), compare_eta.json,
# compare_u.json, compare_w.json, reflection_healy.json, reflection_zelt.json and the HTML
# reports report_eta/ and report_u/. Wave C: T = 0.9 s, H = 0.0267 m, depth 0.13 m;
# gauge at x = 1.035 m, probe 5 cm below still water; the window 6-12 s skips the piston's
# one-period ramp and the first arrival (the wave reaches 1.035 m after about 1.3 s at the
# group celerity 0.81 m/s).
set -euo pipefail
d=$1
wt=${2:-build/cli/wavetank}
win=6,12
"$wt" wave --depth 0.13 --period 0.9 --height 0.0267 --at 1.035,-0.05 \
  --series "$d/stokes2.csv" --duration 12 --dt 0.005 --ramp 1 --json >"$d/stokes2.json"
g="$d/gauges.csv"
p="$d/probes.csv"
"$wt" compare "$d/stokes2.csv:eta [m]" "$g:eta(x=1.035) [m]" --window $win --period 0.9 \
  --max-lag 0.45 --json --report "$d/report_eta" >"$d/compare_eta.json"
"$wt" compare "$d/stokes2.csv:u [m/s]" "$p:u(x=1.035 z=-0.05) [m/s]" --window $win \
  --period 0.9 --max-lag 0.45 --json --report "$d/report_u" >"$d/compare_u.json"
"$wt" compare "$d/stokes2.csv:w [m/s]" "$p:w(x=1.035 z=-0.05) [m/s]" --window $win \
  --period 0.9 --max-lag 0.45 --json >"$d/compare_w.json"
cols="eta(x=0.5) [m],eta(x=0.6) [m],eta(x=0.7) [m],eta(x=0.8) [m],eta(x=0.9) [m]"
"$wt" reflection "$g" --columns "$cols" --gauges 0.5,0.6,0.7,0.8,0.9 --depth 0.13 \
  --period 0.9 --method healy --window $win --json >"$d/reflection_healy.json"
"$wt" reflection "$g" --columns "$cols" --gauges 0.5,0.6,0.7,0.8,0.9 --depth 0.13 \
  --period 0.9 --method zelt --window $win --json >"$d/reflection_zelt.json"
"$wt" spectrum "$g" --column "eta(x=1.035) [m]" --period 0.9 --window $win --json \
  >"$d/spectrum_eta.json"
echo "analyse: wrote $d/{stokes2,compare_*,reflection_*,spectrum_eta}.json"
