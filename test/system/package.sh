#!/usr/bin/env bash
# The Debian package and the systemd units: CPack builds the .deb; its control
# fields name Debian's runtime packages; it holds the binaries, units,
# profiles, scenarios and examples in FHS places; its postinst makes the
# static `lost` user and /etc/lost/keys, and enables nothing; the extracted
# binaries run; both units, alone and with their DDS Security drop-ins, pass
# systemd-analyze verify, and their offline exposure is at most 2.0.
# Usage: package.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
source "$(dirname "$0")/testlib.sh"
build=$(cd "$1" && pwd) src=$(cd "$2" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

(cd "$build" && cpack -G DEB -B "$work/pkg" > "$work/cpack.log" 2>&1) || { cat "$work/cpack.log"; exit 1; }
deb=$(ls "$work"/pkg/lost_*.deb)
dpkg-deb -f "$deb" > "$work/control"
dpkg-deb -c "$deb" | awk '{print $6}' | sed 's#^\./#/#' > "$work/contents"
cat "$work/control"

check "Package: lost" "grep -qx 'Package: lost' '$work/control'"
for dep in libfastrtps2.9 libfastcdr1 libyaml-cpp0.7 libspdlog1.10 libsystemd0 adduser python3-yaml; do
  check "Depends names $dep" "grep '^Depends:' '$work/control' | grep -q '$dep'"
done
for f in /usr/bin/lost-agent /usr/bin/lost-monitor /usr/bin/lost-ctl /usr/bin/lost-sim /usr/bin/lost-team /usr/bin/lost-rosbot /usr/bin/lost-keys \
         /usr/lib/systemd/system/lost-agent@.service /usr/lib/systemd/system/lost-monitor.service \
         /usr/share/lost/dds/profiles.xml /usr/share/lost/scenarios/office.yaml /usr/share/lost/maps/office.pgm \
         /usr/share/doc/lost/examples/agent.yaml /usr/share/doc/lost/examples/ros2/turtlebot4-jazzy.yaml /etc/lost/agents/ \
         /usr/share/doc/lost/examples/systemd/lost-agent-keystore.conf /usr/share/doc/lost/examples/systemd/lost-monitor-keystore.conf; do
  check "holds $f" "grep -qx '$f' '$work/contents'"
done
for tool in lost-agent lost-monitor lost-ctl lost-sim lost-team lost-rosbot lost-keys; do
  check "holds the man page of $tool" "grep -qx '/usr/share/man/man1/$tool.1.gz' '$work/contents'"
done
check "Maintainer is a name and an address, not a placeholder" \
      "grep -qE '^Maintainer: [^<>]+ <[^<>@ ]+@[^<>@ ]+>\$' '$work/control' && ! grep -q 'localhost' '$work/control'"
check "holds nothing under /usr/local" "! grep -q '^/usr/local' '$work/contents'"
check "holds /etc/default/lost-monitor and the copyright file" \
      "grep -qx /etc/default/lost-monitor '$work/contents' && grep -qx /usr/share/doc/lost/copyright '$work/contents'"

dpkg-deb -e "$deb" "$work/control.d"
check "postinst makes the static lost user" "grep -q 'adduser --system --group' '$work/control.d/postinst'"
check "postinst makes /etc/lost/keys the lost user's alone" \
      "grep -q 'chown lost:lost /etc/lost/keys' '$work/control.d/postinst' && grep -q 'chmod 0700 /etc/lost/keys' '$work/control.d/postinst'"
check "no maintainer script enables or starts a unit" \
      "! grep -hE 'systemctl +(enable|start)|deb-systemd-helper +enable' '$work'/control.d/post* '$work'/control.d/pre* 2>/dev/null"

check "/etc/default/lost-monitor is a conffile" "grep -qx /etc/default/lost-monitor '$work/control.d/conffiles'"
dpkg-deb -x "$deb" "$work/root"
check "the monitor's defaults match the example agent's team and domain" \
      "grep -q -- \"--team \$(sed -n 's/^team: //p' '$work/root/usr/share/doc/lost/examples/agent.yaml') \" '$work/root/etc/default/lost-monitor' && grep -q -- \"--domain \$(sed -n 's/^domain: //p' '$work/root/usr/share/doc/lost/examples/agent.yaml') \" '$work/root/etc/default/lost-monitor'"
check "the packaged lost-sim runs" "'$work/root/usr/bin/lost-sim' --help | grep -q scenario"
check "each man page names its tool's options and version" \
      "zcat '$work/root/usr/share/man/man1/lost-sim.1.gz' | grep -q 'scenario' && zcat '$work/root/usr/share/man/man1/lost-ctl.1.gz' | grep -q '0.1.0'"
check "the packaged lost-agent reports a missing config with exit 2" \
      "rc=0; '$work/root/usr/bin/lost-agent' --config /nonexistent.yaml 2>/dev/null || rc=\$?; [ \$rc -eq 2 ]"
check "the packaged example agent config names the packaged scenario" \
      "grep -q '/usr/share/lost/scenarios/office.yaml' '$work/root/usr/share/doc/lost/examples/agent.yaml'"

# systemd-analyze verify needs the unit's executables: point a copy at the extracted ones.
# With security: the unit and its drop-in as one file (the drop-in's empty ExecStart= resets the unit's).
for unit in lost-agent@.service lost-monitor.service; do
  sed "s#/usr/bin/#$work/root/usr/bin/#g" "$work/root/usr/lib/systemd/system/$unit" > "$work/${unit/@/@bug}"
  secure=${unit/lost-/lost-secure-}
  cat "$work/root/usr/lib/systemd/system/$unit" "$work/root/usr/share/doc/lost/examples/systemd/${unit%%[@.]*}-keystore.conf" |
    sed "s#/usr/bin/#$work/root/usr/bin/#g" > "$work/${secure/@/@bug}"
done
check "systemd-analyze verify passes for both units" \
      "systemd-analyze verify '$work/lost-agent@bug.service' '$work/lost-monitor.service'"
check "systemd-analyze verify passes for both with their security drop-ins" \
      "systemd-analyze verify '$work/lost-secure-agent@bug.service' '$work/lost-secure-monitor.service'"
check "the agent's drop-in gives it every enclave file as a credential and --enclave-dir %d" \
      "[ \$(grep -c '^LoadCredential=' '$work/lost-secure-agent@bug.service') -eq 7 ] && grep -q -- '--enclave-dir %d' '$work/lost-secure-agent@bug.service'"
for unit in lost-agent@bug.service lost-monitor.service lost-secure-agent@bug.service lost-secure-monitor.service; do
  score=$(systemd-analyze security --offline=true "$work/$unit" 2>/dev/null | sed -n 's/.*Overall exposure level for .*: \([0-9.]*\) .*/\1/p')
  echo "exposure of $unit: $score"
  check "$unit is hardened (exposure $score <= 2.0)" "awk 'BEGIN{exit !($score <= 2.0)}'"
done
echo "package: $fails failed"
[ "$fails" -eq 0 ]
