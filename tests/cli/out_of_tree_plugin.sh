# Install PASim into a prefix, build the example plugin out of tree against the
# installed package, and load it with the installed pasim.
source "$(dirname "$0")/lib.sh"
cmake --install "$PASIM_BUILD_DIR" --prefix "$work/prefix" > /dev/null
cmake -S "$PASIM_SOURCE_DIR/docs/examples/out_of_tree_plugin" -B "$work/build" -G Ninja \
  -DCMAKE_PREFIX_PATH="$work/prefix" -DPASIM_PLUGIN_OUTPUT_DIR="$work/myplugins" > "$work/configure.log" \
  || { cat "$work/configure.log"; fail "configure"; }
cmake --build "$work/build" > "$work/build.log" || { cat "$work/build.log"; fail "build"; }
[ -f "$work/myplugins/pasim-force-constant_heeling_moment.so" ] || fail "plugin not built"
out=$(PASIM_PLUGIN_PATH="$work/myplugins" "$work/prefix/bin/pasim" plugins --describe constant_heeling_moment)
expect_in "constant_heeling_moment (force plugin, version 1.0)" "$out"
expect_in "moment (real, N*m)  required" "$out"
# The installed pasim finds its own plugins too.
# (captured first: with pipefail, grep -q quitting early would fail pasim on SIGPIPE)
listing=$("$work/prefix/bin/pasim" plugins)
expect_in "box_hull" "$listing"
echo "ok"
