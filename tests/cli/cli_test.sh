#!/usr/bin/env bash
# Usage: cli_test.sh MYOSPACE_BINARY REPO_ROOT
# Runs the command line on shipped files and on bad scenarios; every bad input must exit
# non-zero with a message naming file:line and the bad value, and leave no output file.
set -u
bin="$1"
root="$2"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
passed=0
failed=0

ok() { passed=$((passed + 1)); }
bad() { failed=$((failed + 1)); echo "FAIL: $*"; }

# expect_error NAME EXPECTED_EXIT PATTERN... : runs $work/NAME.xml, checks exit code,
# each grep pattern in stderr, and that no output (or temporary) file was left.
expect_error() {
  local name="$1" code="$2"
  shift 2
  local out="$work/$name.csv" before=$failed
  "$bin" run "$work/$name.xml" -o "$out" > "$work/$name.stdout" 2> "$work/$name.stderr"
  local rc=$?
  [ "$rc" -eq "$code" ] || bad "$name: exit $rc, expected $code: $(cat "$work/$name.stderr")"
  local p
  for p in "$@"; do
    grep -qF -- "$p" "$work/$name.stderr" || bad "$name: message lacks '$p': $(cat "$work/$name.stderr")"
  done
  if ls "$work" | grep -q "^$name\.csv"; then bad "$name: output file left behind"; fi
  [ "$failed" -eq "$before" ] && ok
}

model="$root/data/models/planar_arm.xml"
scenario() {  # scenario NAME BODY: writes a scenario around BODY
  cat > "$work/$1.xml" <<XML
<scenario name="$1">
$2
</scenario>
XML
}

# --- good inputs ---
"$bin" --help > "$work/help.txt" 2>&1 && grep -q "run" "$work/help.txt" && grep -q "inspect" "$work/help.txt" && ok || bad "--help"
"$bin" run --help > "$work/run_help.txt" 2>&1 && grep -q -- "--format" "$work/run_help.txt" && ok || bad "run --help"
"$bin" inspect "$model" > "$work/inspect.txt" 2>&1 && grep -q "muscles: 9" "$work/inspect.txt" && ok || bad "inspect planar_arm"
"$bin" inspect "$model" --moment-arms elbow -o "$work/ma.csv" 2> /dev/null && head -1 "$work/ma.csv" | grep -q "^elbow,m3_elbow_flexor.length,m3_elbow_flexor.moment_arm" && ok || bad "inspect --moment-arms"
scenario good "  <model file=\"$model\"/>
  <time end=\"0.05\"/>
  <excitations default=\"0.1\"/>"
"$bin" run "$work/good.xml" -o "$work/good_out.csv" -q 2> "$work/good.stderr"
[ $? -eq 0 ] && head -1 "$work/good_out.csv" | grep -q "^time,shoulder.q,shoulder.u" && [ "$(wc -l < "$work/good_out.csv")" -eq 7 ] && ok || bad "run good scenario: $(cat "$work/good.stderr")"
"$bin" run "$work/good.xml" -o "$work/good_out.sto" --format sto -q 2> /dev/null && grep -q "^endheader" "$work/good_out.sto" && ok || bad "run --format sto"
# .sto: the states in the -o file (OpenSim's state names only), the rest in <name>_outputs.sto
labels() { sed -n '/^endheader/{n;p;q}' "$1" | tr '\t' '\n'; }
[ -n "$(labels "$work/good_out.sto" | grep '/jointset/shoulder/shoulder/value')" ] && [ -z "$(labels "$work/good_out.sto" | grep '|')" ] &&
  [ -n "$(labels "$work/good_out_outputs.sto" | grep '|tendon_force$')" ] && [ -z "$(labels "$work/good_out_outputs.sto" | grep '/value$')" ] &&
  ok || bad "run --format sto: states and outputs files"
# the top-level help lists the commands, not the validation kinds (validate --help has them)
! grep -q "moment_arm_sweep\|activation_rates" "$work/help.txt" && ok || bad "--help is cluttered by the validation kinds"
# the ./myospace wrapper on an up-to-date build prints nothing of the build on stderr
MYOSPACE_BUILD_DIR="$(cd "$(dirname "$bin")/.." && pwd)" "$root/myospace" --help > /dev/null 2> "$work/wrapper.stderr"
[ $? -eq 0 ] && [ ! -s "$work/wrapper.stderr" ] && ok || bad "./myospace --help stderr: $(cat "$work/wrapper.stderr")"

