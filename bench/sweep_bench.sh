#!/usr/bin/env bash
# Sweep throughput: runs per minute of `myospace sweep` for 1 and 2 processes (--jobs 1,
# --jobs 2, mpirun -n 2) on the planar-arm reach (data/scenarios/reach.xml, Fig 7) with
# 64 runs (data/sweeps/reach_sensitivity.xml), and the parallel efficiency
#   E = T(1 process) / (2 T(2 processes)).
# Prints figures only (not a test). The load average is printed with them: on a shared
# machine other work takes cores and lowers the 2-process figures; the CPU seconds per run
# (user + system of all processes) show what parallel runs cost whatever the load.
#   bash bench/sweep_bench.sh [MYOSPACE_BINARY] [SWEEP_FILE]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bin="${1:-$root/build/tools/myospace}"
sweep="${2:-$root/data/sweeps/reach_sensitivity.xml}"
work="$(mktemp -d "${TMPDIR:-/tmp}/myospace_sweep_bench_XXXXXX")"
trap 'rm -rf "$work"' EXIT
now() { date +%s.%N; }

declare -A seconds cpu load
run() {  # run LABEL COMMAND...
  local label="$1"
  shift
  local t0 t1
  load[$label]=$(cut -d' ' -f1 /proc/loadavg)
  t0=$(now)
  /usr/bin/time -f "%U %S" -o "$work/$label.cpu" "$@" > "$work/$label.log" 2>&1 || { cat "$work/$label.log"; exit 1; }
  t1=$(now)
  seconds[$label]=$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.2f", b - a }')
  cpu[$label]=$(awk '{ printf "%.2f", $1 + $2 }' "$work/$label.cpu")
}

run jobs1 "$bin" sweep "$sweep" -o "$work/jobs1" -q
runs=$(($(wc -l < "$work/jobs1/summary.csv") - 1))
run jobs2 "$bin" sweep "$sweep" -o "$work/jobs2" -j 2 -q
cmp -s "$work/jobs1/summary.csv" "$work/jobs2/summary.csv" || { echo "--jobs 2 summary differs"; exit 1; }
if command -v mpirun > /dev/null; then
  run mpi2 env OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_btl=self,vader \
    OMPI_MCA_btl_vader_single_copy_mechanism=none mpirun --oversubscribe -n 2 "$bin" sweep "$sweep" -o "$work/mpi2" -q
  cmp -s "$work/jobs1/summary.csv" "$work/mpi2/summary.csv" || { echo "mpirun -n 2 summary differs"; exit 1; }
fi

echo
echo "sweep $(basename "$sweep"): $runs runs, $(nproc) cores"
# efficiency: T1 / (n Tn) from wall times; CPU s/run: user + system seconds per run (all
# processes), which shows the cost of parallel runs themselves, whatever the load
printf "%-8s %10s %10s %11s %10s %12s\n" "label" "load avg" "wall (s)" "runs/min" "efficiency" "CPU s/run"
t1=${seconds[jobs1]}
for label in jobs1 jobs2 mpi2; do
  [ -n "${seconds[$label]:-}" ] || continue
  n=1; [ "$label" = jobs1 ] || n=2
  awk -v l="$label" -v t="${seconds[$label]}" -v r="$runs" -v n="$n" -v t1="$t1" -v c="${cpu[$label]}" -v a="${load[$label]}" \
    'BEGIN { printf "%-8s %10s %10.1f %11.1f %10.2f %12.3f\n", l, a, t, r / t * 60, t1 / (n * t), c / r }'
done
awk -F, 'NR > 1 { s += $2 } END { printf "sum of the runs'"'"' own wall times (--jobs 1): %.1f s\n", s }' "$work/jobs1/timing.csv"
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
# Linux's autogroup scheduling gives each session one share of the CPU: while other
# sessions keep the cores busy, the 2 processes of one sweep (same session) share the CPU
# time 1 process would get, and the wall-time efficiency says little; the CPU seconds per
# run (work per run, parallel or not) then are the figure to compare.
if [ "$(cat /proc/sys/kernel/sched_autogroup_enabled 2> /dev/null)" = 1 ]; then
  echo "note: sched_autogroup_enabled = 1 (one CPU share per session; see the comment in this script)"
fi
