# GP timing figure from scripts/timing_table.py's data files (Google Benchmark,
# build/bench/timing): (a) NLML + gradient vs n per kernel, log-log, with the
# fitted exponent in each key entry; (b) the covariance matrix alone; (c) the
# achieved GFLOP/s of the Cholesky beside the machine's measured matrix
# multiply (the practical limit); (d) predicting the 256 x 256 grid.
# Usage: gnuplot -e "dir='reports/data/timing'; out='reports/figures/timing_gp.png'" scripts/plot_timing_gp.gp
if (!exists("dir")) dir = 'reports/data/timing'
if (!exists("out")) out = 'reports/figures/timing_gp.png'
if (out[strlen(out)-2:] eq 'svg') { set terminal svg size 1200,900 dynamic font 'sans,11' } else { set terminal pngcairo size 1200,900 font 'sans,11' }
set output out
set multiplot layout 2,2
set grid
set key top left font ',9'
set logscale xy
set xlabel 'n (observations)'
set format y '%g'

set title '(a) one NLML + gradient evaluation (covariance, Cholesky, Ky^{-1}, gradient)'
set ylabel 'time (ms)'
stats dir.'/timing_nlml.dat' using 1 nooutput
plot for [i=0:STATS_blocks-1] dir.'/timing_nlml.dat' index i using 1:2 with linespoints lw 2 pt 7 title columnheader(1)

set title '(b) covariance matrix K alone'
stats dir.'/timing_kmatrix.dat' using 1 nooutput
plot for [i=0:STATS_blocks-1] dir.'/timing_kmatrix.dat' index i using 1:2 with linespoints lw 2 pt 7 title columnheader(1)

set title '(c) dense linear algebra rate (GFLOP/s from the real time)'
set ylabel 'GFLOP/s'
unset logscale y
set yrange [0:*]
stats dir.'/timing_rates.dat' using 1 nooutput
plot for [i=0:STATS_blocks-1] dir.'/timing_rates.dat' index i using 1:2 with linespoints lw 2 pt 7 title columnheader(1)

set title '(d) mean over the 256 x 256 grid (matern\_add unless named)'
set ylabel 'time (ms)'
set logscale y
set yrange [*:*]
stats dir.'/timing_predict.dat' using 1 nooutput
plot for [i=0:STATS_blocks-1] dir.'/timing_predict.dat' index i using 1:2 with linespoints lw 2 pt 7 title columnheader(1)
unset multiplot
