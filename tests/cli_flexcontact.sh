#!/bin/sh
# simulate with structure.coupling = contact (src/prog/cli_ttc.c): one car with the
# toolkit's nonlinear wheel-rail contact on the flexible track.  Through the program:
# the columns (the rigid-track run's, then body<j>_az and the probe), the rigid limit (a
# track 1e4 times stiffer reproduces simulate on rigid track), the curve's lateral
# momentum balance in flange contact, the vertical irregularity, --summary, and the input
# it rejects / the failure it reports.
. tests/cli_lib.sh
D=$BINDIR/simulate
B=data/tracks/ballasted-zhai2004.ini
# col FILE NAME: the column NAME of a table
col() { awk -F'\t' -v n="$2" '/^#/ { next } !h++ { for (i = 1; i <= NF; i++) if ($i == n) c = i; next } { print $c }' "$1"; }

# ---- columns: the rigid-track run's for the car, then body1_az, body2_az, the probe ---------
short="-p $B -s structure.coupling=contact -s structure.length=36 -s run.speed_kmh=160 -s run.duration=0.3"
run $D $short -o $T/c.tsv
$D -s run.duration=0.01 -o $T/r.tsv 2> /dev/null
grep -v '^#' $T/r.tsv | head -1 | tr '\t' '\n' > $T/rcols
grep -v '^#' $T/c.tsv | head -1 | tr '\t' '\n' > $T/ccols
nr=$(wc -l < $T/rcols)
if [ $rc -eq 0 ] && head -n "$nr" $T/ccols | cmp -s - $T/rcols &&
   [ "$(sed -n "$((nr + 1)),\$p" $T/ccols | tr '\n' ' ')" = "body1_az body2_az probe_rail_vR probe_rail_vL probe_rail_wR probe_rail_wL probe_rail_avR probe_rail_avL probe_rail_awR probe_rail_awL probe_sup_vR probe_sup_vL probe_sup_wR probe_sup_wL probe_sup_avR probe_sup_avL probe_sup_awR probe_sup_awL probe_pad_vR probe_pad_vL probe_pad_wR probe_pad_wL " ]; then
  ok "contact coupling: the rigid-track run's $nr columns in its order, then body1_az, body2_az and the 20 probe columns"
else
  notok "contact coupling columns (status $rc, $(head -c 300 $T/err))"
fi
grep -q '^# coupled train-track (structure.coupling contact): 1 car, .* leading axle from x = -3.0000 m' $T/c.tsv &&
  ok "the comment line names the coupling and the start (default: 3 m before the structure)" ||
  notok "comment line: $(grep '^# coupled' $T/c.tsv)"

# ---- rigid limit: structure x 1e4 (rail bending and torsion, pads, ballast) against rigid
# track with its massless rail springs x 100, both at tolerance 1e-8, over 0.5 s onto a 5 Hz
# lateral sine (tests/test_tt_contact.c's rigid_limit, through the programs).  Compared at
# equal positions s (the contact run starts at s = 22 m, the rigid one at s = 0: both are
# centred straight running until the sine starts at 22.5 m).  Like for like (primary.cz = 0,
# wheelset.roll_inertia = 1 % of the yaw inertia: the contact mode's wheelset bounce and roll
# dynamics, which the rigid-track model has not): wheel loads within 0.5 % of Q0, wheelset
# lateral displacements within 1 %; the full contact mode: lateral within 1 % (its wheel
# loads differ by the roll inertia's share, printed).
SINE="-s run.speed_kmh=100 -s irregularity.type=sine -s irregularity.frequency_hz=5 -s irregularity.amplitude_pp=0.006
  -s irregularity.start=22.5 -s irregularity.ramp_length=2 -s track.rail_ky=4e9 -s integrator.rtol=1e-8
  -s integrator.atol=1e-11 -s output.rate_hz=1000"
STIFF="-s structure.type=ballasted -s structure.length=48 -s structure.coupling=contact -s structure.start=22
  -s run.duration=0.5 -p data/tracks/ballasted-stiffened-1e4.ini"
