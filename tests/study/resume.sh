#!/usr/bin/env bash
# The study interrupted by SIGINT keeps every finished state, leaves no half-written or empty
# file, exits 130, and --resume finishes it with the same study.csv and summary.csv as an
# uninterrupted run, loading (not recomputing) each finished state. Then a damaged checkpoint
# (16 flipped bytes, or cut short) is refused naming the file and the state, the failed
# --resume leaves study.csv and summary.csv byte-identical, and following the advice (delete
# that file, --resume) recomputes just that state with the same result.
# usage: resume.sh STUDY_EXE WORK_DIR
# A tiny step cap keeps it cheap: states end unconverged (exit 2), which is fine here - the
# check is that both paths give the same bytes.
set -euo pipefail
exe=$1
work=$2
rm -rf "$work"
mkdir -p "$work"
args=(--resolution coarse --materials apple --states 0.3 --max-steps 1000 --no-figures)
export OMP_NUM_THREADS=${OMP_NUM_THREADS:-2}

fail() { echo "resume.sh: FAIL: $*" >&2; exit 1; }

set +e
"$exe" "${args[@]}" --out "$work/whole" 2> "$work/whole.log"
rc=$?
set -e
[ "$rc" -eq 2 ] || fail "uninterrupted run exited $rc, expected 2 (unconverged at the step cap); log: $(tail -n 5 "$work/whole.log")"
# The programs' steps (quasi_static_settings, fresh_inflation_settings): the fresh inflation on
# the leapfrog, every dried state on the predictor leapfrog, as relaxations.csv records them.
steps=$(awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) if ($i == "integrator") c = i; next }
                 { print ($1 ~ / fresh$/ ? "fresh" : "dried") "=" $c }' "$work/whole/relaxations.csv" | sort | uniq -c | tr -s ' ' | tr '\n' ';')
[ "$steps" = " 2 dried=predictor_leapfrog; 1 fresh=leapfrog;" ] || fail "relaxations.csv integrators: '$steps'"

"$exe" "${args[@]}" --out "$work/cut" 2> "$work/cut.log" &
pid=$!
# Interrupt once the fresh state is checkpointed (each state takes about a second).
for _ in $(seq 1 600); do
  n=$(find "$work/cut/checkpoints" -name '*.ckpt' 2>/dev/null | wc -l)
  [ "$n" -ge 1 ] && break
  kill -0 "$pid" 2>/dev/null || break
  sleep 0.1
done
kill -INT "$pid" 2>/dev/null || true
set +e
wait "$pid"
rc=$?
set -e
[ "$rc" -eq 130 ] || fail "interrupted run exited $rc, expected 130; log: $(tail -n 5 "$work/cut.log")"
grep -q "run again with --resume" "$work/cut.log" || fail "no resume hint in the log"
kept=$(find "$work/cut/checkpoints" -name '*.ckpt' | wc -l)
[ "$kept" -ge 1 ] && [ "$kept" -lt 3 ] || fail "$kept checkpoints after the interrupt, expected 1..2"
leftovers=$(find "$work/cut" -name '*.tmp.*' | wc -l)
[ "$leftovers" -eq 0 ] || fail "$leftovers temporary files left behind"
empty=$(find "$work/cut" -type f -empty | wc -l)
[ "$empty" -eq 0 ] || fail "$empty empty files left behind"
[ -s "$work/cut/study.csv" ] || fail "no study.csv for the finished states"

set +e
"$exe" "${args[@]}" --out "$work/cut" --resume 2> "$work/resume.log"
rc=$?
set -e
[ "$rc" -eq 2 ] || fail "resumed run exited $rc, expected 2; log: $(tail -n 5 "$work/resume.log")"
resumed=$(grep -c "resumed from" "$work/resume.log" || true)
[ "$resumed" -eq "$kept" ] || fail "$resumed states loaded, $kept were checkpointed"
cmp "$work/whole/study.csv" "$work/cut/study.csv" || fail "study.csv differs from the uninterrupted run"
cmp "$work/whole/summary.csv" "$work/cut/summary.csv" || fail "summary.csv differs from the uninterrupted run"
rows=$(($(wc -l < "$work/cut/study.csv") - 1))
[ "$rows" -eq $((2 * 2 * 23)) ] || fail "study.csv has $rows rows, expected 2 conditions x 2 states x 23 cells"

# A resume with other options is refused before anything is recomputed.
set +e
"$exe" --resolution coarse --materials apple --states 0.3 --max-steps 1000 --no-figures \
  --method fixed_mass --out "$work/cut" --resume 2> "$work/mismatch.log"
rc=$?
set -e
[ "$rc" -eq 1 ] || fail "a resume with another method exited $rc, expected 1"
grep -q "method" "$work/mismatch.log" || fail "the refusal does not name the option"

