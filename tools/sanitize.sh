#!/usr/bin/env bash
# Builds test programs with AddressSanitizer + UndefinedBehaviorSanitizer (UB fatal, leaks
# reported) in build-asan/ and runs them; exits non-zero on any test failure or sanitizer
# finding.
#   tools/sanitize.sh           the broad subset (below): readers, converters, muscle, wrapping,
#                               control solvers, the skeleton and the simulation tests
#   tools/sanitize.sh --ci      what .ci/run affords: the model, scenario and table readers
#                               (test_io, test_model) and the muscle numerics (test_muscle)
#   tools/sanitize.sh --all     every test program (ctest; longer than CI's budget allows)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${MYOSPACE_ASAN_BUILD_DIR:-$root/build-asan}"
subset=(test_io test_model test_muscle test_convert_simm test_convert_osim test_wrap_geometry
        control_activation_solver_test control_excitation_synthesis_test control_posture_test
        skeleton_test test_simulation)
all=false
case "${1:-}" in
  --all) all=true ;;
  --ci) subset=(test_io test_model test_muscle) ;;
  "") ;;
  *) sed -n '2,11p' "$0"; exit 1 ;;
esac
log() { printf 'sanitize: %s\n' "$*" >&2; }
if [ ! -f "$build/build.ninja" ]; then
  log "configuring the ASan + UBSan build in $build"
  cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMYOSPACE_SANITIZE=ON \
    -DMYOSPACE_BUILD_BENCH=OFF -DMYOSPACE_PYTHON=OFF >&2
fi
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
if $all; then
  cmake --build "$build" >&2
  (cd "$build" && ctest --output-on-failure -j"$(nproc)")
  exit
fi
cmake --build "$build" --target "${subset[@]}" >&2
status=0
for t in "${subset[@]}"; do
  exe=$(find "$build/tests" -type f -name "$t" -perm -u+x | head -1)
  start=$(date +%s%N)
  if (cd "$root" && "$exe" >"$build/$t.log" 2>&1); then result=ok; else result=FAILED; status=1; fi
  ms=$(( ($(date +%s%N) - start) / 1000000 ))
  printf 'sanitize: %-36s %s (%d.%03d s)\n' "$t" "$result" $((ms / 1000)) $((ms % 1000))
  [ "$result" = ok ] || grep -m20 -E 'ERROR|runtime error|SUMMARY|FAILED|failed' "$build/$t.log" || true
done
exit $status
