# Sine sweep on flexible track (issue #16): wheelset 1 and car-body floor
# transmissibility of Case 3 (straight, 230 km/h) on rigid track, on the
# ballasted track of Zhai et al. (2004) and on the CRTS I slab track, the
# flexible ones with the contact coupling in a moving window (bin/sweep on a
# structure; FLEX_FREQS of scripts/figures.mk), and the contact mode on the
# ballasted track stiffened 1e4 times (its rigid limit).  Below
# (scripts/flexsweep_diff.sh): ballasted and slab over the stiffened track,
# the track's own effect; the stiffened track over rigid track, the contact
# mode's own physics against the rigid-track model's.
set multiplot layout 2,2 title 'Case 3 (straight, 230 km/h): rigid and flexible track'
set xlabel 'Frequency [Hz]'
eval logfreq
set xrange [0.18:11]
set key top right font ',9'
set ylabel 'Wheelset 1 [-]'
set title 'Wheelset 1 lateral / sine irregularity'
set yrange [0:*]
plot datadir.'/sweep_case3-straight.tsv' using 'freq_hz':'ws1_ratio' with lines ls 3 title 'rigid track', \
     datadir.'/flexsweep_stiff.tsv' using 'freq_hz':'ws1_ratio' with points lc 'black' pt 2 ps 1.4 title 'contact mode, stiffened', \
     datadir.'/flexsweep_ballasted.tsv' using 'freq_hz':'ws1_ratio' with points ls 1 pt 6 ps 1.6 title 'ballasted', \
     datadir.'/flexsweep_slab.tsv' using 'freq_hz':'ws1_ratio' with points ls 2 pt 5 title 'slab'
set ylabel 'Car-body floor [m/s^2 per m]'
set title 'Car body above the front bogie'
set logscale y
set yrange [*:*]
set key top left font ',9'
plot datadir.'/sweep_case3-straight.tsv' using 'freq_hz':'body1_acc_ratio' with lines ls 3 title 'rigid track', \
     datadir.'/flexsweep_stiff.tsv' using 'freq_hz':'body1_acc_ratio' with points lc 'black' pt 2 ps 1.4 title 'contact mode, stiffened', \
     datadir.'/flexsweep_ballasted.tsv' using 'freq_hz':'body1_acc_ratio' with points ls 1 pt 6 ps 1.6 title 'ballasted', \
     datadir.'/flexsweep_slab.tsv' using 'freq_hz':'body1_acc_ratio' with points ls 2 pt 5 title 'slab'
unset logscale y
set key bottom left font ',8'
set ylabel 'Ratio - 1 [%]'
set title 'Wheelset 1: track effect and model effect'
set yrange [*:*]
plot datadir.'/flexsweep_diff.tsv' using 'freq_hz':'ws1_ballasted_pct' with linespoints ls 1 pt 6 title 'ballasted / stiffened', \
     datadir.'/flexsweep_diff.tsv' using 'freq_hz':'ws1_slab_pct' with linespoints ls 2 pt 5 title 'slab / stiffened', \
     datadir.'/flexsweep_diff.tsv' using 'freq_hz':'ws1_stiff_rigid_pct' with linespoints lc 'black' dt 2 pt 2 title 'stiffened / rigid track', \
     0 with lines lc 'gray' notitle
set title 'Car body: track effect and model effect'
plot datadir.'/flexsweep_diff.tsv' using 'freq_hz':'body1_ballasted_pct' with linespoints ls 1 pt 6 title 'ballasted / stiffened', \
     datadir.'/flexsweep_diff.tsv' using 'freq_hz':'body1_slab_pct' with linespoints ls 2 pt 5 title 'slab / stiffened', \
     datadir.'/flexsweep_diff.tsv' using 'freq_hz':'body1_stiff_rigid_pct' with linespoints lc 'black' dt 2 pt 2 title 'stiffened / rigid track', \
     0 with lines lc 'gray' notitle
unset multiplot
