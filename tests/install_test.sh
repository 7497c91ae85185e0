#!/usr/bin/env bash
# The installed aisketch runs from any folder: `install` installs the build tree into a temporary
# prefix with `cmake --install`; `deb` builds the Debian package with CPack, checks that it declares
# its Debian dependencies, and unpacks it. Either way `draw` then runs on the demo photo from an
# unrelated folder, with no AISKETCH_* variables, and must read the installed data and use the network.
# Usage: install_test.sh install|deb BUILD_DIR
set -euo pipefail
mode="$1"
build="$(cd "$2" && pwd)"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
fail() { echo "install_test ($mode): $*" >&2; exit 1; }

case "$mode" in
  install)
    cmake --install "$build" --prefix "$tmp/prefix" >"$tmp/install.log" 2>&1 || { cat "$tmp/install.log"; fail "cmake --install failed"; }
    prefix="$tmp/prefix"
    ;;
  deb)
    command -v dpkg-deb >/dev/null || { echo "dpkg-deb is missing: skipped"; exit 77; }
    (cd "$tmp" && cpack -G DEB --config "$build/CPackConfig.cmake" -B "$tmp/pkg" >"$tmp/cpack.log" 2>&1) || { cat "$tmp/cpack.log"; fail "cpack failed"; }
    deb="$(ls "$tmp"/pkg/*.deb | head -1)"
    [ -f "$deb" ] || fail "no .deb in $tmp/pkg"
    depends="$(dpkg-deb -f "$deb" Depends)"
    for need in libdlib-data libtorch libopencv; do
      grep -q "$need" <<<"$depends" || fail "Depends lacks $need: $depends"
    done
    dpkg-deb -x "$deb" "$tmp/root"
    prefix="$tmp/root/usr"
    ;;
  *) fail "mode must be install or deb" ;;
esac

bin="$prefix/bin/aisketch"
[ -x "$bin" ] || fail "$bin is missing"
[ -f "$prefix/lib/aisketch/libaisketch_torch.so" ] || fail "the networks' module $prefix/lib/aisketch/libaisketch_torch.so is missing"
if ldd "$bin" | grep -q libtorch; then fail "$bin links libtorch itself (it belongs in the module only)"; fi
# OpenCV's imgcodecs (GDAL, GDCM and a hundred more) and ximgproc/video cost ~0.15 s of every start.
if ldd "$bin" | grep -Eq 'libopencv_(imgcodecs|ximgproc|video)\.|libgdal'; then fail "$bin loads OpenCV's imgcodecs, ximgproc or video at start"; fi
share="$prefix/share/aisketch"
for f in data/robots/uarm_swift_pro_v4.json data/models/adain_sketch.safetensors data/models/cd-vgg19-16x/encoder4_distilled.safetensors \
         data/models/cd-vgg19-16x/LICENSE data/fixtures/astronaut.jpg web/index.html; do
  [ -f "$share/$f" ] || fail "$share/$f is missing"
done

mkdir -p "$tmp/elsewhere"
cd "$tmp/elsewhere"
env -u AISKETCH_DATA -u AISKETCH_WEB -u AISKETCH_ENCODER AISKETCH_SHARED="$tmp/no-shared" HOME="$tmp" \
  "$bin" draw "$share/data/fixtures/astronaut.jpg" -o out --json -q >report.json || fail "draw exited $?"
for f in drawing.gcode preview.png overview.png report.json; do [ -s "out/$f" ] || fail "out/$f is missing"; done
grep -q "\"synthesizer\": \"adain\"" report.json || fail "draw did not use the AdaIN network"
grep -q "\"data_dir\": \"$share/data\"" report.json || fail "draw did not read the installed data: $(grep data_dir report.json)"
echo "install_test ($mode): $bin drew the demo photo from $tmp/elsewhere"
