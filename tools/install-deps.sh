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
  # irl live: the web server's messages (Boost.Beast comes with libboost-dev)
  nlohmann-json3-dev
  # speech (recogniser plugins and the speech bank)
  pocketsphinx pocketsphinx-en-us libpocketsphinx-dev libsphinxbase-dev
  espeak-ng libespeak-ng-dev sox
  # the speech bank's Festival voices (tools/make_speech_bank --families) and the
  # recognisers' noise-suppression front end (speexdsp's preprocessor)
  festival festvox-kallpc16k festvox-kdlpc16k festvox-us-slt-hts libspeexdsp-dev
  # irl live's depth camera (OpenNI2; irl builds without it, and then has none)
  libopenni2-dev
  # plots and reports
  python3 python3-matplotlib python3-numpy
  # the cluster path: a real single-node Slurm for the tests (tools/slurm-local.sh)
  slurm-wlm munge
  # fuzzing (tools/fuzz.sh): clang and its libFuzzer and sanitizer runtimes
  clang libclang-rt-14-dev
  # irl live's browser tests: Debian's Chromium, driven by puppeteer-core (npm, below)
  chromium nodejs
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

# The web page's npm packages, pinned in web/package-lock.json, into web/node_modules:
# MediaPipe Pose (@mediapipe/pose, the page's gesture camera; its files are served by
# irl live from there) and the browser tests' puppeteer-core (npm ci downloads no
# browser: puppeteer-core uses Debian's chromium).
install_npm() {
  local web
  web="$(cd "$(dirname "$0")/.." && pwd)/web"
  if [[ -f "$web/package-lock.json" ]] &&
     { [[ ! -f "$web/node_modules/.package-lock.json" ]] ||
       [[ "$web/package-lock.json" -nt "$web/node_modules/.package-lock.json" ]]; }; then
    echo "install-deps: npm ci in web/"
    (cd "$web" && npm ci --no-audit --no-fund --loglevel=error)
  fi
}

if ((${#missing[@]} == 0)); then
  echo "install-deps: all ${#packages[@]} packages present"
  install_npm
  exit 0
fi

echo "install-deps: installing ${#missing[@]} packages: ${missing[*]}"
SUDO=""
if [[ $(id -u) -ne 0 ]]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
install_npm
echo "install-deps: done"
