#!/usr/bin/env bash
# Usage: sweep_cli_test.sh MYOSPACE_BINARY REPO_ROOT
# myospace sweep end to end on a short feed-forward sweep of the planar arm:
#  - --jobs 2, a 2-process mpirun (--oversubscribe) and 3 shards merged give summary.csv
#    byte for byte equal to --jobs 1;
#  - a sweep killed (SIGKILL) mid-run resumes: the finished runs are not rerun (their
#    journal lines stay as they were, no run twice) and the summary equals the whole;
#  - a run with an impossible parameter (a negative F_iso) is recorded with its reason;
#  - bad sweep files and options exit 2 with file:line messages and write nothing.
# mpirun (openmpi-bin) absent: that check is skipped with a message (failed under CI=true).
set -u
bin="$1"
root="$2"
work="$(mktemp -d "${TMPDIR:-/tmp}/myospace_sweep_cli_XXXXXX")"
pids=()
cleanup() {
  local p
  for p in "${pids[@]}"; do kill -9 "$p" 2> /dev/null; done
  rm -rf "$work"
}
trap cleanup EXIT
passed=0
failed=0
ok() { passed=$((passed + 1)); }
bad() { failed=$((failed + 1)); echo "FAIL: $*"; }

scenario="$root/data/scenarios/arm_feedforward.xml"
# 8 runs: F_iso of the elbow flexor, one of them negative (impossible), times two
# excitation levels of the elbow extensor
cat > "$work/study.xml" <<XML
<sweep name="cli">
  <scenario file="$scenario" end="0.15" rate="100"/>
  <design kind="grid"/>
  <parameters>
    <parameter path="muscle[m3_elbow_flexor].max_isometric_force" name="F3" mode="set" values="400 -1 500 650"/>
    <parameter path="excitation[m4_*].value" mode="set" values="0.05 0.3"/>
  </parameters>
  <metrics>
    <metric kind="final" column="elbow.q"/>
    <metric kind="peak" column="elbow.u"/>
    <metric kind="rms" column="m3_elbow_flexor.tendon_force"/>
    <metric kind="steps"/>
  </metrics>
</sweep>
XML

# --- --jobs 1: the reference ---
"$bin" sweep "$work/study.xml" -o "$work/one" -q 2> "$work/one.stderr"
rc=$?
ref="$work/one/summary.csv"
if [ $rc -eq 0 ] && [ -f "$ref" ] && [ "$(wc -l < "$ref")" -eq 9 ] &&
   head -1 "$ref" | grep -qx "run,status,F3,excitation\[m4_\*\].value,elbow.q.final,elbow.u.peak,m3_elbow_flexor.tendon_force.rms,steps,failure" &&
   [ -f "$work/one/report.html" ] && [ -f "$work/one/timing.csv" ]; then ok; else bad "--jobs 1: rc $rc: $(cat "$work/one.stderr")"; fi
# the impossible runs (F3 = -1: runs 2 and 3) are recorded with their reason, the others ok
if [ "$(grep -c '^[0-9]*,ok,' "$ref")" -eq 6 ] && grep -q '^2,invalid,-1,0.05,,,,,".*max_isometric_force = -1' "$ref" &&
   grep -q '^3,invalid,-1,0.3,' "$ref"; then ok; else bad "failed runs not recorded with their reason: $(cat "$ref")"; fi
# the report: histograms and sensitivity plots, the failed runs with their reasons, and
# self-contained (nothing fetched: no script, link, or http source; the SVG namespace URI
# is a name, not a fetch)
if [ "$(grep -o '<svg' "$work/one/report.html" | wc -l)" -ge 6 ] && grep -q 'max_isometric_force = -1 N' "$work/one/report.html" &&
   ! grep -qi 'src="http\|href="http\|url(http\|<script\|<link' "$work/one/report.html"; then ok; else bad "report.html"; fi
# nothing left of the run's temporaries
if [ -z "$(ls "$work/one" | grep -v '^\(journal.txt\|summary.csv\|timing.csv\|report.html\)$')" ]; then ok; else bad "stray files: $(ls "$work/one")"; fi

# --- --jobs 2: the same bytes ---
"$bin" sweep "$work/study.xml" -o "$work/two" -j 2 -q --trajectories 2> "$work/two.stderr"
if cmp -s "$ref" "$work/two/summary.csv"; then ok; else bad "--jobs 2 differs: $(cat "$work/two.stderr"; diff "$ref" "$work/two/summary.csv")"; fi
# --trajectories: one CSV per run that could be built (not the invalid runs 2, 3), whose last
# elbow.q (10 significant digits) is the summary's final elbow.q
last=$(awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) if ($i == "elbow.q") c = i } END { print $c }' "$work/two/trajectories/run-000005.csv" 2> /dev/null)
final=$(awk -F, '$1 == 5 { print $5 }' "$ref")
if [ "$(ls "$work/two/trajectories" | wc -l)" -eq 6 ] && [ ! -e "$work/two/trajectories/run-000002.csv" ] &&
   awk -v a="$last" -v b="$final" 'BEGIN { exit !(a - b < 1e-9 && b - a < 1e-9) }'; then ok
