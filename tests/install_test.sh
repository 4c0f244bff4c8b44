#!/bin/sh
# SPDX-License-Identifier: MIT
# What `make install` and `make package` deliver, used as a user would, away from the source tree:
#  1. `cmake --install BUILD --prefix P` installs P/bin/globalswarm (and the firmware .hex when
#     avr-gcc built it); the installed binary runs a scenario from an unrelated directory.
#  2. CPack's DEB generator builds the .deb; it declares the packages the binary uses without
#     linking them (OSMesa, the DejaVu fonts, ffmpeg) beside dpkg-shlibdeps' libraries, apt-get
#     resolves every dependency on this machine (simulated: nothing is installed), and the binary
#     unpacked from it writes the whole --quick report (frames, plots, videos, claims).
# Usage: install_test.sh BUILD_DIR WORK_DIR
set -eu
build=$1 work=$2
rm -rf "$work" && mkdir -p "$work/elsewhere"

cmake --install "$build" --prefix "$work/prefix" >"$work/install.log"
test -x "$work/prefix/bin/globalswarm" || { echo "FAILED: no bin/globalswarm under the prefix"; exit 1; }
if [ -f "$build/hardware/firmware/globalswarm-lights.hex" ]; then
  test -s "$work/prefix/share/globalswarm/firmware/globalswarm-lights.hex" ||
    { echo "FAILED: the firmware .hex was built but not installed"; exit 1; }
fi
if [ -f "$build/libgs_vision_capture.so" ]; then
  test -s "$work/prefix/lib/globalswarm/libgs_vision_capture.so" ||
    { echo "FAILED: the camera tracker's capture module was built but not installed"; exit 1; }
fi
cd "$work/elsewhere"
"$work/prefix/bin/globalswarm" run door --duration 1 --out door --quiet
lines=$(wc -l <door/trajectory.csv)
[ "$lines" -ge 50 ] || { echo "FAILED: installed binary wrote $lines trajectory lines (>= 50 expected)"; exit 1; }

cpack -G DEB --config "$build/CPackConfig.cmake" -B "$work/pkg" >"$work/cpack.log" 2>&1 ||
  { cat "$work/cpack.log"; echo "FAILED: cpack -G DEB"; exit 1; }
deb=$(ls "$work"/pkg/globalswarm_*.deb)
depends=$(dpkg-deb -f "$deb" Depends)
for p in libosmesa6 fonts-dejavu-core ffmpeg libbox2d2 libcairo2; do
  case "$depends" in *"$p"*) ;; *) echo "FAILED: the .deb does not depend on $p: $depends"; exit 1 ;; esac
done
apt-get install -s "$deb" >"$work/apt.log" 2>&1 ||
  { cat "$work/apt.log"; echo "FAILED: apt-get cannot resolve the .deb's dependencies"; exit 1; }
dpkg-deb -x "$deb" "$work/unpacked"
if [ -f "$build/libgs_vision_capture.so" ]; then
  test -s "$work/unpacked/usr/lib/globalswarm/libgs_vision_capture.so" ||
    { echo "FAILED: the .deb has no lib/globalswarm/libgs_vision_capture.so"; exit 1; }
  case "$depends" in *libopencv-videoio*) ;; *) echo "FAILED: the .deb does not depend on libopencv-videoio: $depends"; exit 1 ;; esac
fi
"$work/unpacked/usr/bin/globalswarm" report --quick --quiet --out report
for f in report/index.html report/claims.json; do
  test -s "$f" || { echo "FAILED: the packaged binary's report has no $f"; exit 1; }
done
# The Python package, when the build made it: in the .deb's dist-packages, importable from there.
if [ -d "$build/python/globalswarm" ]; then
  site="$work/unpacked/usr/lib/python3/dist-packages"
  ls "$site"/globalswarm/_core*.so >/dev/null 2>&1 ||
    { echo "FAILED: the .deb has no globalswarm module in /usr/lib/python3/dist-packages"; exit 1; }
  case "$depends" in *python3-numpy*python3-pandas*) ;; *) echo "FAILED: the .deb does not depend on numpy and pandas: $depends"; exit 1 ;; esac
  py=$(sed -n 's/^Python3_EXECUTABLE:[A-Z]*=//p' "$build/CMakeCache.txt")
  PYTHONPATH="$site" "$py" -c 'import globalswarm as gs; w = gs.World("door"); w.step(u=(1.0, 0.0)); assert w.step_index == 1' ||
    { echo "FAILED: the packaged Python module does not import"; exit 1; }
fi
echo "installed and packaged: $(basename "$deb"), report of $(ls report | wc -l) entries"