# A damaged checkpoint: refused by name, the finished tables untouched, the advice works.
ck="$work/cut/checkpoints"
cp "$work/cut/study.csv" "$work/study.before"
cp "$work/cut/summary.csv" "$work/summary.before"
damage() {  # damage FILE flip|cut
  local f=$1 size
  size=$(stat -c %s "$f")
  if [ "$2" = flip ]; then
    /usr/bin/python3 -c "import sys; p=sys.argv[1]; b=bytearray(open(p,'rb').read()); m=len(b)//2
for i in range(m, m+16): b[i] ^= 0xFF
open(p,'wb').write(b)" "$f"
  else
    truncate -s $((size / 2)) "$f"
  fi
}
for how in flip cut; do
  # the last state (flip): a table written as the run goes would lose its 23 rows; the first
  # dried state (cut): it would lose the fresh rows of the second condition too
  if [ "$how" = flip ]; then state=case_hardened_0.30; name="apple case_hardened X/X0 = 0.30"
  else state=uniform_0.30; name="apple uniform X/X0 = 0.30"; fi
  f="$ck/apple_$state.ckpt"
  damage "$f" "$how"
  set +e
  "$exe" "${args[@]}" --out "$work/cut" --resume 2> "$work/damaged_$how.log"
  rc=$?
  set -e
  [ "$rc" -eq 1 ] || fail "a resume from a damaged ($how) checkpoint exited $rc, expected 1; log: $(tail -n 3 "$work/damaged_$how.log")"
  grep -q "apple_$state.ckpt" "$work/damaged_$how.log" || fail "the refusal ($how) does not name the file"
  grep -qF "$name" "$work/damaged_$how.log" || fail "the refusal ($how) does not name the state '$name'"
  grep -q "delete" "$work/damaged_$how.log" || fail "the refusal ($how) does not say how to recompute the state"
  if [ "$how" = flip ]; then grep -q "corrupt" "$work/damaged_$how.log" || fail "the refusal does not say corrupt"
  else grep -q "truncated" "$work/damaged_$how.log" || fail "the refusal does not say truncated"; fi
  cmp "$work/study.before" "$work/cut/study.csv" || fail "a failed resume ($how) changed study.csv"
  cmp "$work/summary.before" "$work/cut/summary.csv" || fail "a failed resume ($how) changed summary.csv"
  rm "$f"  # the advice: delete that file and --resume
  set +e
  "$exe" "${args[@]}" --out "$work/cut" --resume 2> "$work/recomputed_$how.log"
  rc=$?
  set -e
  [ "$rc" -eq 2 ] || fail "the resume after deleting the damaged ($how) checkpoint exited $rc, expected 2"
  cmp "$work/whole/study.csv" "$work/cut/study.csv" || fail "recomputing $state changed study.csv"
  cmp "$work/whole/summary.csv" "$work/cut/summary.csv" || fail "recomputing $state changed summary.csv"
done
# A checkpoint of turgor 0.1 (format 1: no version, no checksum) is refused naming both versions.
cp "$work/cut/study.csv" "$work/study.before"
f="$ck/apple_fresh.ckpt"
printf '\x01' | dd of="$f" bs=1 seek=8 conv=notrunc status=none  # the format version
set +e
"$exe" "${args[@]}" --out "$work/cut" --resume 2> "$work/old.log"
rc=$?
set -e
[ "$rc" -eq 1 ] || fail "a resume from a format-1 checkpoint exited $rc, expected 1"
grep -q "turgor 0.1" "$work/old.log" && grep -qE "this is turgor [0-9]+\.[0-9]+\.[0-9]+" "$work/old.log" ||
  fail "the refusal of an old checkpoint does not name both versions: $(cat "$work/old.log")"
cmp "$work/study.before" "$work/cut/study.csv" || fail "a refused old checkpoint changed study.csv"
# A relaxation factor outside its rule is refused by the option parser, naming the rule, with
# nothing written: 0.5 lies inside [0, 1000] but not in "0 or [1, 1000]".
# refused OPTION VALUE NAME: the run with OPTION VALUE fails and leaves no $work/NAME behind;
# its stderr is in $work/NAME.log for the caller's checks of the message.
refused() {
  set +e
  "$exe" "${args[@]}" "$1" "$2" --out "$work/$3" 2> "$work/$3.log"
  local rc=$?
  set -e
  [ "$rc" -ne 0 ] || fail "$1 $2 was accepted"
  [ ! -e "$work/$3" ] || fail "$1 $2 left $work/$3 behind"
}
for bad in 0.5 2000 x; do
  refused --permeability-factor "$bad" pf
  # "--permeability-factor: ..." is the option parser's refusal; scene validation's would start
  # "case_hardening_study: error:" instead.
  grep -q -- "^--permeability-factor: " "$work/pf.log" ||
    fail "--permeability-factor $bad: not refused by the option parser: $(cat "$work/pf.log")"
  grep -q "0 (automatic) or \[1, 1000\]" "$work/pf.log" ||
    fail "--permeability-factor $bad: refusal does not state the rule: $(cat "$work/pf.log")"
done
# in_scene OPTION VALUE LINE NAME BAD...: OPTION VALUE puts LINE (the start of a line) into the
# effective scene; each BAD value is refused, naming OPTION, with nothing written.
in_scene() {
  local option=$1 value=$2 line=$3 name=$4
  shift 4
  "$exe" "${args[@]}" "$option" "$value" --print-scene > "$work/$name.toml"
  grep -q "^$line " "$work/$name.toml" ||
    fail "$option $value is not the scene's: $(grep "${line%% *}" "$work/$name.toml")"
  for bad in "$@"; do
    refused "$option" "$bad" "$name"
    grep -q -- "$option" "$work/$name.log" || fail "$option $bad: refusal does not name it"
  done
}
# --force-tolerance outside [1e-6, 0.1] and --fluid-inertia outside [1, 10] are refused.
in_scene --force-tolerance 3e-3 "force_tolerance = 0.003" tol 0 0.5 x
in_scene --fluid-inertia 3 "fluid_inertia = 3.0" fi 0.5 20 x
echo "resume.sh: ok ($kept of 3 states resumed; study.csv and summary.csv identical; damaged checkpoints refused by name)"
