#!/bin/sh
# simulate with structure.coupling = contact for a train (src/prog/cli_ttc.c, ld_ttc's
# trains): the columns (every car's as simulate writes a train on rigid track, the
# connections, then every car's body<j>_az and the probe, as the seed mode's train), uncoupled
# cars through the program (car 2 of a train without couplers is the one-car run from car 2's
# place), --summary and --stats for a train.
. tests/cli_lib.sh
D=$BINDIR/simulate
B=data/tracks/ballasted-zhai2004.ini

# ---- columns ----------------------------------------------------------------------------------
short="-p $B -s structure.coupling=contact -s structure.length=36 -s run.speed_kmh=160 -s run.duration=0.2 -s train.cars=2"
run $D $short -o $T/c.tsv
$D -s train.cars=2 -s run.duration=0.01 -o $T/r.tsv 2> /dev/null
grep -v '^#' $T/r.tsv | head -1 | tr '\t' '\n' > $T/rcols
grep -v '^#' $T/c.tsv | head -1 | tr '\t' '\n' > $T/ccols
nr=$(wc -l < $T/rcols)
if [ $rc -eq 0 ] && [ "$nr" -gt 170 ] && head -n "$nr" $T/ccols | cmp -s - $T/rcols &&
   [ "$(sed -n "$((nr + 1)),\$p" $T/ccols | head -5 | tr '\n' ' ')" = "body1_az body2_az car2_body1_az car2_body2_az probe_rail_vR " ] &&
   [ "$(wc -l < $T/ccols)" -eq $((nr + 4 + 20)) ]; then
  ok "contact coupling, 2 cars: the rigid-track train's $nr columns in its order, then each car's body<j>_az and the 20 probe columns"
else
  notok "contact coupling train columns (status $rc, $(head -c 300 $T/err))"
fi
grep -q '^# coupled train-track (structure.coupling contact): 2 cars, ' $T/c.tsv &&
  grep -q '^# car 2: leading axle 25.0000 m behind car 1' $T/c.tsv &&
  ok "the comment lines name the cars and car 2's offset" || notok "comment lines: $(grep '^# c' $T/c.tsv)"

# ---- uncoupled cars: no couplers, cars 60 m long (41 m of track between them), onto a 4 mm
# lateral sine from s = 5 m; car 2 (from x = 3 m) against the one-car run from x = 3 m, row by
# row (same t, same path positions): wheelset displacements and wheel loads within 1e-4 of
# their ranges (the cars still share the track; test_tt_contact's train_uncoupled: 4e-6)
U="-p $B -s structure.coupling=contact -s structure.length=108 -s run.speed_kmh=160 -s run.duration=0.3
   -s irregularity.type=sine -s irregularity.frequency_hz=5 -s irregularity.amplitude_pp=0.004
   -s irregularity.start=5 -s irregularity.ramp_length=2 -s output.rate_hz=1000"
if $D $U -s train.cars=2 -s car.length=60 -s coupler.kx=0 -s coupler.ky=0 -s coupler.kz=0 \
     -s structure.start=63 -o $T/u2.tsv 2> $T/err &&
   $D $U -s structure.start=3 -o $T/u1.tsv 2>> $T/err; then
  awk -F'\t' 'FNR == 1 { f++; h = 0; r = 0 } /^#/ { next } !h++ { for (i = 1; i <= NF; i++) k[$i] = i; next }
    { r++; if (f == 1) { y[r] = $k["car2_ws1_y"]; q[r] = $k["car2_Q1L"]; next }
      dy = $k["ws1_y"] - y[r]; dq = $k["Q1L"] - q[r]; dy = dy < 0 ? -dy : dy; dq = dq < 0 ? -dq : dq
      if (dy > ey) ey = dy; if (dq > eq) eq = dq
      a = $k["ws1_y"]; a = a < 0 ? -a : a; if (a > ym) ym = a
      if (q0 == "") q0 = $k["Q1L"]; a = $k["Q1L"] - q0; a = a < 0 ? -a : a; if (a > qm) qm = a; n++ }
    END { printf "# uncoupled: %d rows, |dy| %.3g of %.3g m, |dQ| %.3g of %.4g N\n", n, ey, ym, eq, qm
          exit !(n > 250 && ym > 1e-4 && qm > 100 && ey < 1e-4 * ym && eq < 1e-4 * qm) }' $T/u2.tsv $T/u1.tsv &&
    ok "uncoupled cars: car 2 is the one-car run from its place within 1e-4 of the response" ||
    notok "uncoupled cars"
else
  notok "uncoupled runs: $(head -c 300 $T/err)"
fi

# ---- --summary and --stats ------------------------------------------------------------------
run $D $short --summary --stats
if flex_summary_ok '$6 > 40 && $6 < 80' '^simulate: contact coupling, 2 cars, 0.200 s simulated in .* CPU.*exchange steps.*RHS evaluations'; then
  ok "--summary of a train: the seeds' Table-1 columns, finite; --stats names the cars"
else
  notok "--summary / --stats of a train ($rc, $(grep -v '^#' $T/out | tail -1), $(head -c 300 $T/err))"
fi
