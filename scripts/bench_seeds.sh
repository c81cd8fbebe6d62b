#!/bin/sh
# Timing of the seed cases for make bench (issue #16): bin/simulate --summary --stats on
# seed 002 (6 cars on 200 m of slab track, 6.26 s simulated; goal <= 60 s CPU, aim 10 s)
# and, with SEEDS_CASES="002 000", seed 000 (5 cars on 100 m of ballasted track).  Per run
# the solver's CPU time (simulate's own --stats line: "... s simulated in X s CPU"), the
# process's and the wall time (/usr/bin/time) and the load average at its start.
# Prints "name  median  unit  runs" lines like scripts/bench.sh.
# Environment:
#   BINDIR        the programs (default bin)
#   RUNS_SEEDS    runs of each case and build (default 1: a run is long)
#   SEEDS_CASES   cases (default 002)
#   OLD_BINDIR    a second build (e.g. main before a change): its runs alternate with
#                 BINDIR's, old first; each run's --summary is compared with the first
#                 run's (its largest relative difference is in the TSV; a line on stderr
#                 when it is above 1e-8: more than the solver's rounding; a reordered
#                 solve moves the maxima by up to 2e-9, the difference (Q0 - Q)/Q0 most)
#   BENCH_SEEDS_OUT  a TSV of the medians for the README (data/results/bench_seeds.tsv;
#                 make readme renders it: scripts/readme_results.sh benchseeds)
set -eu
BINDIR=${BINDIR:-bin}
RUNS=${RUNS_SEEDS:-1}
CASES=${SEEDS_CASES:-002}
OLD=${OLD_BINDIR:-}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
args() {
  case $1 in
    000) echo "-p data/tracks/ballasted-zhai2004.ini -p analyses/seed000.ini" ;;
    002) echo "-p data/tracks/slab-crts1.ini -p analyses/seed002.ini" ;;
    *) echo "bench_seeds.sh: no seed case $1" >&2; exit 2 ;;
  esac
}
# run CASE LABEL BINDIR: one timed run, appended to $tmp/CASE.LABEL
run() {
  load=$(cut -d' ' -f1 /proc/loadavg)
  # shellcheck disable=SC2046
  /usr/bin/time -f '%e %U %S' -o "$tmp/time" "$3/simulate" $(args "$1") --summary --stats \
    --quiet -o "$tmp/sum.tsv" 2> "$tmp/err"
  # solver CPU, simulated s, steps, unknowns
  s=$(sed -n 's/.* \([0-9.]*\) s simulated in \([0-9.]*\) s CPU; \([0-9]*\) steps of [0-9.e-]* s, \([0-9]*\) unknowns.*/\2 \1 \3 \4/p' "$tmp/err")
  [ -n "$s" ] || { echo "bench_seeds.sh: no --stats line from $3/simulate: $(cat "$tmp/err")" >&2; exit 1; }
  w=$(awk '{ print $1, $2 + $3 }' "$tmp/time")
  ref="$tmp/$1.summary"
  if [ ! -f "$ref" ]; then
    cp "$tmp/sum.tsv" "$ref"
  fi
  # the largest relative difference of its --summary from the first run's, and where
  # (the k-th line that is not a comment: the parameter comments may differ in number)
  awk -F'\t' 'FNR == 1 { f++; k = 0 } /^#/ { next } { k++ } f == 1 { for (i = 1; i <= NF; i++) a[k, i] = $i; next }
    k == 1 { for (i = 1; i <= NF; i++) name[i] = $i; next }
    { for (i = 1; i <= NF; i++) { x = a[k, i] + 0; y = $i + 0; d = x - y; d = d < 0 ? -d : d
        m = x < 0 ? -x : x; r = m > 0 ? d / m : (d > 0 ? 1 : 0)
        if (r > w) { w = r; wn = name[i] } } }
    END { printf "%.3g %s\n", w, wn == "" ? "-" : wn }' "$ref" "$tmp/sum.tsv" > "$tmp/diff"
  read -r rel where < "$tmp/diff"
  echo "$s $w $load $rel $where" >> "$tmp/$1.$2"
  if awk -v r="$rel" 'BEGIN { exit !(r > 1e-8) }'; then
    echo "bench_seeds.sh: seed $1, $3/simulate: --summary differs from the first run's by $rel ($where), more than rounding" >&2
  fi
}
i=0
while [ $i -lt "$RUNS" ]; do
  for c in $CASES; do
    [ -z "$OLD" ] || run "$c" old "$OLD"
    run "$c" new "$BINDIR"
  done
  i=$((i + 1))
done
med() { sort -n | awk '{ v[NR] = $1 } END { print v[int((NR + 1) / 2)] }'; }
field() { cut -d' ' -f"$2" "$1"; }
[ -z "${BENCH_SEEDS_OUT:-}" ] ||
  printf 'case\tbuild\truns\tsolver_cpu_s\tsolver_cpu_min_s\tsolver_cpu_max_s\tprocess_cpu_s\twall_s\tsimulated_s\tsteps\tunknowns\tms_per_step\tcpu_over_simulated\tload_min\tload_max\tsummary_rel_diff\n' > "$BENCH_SEEDS_OUT"
for c in $CASES; do
  for b in old new; do
    f="$tmp/$c.$b"
    [ -f "$f" ] || continue
    cpu=$(field "$f" 1 | med)
    sim=$(field "$f" 2 | head -n 1)
    steps=$(field "$f" 3 | head -n 1)
    unk=$(field "$f" 4 | head -n 1)
    wall=$(field "$f" 5 | med)
    proc=$(field "$f" 6 | med)
    name="seed $c simulate"
    [ "$b" = new ] || name="seed $c simulate (OLD_BINDIR)"
    printf '%-40s %12s %6s %5s\n' "$name, solver CPU" "$cpu" s "$RUNS"
    printf '%-40s %12s %6s %5s\n' "$name, process CPU" "$proc" s "$RUNS"
    printf '%-40s %12s %6s %5s\n' "$name, wall" "$wall" s "$RUNS"
    printf '%-40s %12s %6s %5s\n' "$name, simulated time" "$sim" s "$RUNS"
    [ -z "${BENCH_SEEDS_OUT:-}" ] ||
      awk -v c="$c" -v b="$b" -v n="$RUNS" -v cpu="$cpu" -v proc="$proc" -v wall="$wall" \
          -v sim="$sim" -v steps="$steps" -v unk="$unk" '
        { lo = NR == 1 || $1 < lo ? $1 : lo; hi = NR == 1 || $1 > hi ? $1 : hi
          l0 = NR == 1 || $7 < l0 ? $7 : l0; l1 = NR == 1 || $7 > l1 ? $7 : l1
          rd = $8 + 0 > rd ? $8 + 0 : rd }
        END { printf "%s\t%s\t%d\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%.3f\t%.2f\t%s\t%s\t%.3g\n", c, b, n,
          cpu, lo, hi, proc, wall, sim, steps, unk, 1e3 * cpu / steps, cpu / sim, l0, l1, rd }' "$f" >> "$BENCH_SEEDS_OUT"
  done
done
