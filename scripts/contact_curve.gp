# One car in flange contact on the flexible ballasted track (analyses/contact-r1500.ini,
# structure.coupling = contact): R 1500 m at 200 km/h against the same run on straight
# track.  Against the leading axle's position s: (a) rail lateral displacement and (b)
# lateral pad force at the probe (support at structure.probe_x = 36 m; + left, the curve
# is left-hand, so outward is -), (c) lateral and (d) vertical force of wheelset 1's
# wheels.  Tables from scripts/contact.mk: contact_r1500.tsv, contact_straight.tsv.
c = datadir.'/contact_r1500.tsv'
s = datadir.'/contact_straight.tsv'
set multiplot layout 2,2 title 'One car on the flexible ballasted track, 200 km/h: R 1500 m (flange contact) against straight'
set key bottom left font ',9' samplen 2
set xlabel 'Leading axle s [m]'
set title '(a) Rail lateral displacement at the probe (x = 36 m)'
set ylabel 'Displacement [mm]'
plot c using 's':(column('probe_rail_vR') * 1e3) with lines ls 2 lw 1 title 'curve, outer (right) rail', \
     c using 's':(column('probe_rail_vL') * 1e3) with lines ls 1 lw 1 title 'curve, inner (left) rail', \
     s using 's':(column('probe_rail_vR') * 1e3) with lines ls 3 lw 1 title 'straight, right rail'
set title '(b) Lateral pad force at the probe'
set ylabel 'Force [kN]'
plot c using 's':(column('probe_pad_vR') * 1e-3) with lines ls 2 lw 1 title 'curve, outer rail', \
     c using 's':(column('probe_pad_vL') * 1e-3) with lines ls 1 lw 1 title 'curve, inner rail', \
     s using 's':(column('probe_pad_vR') * 1e-3) with lines ls 3 lw 1 title 'straight, right rail'
set title '(c) Lateral wheel force Y, wheelset 1 (+ towards the field side)'
set ylabel 'Y [kN]'
set key center right
plot c using 's':(column('Y1R') * 1e-3) with lines ls 2 lw 1 title 'curve, outer wheel', \
     c using 's':(column('Y1L') * 1e-3) with lines ls 1 lw 1 title 'curve, inner wheel', \
     s using 's':(column('Y1R') * 1e-3) with lines ls 3 lw 1 title 'straight, right wheel'
set title '(d) Vertical wheel force Q, wheelset 1'
set ylabel 'Q [kN]'
plot c using 's':(column('Q1R') * 1e-3) with lines ls 2 lw 1 title 'curve, outer wheel', \
     c using 's':(column('Q1L') * 1e-3) with lines ls 1 lw 1 title 'curve, inner wheel', \
     s using 's':(column('Q1R') * 1e-3) with lines ls 3 lw 1 title 'straight, right wheel'
unset multiplot
