#!/bin/sh
# The README's table of analyses/contact-r1500.ini (README "Flange contact on the flexible
# track"): one car on the ballasted track with structure.coupling = contact, R 1500 m
# against straight, from the histories contact_r1500.tsv and contact_straight.tsv of
# scripts/contact.mk.  Means and extremes over t >= 0.15 s (after the car has settled from
# the rigid-track steady state onto the flexible rails: its wheelsets start seated with
# equal wheel loads, and the curve's load transfer takes about 0.1 s), and the
# car's lateral momentum balance (scripts/contact_balance.awk) over the same window.
# Usage: sh scripts/contact_table.sh BINDIR FIGDIR
set -eu
bin=$1 dir=$2
c=$dir/contact_r1500.tsv s=$dir/contact_straight.tsv
T1=0.15
# stats FILE (t >= T1): mean ws1_y, over the flange gap, mean Y1R, Y1L, Q1R, Q1L; max Y/Q of
# wheel 1R; most negative probe_rail_vR; largest |probe_pad_vR|
stats() {
  awk -F'\t' -v t1=$T1 '/^# coupled/ { if (match($0, /flange gap [0-9.e+-]+/)) g = substr($0, RSTART + 11, RLENGTH - 11) }
    /^#/ { next } !h++ { for (i = 1; i <= NF; i++) k[$i] = i; next }
    $1 >= t1 - 1e-9 { if ($k["YQ1R"] > yq) yq = $k["YQ1R"]; if ($k["probe_rail_vR"] < v) v = $k["probe_rail_vR"]
      f = $k["probe_pad_vR"]; if (f < 0) f = -f; if (f > pf) pf = f
      n++; y += $k["ws1_y"]; a += $k["Y1R"]; b += $k["Y1L"]; q += $k["Q1R"]; r += $k["Q1L"] }
    END { printf "%.4f %.3f %.2f %.2f %.2f %.2f %.3f %.3f %.2f\n", 1e3 * y / n, y / n / g, 1e-3 * a / n,
          1e-3 * b / n, 1e-3 * q / n, 1e-3 * r / n, yq, 1e3 * v, 1e-3 * pf }' "$1"
}
set -- $(stats "$c" | sed "s/-0\.0*\( \|$\)/0 /g") $(stats "$s" | sed "s/-0\.0*\( \|$\)/0 /g")
echo "| from t = $T1 s (leading axle at s > 30 m) | R 1500 m, 200 km/h, no cant | straight |"
echo "|---|---|---|"
echo "| wheelset 1 lateral displacement (mean), mm / flange gaps | $1 / $2 | ${10} / ${11} |"
echo "| lateral force Y of wheelset 1, outer (right) wheel (mean), kN | $3 | ${12} |"
echo "| the same, inner (left) wheel, kN | $4 | ${13} |"
echo "| vertical force Q of wheelset 1, outer wheel (mean), kN | $5 | ${14} |"
echo "| the same, inner wheel, kN | $6 | ${15} |"
echo "| largest Y/Q, outer wheel of wheelset 1 | $7 | ${16} |"
echo "| outer rail at the probe: largest lateral displacement (+ left), mm | $8 | ${17} |"
echo "| outer rail at the probe: largest lateral pad force, kN | $9 | ${18} |"
# the balance of the curve run, with the case's keys
pp=$("$bin/simulate" -p data/tracks/ballasted-zhai2004.ini -p analyses/contact-r1500.ini --print-params)
key() { printf '%s\n' "$pp" | awk -v k="$1" '$1 == k { print $3; exit }'; }
t2=$(awk -F'\t' '/^#/ { next } !h++ { next } { t = $1 } END { printf "%.3f\n", t - 0.02 }' "$c")
awk -v mb="$(key body.mass)" -v mt="$(key bogie.mass)" -v mw="$(key wheelset.mass)" \
    -v V="$(key run.speed_kmh | awk '{ print $1 / 3.6 }')" -v kap="$(key track.radius | awk '{ print 1 / $1 }')" \
    -v phi=0 -v t1=$T1 -v t2="$t2" -v dt=0.01 -f scripts/contact_balance.awk "$c" |
  awk -F'\t' -v t1=$T1 -v t2="$t2" '{ printf "\nThe car'"'"'s lateral balance in the curve (t = %s to %s s): the wheelsets'"'"' mean track-shifting force, %.2f kN, against M V²/R = %.2f kN and the bodies'"'"' lateral momentum change %.3f kN: residual %.3f %% of M V²/R (%.2f %% without the momentum term: the car body is still settling outward).\n", t1, t2, -1e-3 * $1, 1e-3 * $2, 1e-3 * $3, 100 * $4, 100 * $5 }'
