#!/usr/bin/env bash
# Installs graspd's build and test dependencies from Debian 12's archive. Idempotent: packages
# already present are not reinstalled, and apt's lists are only refreshed when something is
# missing. Run as root (or with sudo available).
set -euo pipefail

# Why each package is here:
packages=(
  build-essential      # g++ 12 and make: the compiler and build driver
  cmake                # the build system (3.25 on Debian 12)
  ninja-build          # the build tool of scripts/test.sh's builds (it compiles a target's files before its libraries are linked; make waits)
  libeigen3-dev        # Eigen 3.4: every matrix and vector in planner_core
  libqhull-dev         # qhull (reentrant qhull_r): 6-D convex hulls of wrench sets (ε, volume, facets)
  libglpk-dev          # GLPK: the general LP backend and the test oracle of the dense simplex
  nlohmann-json3-dev   # JSON documents of graspctl (requests in, analyses and plans out)
  libspdlog-dev        # logging in the daemon and tools (product dependency)
  libnlopt-dev         # NLopt SLSQP (C API): the offline posture optimiser, like the thesis's fmincon
  libyaml-cpp-dev      # yaml-cpp: hand models, scenarios and plan requests written in YAML
  libmujoco-dev        # MuJoCo 2.2: mock_world's second physics engine (physics.engine: mujoco), one nobody here wrote
  catch2               # Catch2 v2: unit and integration tests, registered with CTest
  libbenchmark-dev     # Google Benchmark: bench/ (performance targets are measured there)
  clang-tidy-19        # the naming convention of .clang-tidy, checked by scripts/test.sh (19's naming check: 0.4 s of a file where 14's took 5.1 s)
  zlib1g-dev           # zlib's crc32: the CRC-32 of the PA10 and Tekscan frames (drivers/wire)
  clang                # clang++ for the builds gcc cannot do: libFuzzer targets, ThreadSanitizer
  libclang-rt-14-dev   # clang's sanitizer and libFuzzer runtimes (tests/sanitizers/)
  pkg-config           # finds libsystemd for CMake
  libsystemd-dev       # sd_notify: graspd tells systemd READY, STATUS and WATCHDOG (Type=notify)
  systemd              # systemd-analyze: the test that verifies systemd/graspd.service
  libfastrtps-dev      # Fast DDS 2.9 (and Fast CDR): graspd's DDS interface, daemon/dds/
  openssl              # scripts/make_dds_pki.sh: the DDS Security development PKI (CAs, certificates, signed governance and permissions); the tests make their own
  libcli11-dev         # CLI11 (header-only): the command lines of graspd and graspctl, --help on each subcommand
  fastddsgen           # compiles daemon/dds/graspd.idl into C++ types at build time (needs a Java runtime, which it pulls in)
  stress-ng            # the CPU load of scripts/soak.sh --load (streams that keep up under load)
  rt-tests             # cyclictest: the machine's own wake-up floor, beside graspd's loop (bench_graspd)
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} dependencies present"
  exit 0
fi

sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
echo "setup: installing ${missing[*]}"
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
