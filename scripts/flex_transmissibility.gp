# Sine sweep on flexible track (issue #16): wheelset 1 and car-body floor
# transmissibility of Case 3 (straight, 230 km/h) on rigid track, on the
# ballasted track of Zhai et al. (2004) and on the CRTS I slab track, the
# flexible ones with the contact coupling in a moving window (bin/sweep on a
# structure; FLEX_FREQS of scripts/figures.mk); below, the flexible tracks'
# values over rigid track's (scripts/flexsweep_diff.sh).  Part of that
# difference is the contact mode's own physics, not the track's: in the rigid
# limit (tests/cli_sweep_flex.sh) the car-body ratios differ by up to 4 %.
set multiplot layout 2,2 title 'Case 3 (straight, 230 km/h): rigid and flexible track'
set xlabel 'Frequency [Hz]'
eval logfreq
set xrange [0.18:11]
set key top right font ',9'
set ylabel 'Wheelset 1 [-]'
set title 'Wheelset 1 lateral / sine irregularity'
set yrange [0:*]
plot datadir.'/sweep_case3-straight.tsv' using 'freq_hz':'ws1_ratio' with lines ls 3 title 'rigid track', \
     datadir.'/flexsweep_ballasted.tsv' using 'freq_hz':'ws1_ratio' with points ls 1 pt 6 ps 1.6 title 'ballasted', \
     datadir.'/flexsweep_slab.tsv' using 'freq_hz':'ws1_ratio' with points ls 2 pt 5 title 'slab'
set ylabel 'Car-body floor [m/s^2 per m]'
set title 'Car body above the front bogie'
set logscale y
set yrange [*:*]
set key top left font ',9'
plot datadir.'/sweep_case3-straight.tsv' using 'freq_hz':'body1_acc_ratio' with lines ls 3 title 'rigid track', \
     datadir.'/flexsweep_ballasted.tsv' using 'freq_hz':'body1_acc_ratio' with points ls 1 pt 6 ps 1.6 title 'ballasted', \
     datadir.'/flexsweep_slab.tsv' using 'freq_hz':'body1_acc_ratio' with points ls 2 pt 5 title 'slab'
unset logscale y
set key bottom left font ',9'
set ylabel 'Flexible / rigid - 1 [%]'
set title 'Wheelset 1: flexible against rigid track'
set yrange [*:*]
plot datadir.'/flexsweep_diff.tsv' using 'freq_hz':'ws1_ballasted_pct' with linespoints ls 1 pt 6 title 'ballasted', \
     datadir.'/flexsweep_diff.tsv' using 'freq_hz':'ws1_slab_pct' with linespoints ls 2 pt 5 title 'slab', \
     0 with lines lc 'gray' notitle
set title 'Car body: flexible against rigid track'
plot datadir.'/flexsweep_diff.tsv' using 'freq_hz':'body1_ballasted_pct' with linespoints ls 1 pt 6 title 'ballasted', \
     datadir.'/flexsweep_diff.tsv' using 'freq_hz':'body1_slab_pct' with linespoints ls 2 pt 5 title 'slab', \
     0 with lines lc 'gray' notitle
unset multiplot
