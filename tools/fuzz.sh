#!/usr/bin/env bash
# Builds the libFuzzer targets (fuzz/, clang, AddressSanitizer + UndefinedBehaviorSanitizer)
# in build-fuzz/ and runs each for a while on a seed corpus of the repository's own inputs
# (data/, tests/, validation/) and, where present, ../shared/'s models. Prints executions,
# coverage and findings per target; exits non-zero if any target found a crash, a leak, a
# timeout or undefined behaviour (the reproducer is in build-fuzz/findings/).
#   tools/fuzz.sh [--seconds N] [target...]     targets: model_xml scenario_xml osim simm table
# The corpus grows in build-fuzz/corpus/ (kept between runs; not part of the repository).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${MYOSPACE_FUZZ_BUILD_DIR:-$root/build-fuzz}"
seconds=60
targets=()
while [ $# -gt 0 ]; do
  case "$1" in
    --seconds) seconds="$2"; shift 2 ;;
    -h|--help) sed -n '2,9p' "$0"; exit 0 ;;
    *) targets+=("$1"); shift ;;
  esac
done
[ ${#targets[@]} -gt 0 ] || targets=(model_xml scenario_xml osim simm table)

log() { printf 'fuzz: %s\n' "$*" >&2; }
if ! command -v clang++ >/dev/null || ! dpkg-query -W libomp-14-dev >/dev/null 2>&1; then
  log "installing clang (Debian 12)"
  sudo=(); [ "$(id -u)" -eq 0 ] || sudo=(sudo)
  "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends clang libclang-rt-14-dev libomp-14-dev >&2
fi
# one build at a time in build-fuzz/ (two concurrent ninja runs on one tree can leave
# objects of different header versions side by side: bogus findings)
mkdir -p "$build"
exec 9>"$build/.fuzz-build.lock"
flock 9
if [ ! -f "$build/build.ninja" ]; then
  log "configuring the fuzzing build in $build"
  CC=clang CXX=clang++ cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DMYOSPACE_FUZZ=ON -DBUILD_TESTING=OFF -DMYOSPACE_BUILD_BENCH=OFF >&2
fi
cmake --build "$build" --target $(printf 'fuzz_%s ' "${targets[@]}") >&2
flock -u 9

# seeds: small inputs of each kind (libFuzzer mutates up to -max_len bytes)
seed() {  # seed <target> <files...>
  local dir="$build/corpus/$1"; shift
  mkdir -p "$dir"
  local f
  for f in "$@"; do
    [ -f "$f" ] && [ "$(stat -c %s "$f")" -le 262144 ] && cp -n "$f" "$dir/seed_$(basename "$f")" 2>/dev/null || true
  done
}
shared="$root/../shared"
shopt -s nullglob
seed model_xml "$root"/data/models/*.xml "$root"/validation/reference/*.xml
seed scenario_xml "$root"/data/scenarios/*.xml "$root"/validation/scenarios/*.xml "$root"/validation/cases/*.xml
seed osim "$root"/data/models/opensim/*.osim "$shared"/models/opensim/*/*.osim
seed simm "$shared"/models/simm/*/*.jnt "$shared"/models/simm/*/*.msl
seed table "$root"/validation/reference/*.csv "$root"/validation/reference/*.sto "$shared"/data/published/*/*.csv

status=0
mkdir -p "$build/findings"
# the targets' scratch files go to a directory of this run, removed at the end whatever happens
scratch=$(mktemp -d "${TMPDIR:-/tmp}/myospace_fuzz_run_XXXXXX")
trap 'rm -rf "$scratch"' EXIT
export TMPDIR="$scratch"
for t in "${targets[@]}"; do
  logfile="$build/fuzz_$t.log"
  # inputs up to: whole small models for the XML readers; SIMM files are converted four
  # times per input (strict, lenient; as joint and muscle file), so shorter
  case "$t" in simm) max_len=4096 ;; osim|model_xml) max_len=32768 ;; *) max_len=16384 ;; esac
  if "$build/fuzz/fuzz_$t" -max_total_time="$seconds" -timeout=20 -rss_limit_mb=2048 -max_len="$max_len" \
       -print_final_stats=1 -artifact_prefix="$build/findings/${t}_" "$build/corpus/$t" >"$logfile" 2>&1; then
    result=ok
  else
    result=FOUND; status=1
  fi
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$logfile" | grep -o '[0-9]*$' || echo "?")
  cov=$(grep -o 'cov: [0-9]*' "$logfile" | tail -1 | grep -o '[0-9]*' || echo "?")
  printf 'fuzz_%-13s %s  %s executions in %s s, coverage %s edges, corpus %s inputs\n' "$t" "$result" "$runs" \
    "$seconds" "$cov" "$(ls "$build/corpus/$t" | wc -l)"
  [ "$result" = ok ] || { grep -m5 -E 'ERROR|SUMMARY|terminate|uncaught|runtime error' "$logfile" || true; ls "$build/findings/${t}_"* 2>/dev/null || true; }
done
exit $status
