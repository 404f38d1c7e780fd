#!/bin/sh
# The project installed as a user would install it, then used from the prefix alone:
#   install_test.sh SOURCE_DIR BUILD_DIR WORK_DIR
# installs BUILD_DIR to a prefix, moves the prefix elsewhere (to a path with a space), and from
# there renders, reports and simulates, with the data found relative to the programs (not the
# source tree: a file taken out of the prefix's data is missed, by its prefix path); builds the
# consumer program (tests/install/consumer) against the installed CMake package and through
# pkg-config, which print the same frame as the subproject build; and checks that headers
# compiled with another tile size than the library's fail to link.
set -eu
src=$1
build=$2
work=$3
rm -rf "$work"
mkdir -p "$work/run"
cmake --install "$build" --prefix "$work/staged" >/dev/null
mv "$work/staged" "$work/moved prefix"
prefix="$work/moved prefix"
share="$prefix/share/spectrast"
cd "$work/run"  # nothing relative to the source or build tree

"$prefix/bin/spectrast" --version
"$prefix/bin/spectrast" render "$share/scenes/accuracy/metals.json" -o metals.exr --quiet
test -s metals.exr
"$prefix/bin/spectrast" report "$share/scenes/accuracy/lasers.json" --quick --repeats 1 \
  --width 32 --height 24 --out "report dir" >/dev/null
test -s "report dir/report.md"
ls "report dir"/*.png >/dev/null
"$prefix/bin/spectrast-sim" --board "$share/boards/host-sim.json" --headless --frames 3 \
  --fb sim.fb --quiet "$share/scenes/mcu-sequence.json"
test -s sim.fb

# The prefix's own data, not the source tree's: without its gold constants the metals fail.
mv "$share/data/metals/Au.csv" Au.csv
if "$prefix/bin/spectrast" render "$share/scenes/accuracy/metals.json" -o x.exr --quiet \
    2>missing.txt; then
  echo "install_test: rendered gold without the prefix's Au.csv: the data came from elsewhere"
  exit 1
fi
grep -q "moved prefix/share/spectrast/data/metals" missing.txt || {
  echo "install_test: the missing-data error does not name the prefix's data:"
  cat missing.txt
  exit 1
}
mv Au.csv "$share/data/metals/Au.csv"

"$prefix/bin/pack_assets" "$share/scenes/mcu-sequence.json" sequence.spak >/dev/null
cmake -S "$src/tests/install/consumer" -B consumer-cmake -DCMAKE_PREFIX_PATH="$prefix" >/dev/null
cmake --build consumer-cmake >/dev/null
./consumer-cmake/consumer_frame sequence.spak >cmake.txt

# pkg-config's flags are words for a shell to split: through a link whose path has no space.
ln -s "$prefix" "$work/prefix"
export PKG_CONFIG_PATH="$work/prefix/lib/pkgconfig"
# shellcheck disable=SC2046 # pkg-config's words are separate arguments
c++ -std=c++20 -O2 "$src/tests/install/consumer/frame.cpp" -o consumer-pc \
  $(pkg-config --cflags --libs spectrast)
./consumer-pc sequence.spak >pkg-config.txt

cmake -S "$src/tests/subproject" -B subproject -DSPECTRAST_SOURCE="$src" >/dev/null
cmake --build subproject -j2 >/dev/null
./subproject/consumer_frame sequence.spak >subproject.txt
cat cmake.txt
cmp cmake.txt pkg-config.txt
cmp cmake.txt subproject.txt

# Another tile size than the library's: the Rasterizer's names differ (raster/limits.h).
# shellcheck disable=SC2046
if c++ -std=c++20 "$src/tests/install/consumer/frame.cpp" -o wrong-tile \
    $(pkg-config --cflags --libs spectrast) -USPECTRAST_TILE_SIZE -DSPECTRAST_TILE_SIZE=64 \
    2>wrong-tile.txt; then
  echo "install_test: headers compiled with 64-pixel tiles linked against 32-pixel libraries"
  exit 1
fi
grep -q "tile64" wrong-tile.txt
echo "install_test: the prefix renders, reports, simulates and builds consumers"
