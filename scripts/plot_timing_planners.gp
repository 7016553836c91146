# Planner and simulator timing bars from scripts/timing_table.py's
# timing_planners.dat: A* (8-connected) for each α, RRT* per 1000 iterations
# with the paper's complexity objective and with plain path length, and one
# vessel simulation of a 300 m path. Log scale: they span two decades.
# Usage: gnuplot -e "dir='reports/data/timing'; out='reports/figures/timing_planners.png'" scripts/plot_timing_planners.gp
if (!exists("dir")) dir = 'reports/data/timing'
if (!exists("out")) out = 'reports/figures/timing_planners.png'
if (out[strlen(out)-2:] eq 'svg') { set terminal svg size 900,520 dynamic font 'sans,12' } else { set terminal pngcairo size 900,520 font 'sans,12' }
set output out
set title 'planners (256 x 256 field, 1 m cells) and the vessel simulator'
set ylabel 'wall time per run (ms)'
set style fill solid 0.85 border -1
set boxwidth 0.7
set grid ytics
set logscale y
set yrange [0.5:*]
set xtics rotate by -30 left
set format y '%g'
stats dir.'/timing_planners.dat' skip 1 using 2 nooutput
set xrange [-0.6:STATS_records - 0.4]
colour(s) = s[1:2] eq 'A*' ? 0x1f4e9c : s[1:4] eq 'RRT*' ? 0xc0392b : 0x7d3c98
plot dir.'/timing_planners.dat' skip 1 using 0:2:(colour(strcol(1))):xtic(1) with boxes lc rgb variable notitle, \
     '' skip 1 using 0:2:(sprintf('%.3g', $2)) with labels offset 0,0.7 notitle
