#!/usr/bin/env bash
# Install test (docs/INSTALL.md): from a clean clone of the committed tree,
# the one install command into a temporary prefix, then programs built only
# against what was installed:
#   - the installed files: header, libdemcontact.a, libdemcontact.so.X.Y.Z
#     with its SONAME and symlinks, demcontact.pc, the CMake package, docs;
#   - the shared library exports only dc_* symbols, the archive defines no
#     strong Rust runtime symbol that would clash with another Rust library;
#   - a C program built with `pkg-config --cflags --libs demcontact`, and
#     statically with `pkg-config --static` (fully static, and with only
#     demcontact static), each run and checking a computed force;
#   - a C++ program built with CMake `find_package(demcontact CONFIG)`
#     against demcontact::demcontact (shared) and
#     demcontact::demcontact_static, each run; an incompatible version
#     request must be refused.
# Needs cmake, pkg-config, cc, c++, readelf, nm (a missing one fails).
# DC_INSTALL_SRC=DIR tests DIR as it is instead of a clone of HEAD.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)

fail() { printf 'install test FAILED: %s\n' "$*" >&2; exit 1; }
for tool in cmake pkg-config cc c++ readelf nm git; do
    command -v "$tool" >/dev/null || fail "$tool is not installed"
done

work=$(mktemp -d "${TMPDIR:-/tmp}/demcontact-install.XXXXXX")
trap 'rm -rf "$work"' EXIT
if [ -n "${DC_INSTALL_SRC:-}" ]; then
    src=$(cd "$DC_INSTALL_SRC" && pwd)
else
    git clone --quiet "$root" "$work/src"
    src=$work/src
fi
prefix=$work/prefix
t0=$(date +%s)

# The install command of docs/INSTALL.md.
cmake -S "$src" -B "$work/build" -DCMAKE_INSTALL_PREFIX="$prefix" >"$work/configure.log" ||
    { cat "$work/configure.log"; fail "configure"; }
cmake --build "$work/build"
cmake --install "$work/build" >"$work/install.log" || { cat "$work/install.log"; fail "install"; }
echo "build and install: $(( $(date +%s) - t0 )) s"

version=$(sed -n '/^\[workspace.package\]/,/^\[/s/^version = "\(.*\)"/\1/p' "$src/Cargo.toml")
IFS=. read -r major minor patch <<<"$version"
if [ "$major" = 0 ]; then soversion=0.$minor; else soversion=$major; fi
lib=$prefix/lib
echo "version $version, SONAME libdemcontact.so.$soversion"

# Installed files.
for f in include/demcontact.h lib/libdemcontact.a "lib/libdemcontact.so.$version" \
    lib/pkgconfig/demcontact.pc lib/cmake/demcontact/demcontactConfig.cmake \
    lib/cmake/demcontact/demcontactConfigVersion.cmake share/doc/demcontact/README.md \
    share/doc/demcontact/CHANGELOG.md share/doc/demcontact/ABI.md share/doc/demcontact/INSTALL.md \
    share/doc/demcontact/C_API.md; do
    [ -f "$prefix/$f" ] || fail "$f not installed"
done
[ "$(readlink "$lib/libdemcontact.so")" = "libdemcontact.so.$soversion" ] ||
    fail "libdemcontact.so does not point to libdemcontact.so.$soversion"
[ "$(readlink "$lib/libdemcontact.so.$soversion")" = "libdemcontact.so.$version" ] ||
    fail "libdemcontact.so.$soversion does not point to libdemcontact.so.$version"
if [ -f "$src/fortran/demcontact.f90" ]; then
    cmp "$src/fortran/demcontact.f90" "$prefix/share/demcontact/fortran/demcontact.f90" ||
        fail "the Fortran module source is not installed"
fi
cmp "$src/include/demcontact.h" "$prefix/include/demcontact.h" || fail "installed header differs"

# The SONAME, set by the Rust link of the cdylib (capi-lib/build.rs).
soname=$(readelf -d "$lib/libdemcontact.so.$version" | sed -n 's/.*(SONAME).*\[\(.*\)\]/\1/p')
[ "$soname" = "libdemcontact.so.$soversion" ] || fail "SONAME is '$soname'"