else bad "--trajectories: $(ls "$work/two/trajectories"), last elbow.q '$last' vs summary '$final'"; fi

# --- mpirun -n 2: the same bytes ---
if command -v mpirun > /dev/null; then
  OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_btl=self,vader OMPI_MCA_btl_vader_single_copy_mechanism=none \
    mpirun --oversubscribe -n 2 "$bin" sweep "$work/study.xml" -o "$work/mpi" -q > "$work/mpi.stdout" 2> "$work/mpi.stderr"
  rc=$?
  if [ $rc -eq 0 ] && cmp -s "$ref" "$work/mpi/summary.csv"; then ok; else bad "mpirun -n 2: rc $rc: $(cat "$work/mpi.stderr"; diff "$ref" "$work/mpi/summary.csv" 2>&1)"; fi
elif [ "${CI:-}" = true ]; then
  bad "mpirun not found (openmpi-bin) under CI=true"
else
  echo "sweep_cli_test: mpirun not found (apt-get install openmpi-bin): the MPI check is skipped" >&2
fi

# --- shards 0/3, 1/3, 2/3 into one directory, merged ---
for i in 0 1 2; do "$bin" sweep "$work/study.xml" -o "$work/shards" --shard $i/3 -q 2>> "$work/shards.stderr"; done
rm -f "$work/shards/summary.csv"  # the last shard wrote it (all runs were there): --merge must make it again
"$bin" sweep "$work/study.xml" -o "$work/shards" --merge -q 2>> "$work/shards.stderr"
if cmp -s "$ref" "$work/shards/summary.csv" && [ -f "$work/shards/journal-shard-2-of-3.txt" ]; then ok; else bad "shards merged differ: $(cat "$work/shards.stderr")"; fi
# a merge with a shard missing is an error that names the missing runs
"$bin" sweep "$work/study.xml" -o "$work/part" --shard 1/3 -q 2> /dev/null
"$bin" sweep "$work/study.xml" -o "$work/part" --merge 2> "$work/part.stderr"
rc=$?
if [ $rc -eq 2 ] && grep -q "holds 3 of the sweep's 8 runs (missing: 0, 2, 3, 5, 6)" "$work/part.stderr" && [ ! -f "$work/part/summary.csv" ]; then ok
else bad "merge of an incomplete sweep: rc $rc: $(cat "$work/part.stderr")"; fi

# --- killed mid-run, resumed ---
# more and longer runs, so that the kill lands mid-sweep
sed -e 's/end="0.15"/end="1.5"/' -e 's/values="0.05 0.3"/values="0.05 0.1 0.2 0.3"/' "$work/study.xml" > "$work/long.xml"
"$bin" sweep "$work/long.xml" -o "$work/whole" -q 2> /dev/null
"$bin" sweep "$work/long.xml" -o "$work/killed" -q 2> /dev/null &
pid=$!
pids+=("$pid")
journal="$work/killed/journal.txt"
for _ in $(seq 1 600); do  # up to 30 s
  [ -f "$journal" ] && [ "$(wc -l < "$journal")" -ge 4 ] && break
  sleep 0.05
done
kill -9 "$pid" 2> /dev/null
wait "$pid" 2> /dev/null
before=$(($(wc -l < "$journal") - 1))
cp "$journal" "$work/journal.killed"
if [ ! -f "$work/killed/summary.csv" ] && [ "$before" -ge 3 ] && [ "$before" -lt 16 ]; then ok
else bad "the kill did not land mid-sweep ($before of 16 runs done, summary $(ls "$work/killed"))"; fi
"$bin" sweep "$work/long.xml" -o "$work/killed" 2> "$work/resume.stderr"
rc=$?
lines=$(($(wc -l < "$journal") - 1))
# the killed run's journal is the start of the resumed one (a line cut short by the kill dropped)
if [ $rc -eq 0 ] && cmp -s "$work/whole/summary.csv" "$work/killed/summary.csv" && [ "$lines" -eq 16 ] &&
   [ "$(cut -f1 "$journal" | sort | uniq -d | wc -l)" -eq 0 ] &&
   cmp -s <(head -n $((before + 1)) "$work/journal.killed") <(head -n $((before + 1)) "$journal") &&
   grep -q "$before done before, $((16 - before)) to run" "$work/resume.stderr"; then ok
