#!/usr/bin/env bash
# ParaView reads the XDMF beside a result file (tests/paraview/read_xdmf.py, in pvpython) and
# renders a picture on a virtual X server of its own: Xvfb picks a free display and says which
# once it accepts connections (-displayfd), so runs side by side never share a display.
#   tests/scripts/paraview_xdmf.sh MOORFARM FARM OUTDIR [--set KEY=VALUE]...
set -euo pipefail
exe=$1 farm=$2 dir=$3
shift 3
mkdir -p "$dir"
name=$(basename "$farm" .yaml)
rm -f "$dir/$name.h5" "$dir/$name.xdmf" "$dir/$name.png"
"$exe" run "$farm" -o "$dir/$name.h5" -q "$@"
# One virtual X server per attempt. Under load the server sometimes turns pvpython's first
# connection away although it has said it is ready ("bad X server connection", one run in
# three here), and once (a CI run beside a compile, 2026-12-24) the software renderer crashed
# inside the render after the data had been checked (SIGSEGV in vtkSMViewProxy::StillRender);
# those two, and only those, are tried again on a fresh server, up to three times.
render() {
  local x xpid out rc
  x=$(mktemp -d)
  Xvfb -displayfd 1 -screen 0 1280x1024x24 -nolisten tcp > "$x/display" 2> "$x/log" &
  xpid=$!
  for _ in $(seq 100); do [ -s "$x/display" ] && break; sleep 0.1; done
  if [ ! -s "$x/display" ]; then echo "Xvfb did not start:"; cat "$x/log"; kill $xpid 2>/dev/null; return 1; fi
  rc=0
  out=$(DISPLAY=:$(head -1 "$x/display") pvpython "$(dirname "$0")/../paraview/read_xdmf.py" \
        "$dir/$name.xdmf" "$dir/$name.h5" "$dir/$name.png" 2>&1) || rc=$?
  kill $xpid 2>/dev/null
  wait $xpid 2>/dev/null || true
  rm -rf "$x"
  echo "$out" | grep -v "no caching possible"  # the XDMF reader's note on hyperslabs, for every grid
  if [ $rc -ne 0 ] && echo "$out" | grep -q "bad X server connection"; then return 2; fi
  if [ $rc -ne 0 ] && echo "$out" | grep -q "caught a signal: SIGSEGV" && echo "$out" | grep -q "StillRender"; then
    return 2
  fi
  return $rc
}
for attempt in 1 2 3; do
  rc=0
  render || rc=$?
  [ $rc -ne 2 ] && exit $rc
  echo "paraview_xdmf.sh: attempt $attempt lost its X server or its renderer; again on a fresh one"
done
exit 1
