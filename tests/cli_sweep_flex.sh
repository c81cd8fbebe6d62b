#!/bin/sh
# bin/sweep on a flexible structure (structure.coupling = contact, a moving
# track window): the rigid limit against the rigid-track sweep, the header,
# and the set-ups it refuses.
. tests/cli_lib.sh
B=$BINDIR
body() { grep -v '^#' "$1"; }
# verdict NAME: passes when the last command succeeded
verdict() { if [ $? -eq 0 ]; then ok "$1"; else notok "$1"; fi; }

# The track 1e4 times stiffer (tests/test_tt_contact.c's rigid_case keys; the
# rigid model's massless rail springs 100 times stiffer, its tolerances
# tightened); short measurements (settling 0.5 s, windows of 0.3 s).
STIFF="-s track.rail_ky=4e9 -s integrator.rtol=1e-8 -s integrator.atol=1e-11
  -p data/tracks/ballasted-stiffened-1e4.ini -s sweep.settle_s=0.5 -s sweep.window_s=0.3"
FLEX="-s structure.type=ballasted -s structure.coupling=contact"

# compare A B COLS TOL: every row's columns COLS (comma list) of A within the
# relative TOL of B's, ws1_phase_deg within 1 degree; prints the largest.
compare() {
  body "$1" > "$T/c1"; body "$2" > "$T/c2"
  paste "$T/c1" "$T/c2" | awk -F'\t' -v cols="$3" -v tol="$4" '
    NR==1 { n = NF / 2; for (i = 1; i <= n; i++) c[$i] = i; next }
    { m = split(cols, k, ",")
      for (j = 1; j <= m; j++) { i = c[k[j]]; a = $i; b = $(i + n)
        e = k[j] == "ws1_phase_deg" ? (a - b) / 100 : a / b - 1; if (e < 0) e = -e
        if (e > w[k[j]]) w[k[j]] = e
        if (k[j] == "ws1_phase_deg" ? e > 0.01 : e > tol) bad = 1 }
      if ($(c["converged"]) != 1 || $(c["converged"] + n) != 1) bad = 1 }
    END { for (j in w) printf "# %s: largest relative difference %.3g%s\n", j, w[j],
            j == "ws1_phase_deg" ? " (x 100 deg)" : ""; exit bad }'
}

WS=ws1_ratio,ws2_ratio,ws3_ratio,ws4_ratio,ws1_gain,ws1_phase_deg
ACC=bogie1_acc_ratio,bogie2_acc_ratio,body1_acc_ratio,body2_acc_ratio
# shellcheck disable=SC2086
OMP_NUM_THREADS=2 "$B/sweep" -p analyses/case3-straight.ini $STIFF $FLEX --freqs 2,5 -o "$T/f.tsv"
verdict "sweep on a ballasted structure with the contact coupling exits 0"
# shellcheck disable=SC2086
"$B/sweep" -p analyses/case3-straight.ini $STIFF --freqs 2,5 -o "$T/r.tsv"
check "the header names the moving window" \
  grep -q '^# structure.type ballasted, coupling contact: a moving window of 60 m' "$T/f.tsv"
[ "$(body "$T/f.tsv" | head -1)" = "$(body "$T/r.tsv" | head -1)" ]
verdict "the same columns as on rigid track"
compare "$T/f.tsv" "$T/r.tsv" "$WS" 0.01
verdict "rigid limit (2, 5 Hz, 230 km/h): wheelset transmissibility within 1 %, phase within 1 deg"
# The accelerations differ by more (measured 0.06-4 %): the contact mode's
# primary dampers carry the wheelsets' kinematic bounce and roll, which the
# rigid model leaves out; reported, not asserted.
compare "$T/f.tsv" "$T/r.tsv" "$ACC" 1
# Like for like at 5 Hz: without the primary dampers (primary.cz = 0 in both)
# every column agrees within 1 %.  (Not at 2 Hz: the run is longer, and
# without those dampers the contact mode's wheelset bounce and roll on the
# stiffened track grow; tests/test_tt_window.c says more.)
# shellcheck disable=SC2086
"$B/sweep" -p analyses/case3-straight.ini $STIFF $FLEX -s primary.cz=0 --freqs 5 -o "$T/fl.tsv"
# shellcheck disable=SC2086
"$B/sweep" -p analyses/case3-straight.ini $STIFF -s primary.cz=0 --freqs 5 -o "$T/rl.tsv"
compare "$T/fl.tsv" "$T/rl.tsv" "$WS,$ACC" 0.01
verdict "rigid limit like for like (5 Hz, primary.cz = 0): every transmissibility within 1 %"

# The table does not depend on the number of threads (each frequency its own
# structure, window and coupling).
tiny="-s structure.length=36 -s sweep.settle_s=0.2 -s sweep.window_s=0.2 -s sweep.max_windows=2"
# shellcheck disable=SC2086
OMP_NUM_THREADS=1 "$B/sweep" -p analyses/case3-straight.ini $FLEX $tiny --freqs 5,8 -o "$T/t1.tsv" 2>/dev/null
# shellcheck disable=SC2086
OMP_NUM_THREADS=2 "$B/sweep" -p analyses/case3-straight.ini $FLEX $tiny --freqs 5,8 -o "$T/t2.tsv" 2>/dev/null
[ "$(body "$T/t1.tsv")" = "$(body "$T/t2.tsv")" ] && [ "$(body "$T/t1.tsv" | wc -l)" -eq 3 ]
verdict "one thread and two give the same table"

# Refused set-ups: exit 2, one line naming the key, no output file.
# shellcheck disable=SC2086
expect_rejected "seed coupling on a structure" structure.coupling "$B/sweep" -s structure.type=ballasted --freqs 2
# shellcheck disable=SC2086
expect_rejected "a curve on a structure" track.radius "$B/sweep" $FLEX -s track.radius=2000 --freqs 2
# shellcheck disable=SC2086
expect_rejected "--model bogie on a structure" structure.type "$B/sweep" $FLEX --model bogie --freqs 2
# shellcheck disable=SC2086
expect_rejected "--linear on a structure" structure.type "$B/sweep" $FLEX --linear --freqs 2
# shellcheck disable=SC2086
expect_rejected "a window shorter than the car" structure.length "$B/sweep" $FLEX -s structure.length=18 --freqs 2
