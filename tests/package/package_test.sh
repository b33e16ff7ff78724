#!/usr/bin/env bash
# The installed package, as an out-of-tree consumer sees it:
#   package_test.sh BUILD_DIR SOURCE_ROOT CMAKE GENERATOR MAKE_PROGRAM [PYTHON]
# installs BUILD_DIR into a temporary prefix (cmake --install --prefix), checks the
# layout (headers under include/myospace/<module>/, the archives, the CMake package, no
# path into the source or build tree), configures examples/ against it with
# find_package(myospace CONFIG REQUIRED), checks the link rule on its link line (static
# SUNDIALS before Simbody, --exclude-libs,ALL), builds it, runs the example, imports the
# installed Python package (when built) and reads the pkg-config file. Removes the prefix and the consumer's build afterwards.
set -uo pipefail
build=$1 root=$2 cmake=$3 generator=$4 make_program=${5:-} python=${6:-}
tmp=$(mktemp -d "${TMPDIR:-/tmp}/myospace_package_XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT
prefix=$tmp/prefix
fail() { echo "package_test: FAIL: $*" >&2; exit 1; }
now() { date +%s.%N; }
elapsed() { awk -v a="$1" -v b="$(now)" 'BEGIN { printf "%.2f", b - a }'; }

t=$(now)
"$cmake" --install "$build" --prefix "$prefix" > "$tmp/install.log" 2>&1 || fail "cmake --install: $(cat "$tmp/install.log")"
echo "install: $(elapsed "$t") s, $(du -sh "$prefix" | cut -f1), $(find "$prefix" -type f | wc -l) files"

for f in include/myospace/common/error.h include/myospace/sim/simulation.h include/myospace/io/model_xml.h \
         include/myospace/convert/convert.h lib/libmyospace_sim.a lib/libmyospace_common.a \
         lib/cmake/myospace/myospaceConfig.cmake lib/cmake/myospace/myospaceConfigVersion.cmake \
         lib/cmake/myospace/myospaceTargets.cmake lib/pkgconfig/myospace.pc; do
  [ -f "$prefix/$f" ] || fail "not installed: $f"
done
# one header directory per module, none outside them, no sources
for m in common muscle model io convert skeleton control sim view sweep; do
  [ -d "$prefix/include/myospace/$m" ] || fail "no include/myospace/$m/"
done
# the validation suite is not part of the engine's package (docs/architecture.md)
[ ! -e "$prefix/include/myospace/validate" ] && [ ! -e "$prefix/lib/libmyospace_validate.a" ] ||
  fail "the validation suite was installed"
[ -z "$(find "$prefix/include" -name '*.cpp')" ] || fail "sources installed"
# private headers stay private (the module's own .cpp files include them)
for f in include/myospace/skeleton/skeleton_impl.h include/myospace/convert/osim_reader.h \
         include/myospace/convert/osim_xml.h; do
  [ ! -e "$prefix/$f" ] || fail "private header installed: $f"
done
# relocatable: nothing in the package names the source or the build tree
if grep -rl -e "$root/lib" -e "$build" "$prefix/lib/cmake" "$prefix/lib/pkgconfig"; then
  fail "the installed package names the source or build tree (above)"
fi

t=$(now)
args=(-S "$root/examples" -B "$tmp/consumer" -G "$generator" -DCMAKE_BUILD_TYPE=Release
      -DCMAKE_PREFIX_PATH="$prefix")
[ -n "$make_program" ] && args+=(-DCMAKE_MAKE_PROGRAM="$make_program")
"$cmake" "${args[@]}" > "$tmp/configure.log" 2>&1 || fail "configuring examples/: $(cat "$tmp/configure.log")"
echo "configure examples/ against the prefix: $(elapsed "$t") s"

# the link rule on the consumer's link line
if [ -f "$tmp/consumer/build.ninja" ]; then
  line=$(grep -A3 "^build example_embed_simulation" "$tmp/consumer/build.ninja" | grep "LINK_LIBRARIES" || true)
else
  line=$(cat "$tmp/consumer/CMakeFiles/example_embed_simulation.dir/link.txt" 2>/dev/null || true)
fi
[ -n "$line" ] || fail "no link line for example_embed_simulation found"
words=($line)
pos() { local i; for i in "${!words[@]}"; do case "${words[$i]}" in *"$1"*) echo "$i"; return;; esac; done; echo -1; }
cvode=$(pos libsundials_cvode.a) simtk=$(pos SimTKmath) sim=$(pos libmyospace_sim.a)
[ "$cvode" -ge 0 ] || fail "libsundials_cvode.a not on the link line: $line"
[ "$simtk" -ge 0 ] || fail "SimTKmath not on the link line: $line"
[ "$sim" -ge 0 ] && [ "$sim" -lt "$cvode" ] || fail "libmyospace_sim.a must come before libsundials_cvode.a: $line"
[ "$cvode" -lt "$simtk" ] || fail "libsundials_cvode.a must come before SimTKmath: $line"
grep -q -- "--exclude-libs,ALL" <<< "$line$(grep LINK_FLAGS "$tmp/consumer/build.ninja" 2>/dev/null)" ||
  fail "no --exclude-libs,ALL on the link line: $line"
