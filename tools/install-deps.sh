#!/usr/bin/env bash
# Installs the Debian packages (and the web page's npm packages) the project uses.
# Idempotent: packages already installed are skipped, and apt-get runs only when
# something is missing.
#
#   tools/install-deps.sh               # everything
#   tools/install-deps.sh --quickstart  # only what tools/quickstart.sh builds and runs
#   tools/install-deps.sh --rest        # everything else: the test suite's, fuzzing's,
#                                       # the cluster path's and irl live's page
#
# tools/quickstart.sh installs --quickstart first and --rest while it builds and runs,
# so that the packages only the tests need are downloaded while the compiler works.
set -euo pipefail

usage() { sed -n '2,12p' "$0" | sed 's/^# \{0,1\}//'; }
group=all
case "${1:-}" in
  "") ;;
  --quickstart) group=quickstart ;;
  --rest) group=rest ;;
  -h | --help) usage; exit 0 ;;
  *) echo "install-deps: unknown option '$1'" >&2; usage >&2; exit 2 ;;
esac

quickstart=(
  # build
  build-essential cmake ninja-build pkg-config git
  # core libraries (GoogleTest and Google Benchmark: the configure step looks for them)
  libyaml-cpp-dev libeigen3-dev libopencv-dev libpng-dev libboost-dev libboost-filesystem-dev
  libfmt-dev libgtest-dev libgmock-dev libbenchmark-dev
  # irl live: the web server's messages (Boost.Beast comes with libboost-dev), and
  # HTTPS for a page reached from another machine (OpenSSL)
  nlohmann-json3-dev libssl-dev
  # speech (recogniser plugins and the speech bank), and the recognisers'
  # noise-suppression front end (speexdsp's preprocessor)
  pocketsphinx pocketsphinx-en-us libpocketsphinx-dev libsphinxbase-dev
  espeak-ng libespeak-ng-dev sox libspeexdsp-dev
  # irl live's depth camera (OpenNI2; irl builds without it, and then has none)
  libopenni2-dev
  # plots and reports
  python3 python3-matplotlib python3-numpy python3-yaml
)
rest=(
  clang-format
  # the Debian package's test (CPack's shlibdeps step runs file on the binaries)
  file
  # the speech bank's Festival voices (tools/make_speech_bank --families)
  festival festvox-kallpc16k festvox-kdlpc16k festvox-us-slt-hts
  # the speech recognisers' acoustic adaptation (adapt: map, mllr) and its tests:
  # sphinxtrain's bw, map_adapt, mllr_solve and mllr_transform, sphinxbase's sphinx_fe
  sphinxtrain sphinxbase-utils
  # the cluster path: a real single-node Slurm for the tests (tools/slurm-local.sh)
  slurm-wlm munge
  # fuzzing (tools/fuzz.sh): clang and its libFuzzer and sanitizer runtimes (the
  # unversioned names: clang 14 on Debian 12, clang 19 on Debian 13)
  clang libclang-rt-dev
  # irl live's browser tests: Debian's Chromium, driven by puppeteer-core (npm, below)
  chromium nodejs
)
# The release, said once: the package names above are Debian's, the same on 12 and 13
# (docs/development.md, Supported systems).
if [[ -r /etc/os-release ]]; then
  # shellcheck disable=SC1091
  release=$(. /etc/os-release && echo "${PRETTY_NAME:-${ID:-unknown} ${VERSION_ID:-}}")
  echo "install-deps: found $release"
  case $(. /etc/os-release && echo "${ID:-}:${VERSION_ID:-}") in
    debian:12 | debian:13) ;;
    *) echo "install-deps: not a release the project tests (Debian 12 and 13); trying Debian's package names" >&2 ;;
  esac
fi
case $group in
  quickstart) packages=("${quickstart[@]}") ;;
  rest) packages=("${rest[@]}") ;;
  all) packages=("${quickstart[@]}" "${rest[@]}") ;;
esac
# Debian's nodejs comes without npm (its own package); NodeSource's includes it.
if [[ $group != quickstart ]] && ! command -v npm > /dev/null &&
   ! grep -qw npm <<< "$(dpkg-query -W -f='${Provides}' nodejs 2>/dev/null)"; then
  packages+=(npm)
fi

missing=()
for p in "${packages[@]}"; do
  if ! grep -q "install ok installed" <<< "$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null)"; then
    missing+=("$p")
  fi
done

# The web page's npm packages, pinned in web/package-lock.json, into web/node_modules:
# MediaPipe Pose (@mediapipe/pose, the page's gesture camera; its files are served by
# irl live from there) and the browser tests' puppeteer-core (npm ci downloads no
# browser: puppeteer-core uses Debian's chromium).
install_npm() {
  [[ $group != quickstart ]] || return 0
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
# A second install started while another holds apt's lock (the quick start's background
# --rest, say) waits for it up to 10 minutes instead of failing at once.
lock=(-o DPkg::Lock::Timeout=600)
# One index update an hour is enough (apt rebuilds pkgcache.bin after each): --rest,
# right after --quickstart, skips it.
if [[ -z $(find /var/lib/apt/lists -maxdepth 1 -name '*_Packages*' -print -quit 2>/dev/null) ||
      -z $(find /var/cache/apt/pkgcache.bin -mmin -60 2>/dev/null) ]]; then
  $SUDO apt-get "${lock[@]}" update -qq
fi
# --force-unsafe-io: dpkg does not sync each unpacked file to disk (a fresh install
# that a crash interrupts is simply run again).
$SUDO apt-get "${lock[@]}" install -y -qq --no-install-recommends \
  -o Dpkg::Options::=--force-unsafe-io \
  "${missing[@]}"
install_npm
echo "install-deps: done"
