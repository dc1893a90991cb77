#!/usr/bin/env bash
# Installs every Debian package the project uses. Idempotent: packages already
# installed are skipped, and apt-get runs only when something is missing.
set -euo pipefail

packages=(
  # build
  build-essential cmake ninja-build pkg-config git clang-format
  # core libraries
  libyaml-cpp-dev libeigen3-dev libopencv-dev libboost-dev libboost-filesystem-dev
  libfmt-dev libgtest-dev libgmock-dev libbenchmark-dev
  # speech (recogniser plugins and the speech bank)
  pocketsphinx pocketsphinx-en-us libpocketsphinx-dev libsphinxbase-dev
  espeak-ng libespeak-ng-dev sox
  # plots and reports
  python3 python3-matplotlib python3-numpy
  # the cluster path: a real single-node Slurm for the tests (tools/slurm-local.sh)
  slurm-wlm munge
  # fuzzing (tools/fuzz.sh): clang and its libFuzzer and sanitizer runtimes
  clang libclang-rt-14-dev

)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if ((${#missing[@]} == 0)); then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${#missing[@]} packages: ${missing[*]}"
SUDO=""
if [[ $(id -u) -ne 0 ]]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
echo "install-deps: done"
