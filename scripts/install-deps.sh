#!/usr/bin/env bash
# Installs the Debian packages stsopt builds and runs with; does nothing when all are there.
set -euo pipefail
packages=(
  build-essential cmake pkg-config
  coinor-libipopt-dev   # IPOPT 3.11 with MUMPS
  libeigen3-dev         # linear algebra and AutoDiff
  nlohmann-json3-dev    # scenario and solution files
  libcli11-dev          # command line
  libboost-dev          # Boost.Odeint (header-only): time-domain replay
  libssl-dev            # libcrypto's SHA-256: solution.json names its trajectory.csv
  gnuplot-nox           # the figures of stsopt pareto
  fonts-dejavu-core     # the font the figures name (pngcairo needs one installed)
  libsuitesparse-dev    # AMD ordering and LDL factorization: the banded backend's KKT solve
  liblapacke-dev        # dense Bunch-Kaufman (dsytrf) per stage: the stage-ordered LDL^T
  libgtest-dev libbenchmark-dev
  python3-dev python3-pybind11 python3-numpy  # the Python module and its tests
  clang libclang-rt-14-dev  # make fuzz: clang and its libFuzzer, ASan and UBSan runtimes
  chromium chromium-driver python3-selenium  # the HTML report's test in a headless browser
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]} == 0)); then
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
sudo_cmd=()
if [[ $(id -u) -ne 0 ]]; then sudo_cmd=(sudo); fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
