#!/usr/bin/env bash
# PlushLab: one entry point for setting up, building, testing and running.
#   ./run.sh demo    install dependencies, build, compute the sample teddy's fields and pattern into out/
#   ./run.sh test    install dependencies, build, run the whole test suite (ctest, under Xvfb)
#   ./run.sh bench   build and run the Google Benchmark timings (tests/bench)
#   ./run.sh gui     start the workbench (once it is built)
#   ./run.sh build | deps | samples | fuzz SECONDS
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")"
ROOT=$(pwd)
BUILD="$ROOT/build"
SAMPLES="$ROOT/data/samples"

# Debian packages the build, the tests and the demo need (libopenblas0-serial:
# a fast single-threaded BLAS for the stuffing simulation's Cholesky steps;
# python3-*: the filters' Python package, build/python/plushlab, and its tests;
# libtorch-dev: the learned part segmenter's point network).
PACKAGES=(
  build-essential cmake ccache pkg-config zlib1g-dev
  libvtk9-dev libvtk9-qt-dev qtbase5-dev libqt5svg5-dev
  libcgal-dev libeigen3-dev libsuitesparse-dev libopenblas0-serial
  libgtest-dev libgmock-dev libbenchmark-dev
  nlohmann-json3-dev libcli11-dev libpolyclipping-dev libnest2d-dev libnlopt-cxx-dev libboost-dev
  xvfb xauth clang libclang-rt-dev poppler-utils
  python3-dev python3-vtk9 python3-numpy
  libtorch-dev
)

log() { printf '[run.sh] %s\n' "$*" >&2; }

as_root() {
  if [ "$(id -u)" -eq 0 ]; then "$@"; else sudo "$@"; fi
}

deps() {
  local missing=()
  for p in "${PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if [ ${#missing[@]} -gt 0 ]; then
    log "installing ${#missing[@]} Debian packages: ${missing[*]}"
    as_root apt-get update -qq
    as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
  fi
}

# The sample meshes (bear.off, triceratops.off, ...) come from Debian's
# libcgal-demo package; they are unpacked into data/samples/ and never committed.
samples() {
  [ -f "$SAMPLES/bear.off" ] && [ -f "$SAMPLES/triceratops.off" ] && return 0
  log "fetching the sample meshes from Debian's libcgal-demo package"
  local tmp; tmp=$(mktemp -d)
  local deb
  deb=$(ls /var/cache/apt/archives/libcgal-demo_*.deb 2>/dev/null | head -n 1 || true)
  if [ -z "$deb" ]; then
    (cd "$tmp" && apt-get download libcgal-demo >/dev/null 2>&1) || {
      as_root apt-get update -qq
      (cd "$tmp" && apt-get download libcgal-demo >/dev/null 2>&1)
    }
    deb=$(ls "$tmp"/libcgal-demo_*.deb | head -n 1)
  fi
  dpkg-deb -x "$deb" "$tmp/x"
  tar -xzf "$tmp/x/usr/share/doc/libcgal-dev/data.tar.gz" -C "$tmp" data/meshes
  mkdir -p "$SAMPLES"
  cp "$tmp"/data/meshes/* "$SAMPLES/"
  rm -rf "$tmp"
  log "$(ls "$SAMPLES" | wc -l) sample meshes in data/samples/"
}

build() {
  deps
  samples
  # Paths under the checkout are hashed relative to it, so a fresh clone in
  # another folder (CI) reuses what ccache compiled for this one.
  export CCACHE_BASEDIR="$ROOT"
  if [ ! -f "$BUILD/CMakeCache.txt" ]; then
    cmake --preset release >/dev/null
  fi
  cmake --build "$BUILD" -j 2
}

cmd=${1:-help}
shift || true
case "$cmd" in
  deps) deps ;;
  samples) samples ;;
  build) build ;;
  demo)
    build
    mkdir -p out
    log "computing the fields and the pattern of the sample teddy (data/samples/bear.off) into out/"
    "$BUILD/ui/cli/plushlab" fields "$SAMPLES/bear.off" -o out "$@"
    "$BUILD/ui/cli/plushlab" pattern "$SAMPLES/bear.off" -o out "$@"
    if command -v xvfb-run >/dev/null; then
      # The teddy stands along +y in bear.off.
      render() { xvfb-run -a -s "-screen 0 1280x1024x24" "$BUILD/ui/views/plushlab-render" out/fields.vtp \
                   --look -z --up y --width 900 --height 900 "$@"; }
      render --array ConformalFactor --extreme-points out/extreme_points.vtp -o out/conformal_factor.png
      render --array SeamCost --skeleton out/skeleton.vtp --opacity 0.6 -o out/seam_cost.png
      render --array MeanCurvature -o out/mean_curvature.png
      for view in "front -z" "back z" "side x"; do
        read -r side axis <<< "$view"
        xvfb-run -a -s "-screen 0 1280x1024x24" "$BUILD/ui/views/plushlab-render" out/pieces.vtp --array PieceId \
          --skeleton out/seams.vtp --look "$axis" --up y --width 900 --height 900 -o "out/pieces_$side.png"
      done
      xvfb-run -a -s "-screen 0 1600x1200x24" "$BUILD/ui/views/plushlab-render" out/pieces2d.vtp --array PieceId \
        --look -z --up y --width 1400 --height 1000 -o out/pieces2d.png
    fi
    if command -v pdftoppm >/dev/null; then  # the overview and the first tile of pattern.pdf
      pdftoppm -png -r 60 -f 1 -l 1 -singlefile out/pattern.pdf out/sheet_overview
      pdftoppm -png -r 60 -f 2 -l 2 -singlefile out/pattern.pdf out/sheet_page2
    fi
    log "done: $(ls out | tr '\n' ' ')"
    ;;
  test)
    build
    cd "$BUILD"
    xvfb-run -a -s "-screen 0 1280x1024x24" ctest --output-on-failure -j2 "$@"
    ;;
  bench)
    build
    "$BUILD/tests/bench/plush_bench" --benchmark_min_time=0.5 "$@"
    ;;
  fuzz)
    build
    seconds=${1:-60}
    corpus=$(mktemp -d)
    cp "$ROOT"/tests/fuzz/corpus/* "$corpus/"
    "$BUILD/tests/fuzz/fuzz_readers" -max_total_time="$seconds" -rss_limit_mb=512 -timeout=2 "$corpus"
    ;;
  gui)
    build
    if [ -x "$BUILD/ui/workbench/plushlab-workbench" ]; then
      exec "$BUILD/ui/workbench/plushlab-workbench" "$@"
    else
      log "the workbench is not built yet (see the workbench issue)"; exit 2
    fi
    ;;
  help|*)
    sed -n '2,8p' "$0" | sed 's/^# \{0,1\}//'
    [ "$cmd" = help ] || exit 2
    ;;
esac
