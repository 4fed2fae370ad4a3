#!/usr/bin/env bash
# Issue #17: omnimodel maps across MPI ranks (docs/cluster.md). One command, one table:
#   tests/bench/mpi_bench.sh [--reps N] [--bin DIR]
# For thesis Table B.3 at depth 6 (3-D medium spheres, 3 DOFs) and a 4-DOF scene (the 3-D housing &
# catch at depth 3: 364 leaves, half of C-space decided safe; and at depth 4: 9644 leaves), collDetBSD:
# the median wall time of 1 rank (the one-process build) and of 2 ranks (mpirun), each rank on
# one thread; T2/T1 against the issue's target (<= 0.6) and the efficiency T1 / (2 T2). Then a
# 16-rank run of B.3 (oversubscribed on a small machine) and its max/min rank share of the leaves,
# showing the dynamic queue balances. Every MPI map is checked to be the one-process map.
set -euo pipefail
cd "$(dirname "$0")/../.."
reps=3
bin=build/bin
while [ $# -gt 0 ]; do
  case "$1" in
    --reps) reps=$2; shift 2 ;;
    --bin) bin=$2; shift 2 ;;
    *) echo "usage: tests/bench/mpi_bench.sh [--reps N] [--bin DIR]" >&2; exit 2 ;;
  esac
done
cspace=$PWD/$bin/cspace
[ -x "$cspace" ] || { echo "no $cspace: build first (cmake --build build --target cspace)" >&2; exit 2; }
command -v mpirun >/dev/null || { echo "mpirun not found (Debian openmpi-bin)" >&2; exit 2; }
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
export OMPI_MCA_btl=self,vader OMPI_MCA_btl_vader_single_copy_mechanism=none
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

seconds() { # command... → wall seconds on stdout
  local t0 t1
  t0=$(date +%s.%N)
  "$@" >/dev/null 2>"$tmp/err" || { cat "$tmp/err" >&2; exit 1; }
  t1=$(date +%s.%N)
  echo "$t1 - $t0" | bc -l
}
median() { sort -g | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR+1)/2] : (a[NR/2] + a[NR/2+1]) / 2}'; }
same_cells() { # a quick check (tests/cli/mpi_cli_test.cpp compares cell for cell): leaves and volumes
  "$cspace" info "$1" | grep -E '^(leaves|contact_percent|safe_percent|prohibited_percent):' >"$tmp/a"
  "$cspace" info "$2" | grep -E '^(leaves|contact_percent|safe_percent|prohibited_percent):' >"$tmp/b"
  cmp -s "$tmp/a" "$tmp/b"
}

printf '\n%-34s %7s | %9s %9s | %7s %7s | %s\n' "scene (collDetBSD, 1 thread/rank)" depth "1 rank s" "2 ranks s" "T2/T1" "effic." "target T2/T1 <= 0.6"
for case in "medium_spheres_3d.json 6 B.3" "housing_catch_3d.json 3 4-DOF" "housing_catch_3d.json 4 4-DOF"; do
  set -- $case
  scene=resources/scenes/$1 depth=$2 label=$3
  one=() two=()
  for ((i = 0; i < reps; i++)); do
    one+=("$(seconds "$cspace" map "$scene" -o "$tmp/one.map" --method collDetBSD --depth "$depth" --threads 1)")
    two+=("$(seconds mpirun --bind-to none -np 2 --oversubscribe "$cspace" map "$scene" -o "$tmp/two.map" --method collDetBSD --depth "$depth" --threads 1)")
  done
  same_cells "$tmp/one.map" "$tmp/two.map" || { echo "$label: the 2-rank map differs from the one-process map" >&2; exit 1; }
  [ "$label" = B.3 ] && cp "$tmp/one.map" "$tmp/b3.map"
  t1=$(printf '%s\n' "${one[@]}" | median)
  t2=$(printf '%s\n' "${two[@]}" | median)
  ratio=$(echo "$t2 / $t1" | bc -l)
  eff=$(echo "$t1 / (2 * $t2)" | bc -l)
  verdict=$(echo "$ratio <= 0.6" | bc -l | sed 's/1/met/;s/0/missed/')
  printf '%-34s %7s | %9.2f %9.2f | %7.2f %7.2f | %s\n' "$label $1" "$depth" "$t1" "$t2" "$ratio" "$eff" "$verdict"
done

t16=$(seconds mpirun --bind-to none -np 16 --oversubscribe "$cspace" map resources/scenes/medium_spheres_3d.json -o "$tmp/16.map" --method collDetBSD --depth 6 --threads 1)
same_cells "$tmp/b3.map" "$tmp/16.map" || { echo "16 ranks: the map differs from the one-process map" >&2; exit 1; }
"$cspace" info "$tmp/16.map" | awk -v t="$t16" '
  /^rank [0-9]+: / { n = $3 + 0; if (min == "" || n < min) min = n; if (n > max) max = n; r++ }
  END { printf "\n16 ranks, B.3 depth 6: %.2f s; leaves per rank max %d / min %d = %.2f (over %d ranks)\n", t, max, min, (min > 0 ? max / min : 0), r }'
