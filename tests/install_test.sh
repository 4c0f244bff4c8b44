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
"$work/unpacked/usr/bin/globalswarm" report --quick --quiet --out report
for f in report/index.html report/claims.json; do
  test -s "$f" || { echo "FAILED: the packaged binary's report has no $f"; exit 1; }
done
echo "installed and packaged: $(basename "$deb"), report of $(ls report | wc -l) entries"
