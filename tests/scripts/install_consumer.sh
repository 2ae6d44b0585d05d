#!/usr/bin/env bash
# The installed tree works for an outside project: `cmake --install` into a fresh prefix, then
#   1. tests/install/ (CMake, find_package(moorfarm), C++ through moorfarm/moorfarm.hpp),
#   2. src/app/coupling_example.c compiled alone with `pkg-config --cflags --libs moorfarm` (C),
#   3. src/app/coupling_example.f90 with the installed moorfarm.f90 and pkg-config (Fortran),
# both run on the OC4 farm and print, line for line, what the in-tree example prints. Also
# checks that the prefix holds the public headers and nothing internal.
#   tests/scripts/install_consumer.sh BUILD_DIR SOURCE_DIR WORK_DIR IN_TREE_EXAMPLE
set -euo pipefail
build=$1 src=$(cd "$2" && pwd) work=$3 example=$4
rm -rf "$work" && mkdir -p "$work"
prefix=$work/prefix
cmake --install "$build" --prefix "$prefix" >/dev/null
headers=$(cd "$prefix/include" && find . -type f | sort | tr '\n' ' ')
[ "$headers" = "./moorfarm/moorfarm.f90 ./moorfarm/moorfarm.hpp ./moorfarm/moorfarm_c.h " ] || { echo "installed headers: $headers"; exit 1; }
[ -x "$prefix/bin/moorfarm" ] || { echo "no bin/moorfarm"; exit 1; }
"$prefix/bin/moorfarm" --version | head -1
farm=$src/farm/oc4_semi.yaml
"$example" "$farm" > "$work/in_tree.txt"

cmake -S "$src/tests/install" -B "$work/cmake" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$work/cmake" >/dev/null
"$work/cmake/consumer_cpp" "$farm" > "$work/cmake.txt"
diff "$work/in_tree.txt" "$work/cmake.txt"

export PKG_CONFIG_PATH=$prefix/lib/pkgconfig
cc -o "$work/consumer_c" "$src/src/app/coupling_example.c" $(pkg-config --cflags --libs moorfarm) -lm
LD_LIBRARY_PATH=$(pkg-config --variable=libdir moorfarm) "$work/consumer_c" "$farm" > "$work/pkgconfig.txt"
diff "$work/in_tree.txt" "$work/pkgconfig.txt"

# Fortran: the installed module source compiled with the host, linked by pkg-config.
if command -v gfortran >/dev/null; then
  (cd "$work" && gfortran -o consumer_f "$prefix/include/moorfarm/moorfarm.f90" "$src/src/app/coupling_example.f90" \
     $(pkg-config --libs moorfarm))
  LD_LIBRARY_PATH=$(pkg-config --variable=libdir moorfarm) "$work/consumer_f" "$farm" > "$work/fortran.txt"
  diff "$work/in_tree.txt" "$work/fortran.txt"
  echo "fortran: the installed module's host prints what the in-tree example prints"
fi

# The Python package, imported from the prefix alone (from another directory, so nothing of
# the source or build tree is on the path), runs the OC4 farm's statics.
site=$(echo "$prefix"/lib/python3*/dist-packages)
if [ -d "$site/moorfarm" ]; then
  (cd / && PYTHONPATH=$site /usr/bin/python3 -c "
import moorfarm
assert moorfarm.__file__.startswith('$site'), moorfarm.__file__
eq = moorfarm.statics('$farm')
print('python: moorfarm', moorfarm.__version__, 'from the prefix: fairlead tension', round(eq['tension'][0, 1]), 'N')")
fi
echo "installed moorfarm $(pkg-config --modversion moorfarm): CMake and pkg-config consumers print what the in-tree example prints ($(wc -l < "$work/in_tree.txt") lines)"