# Exported symbols: dc_* only.
others=$(nm -D --defined-only "$lib/libdemcontact.so.$version" | awk '{print $3}' | grep -v '^dc_' || true)
[ -z "$others" ] || fail "libdemcontact.so exports non-dc_ symbols: $others"
exports=$(nm -D --defined-only "$lib/libdemcontact.so.$version" | grep -c ' T dc_')
# No strong definition of a Rust runtime symbol (allocator shims, the
# personality routine) in the archive.
clash=$(nm -g --defined-only "$lib/libdemcontact.a" 2>/dev/null |
    awk 'NF == 3 && $2 != "W" && $2 != "V" {print $3}' |
    grep -E '__rust_(alloc|dealloc|realloc|alloc_zeroed|alloc_error_handler)|^rust_eh_personality$' || true)
[ -z "$clash" ] || fail "libdemcontact.a defines Rust runtime symbols: $clash"
echo "libdemcontact.a $(stat -c %s "$lib/libdemcontact.a") bytes," \
    "libdemcontact.so.$version $(stat -c %s "$lib/libdemcontact.so.$version") bytes, $exports dc_* exports"

# C through pkg-config.
export PKG_CONFIG_PATH=$lib/pkgconfig
[ "$(pkg-config --modversion demcontact)" = "$version" ] || fail "demcontact.pc version"
[ "$(pkg-config --variable=soname demcontact)" = "libdemcontact.so.$soversion" ] ||
    fail "demcontact.pc soname"
cflags=(-std=c99 -Wall -Wextra -Werror -pedantic "-DDC_EXPECTED_VERSION=\"$version\"")
c_src=$src/cmake/test/consumer.c
# shellcheck disable=SC2046
cc "${cflags[@]}" "$c_src" $(pkg-config --cflags --libs demcontact) -lm \
    -Wl,-rpath,"$(pkg-config --variable=libdir demcontact)" -o "$work/c_shared"
readelf -d "$work/c_shared" | grep -q "NEEDED.*\[libdemcontact.so.$soversion\]" ||
    fail "c_shared does not need libdemcontact.so.$soversion"
"$work/c_shared"
# Fully static executable.
# shellcheck disable=SC2046
cc -static "${cflags[@]}" "$c_src" $(pkg-config --cflags --libs --static demcontact) -lm \
    -o "$work/c_static"
readelf -d "$work/c_static" 2>/dev/null | grep -q NEEDED && fail "c_static needs shared libraries"
"$work/c_static"
# demcontact static, the C library shared.
# shellcheck disable=SC2046
cc "${cflags[@]}" "$c_src" $(pkg-config --cflags demcontact) \
    -Wl,-Bstatic $(pkg-config --libs --static demcontact) -Wl,-Bdynamic -lm -o "$work/c_static_dc"
readelf -d "$work/c_static_dc" | grep -q 'NEEDED.*libdemcontact' && fail "c_static_dc needs libdemcontact.so"
"$work/c_static_dc"

# C++ through the CMake package.
cmake -S "$src/cmake/test" -B "$work/cxx" -DCMAKE_PREFIX_PATH="$prefix" \
    -DDC_EXPECTED_VERSION="$version" >"$work/cxx.log" || { cat "$work/cxx.log"; fail "find_package"; }
cmake --build "$work/cxx" >>"$work/cxx.log" || { cat "$work/cxx.log"; fail "C++ consumer build"; }
readelf -d "$work/cxx/consumer_shared" | grep -q "NEEDED.*\[libdemcontact.so.$soversion\]" ||
    fail "consumer_shared does not need libdemcontact.so.$soversion"
readelf -d "$work/cxx/consumer_static" | grep -q 'NEEDED.*libdemcontact' &&
    fail "consumer_static needs libdemcontact.so"
"$work/cxx/consumer_shared"
"$work/cxx/consumer_static"
# The package refuses a version of another ABI series.
if [ "$major" = 0 ]; then other=0.$((minor + 1)); else other=$((major + 1)); fi
if cmake -S "$src/cmake/test" -B "$work/cxx_other" -DCMAKE_PREFIX_PATH="$prefix" \
    -DDC_EXPECTED_VERSION="$other" >"$work/cxx_other.log" 2>&1; then
    fail "find_package(demcontact $other) accepted version $version"
fi
tr -s '\n ' '  ' <"$work/cxx_other.log" | grep -q "compatible with requested version \"$other\"" ||
    { cat "$work/cxx_other.log"; fail "find_package(demcontact $other) failed for another reason"; }
echo "install test passed in $(( $(date +%s) - t0 )) s"
