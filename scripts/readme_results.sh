#!/bin/sh
# Rewrites the README's result tables (between <!-- results:NAME:begin -->
# and <!-- results:NAME:end -->) from the figure pipeline's outputs, as
# scripts/readme_params.sh does the parameter reference, so no number in them
# is typed.  Usage: sh scripts/readme_results.sh DIR [--check] [NAME...]
# DIR holds the pipeline's files (build/fig): carbody_bands.txt (bands),
# comfort_summary.tsv (comfort), steady_<case>.tsv (steady), sweep_<case>.tsv
# (sweep), flexsweep_{ballasted,slab,stiff}.tsv with
# sweep_case3-straight.tsv (flexsweep), train5_table.md (train5: scripts/train5_table.sh's table),
# train_yawdamp.tsv (yawdamp), design_optimum.tsv and design_cscan.tsv (design), seeds_comparison.tsv and
# seeds_explain.tsv (seeds, seednotes: issue #16, through scripts/seeds_readme.sh),
# contact_table.md (contact: scripts/contact_table.sh's table, issue #16).
# The table before and after issue #11's fixes (fixes) is scripts/fix_table.sh's
# from data/results/fixes_*.tsv (scripts/fix_numbers.sh's rows).  The seed cases'
# timing (benchseeds) is data/results/bench_seeds.tsv, scripts/bench_seeds.sh's
# medians (BENCH_SEEDS_OUT, OLD_BINDIR: before and after, alternated).
# --check compares instead of writing; NAMEs pick tables (default all).
set -eu
dir=$1; shift
check=0
[ "${1:-}" = --check ] && { check=1; shift; }
names=${*:-bands comfort steady sweep flexsweep train5 yawdamp design seeds seednotes contact fixes benchseeds}
cases="case1-r2000 case2-r5000 case3-straight"
label() { case $1 in case1-r2000) echo "1: R 2000 m" ;; case2-r5000) echo "2: R 5000 m" ;; *) echo "3: straight" ;; esac; }
# col FILE NAME: the column NAME of a TSV table (comments skipped)
col() { awk -F'\t' -v n="$2" '/^#/ { next } !h++ { for (i = 1; i <= NF; i++) if ($i == n) k = i; next } { print $k }' "$1"; }

