#!/usr/bin/env bash
# The portable build (MOORFARM_NATIVE=OFF: generic x86-64 with the hot loops cloned for
# x86-64-v3 and chosen at start, core/Dispatch.hpp) builds, says in --version which clones run,
# and computes what the build under test computes: the floating OC4 platform in a JONSWAP sea
# for 20 s, fairlead tensions and point positions compared record by record.
#   tests/scripts/portable_build.sh SOURCE_DIR BUILD_DIR MOORFARM_UNDER_TEST
set -euo pipefail
src=$1 dir=$2 ref=$3
generator=()
command -v ninja >/dev/null && generator=(-G Ninja)
cmake -S "$src" -B "$dir" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release -DMOORFARM_BUILD_TESTS=OFF \
  -DMOORFARM_NATIVE=OFF -DMOORFARM_DISPATCH=ON >/dev/null
cmake --build "$dir" -j2 --target moorfarm >/dev/null
exe=$dir/src/moorfarm
version=$("$exe" --version)
echo "$version"
if ! grep -q "generic x86-64 with x86-64-v3 clones" <<<"$version" || ! grep -q "chosen at start" <<<"$version"; then
  echo "the portable build does not say which clones it runs" >&2
  exit 1
fi
sea="environment.waves={type: jonswap, hs: 6, tp: 10, components: 200}"
for b in portable reference; do
  e=$exe
  [ $b = reference ] && e=$ref
  rm -f "$dir/$b.h5"
  "$e" run "$src/farm/oc4_floating.yaml" -o "$dir/$b.h5" -q --set solver.duration=20 --set "$sea"
done
/usr/bin/python3 - "$dir/portable.h5" "$dir/reference.h5" <<'PY'
import sys
import h5py
import numpy as np
with h5py.File(sys.argv[1], "r") as p, h5py.File(sys.argv[2], "r") as r:
    assert p.attrs["status"] == b"complete" and r.attrs["status"] == b"complete"
    for name in ("lines/tension_a", "lines/tension_b", "points/position"):
        a, b = p[name][()], r[name][()]
        assert a.shape == b.shape, (name, a.shape, b.shape)
        scale = np.abs(b).max()
        err = np.abs(a - b).max() / scale
        # The two builds run the same operations at different vector widths, with and without
        # FMA contraction and with different vector math routines in the wave sums: rounding
        # differences (measured on an AMD EPYC: 2e-12 of the largest tension, 3e-17 of the largest
        # coordinate). A kernel that went wrong in one of them moves these by 1e-3 or more.
        assert err < 1e-8, f"{name}: the portable build differs by {err:.3g} of the largest value"
        print(f"{name}: largest difference {err:.3g} of the largest value ({scale:.4g})")
PY
