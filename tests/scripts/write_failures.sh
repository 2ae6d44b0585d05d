#!/usr/bin/env bash
# Result files under write failures and kills, each a finding that once lost results or
# crashed (the issue "Reliability you can prove"):
#  1. `-o /dev/full`: refused (exit 2), the device left as it is (a result is built beside
#     its path and renamed over it: never over a device);
#  1b. a full file system (a 2 MB tmpfs, where this machine lets root mount one): exit 4
#     naming the cause, no crash in MPI_Finalize, no `.partial` left; a batch the same;
#  2. results the file system cannot hold: refused before statics, exit 4, nothing written;
#  3. a run killed during statics: the file opens, status `running`, no records;
#  4. the result file removed while the run writes it: exit 4, saying the records are lost;
#  5. `-o` naming an existing file that is not a moorfarm result: refused (exit 2), untouched;
#     an earlier result is replaced, with a warning.
#   tests/scripts/write_failures.sh MOORFARM FARM_DIR TMPDIR
set -uo pipefail
exe=$1 farms=$2 tmp=$3
mkdir -p "$tmp"
fail() { echo "FAIL: $*"; exit 1; }

out=$("$exe" run "$farms/oc4_semi.yaml" -o /dev/full -q --set solver.duration=1 2>&1); rc=$?
[ $rc -eq 2 ] || fail "/dev/full: exit $rc (want 2): $out"
grep -q "is not a regular file" <<<"$out" || fail "/dev/full: not refused as a device: $out"
[ -c /dev/full ] || fail "/dev/full is no longer a device"
echo "1. /dev/full: refused, exit 2, the device untouched"

full=$tmp/full_fs
mkdir -p "$full"
if mountpoint -q "$full" || mount -t tmpfs -o size=2M tmpfs "$full" 2>/dev/null; then
  trap 'umount "$full" 2>/dev/null' EXIT
  rm -f "$full"/*
  # The disk fills while the run is in its statics, so the first block of records finds no space.
  "$exe" run "$farms/shared_mooring_demo.yaml" -o "$full/run.h5" -q --set solver.duration=60 \
    --set output.interval=0.2 >"$tmp/full.log" 2>&1 &
  pid=$!
  # Once the file is in place (its size checked, statics begun), another writer fills the disk.
  for _ in $(seq 1200); do [ -e "$full/run.h5" ] && break; sleep 0.05; done
  dd if=/dev/zero of="$full/fill" bs=4k 2>/dev/null
  wait $pid; rc=$?
  out=$(cat "$tmp/full.log")
  [ $rc -eq 4 ] || fail "full disk: exit $rc (want 4): $out"
  grep -q "no space left on the device" <<<"$out" || fail "full disk: the cause is not named: $out"
  ! grep -q "Segmentation" <<<"$out" || fail "full disk: crashed: $out"
  [ ! -e "$full/run.h5.partial" ] || fail "full disk: a .partial file was left"
  echo "1b. full file system: exit 4, $(grep -o 'writing the results failed: [^(]*' <<<"$out")"
  umount "$full" 2>/dev/null || true
else
  echo "1b. full file system: not tested here (this machine does not let us mount a tmpfs)"
fi

rm -f "$tmp/huge.h5"
out=$("$exe" run "$farms/oc4_semi.yaml" -o "$tmp/huge.h5" -q --set solver.duration=1e6 --set output.interval=0.002 \
      --set output.node_positions=true --set output.segment_tensions=true 2>&1); rc=$?
[ $rc -eq 4 ] || fail "too large: exit $rc (want 4): $out"
grep -q "the results need about" <<<"$out" || fail "too large: no estimate in: $out"
[ ! -e "$tmp/huge.h5" ] || fail "too large: a file was left"
echo "2. too large for the disk: exit 4, $(grep -o 'the results need about [^:]*' <<<"$out")"

rm -f "$tmp/killed_statics.h5"
"$exe" run "$farms/shared_mooring_demo.yaml" -o "$tmp/killed_statics.h5" -q --set solver.duration=10 >/dev/null 2>&1 &
pid=$!
# Once its file is in place the run is in statics (some seconds): kill it half a second later.
for _ in $(seq 1200); do [ -e "$tmp/killed_statics.h5" ] && break; sleep 0.05; done
sleep 0.5
kill -9 $pid 2>/dev/null
wait $pid 2>/dev/null
/usr/bin/python3 - "$tmp/killed_statics.h5" <<'PY' || fail "killed in statics: the file does not open as a running result"
import sys
import h5py
with h5py.File(sys.argv[1], "r") as f:
    status = f.attrs["status"].decode()
    assert status == "running", status
    assert f["/time"].shape[0] == 0, f["/time"].shape
    print(f"3. killed during statics: the file opens, status {status!r}, {f['/time'].shape[0]} records")
PY

rm -f "$tmp/removed.h5"
"$exe" run "$farms/shared_mooring_demo.yaml" -o "$tmp/removed.h5" -q --set solver.duration=1 >"$tmp/removed.log" 2>&1 &
pid=$!
for _ in $(seq 100); do [ -e "$tmp/removed.h5" ] && break; sleep 0.05; done
rm -f "$tmp/removed.h5"
wait $pid; rc=$?
out=$(cat "$tmp/removed.log")
[ $rc -eq 4 ] || fail "removed: exit $rc (want 4): $out"
grep -q "removed or replaced while the run wrote it" <<<"$out" || fail "removed: not reported: $out"
echo "4. removed while written: exit 4, reported"

echo "not a result" > "$tmp/other.txt"
out=$("$exe" run "$farms/oc4_semi.yaml" -o "$tmp/other.txt" -q --set solver.duration=1 2>&1); rc=$?
[ $rc -eq 2 ] || fail "existing non-result: exit $rc (want 2): $out"
[ "$(cat "$tmp/other.txt")" = "not a result" ] || fail "existing non-result: the file was changed"
"$exe" run "$farms/oc4_semi.yaml" -o "$tmp/earlier.h5" -q --set solver.duration=1 >/dev/null 2>&1
out=$("$exe" run "$farms/oc4_semi.yaml" -o "$tmp/earlier.h5" -q --set solver.duration=1 2>&1); rc=$?
[ $rc -eq 0 ] || fail "earlier result: exit $rc: $out"
grep -q "holds an earlier result; this run replaces it" <<<"$out" || fail "earlier result replaced without a word: $out"
echo "5. an existing non-result refused and untouched; an earlier result replaced with a warning"