else bad "resume: rc $rc, $lines journal lines: $(cat "$work/resume.stderr")"; fi

# a journal whose last line was cut short by a kill: the line is dropped, its run rerun
cp -r "$work/one" "$work/cut"
rm "$work/cut/summary.csv"
head -c -20 "$work/one/journal.txt" > "$work/cut/journal.txt"
"$bin" sweep "$work/study.xml" -o "$work/cut" 2> "$work/cut.stderr"
if cmp -s "$ref" "$work/cut/summary.csv" && [ "$(wc -l < "$work/cut/journal.txt")" -eq 9 ] &&
   grep -q "7 done before, 1 to run" "$work/cut.stderr"; then ok; else bad "cut-short journal line: $(cat "$work/cut.stderr")"; fi

# a worker process killed mid-run (--jobs 2): its run is run again, the summary is the whole's
"$bin" sweep "$work/long.xml" -o "$work/worker" -j 2 2> "$work/worker.stderr" &
pid=$!
pids+=("$pid")
journal="$work/worker/journal.txt"
for _ in $(seq 1 600); do
  [ -f "$journal" ] && [ "$(wc -l < "$journal")" -ge 3 ] && break
  sleep 0.05
done
child=$(pgrep -P "$pid" | head -1)
[ -n "$child" ] && kill -9 "$child"
wait "$pid"
rc=$?
if [ -n "$child" ] && [ $rc -eq 0 ] && cmp -s "$work/whole/summary.csv" "$work/worker/summary.csv" &&
   grep -q "the worker process running run [0-9]* died of signal 9 (Killed); running it again" "$work/worker.stderr"; then ok
else bad "a killed worker: child '$child', rc $rc: $(cat "$work/worker.stderr")"; fi

# --- a changed sweep file does not reuse another sweep's results ---
sed -e 's/values="400 -1 500 650"/values="400 -1 500 700"/' "$work/study.xml" > "$work/changed.xml"
"$bin" sweep "$work/changed.xml" -o "$work/one" -q 2> "$work/changed.stderr"
rc=$?
if [ $rc -eq 2 ] && grep -q "journal.txt:1: the results of another sweep" "$work/changed.stderr" && cmp -s "$ref" "$work/one/summary.csv"; then ok
else bad "changed sweep into an old directory: rc $rc: $(cat "$work/changed.stderr")"; fi

# --- bad input: exit 2, file:line, no results ---
expect_bad() {  # expect_bad NAME PATTERN [sweep args...]
  local name="$1" pattern="$2"
  shift 2
  "$bin" sweep "$@" -o "$work/bad_$name" -q > /dev/null 2> "$work/bad_$name.stderr"
  local rc=$?
  if [ $rc -eq 2 ] && grep -qF -- "$pattern" "$work/bad_$name.stderr" && [ ! -e "$work/bad_$name" ]; then ok
  else bad "$name: rc $rc, expected 2 and '$pattern': $(cat "$work/bad_$name.stderr")"; fi
}
sed 's/kind="grid"/kind="grid" samples="3"/' "$work/study.xml" > "$work/b1.xml"
expect_bad samples "b1.xml:3: <design>: samples is for random and latin_hypercube designs" "$work/b1.xml"
sed 's/muscle\[m3_elbow_flexor\]/muscle[m3_elbo]/' "$work/study.xml" > "$work/b2.xml"
expect_bad path "b2.xml:5: <parameter path=\"muscle[m3_elbo].max_isometric_force\">: [m3_elbo] matches no muscle" "$work/b2.xml"
sed 's/column="elbow.q"/column="elbow.angle"/' "$work/study.xml" > "$work/b3.xml"
expect_bad column "b3.xml:9: <metric name=\"elbow.angle.final\">: column \"elbow.angle\" is not an output" "$work/b3.xml"
printf '<sweep>\n  <scenario file="%s"/>\n  <design kind="grid">\n</sweep>\n' "$scenario" > "$work/b4.xml"
expect_bad xml "b4.xml:" "$work/b4.xml"
expect_bad shard "--shard = \"3/3\"" "$work/study.xml" --shard 3/3
expect_bad missing "cannot open" "$work/none.xml"
"$bin" sweep "$work/study.xml" -o "$work/study.xml" -q 2> "$work/onto.stderr"
rc=$?
if [ $rc -eq 2 ] && grep -q "study.xml" "$work/onto.stderr" && grep -q "<sweep" "$work/study.xml"; then ok; else bad "-o onto the sweep file: rc $rc"; fi

echo "sweep_cli_test: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
