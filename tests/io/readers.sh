#!/usr/bin/env bash
# The files the programs write are read by real readers: the study's and single_cell's .xyz
# with ASE, their .vtp and .pvd with VTK's XML reader (scripts/check_outputs.py).
# usage: readers.sh STUDY_EXE SINGLE_CELL_EXE WORK_DIR READER   (READER: ase or vtk)
# Exit 77 (ctest: skipped) when READER's Python module is missing. Tiny step caps: the runs end
# unconverged (exit 2), which is fine here - what is checked is the files.
set -euo pipefail
study=$1
single=$2
work=$3
reader=$4
script="$(dirname "$0")/../../scripts/check_outputs.py"
rm -rf "$work"
mkdir -p "$work"
set +e
/usr/bin/python3 "$script" --readers "$reader" "$work" > /dev/null 2> "$work/probe.log"
rc=$?
set -e
if [ "$rc" -eq 77 ]; then cat "$work/probe.log" >&2; exit 77; fi
set +e
"$study" --resolution coarse --materials apple --states 0.6,0.3 --max-steps 300 --no-figures \
  --out "$work/study" 2> "$work/study.log"
rc=$?
set -e
[ "$rc" -eq 0 ] || [ "$rc" -eq 2 ] || { echo "readers.sh: the study exited $rc: $(tail -n 3 "$work/study.log")" >&2; exit 1; }
set +e
"$single" --wall-particles 24 --max-steps 300 --out "$work/single" > /dev/null 2> "$work/single.log"
rc=$?
set -e
[ "$rc" -eq 0 ] || [ "$rc" -eq 2 ] || { echo "readers.sh: single_cell exited $rc: $(tail -n 3 "$work/single.log")" >&2; exit 1; }
exec /usr/bin/python3 "$script" --readers "$reader" "$work/study" "$work/single"
