#!/usr/bin/env bash
# Runs a benchmark of this working tree and of an earlier commit in interleaved pairs, so that a
# speed claim compares two builds in the same minutes of a shared, noisy machine (every "before"
# figure in the README was measured this way).
#
#   scripts/bench_ab.sh [--pairs N] [--rows REGEX] [--cpu C] REV -- TARGET [ARGS...]
#
# TARGET is a binary's path inside the build folder (apps/twin, sensors/twin_bench_camera, ...).
# It is built here (build/) and for REV in a temporary git worktree, each with the build type of
# scripts/build.sh; then it runs N times each (default 3), REV first in odd pairs and this tree
# first in even ones, pinned to core C (default 1) with LP_NUM_THREADS=1 unless already set. Lines
# of the output matching REGEX (default: every line) are printed, tagged with the build. The
# worktree and its build are removed at the end.
#
# Example: the camera frame on the twin's own scene against the commit before HEAD:
#   scripts/bench_ab.sh --rows 'wall time|^\| render' HEAD~1 -- apps/twin bench --max-nodes 10 --skip-grasp --camera
set -euo pipefail
cd "$(dirname "$0")/.."

pairs=3 rows='' cpu=1
while [ $# -gt 0 ]; do
  case "$1" in
    --pairs) pairs=$2; shift 2 ;;
    --rows) rows=$2; shift 2 ;;
    --cpu) cpu=$2; shift 2 ;;
    --) shift; break ;;
    -*) echo "bench_ab.sh: unknown option $1 (see the header of $0)" >&2; exit 2 ;;
    *) rev=$1; shift ;;
  esac
done
if [ -z "${rev:-}" ] || [ $# -lt 1 ]; then
  echo "usage: scripts/bench_ab.sh [--pairs N] [--rows REGEX] [--cpu C] REV -- TARGET [ARGS...]" >&2
  exit 2
fi
target=$1
shift
if ! [[ "$pairs" =~ ^[1-9][0-9]*$ ]]; then echo "bench_ab.sh: --pairs needs a positive integer, got '$pairs'" >&2; exit 2; fi
sha=$(git rev-parse --verify --quiet "$rev^{commit}") || { echo "bench_ab.sh: '$rev' is not a commit here" >&2; exit 2; }
short=${sha:0:7}

tmp=$(mktemp -d "${TMPDIR:-/tmp}/twin_ab.XXXXXX")
cleanup() {
  git worktree remove --force "$tmp/src" >/dev/null 2>&1 || true
  rm -rf "$tmp"
}
trap cleanup EXIT

build_target() {  # source folder, build folder
  cmake -S "$1" -B "$2" -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
  cmake --build "$2" -j"$(nproc)" --target "$(basename "$target")" >/dev/null
  [ -x "$2/$target" ] || { echo "bench_ab.sh: $2/$target was not built" >&2; exit 1; }
}
echo "bench_ab.sh: building $target here and at $short (this takes minutes for a fresh build of $short)" >&2
build_target . build
git worktree add --detach --quiet "$tmp/src" "$sha"
build_target "$tmp/src" "$tmp/build"

export LP_NUM_THREADS=${LP_NUM_THREADS:-1}
run_one() {  # tag, binary, the benchmark's arguments
  local tag=$1 bin=$2 out
  shift 2
  # The binaries find their assets through the source folder they were built from.
  out=$(taskset -c "$cpu" "$bin" "$@" 2>&1) || { echo "[$tag] failed:"; echo "$out" | tail -5; return 1; }
  if [ -n "$rows" ]; then out=$(echo "$out" | grep -E -- "$rows" || true); fi
  echo "$out" | sed "s/^/[$tag] /"
}
for ((i = 1; i <= pairs; ++i)); do
  echo "== pair $i of $pairs (LP_NUM_THREADS=$LP_NUM_THREADS, core $cpu)"
  if ((i % 2)); then
    run_one "$short" "$tmp/build/$target" "$@"
    run_one "now" "build/$target" "$@"
  else
    run_one "now" "build/$target" "$@"
    run_one "$short" "$tmp/build/$target" "$@"
  fi
done
