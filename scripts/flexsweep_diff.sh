#!/bin/sh
# The flexible-track sweeps of Case 3 (plots/flex_transmissibility.png): per
# frequency of the flexible sweeps, ws1_ratio and body1_acc_ratio on the
# ballasted and the slab track over those of the contact mode on the
# stiffened track (the track's own effect), and the stiffened track's over
# rigid track's (the contact mode's own physics), less 1, in per cent.
# Usage: sh scripts/flexsweep_diff.sh FIGDIR
set -eu
dir=$1
printf 'freq_hz\tws1_ballasted_pct\tws1_slab_pct\tws1_stiff_rigid_pct\tbody1_ballasted_pct\tbody1_slab_pct\tbody1_stiff_rigid_pct\n'
awk -F'\t' '
  FNR == 1 { file++ } /^#/ { next }
  !h[file]++ { for (i = 1; i <= NF; i++) k[file, $i] = i; next }
  { f = $1 + 0; w[file, f] = $k[file, "ws1_ratio"]; b[file, f] = $k[file, "body1_acc_ratio"]
    if (file == 2) order[++n] = f }
  END { for (j = 1; j <= n; j++) { f = order[j]
      printf "%s\t%.6g\t%.6g\t%.6g\t%.6g\t%.6g\t%.6g\n", f,
        100 * (w[2, f] / w[4, f] - 1), 100 * (w[3, f] / w[4, f] - 1), 100 * (w[4, f] / w[1, f] - 1),
        100 * (b[2, f] / b[4, f] - 1), 100 * (b[3, f] / b[4, f] - 1), 100 * (b[4, f] / b[1, f] - 1) } }' \
  "$dir/sweep_case3-straight.tsv" "$dir/flexsweep_ballasted.tsv" "$dir/flexsweep_slab.tsv" \
  "$dir/flexsweep_stiff.tsv"