# the format follows the -o extension; a contradicting --format is refused, writing nothing
"$bin" run "$work/good.xml" -o "$work/inferred.sto" -q 2> /dev/null && grep -q "^endheader" "$work/inferred.sto" && ok || bad "run -o x.sto infers sto"
"$bin" run "$work/good.xml" -o "$work/mismatch.sto" --format csv -q 2> "$work/mismatch.stderr"
[ $? -eq 2 ] && grep -q "mismatch.sto" "$work/mismatch.stderr" && [ ! -e "$work/mismatch.sto" ] && ok || bad "run -o x.sto --format csv refused"
# a log (stderr not a terminal) gets progress lines at the interval of wall time
"$bin" run "$root/data/scenarios/reach.xml" -o "$work/reach.csv" --progress-interval 0.05 2> "$work/progress.stderr" > /dev/null
[ "$(grep -c '^myospace: t = .* s, wall .* real time$' "$work/progress.stderr")" -ge 2 ] && ok || bad "progress lines in a log: $(cat "$work/progress.stderr")"
# output column names are unique (the reach has a station and a task both named "hand")
[ -z "$(head -1 "$work/reach.csv" | tr ',' '\n' | sort | uniq -d)" ] && head -1 "$work/reach.csv" | grep -q "hand.actual_x" && ok || \
  bad "unique column names: $(head -1 "$work/reach.csv" | tr ',' '\n' | sort | uniq -d)"
# --at outside the coordinate's range is refused
"$bin" inspect "$model" --moment-arms elbow --at shoulder=9 > /dev/null 2> "$work/at_range.stderr"
[ $? -eq 2 ] && grep -q "shoulder=9: 9 is outside the range" "$work/at_range.stderr" && ok || bad "inspect --at out of range: $(cat "$work/at_range.stderr")"

# --- wrapping (data/models/elbow_wrap.xml: the triceps wraps a cylinder of radius 0.02 m
# about the elbow axis, so its moment arm is exactly -0.02 m while it wraps) ---
wrapped="$root/data/models/elbow_wrap.xml"
"$bin" inspect "$wrapped" > "$work/inspect_wrap.txt" 2>&1 && \
  grep -q "triceps .*wraps olecranon (cylinder on humerus, quadrant -x)" "$work/inspect_wrap.txt" && \
  grep -q "brachialis .*wraps distal_humerus (ellipsoid on humerus, hybrid, quadrant +x)" "$work/inspect_wrap.txt" && ok || \
  bad "inspect lists wraps: $(cat "$work/inspect_wrap.txt")"
"$bin" inspect "$wrapped" --moment-arms elbow_flexion --points 5 -o "$work/ma_wrap.csv" 2> /dev/null && \
  awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) if ($i == "triceps.moment_arm") c = i }
           NR > 2 { d = $c + 0.02; if (d < -1e-12 || d > 1e-12) bad = 1 } END { exit !(c > 0 && !bad) }' "$work/ma_wrap.csv" && \
  ok || bad "inspect --moment-arms on a wrapped path: $(cat "$work/ma_wrap.csv")"
"$bin" inspect "$wrapped" --path triceps --at elbow_flexion=1 > "$work/path.txt" 2>&1 && \
  grep -q "tangent point 1 on olecranon" "$work/path.txt" && grep -q "wrap olecranon: wraps" "$work/path.txt" && ok || \
  bad "inspect --path: $(cat "$work/path.txt")"
"$bin" inspect "$wrapped" --ignore-wrapping > "$work/inspect_nowrap.txt" 2> "$work/inspect_nowrap.stderr" && \
  ! grep -q "wraps" "$work/inspect_nowrap.txt" && grep -q "wrapping over olecranon ignored" "$work/inspect_nowrap.stderr" && ok || \
  bad "inspect --ignore-wrapping on a native model: $(cat "$work/inspect_nowrap.stderr")"
"$bin" run "$root/data/scenarios/elbow_wrap.xml" -o "$work/elbow_wrap.csv" -q 2> "$work/elbow_wrap.stderr" && \
  [ "$(grep -vc '^#' "$work/elbow_wrap.csv")" -eq 302 ] && ok || bad "run elbow_wrap: $(cat "$work/elbow_wrap.stderr")"
"$bin" inspect "$wrapped" --path nobody > /dev/null 2> "$work/path_bad.stderr"
[ $? -eq 2 ] && grep -q "nobody" "$work/path_bad.stderr" && ok || bad "inspect --path unknown muscle"

# --- bad inputs ---
scenario unknown_muscle "  <model file=\"$model\"/>
  <time end=\"0.1\"/>
  <excitations>
    <constant muscle=\"biceps\" value=\"0.5\"/>
  </excitations>"
