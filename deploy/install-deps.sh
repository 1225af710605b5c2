#!/usr/bin/env bash
# Installs, with apt-get only, whatever the build, the tests and the tools need
# and the machine lacks. Idempotent: a second run installs nothing.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config
  libfastrtps-dev fastddsgen fastdds-tools     # Fast DDS 2.9, its IDL generator, discovery server
  libeigen3-dev libspdlog-dev libyaml-cpp-dev libcli11-dev
  libtinyxml2-dev                             # the QoS profiles are checked before Fast DDS reads them
  libssl-dev openssl                          # DDS Security: deploy/lost-keys, and enclaves checked before Fast DDS reads them
  libgtest-dev libgmock-dev libbenchmark-dev
  libsystemd-dev                              # sd_notify for Type=notify units
  libxml2-utils                               # xmllint: tests parse every SVG we write
  librsvg2-bin                                # rsvg-convert: SVG figures to PNG for a look
  help2man                                    # a man page per tool, from its --help
  iproute2 nftables                           # multi-host tests: netns hosts and packet loss
  tcpdump                                     # the off-host guard (test/system/offhost_guard.sh)
  python3 python3-yaml time                   # deploy/lost-team, bench/ scripts (and /usr/bin/time), make_maps.py
  cyclonedds-dev cyclonedds-tools             # a second DDS (and its idlc): the ROS 2 wire types are tested against it
  clang libfuzzer-14-dev                      # the fuzz preset: test/fuzz's libFuzzer targets
  libcpp-httplib-dev nlohmann-json3-dev       # lost-monitor's web console (--http) and the HTML reports
  chromium curl                               # the web console's system test: the page headless, the API
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -ne 0 ] && SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
