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
# The sandbox's rating (issue 24: below 3.0), said either way.
security=$(systemd-analyze security --offline=yes --no-pager "$prefix/lib/systemd/system/graspd.service" 2>&1 || true)
exposure=$(echo "$security" | sed -n 's/.*Overall exposure level for graspd.service: \([0-9.]*\).*/\1/p')
echo "systemd-analyze security: exposure ${exposure:-unknown}"
if [ -z "$exposure" ] || ! awk -v e="$exposure" 'BEGIN { exit !(e < 3.0) }'; then
  echo "the unit's exposure is not below 3.0:"; echo "$security" | grep -E "✗|Overall"; fail=1
fi
# Its IPAddressAllow= drop-in for the installed (hardware) configuration names the PA10's and the
# Tekscan bridge's addresses, which IPAddressDeny=any would otherwise block.
allow=$("$prefix/bin/graspd" --ip-address-allow "$prefix/etc/graspd/graspd.yaml" 2>&1) || { echo "--ip-address-allow failed: $allow"; fail=1; }
for line in "[Service]" "IPAddressAllow=localhost" "IPAddressAllow=192.0.2.10" "IPAddressAllow=192.0.2.11"; do
  echo "$allow" | grep -qxF "$line" || { echo "the drop-in lacks: $line"; echo "$allow"; fail=1; }
done
# systemd reads it as the unit's own: verify the unit with it as a drop-in.
mkdir -p "$prefix/lib/systemd/system/graspd.service.d"
echo "$allow" > "$prefix/lib/systemd/system/graspd.service.d/ip-address-allow.conf"
with=$(SYSTEMD_UNIT_PATH="$prefix/lib/systemd/system:" systemd-analyze verify "$prefix/lib/systemd/system/graspd.service" 2>&1) \
  || { echo "systemd-analyze verify with the drop-in failed:"; echo "$with"; fail=1; }
[ -z "$with" ] || { echo "systemd-analyze says of the unit with the drop-in:"; echo "$with"; fail=1; }
[ $fail -eq 0 ] && echo "install: all in place, check-config ok, systemd-analyze verify clean, exposure $exposure"
exit $fail