table_bands() {
  echo "| case | below 0.5 Hz | 0.5–2 Hz | 2–10 Hz |"
  echo "|---|---|---|---|"
  awk '$1 == "#" && ($2 == "R2000" || $2 == "R5000" || $2 == "straight") {
    l = $2 == "R2000" ? "1: R 2000 m" : $2 == "R5000" ? "2: R 5000 m" : "3: straight"
    printf "| %s | %.3g | %.3g | %.3g |\n", l, $3, $4, $5 }' "$dir/carbody_bands.txt"
}
table_comfort() {
  echo "| case | Sperling Wz (lateral) | a_wd rms, m/s² | a_Y95, m/s² | N_MV (y only) | max Cc_y, m/s² | 5 s blocks |"
  echo "|---|---|---|---|---|---|---|"
  awk -F'\t' '/^#/ { next } !h++ { for (i = 1; i <= NF; i++) k[$i] = i; next }
    { l = $1 == "case1-r2000" ? "1: R 2000 m" : $1 == "case2-r5000" ? "2: R 5000 m" : "3: straight"
      printf "| %s | %.2f | %.3g | %.3g | %.2f | %.3g | %d |\n", l, $k["wz_lateral"], $k["awd_rms"],
        $k["ay_p95"], $k["nmv"], $k["ccy_max"], $k["n_blocks"] }' "$dir/comfort_summary.tsv"
}
table_steady() {
  echo "| wheelset | R 2000 m / 200 mm | R 5000 m / 12.5 mm | straight |"
  echo "|---|---|---|---|"
  for c in $cases; do col "$dir/steady_$c.tsv" y_norm > "$tmp/$c"; done
  # outward positive: the curves are left-hand, outward is y < 0
  paste "$tmp/case1-r2000" "$tmp/case2-r5000" "$tmp/case3-straight" |
    awk -F'\t' '{ printf "| %d | %.3f | %.3f | %.3f |\n", NR, -$1 + 0, -$2 + 0, -$3 + 0 }' | sed 's/-0\.000/0.000/g'
}
table_sweep() {
  echo "| f (Hz) | Case 1, R 2000 m | Case 2, R 5000 m | Case 3, straight |"
  echo "|---|---|---|---|"
  for c in $cases; do
    awk -F'\t' '/^#/ { next } !h++ { for (i = 1; i <= NF; i++) k[$i] = i; next }
      $1 == 0.4 || $1 == 1 || $1 == 2 || $1 == 4 || $1 == 8 { print $k["ws1_ratio"] }' "$dir/sweep_$c.tsv" > "$tmp/$c"
  done
  printf '0.4\n1\n2\n4\n8\n' > "$tmp/f"
  paste "$tmp/f" "$tmp/case1-r2000" "$tmp/case2-r5000" "$tmp/case3-straight" |
    awk -F'\t' '{ printf "| %s | %.4g | %.4g | %.4g |\n", $1, $2, $3, $4 }'
}
# Case 3 on rigid, ballasted and slab track (issue #16), and on the stiffened
# ballasted track in the contact mode (its rigid limit): ws1 and front
# car-body transmissibility at the flexible sweeps' frequencies, and each
# sweep's window and simulated time (its table's comments).
table_flexsweep() {
  echo "| f (Hz) | ws1 rigid | ws1 stiffened | ws1 ballasted | ws1 slab | body1 rigid (s⁻²) | body1 stiffened | body1 ballasted | body1 slab |"
  echo "|---|---|---|---|---|---|---|---|---|"
  col "$dir/flexsweep_ballasted.tsv" freq_hz > "$tmp/f"
  for t in stiff ballasted slab; do
    col "$dir/flexsweep_$t.tsv" ws1_ratio > "$tmp/w_$t"
    col "$dir/flexsweep_$t.tsv" body1_acc_ratio > "$tmp/b_$t"
  done
  # the rigid sweep's rows at the same frequencies
  awk -F'\t' 'NR == FNR { f[$1 + 0] = 1; next } /^#/ { next } !h++ { for (i = 1; i <= NF; i++) k[$i] = i; next }
    ($1 + 0) in f { print $k["ws1_ratio"] "\t" $k["body1_acc_ratio"] }' "$tmp/f" "$dir/sweep_case3-straight.tsv" > "$tmp/r"
  paste "$tmp/f" "$tmp/r" "$tmp/w_stiff" "$tmp/w_ballasted" "$tmp/w_slab" "$tmp/b_stiff" "$tmp/b_ballasted" "$tmp/b_slab" |
    awk -F'\t' '{ printf "| %s | %.4g | %.4g | %.4g | %.4g | %.4g | %.4g | %.4g | %.4g |\n", $1, $2, $4, $5, $6, $3, $7, $8, $9 }'
  echo
  for t in stiff ballasted slab; do
    awk -v t="$t" '/^# structure.type / { sub(/^# structure.type [a-z]*, coupling contact: /, ""); w = $0 }
      /^# simulated / { sub(/^# /, ""); n = $0 }
      END { printf "%s: %s; %s.  \n", t == "stiff" ? "stiffened" : t, w, n }' "$dir/flexsweep_$t.tsv"
  done
}
table_train5() { cat "$dir/train5_table.md"; }
# the train's body-yaw mode against the inter-car yaw damper (train_yawdamp.tsv)
table_yawdamp() {
  awk -F'\t' '!h++ { next } { c[NR] = $1; z[NR] = $3; f[NR] = $2; n = NR }
    END { l1 = "| `intercar.cyaw` (N s/m per side) |"; l2 = "|---|"; l3 = "| damping ratio |"; l4 = "| frequency (Hz) |"
      for (i = 2; i <= n; i++) { l1 = l1 " " c[i] " |"; l2 = l2 "---|"; l3 = l3 sprintf(" %.4f |", z[i]); l4 = l4 sprintf(" %.3f |", f[i]) }
      print l1; print l2; print l3; print l4 }' "$dir/train_yawdamp.tsv"
}
table_design() {
  echo "| | yaw_damper.c (N s/m) | secondary.ky (N/m) | N_MV | v_crit (km/h) | cases | search |"
  echo "|---|---|---|---|---|---|---|"
  awk -F'\t' '/^#/ { next } !h++ { for (i = 1; i <= NF; i++) k[$i] = i; next }
    { w = $1 == "default" ? "default vehicle" : $1 == "grid_best" ? "best case of the grid" : \
          $1 == "nm_default" ? "Nelder–Mead from the default vehicle" : \
          $1 == "nm_grid_best" ? "Nelder–Mead from the best grid case" : $1 == "optimum" ? "**optimum**" : $1
      printf "| %s | %.4g | %.4g | %.4f | %.0f | %s | %s |\n", w, $k["yaw_damper.c"], $k["secondary.ky"], $k["nmv"],
        $k["critical_speed_kmh"], $k["evaluations"], $k["stop"] }' "$dir/design_optimum.tsv"
  # the line along yaw_damper.c through the optimum, beyond the bounds
  ky=$(awk -F'\t' '$1 == "optimum" { print $3 }' "$dir/design_optimum.tsv")
  awk -F'\t' -v ky="$ky" '/^#/ { next } !h++ { for (i = 1; i <= NF; i++) k[$i] = i; next } $k["status"] == "ok" {
      n++; x = $k["yaw_damper.c"] + 0; if (lo == "" || x < lo) lo = x; if (hi == "" || x > hi) hi = x
      if (b == "" || $k["nmv"] < b) { b = $k["nmv"]; c = $k["yaw_damper.c"]; v = $k["critical_speed_kmh"] }
      if (vm == "" || $k["critical_speed_kmh"] < vm) { vm = $k["critical_speed_kmh"]; cm = $k["yaw_damper.c"]; nm = $k["nmv"] } }
    END { printf "| smallest N_MV of %d cases along yaw_damper.c = %g–%g at the optimum'"'"'s secondary.ky | %.4g | %.4g | %.4f | %.0f | %d | grid |\n", n, lo, hi, c, ky, b, v, n
          printf "| lowest v_crit along that line | %.4g | %.4g | %.4f | %.0f | %d | grid |\n", cm, ky, nm, vm, n }' "$dir/design_cscan.tsv"
}
table_seeds() { sh scripts/seeds_readme.sh table "$dir"; }
table_seednotes() { sh scripts/seeds_readme.sh notes "$dir"; }
table_contact() { cat "$dir/contact_table.md"; }
table_fixes() { sh scripts/fix_table.sh; }
# the seed cases' CPU time before and after the last solver change (bench_seeds.tsv)
table_benchseeds() {
  echo "| case | solver | solver CPU: median (range) | runs | a step | CPU / simulated time | process CPU | wall | load average | \`--summary\` against the first run before |"
  echo "|---|---|---|---|---|---|---|---|---|---|"
  awk -F'\t' '/^#/ { next } !h++ { for (i = 1; i <= NF; i++) k[$i] = i; next }
    { c = $k["case"]; b = $k["build"]; t = $k["solver_cpu_s"]
      if (b == "old") o[c] = t; else w[c] = t
      if (!(c in seen)) { seen[c] = 1; order[++nc] = c }
      printf "| seed %s | %s | %.1f s (%.1f–%.1f) | %d | %.3f ms | %.2f× | %.1f s | %.1f s | %s–%s | %s |\n", c,
        b == "old" ? "before" : "now", t, $k["solver_cpu_min_s"], $k["solver_cpu_max_s"], $k["runs"],
        $k["ms_per_step"], $k["cpu_over_simulated"], $k["process_cpu_s"], $k["wall_s"],
        $k["load_min"], $k["load_max"], $k["summary_rel_diff"] == 0 ? "equal" : "within " $k["summary_rel_diff"] }
    END { for (i = 1; i <= nc; i++) { c = order[i]
            if ((c in o) && (c in w))
              printf "| seed %s | before / now | %.2f× (medians) | | | | | | | |\n", c, o[c] / w[c] } }' \
    data/results/bench_seeds.tsv
}

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cp README.md "$tmp/readme"
for n in $names; do
  "table_$n" > "$tmp/table"
  awk -v t="$tmp/table" -v b="<!-- results:$n:begin -->" -v e="<!-- results:$n:end -->" '
    $0 == b { print; while ((getline l < t) > 0) print l; skip = 1; found = 1; next }
    $0 == e { skip = 0 }
    !skip { print }
    END { if (!found) { print "no marker " b > "/dev/stderr"; exit 1 } }' "$tmp/readme" > "$tmp/new"
  mv "$tmp/new" "$tmp/readme"
done
if [ "$check" = 1 ]; then
  if ! cmp -s README.md "$tmp/readme"; then
    echo "README.md result tables ($names) differ from $dir (run 'make readme' after 'make figures'):"
    diff README.md "$tmp/readme" | head -n 20
    exit 1
  fi
else
  cp "$tmp/readme" README.md
fi