# compare FLEX RIGID: n, max |dQ| / Q0, max |dy| / max |y|, max |Q - Q0|
compare() {
  awk -F'\t' 'FNR == 1 { f++; h = 0 } /^#/ { next } !h++ { for (i = 1; i <= NF; i++) k[$i] = i; next }
    { key = sprintf("%.4f", $k["s"]) }
    f == 1 { for (a = 1; a <= 4; a++) { y[key, a] = $k["ws" a "_y"]; for (w = 0; w < 2; w++) q[key, a, w] = $k["Q" a (w ? "R" : "L")] }; next }
    (key, 1) in y { n++; if (Q0 == "") Q0 = $k["Q1L"]
      for (a = 1; a <= 4; a++) { d = $k["ws" a "_y"] - y[key, a]; d = d < 0 ? -d : d; if (d > dy) dy = d
        v = $k["ws" a "_y"]; v = v < 0 ? -v : v; if (v > ym) ym = v
        for (w = 0; w < 2; w++) { d = $k["Q" a (w ? "R" : "L")] - q[key, a, w]; d = d < 0 ? -d : d; if (d > dq) dq = d
          d = $k["Q" a (w ? "R" : "L")] - Q0; d = d < 0 ? -d : d; if (d > qr) qr = d } } }
    END { printf "%d %.6g %.6g %.6g\n", n, dq / Q0, dy / ym, qr }' "$1" "$2"
}
# shellcheck disable=SC2086
for like in full "like"; do
  extra=""; [ $like = like ] && extra="-s primary.cz=0 -s wheelset.roll_inertia=12"
  if $D $SINE $STIFF $extra -o $T/flex.tsv 2> $T/err && $D $SINE $extra -s run.duration=1.292 -o $T/rig.tsv 2>> $T/err; then
    set -- $(compare $T/flex.tsv $T/rig.tsv)
    echo "# rigid limit ($like): $1 samples compared, max |dQ| $2 of Q0, max |dy| $3 of the largest |y| (Q varies by $4 N)"
    if [ $like = like ]; then
      awk -v n=$1 -v q=$2 -v y=$3 -v r=$4 'BEGIN { exit !(n == 501 && q < 0.005 && y < 0.01 && r > 300) }' &&
        ok "rigid limit, like for like: wheel loads within 0.5 % of Q0 ($2), wheelset lateral within 1 % ($3)" ||
        notok "rigid limit, like for like: n $1, dQ/Q0 $2, dy $3, Q range $4 N"
    else
      awk -v n=$1 -v y=$3 'BEGIN { exit !(n == 501 && y < 0.01) }' &&
        ok "rigid limit, full contact mode: wheelset lateral within 1 % ($3; wheel loads $2 of Q0)" ||
        notok "rigid limit, full contact mode: n $1, dy $3"
    fi
  else
    notok "rigid limit ($like) runs: $(head -c 300 $T/err)"
  fi
done

# ---- the curve (analyses/contact-r1500.ini: R 1500 m at 200 km/h, no cant, flange contact):
# the car's lateral momentum balance, sum of the wheelsets' H against M V^2 kappa plus the
# bodies' momentum change (scripts/contact_balance.awk), from t = 0.15 s (settled from the
# rigid-track steady state) to the end.  Measured: residual 0.014-0.025 % of M V^2 kappa at
# 1-20 kHz sampling, where the momentum term is 0.9-1 % (the car body still drifts outward
# onto the flexible rails); the bound 0.1 % holds the neglected terms (the track frame's
# kappa^2 V^2 y and yaw cosines, below 1e-5 here, and the rates' central differences) with
# a margin and fails at a tenth of the momentum term.  Flange contact: wheelset 1 beyond the
# flange gap with an outer Y above 10 kN (test_tt_contact's flange_curve).
C="-p $B -p analyses/contact-r1500.ini -s output.rate_hz=1000"
if $D $C -o $T/curve.tsv 2> $T/err; then
  pp=$($D $C --print-params)
  key() { printf '%s\n' "$pp" | awk -v k="$1" '$1 == k { print $3; exit }'; }
  set -- $(awk -v mb="$(key body.mass)" -v mt="$(key bogie.mass)" -v mw="$(key wheelset.mass)" -v V=$(echo 200 | awk '{ print $1 / 3.6 }') \
    -v kap=$(echo 1500 | awk '{ print 1 / $1 }') -v phi=0 -v t1=0.15 -v t2=0.66 -v dt=0.01 -f scripts/contact_balance.awk $T/curve.tsv)
  echo "# curve balance: mean sum H $1 N, M V^2 kappa $2 N, momentum change $3 N, residual $4 (without momentum $5)"
  awk -v r=$4 -v f=$2 'BEGIN { exit !(r < 0.001 && r > -0.001 && f > 8e4) }' &&
    ok "curve in flange contact on the flexible rails: lateral momentum balance within 0.1 % ($4)" ||
    notok "curve balance residual $4 (mean sum H $1, M V^2 kappa $2, momentum $3)"
  gap=$(sed -n 's/^# coupled.*flange gap \([0-9.e+-]*\) m.*/\1/p' $T/curve.tsv)
  awk -F'\t' -v g="$gap" '/^#/ { next } !h++ { for (i = 1; i <= NF; i++) k[$i] = i; next }
    $1 >= 0.15 { n++; y += $k["ws1_y"]; Y += $k["Y1R"] } END { printf "# ws1 %.4g mm (gap %.4g mm), outer Y %.4g N\n", 1e3 * y / n, 1e3 * g, Y / n; exit !(n > 400 && -y / n > g && Y / n > 1e4) }' $T/curve.tsv &&
    ok "curve: wheelset 1 beyond its flange gap, outer wheel's lateral force above 10 kN" || notok "curve: not in flange contact"
