# How the executed-vs-planned gap depends on the hull and the LOS acceptance
# distance R (and the dilation), at α = 0.75: executed minus planned length
# (top) and cost (bottom) in % of planned, for A* and RRT*. A bar is the mean
# over seeds of the mean over scenarios; its error bar spans the seeds' min to max.
# Usage: gnuplot -e "data='reports/data/sensitivity_wide.csv'; out='reports/figures/sensitivity.png'" scripts/plot_sensitivity.gp
if (!exists("data")) data = 'reports/data/sensitivity_wide.csv'
if (!exists("out")) out = 'reports/figures/sensitivity.png'
if (out[strlen(out)-2:] eq 'svg') { set terminal svg size 1000,760 dynamic font 'sans,11' } else { set terminal pngcairo size 1000,760 font 'sans,11' }
set output out
set datafile separator ','
set datafile missing 'nan'
# Columns: setting, tick, length, R, dilation, then per planner (A*, RRT*)
# length mean/min/max and cost mean/min/max.
set style data histograms
set style histogram errorbars gap 1 lw 1
set style fill solid 0.9 border -1
set boxwidth 0.9
set grid ytics
set xtics rotate by -30 left
set key top left
stats data skip 1 using 6 nooutput
set xrange [-0.6:STATS_records - 0.4]
# Zero is the planned path: bars above it are executed longer / costlier.
set xzeroaxis lt -1 lw 1.5
set multiplot layout 2,1 title 'Executed vs planned at α = 0.75: hull length (m) / acceptance distance R (m)'
set ylabel 'length: executed − planned (%)'
set format x ''
plot data skip 1 using 6:7:8:xtic(2) lc rgb '#1f4e9c' title 'A*', \
     '' skip 1 using 12:13:14 lc rgb '#c0392b' title 'RRT*'
set format x '%g'
set ylabel 'cost: executed − planned (%)'
plot data skip 1 using 9:10:11:xtic(2) lc rgb '#1f4e9c' title 'A*', \
     '' skip 1 using 15:16:17 lc rgb '#c0392b' title 'RRT*'
unset multiplot