expect_error unknown_muscle 2 "unknown_muscle.xml:5:" "biceps" "is not a muscle of the model"

scenario negative_duration "  <model file=\"$model\"/>
  <time start=\"1\" end=\"0.5\"/>"
expect_error negative_duration 2 "negative_duration.xml:3:" "end = 0.5" "must be > start"

scenario missing_model "  <model file=\"no_such_model.xml\"/>
  <time end=\"0.1\"/>"
expect_error missing_model 2 "missing_model.xml:2:" "no_such_model.xml"

scenario non_numeric "  <model file=\"$model\"/>
  <time end=\"0.1\"/>
  <integrator relative_tolerance=\"tight\"/>"
expect_error non_numeric 2 "non_numeric.xml:4:" "\"tight\""

scenario unknown_element "  <model file=\"$model\"/>
  <time end=\"0.1\"/>
  <controler/>"
expect_error unknown_element 2 "unknown_element.xml:4:" "controler"

scenario out_of_range "  <model file=\"$model\"/>
  <time end=\"0.1\"/>
  <excitations default=\"1.5\"/>"
expect_error out_of_range 2 "out_of_range.xml:4:" "1.5"

scenario non_finite "  <model file=\"$model\"/>
  <time end=\"inf\"/>"
expect_error non_finite 2 "non_finite.xml:3:" "inf"

printf '<scenario name="x">\n  <model file="a.xml">\n</scenario>\n' > "$work/malformed.xml"
expect_error malformed 2 "malformed.xml:"

scenario unknown_coordinate "  <model file=\"$model\"/>
  <time end=\"0.1\"/>
  <initial_state><coordinate name=\"knee\" value=\"0.1\"/></initial_state>"
expect_error unknown_coordinate 2 "unknown_coordinate.xml:4:" "knee"

# a numerical failure: the rows up to it are written and marked incomplete, exit 3 (60
# steps per 10 ms output interval at max_step 1 ms pass until the restart of the step
# at 0.2 s, whose start-up needs more)
scenario too_much_work "  <model file=\"$model\"/>
  <time end=\"0.5\"/>
  <integrator max_steps=\"60\" max_step=\"0.001\"/>
  <output rate=\"100\"/>
  <excitations default=\"0.3\"><step muscle=\"m1_shoulder_flexor\" time=\"0.2\" before=\"0.3\" after=\"1\"/></excitations>"
"$bin" run "$work/too_much_work.xml" -o "$work/too_much_work.csv" > /dev/null 2> "$work/too_much_work.stderr"
rc=$?
if [ "$rc" -eq 3 ] && grep -q "CV_TOO_MUCH_WORK" "$work/too_much_work.stderr" && \
   tail -1 "$work/too_much_work.csv" | grep -q "^# incomplete: .*CV_TOO_MUCH_WORK" && \
   [ "$(grep -vc '^#' "$work/too_much_work.csv")" -gt 2 ]; then ok; else
  bad "too_much_work: exit $rc: $(cat "$work/too_much_work.stderr")"; fi

# --check-accuracy: the feed-forward arm (data/scenarios/arm_feedforward.xml's excitations)
# at rtol 1e-2 errs by ~0.05 rad (measured against a rerun at 1e-3): warned, exit 0, the
# file written; at 1e-6 (error ~3e-5 rad, 28 x rtol) within its tolerance, no warning
for tol in 1e-2 1e-6; do
  sed "s/relative_tolerance=\"[0-9e.-]*\" absolute_tolerance=\"[0-9e.-]*\"/relative_tolerance=\"$tol\" absolute_tolerance=\"$tol\"/; s#\.\./models/#$root/data/models/#" \
    "$root/data/scenarios/arm_feedforward.xml" > "$work/accuracy_$tol.xml"
  "$bin" run "$work/accuracy_$tol.xml" -o "$work/accuracy_$tol.csv" --check-accuracy > /dev/null 2> "$work/accuracy_$tol.stderr"
  echo $? > "$work/accuracy_$tol.rc"
done
if [ "$(cat "$work/accuracy_1e-2.rc")" -eq 0 ] && [ -s "$work/accuracy_1e-2.csv" ] && \
   grep -q "warning: the run does not meet its tolerance" "$work/accuracy_1e-2.stderr" && \
   [ "$(cat "$work/accuracy_1e-6.rc")" -eq 0 ] && grep -q "within its tolerance" "$work/accuracy_1e-6.stderr" && \
   ! grep -q "warning" "$work/accuracy_1e-6.stderr"; then ok; else
  bad "check-accuracy: $(cat "$work/accuracy_1e-2.stderr" "$work/accuracy_1e-6.stderr")"; fi