else
  notok "curve run: $(head -c 300 $T/err)"
fi

# ---- vertical irregularity (virreg.*, from s = 2 m: on the structure and the ground before it):
# acts on the wheel loads; both rails alike on straight track leave the lateral motion at zero
V="$short -s virreg.type=sine -s virreg.frequency_hz=20 -s virreg.amplitude_pp=0.002 -s virreg.start=2 -s virreg.ramp_length=1"
if $D $V -o $T/v.tsv 2> $T/err; then
  awk -F'\t' 'FNR == 1 { f++; h = 0 } /^#/ { next } !h++ { for (i = 1; i <= NF; i++) k[$i] = i; next }
    { q = $k["Q1L"]; if (f == 1) { if (q0 == "") q0 = q; d = q - q0; d = d < 0 ? -d : d; if (d > dv) dv = d
        y = $k["ws1_y"]; y = y < 0 ? -y : y; if (y > ym) ym = y }
      else { if (p0 == "") p0 = q; d = q - p0; d = d < 0 ? -d : d; if (d > dn) dn = d } }
    END { printf "# virreg: wheel load varies by %.4g N (without it %.4g N), |ws1_y| <= %.3g m\n", dv, dn, ym; exit !(dv > 10 * dn && dv > 5e3 && ym < 1e-12) }' $T/v.tsv $T/c.tsv &&
    ok "vertical irregularity moves the wheel loads (10 times their variation without it), lateral stays 0" ||
    notok "vertical irregularity"
else
  notok "virreg run: $(head -c 300 $T/err)"
fi

# ---- --summary and --stats ----------------------------------------------------------------
run $D $short --summary --stats
if flex_summary_ok '$5 > 2 && $6 > 40 && $6 < 80' '^simulate: contact coupling, 1 car, 0.300 s simulated in .* CPU.*exchange steps.*RHS evaluations'; then
  ok "--summary: the seeds' Table-1 columns, finite; --stats: CPU, steps, RHS evaluations"
else
  notok "--summary / --stats ($rc, $(grep -v '^#' $T/out | tail -1), $(head -c 300 $T/err))"
fi

# ---- bad input (exit 2, one line, no output file) and a numerical failure (exit 3) ---------
expect_rejected "a start beyond the structure with run.duration 0 (nothing to run)" "structure.start" \
  $D $short -s run.duration=0 -s structure.start=60
expect_rejected "a probe beyond the structure" "structure.probe_x" $D $short -s structure.probe_x=40
rm -f $T/out.tsv
$D $short -s run.duration=0.4 -s structure.length=48 -s irregularity.type=sine -s irregularity.amplitude_pp=0.08 \
  -s irregularity.frequency_hz=3 -s irregularity.start=2 -o $T/out.tsv > /dev/null 2> $T/err; rc=$?
[ $rc -eq 3 ] && [ ! -e $T/out.tsv ] && grep -q "simulate: contact mode: vehicle step to t = .* flange climbed" $T/err &&
  ok "derailment (80 mm sine): exit 3 naming the time, no output file" || notok "derailment: status $rc, $(tail -n 1 $T/err)"
