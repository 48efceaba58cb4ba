#!/usr/bin/env bash
# Installs the build tree into a scratch prefix and checks that everything lands in its FHS
# place, that the installed graspd validates the installed configuration with the installed
# plugins, and that systemd-analyze accepts the installed unit.
# Usage: check_install.sh BUILD_DIR PREFIX
set -euo pipefail
build=$1
prefix=$2
rm -rf "$prefix"
cmake --install "$build" --prefix "$prefix" >/dev/null
fail=0
for f in bin/graspd bin/graspctl bin/mock_world \
         lib/graspd/plugins/libgraspd_driver_dlr_hit2.so lib/graspd/plugins/libgraspd_driver_pa10.so \
         lib/graspd/plugins/libgraspd_driver_tekscan.so \
         etc/graspd/graspd.yaml etc/graspd/hands/dlr_hit2.yaml etc/graspd/hands/dlr_hit2_fingertip.json \
         lib/systemd/system/graspd.service lib/sysusers.d/graspd.conf \
         include/drivers/driver.hpp include/rt/periodic_loop.hpp lib/cmake/graspdDrivers/graspdDriversConfig.cmake \
         share/graspd/sim/mock_world.yaml share/graspd/sim/graspd.yaml share/graspd/scenarios/seed_cylinder_task.yaml share/doc/graspd/faults.md; do
  if [ ! -e "$prefix/$f" ]; then echo "missing: $f"; fail=1; fi
done
grep -q "^record_directory: /var/lib/graspd" "$prefix/etc/graspd/graspd.yaml" || { echo "installed config does not keep records in /var/lib/graspd"; fail=1; }
grep -q "^ExecStart=$prefix/bin/graspd --config $prefix/etc/graspd/graspd.yaml" "$prefix/lib/systemd/system/graspd.service" \
  || { echo "the unit does not name the installed graspd and config"; fail=1; }
# The installed graspd loads the installed plugins (next to it, lib/graspd/plugins), not the build tree's.
out=$("$prefix/bin/graspd" --check-config "$prefix/etc/graspd/graspd.yaml" 2>&1) || { echo "check-config failed: $out"; fail=1; }
echo "$out"
[ "$(echo "$out" | grep -c "plugin $prefix/lib/graspd/plugins/libgraspd_driver_")" -eq 3 ] \
  || { echo "the installed graspd did not load the installed plugins"; fail=1; }
# systemd-analyze: the unit's syntax, its directives and its commands (which must exist).
verify=$(systemd-analyze verify "$prefix/lib/systemd/system/graspd.service" 2>&1) || { echo "systemd-analyze verify failed:"; echo "$verify"; fail=1; }
if [ -n "$verify" ]; then echo "systemd-analyze says:"; echo "$verify"; echo "$verify" | grep -qv "^$" && fail=1; fi
[ $fail -eq 0 ] && echo "install: all in place, check-config ok, systemd-analyze verify clean"
exit $fail
