#!/bin/sh
# simulate on a flexible track: the coupled train-track system's columns,
# the probe, --summary, and the input it rejects.
. tests/cli_lib.sh
D=$BINDIR/simulate
B=data/tracks/ballasted-zhai2004.ini
S=data/tracks/slab-crts1.ini
short="-s structure.length=30 -s run.duration=0.3 -s integrator.track_dt=4e-4 -s irregularity.type=none"

run $D -p $B $short
hdr=$(grep -v '^#' $T/out | head -1)
echo "$hdr" | tr '\t' '\n' > $T/cols
[ $rc -eq 0 ] && [ "$(head -1 $T/cols)" = t ] && grep -qx Q1L $T/cols && grep -qx dQQ4R $T/cols &&
  grep -qx body2_az $T/cols && grep -qx probe_rail_wR $T/cols && grep -qx probe_pad_wL $T/cols &&
  [ "$(wc -l < $T/cols)" -eq $((1 + 44 + 2 + 20)) ] && ok "ballasted: one car, 67 columns" ||
  notok "ballasted columns ($rc, $(head -c 300 $T/err))"
# the car's wheels carry its weight: Q near the static wheel load on every wheel
grep -v '^#' $T/out | awk -F'\t' 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
  { n++; for (k = 1; k <= 4; k++) for (w = 0; w < 2; w++) { q = $c["Q" k (w ? "R" : "L")]; if (q < 4e4 || q > 7e4) bad++ } }
  END { exit bad > 0 || n < 50 }' && ok "wheel loads near their static value" || notok "wheel loads"

# a two-car train on slab track: car2_ columns and the connection
run $D -p $S -s "train.cars=data/vehicles/xianfeng-motor.ini data/vehicles/xianfeng-trailer.ini" \
  -s run.speed_kmh=200 $short -s structure.length=40
grep -v '^#' $T/out | head -1 | tr '\t' '\n' > $T/cols
[ $rc -eq 0 ] && grep -qx car2_Q4R $T/cols && grep -qx conn1_Fz $T/cols && grep -qx car2_body1_az $T/cols &&
  ok "slab: two cars, car2_ and conn1_ columns" || notok "slab train ($rc, $(head -c 300 $T/err))"

run $D -p $B $short --summary
[ $rc -eq 0 ] && [ "$(grep -v '^#' $T/out | head -1 | cut -f1,5,7)" = "$(printf 'lat_rail_disp_mm\tlat_wr_force_kN\tderail_factor')" ] &&
  [ "$(grep -vc '^#' $T/out)" -eq 2 ] &&
  grep -v '^#' $T/out | awk -F'\t' 'NR == 2 { exit !($2 > 0.1 && $2 < 3 && $6 > 40 && $6 < 80) }' &&
  ok "--summary: one row, vertical rail displacement and wheel force plausible" ||
  notok "--summary ($rc, $(grep -v '^#' $T/out | tail -1))"

expect_rejected "rigid track: --summary rejected" "summary" $D --summary
expect_rejected "curved track rejected by the seed coupling, pointing to the contact coupling" \
  "no creep or flange forces.*structure.coupling = contact" $D -p $B $short -s track.radius=2000
expect_rejected "probe beyond the structure" "probe_x" $D -p $B $short -s structure.probe_x=40