"$bin" inspect "$work/nothing_here.xml" > /dev/null 2> "$work/inspect_missing.stderr"
[ $? -eq 2 ] && grep -q "nothing_here.xml" "$work/inspect_missing.stderr" && ok || bad "inspect missing file"

# --- robustness: numbers are decimal, outputs never overwrite inputs, no stray files ---
scenario hex_number "  <model file=\"$model\"/>
  <time end=\"0x1p3\"/>"
expect_error hex_number 2 "hex_number.xml:3:" "0x1p3"

# an output path that names an input is refused, the input intact (exit 2, nothing written)
cp "$model" "$work/arm_copy.xml"
scenario self_output "  <model file=\"$work/arm_copy.xml\"/>
  <time end=\"0.05\"/>"
sum_scenario="$(md5sum < "$work/self_output.xml")"
sum_model="$(md5sum < "$work/arm_copy.xml")"
"$bin" run "$work/self_output.xml" -o "$work/self_output.xml" -q 2> "$work/self1.stderr"
[ $? -eq 2 ] && grep -q "is the input file" "$work/self1.stderr" && [ "$(md5sum < "$work/self_output.xml")" = "$sum_scenario" ] && ok || bad "run -o onto the scenario: $(cat "$work/self1.stderr")"
"$bin" run "$work/self_output.xml" -o "$work/../$(basename "$work")/arm_copy.xml" -q 2> "$work/self2.stderr"
[ $? -eq 2 ] && grep -q "is the input file" "$work/self2.stderr" && [ "$(md5sum < "$work/arm_copy.xml")" = "$sum_model" ] && ok || bad "run -o onto the model: $(cat "$work/self2.stderr")"
"$bin" convert "$work/arm_copy.xml" -o "$work/arm_copy.xml" 2> "$work/self3.stderr"
[ $? -eq 2 ] && grep -q "is the input file" "$work/self3.stderr" && [ "$(md5sum < "$work/arm_copy.xml")" = "$sum_model" ] && ok || bad "convert -o onto the input: $(cat "$work/self3.stderr")"
"$bin" inspect "$work/arm_copy.xml" --moment-arms elbow -o "$work/arm_copy.xml" 2> "$work/self4.stderr"
[ $? -eq 2 ] && grep -q "is the input file" "$work/self4.stderr" && [ "$(md5sum < "$work/arm_copy.xml")" = "$sum_model" ] && ok || bad "inspect -o onto the model: $(cat "$work/self4.stderr")"
"$bin" run "$work/self_output.xml" -o "" -q 2> "$work/empty_o.stderr"
[ $? -eq 2 ] && grep -q "output path is empty" "$work/empty_o.stderr" && [ ! -e "$work/self_output.csv" ] && ok || bad "run -o \"\": $(cat "$work/empty_o.stderr")"
# a FIFO as the model is refused at once (timeout: it must not block on opening it)
mkfifo "$work/fifo_model.xml"
scenario fifo "  <model file=\"$work/fifo_model.xml\"/>
  <time end=\"0.05\"/>"
timeout 20 "$bin" run "$work/fifo.xml" -o "$work/fifo.csv" -q 2> "$work/fifo.stderr"
[ $? -eq 2 ] && grep -q "not a regular file" "$work/fifo.stderr" && ok || bad "FIFO model: $(cat "$work/fifo.stderr")"
rm -f "$work/fifo_model.xml"
# a run stopped by SIGTERM leaves nothing; one killed outright (SIGKILL) leaves its
# temporary, which the next run onto the same target removes
long_run() {
  "$bin" run "$root/data/scenarios/reach.xml" -o "$work/killed.csv" -q 2> /dev/null &
  local pid=$! i
  for i in $(seq 1 200); do ls "$work" | grep -q '^killed\.csv\.tmp-' && break; sleep 0.05; done
  kill "-$1" "$pid" 2> /dev/null; wait "$pid" 2> /dev/null
}
long_run TERM
[ -z "$(ls "$work" | grep '^killed\.csv')" ] && ok || bad "SIGTERM left: $(ls "$work" | grep '^killed')"
long_run KILL
ls "$work" | grep -q '^killed\.csv\.tmp-' && ok || bad "SIGKILL: no temporary seen (the run ended before the kill?)"
"$bin" run "$work/self_output.xml" -o "$work/killed.csv" -q 2> /dev/null
[ -z "$(ls "$work" | grep '^killed\.csv\.tmp-')" ] && [ -s "$work/killed.csv" ] && ok || bad "stale temporary kept: $(ls "$work" | grep '^killed')"

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