echo "link line: libmyospace_sim.a (word $sim) < libsundials_cvode.a ($cvode) < SimTKmath ($simtk), --exclude-libs,ALL"

t=$(now)
"$cmake" --build "$tmp/consumer" -- -j1 > "$tmp/build.log" 2>&1 || fail "building examples/: $(cat "$tmp/build.log")"
echo "build examples/: $(elapsed "$t") s"

t=$(now)
out=$("$tmp/consumer/example_embed_simulation" 2>&1) || fail "example_embed_simulation: $out"
grep -q "^51 rows" <<< "$out" || fail "unexpected output of example_embed_simulation: $out"
echo "run example_embed_simulation: $(elapsed "$t") s"
echo "$out" | sed 's/^/  /'

# the Python package, when built: importable from where it was installed
module=$(find "$prefix" -name '_myospace*.so' | head -1)
if [ -n "$module" ] && [ -n "$python" ]; then
  site=$(dirname "$(dirname "$module")")
  py=$(PYTHONPATH="$site" PYTHONDONTWRITEBYTECODE=1 "$python" -c \
       'import myospace; m = myospace.load_model("'"$root"'/data/models/planar_arm.xml"); print(myospace.__file__, len(m.muscles))' 2>&1) ||
    fail "import myospace from ${site#$prefix/}: $py"
  case "$py" in "$site/myospace/__init__.py 9") ;; *) fail "installed Python module: $py";; esac
  echo "python: import myospace from ${site#$prefix/}: OK"
fi

if command -v pkg-config > /dev/null; then
  libs=$(PKG_CONFIG_PATH="$prefix/lib/pkgconfig" pkg-config --libs myospace) || fail "pkg-config --libs myospace"
  case " $libs " in *" -lmyospace_sim "*) ;; *) fail "pkg-config --libs: no -lmyospace_sim: $libs";; esac
  libdir=$(PKG_CONFIG_PATH="$prefix/lib/pkgconfig" pkg-config --variable=libdir myospace)
  [ "$(realpath "$libdir")" = "$(realpath "$prefix/lib")" ] || fail "pkg-config libdir $libdir is not $prefix/lib"
  echo "pkg-config --libs myospace: $libs"
  # and a link by hand with it
  t=$(now)
  flags=$(PKG_CONFIG_PATH="$prefix/lib/pkgconfig" pkg-config --cflags --libs myospace)
  c++ -O2 -DMYOSPACE_SOURCE_ROOT="\"$root\"" "$root/examples/embed_simulation.cpp" $flags -o "$tmp/embed_pc" \
    > "$tmp/pc.log" 2>&1 || fail "c++ ... \$(pkg-config --cflags --libs myospace): $(cat "$tmp/pc.log")"
  out=$("$tmp/embed_pc" 2>&1) && grep -q "^51 rows" <<< "$out" || fail "example linked with pkg-config: $out"
  echo "build and run the example with pkg-config's flags: $(elapsed "$t") s"
fi
echo "package_test: OK"
