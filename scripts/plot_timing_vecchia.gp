# Vecchia GP time per sample vs the number of samples (log x): flat means
# linear in n for fixed m. Data: scripts/timing_table.py's timing_vecchia.dat
# (SAFEPATH_TIMING_LARGE=1 runs of bench/timing).
# Usage: gnuplot -e "dir='reports/data/timing'; out='reports/figures/timing_vecchia.png'" scripts/plot_timing_vecchia.gp
if (!exists("dir")) dir = 'reports/data/timing'
if (!exists("out")) out = 'reports/figures/timing_vecchia.png'
set terminal pngcairo size 900,560 font 'sans,12'
set output out
set title 'Vecchia GP (m = 30), surveys of a 1024 m field: time per sample vs samples'
set logscale x
set xlabel 'samples n'
set ylabel 'µs per sample'
set yrange [0:*]
set grid
set key top left box opaque
plot for [i=0:1] dir.'/timing_vecchia.dat' index i using 1:2 with linespoints pt 7 lw 2 title columnheader(1)
