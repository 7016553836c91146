# How the executed-vs-planned gap depends on the hull and the LOS acceptance
# distance R (and the dilation), at α = 0.75: executed minus planned length
# (top) and cost (bottom) in % of planned, for every planner of the study. A bar is the mean
# over seeds of the mean over scenarios; its error bar spans the seeds' min to max.
# Usage: gnuplot -e "data='reports/data/sensitivity_wide.csv'; out='reports/figures/sensitivity.png'" scripts/plot_sensitivity.gp
if (!exists("data")) data = 'reports/data/sensitivity_wide.csv'
if (!exists("out")) out = 'reports/figures/sensitivity.png'
if (out[strlen(out)-2:] eq 'svg') { set terminal svg size 1000,760 dynamic font 'sans,11' } else { set terminal pngcairo size 1000,760 font 'sans,11' }
set output out
set datafile separator ','
set datafile missing 'nan'
# Columns: setting, tick, length, R, dilation, then per planner (in the order
# of planners.csv beside the data) length mean/min/max and cost mean/min/max.
if (!exists("planners")) planners = data[1:strstrt(data, 'sensitivity_wide.csv') - 1].'planners.csv'
names = system(sprintf("awk -F, 'NR>1{printf \"%%s \", $1}' %s", planners))
title_of(p) = system(sprintf("awk -F, '$1==\"%s\"{print $2}' %s", p, planners))
np = words(names)
colours = '#1f4e9c #c0392b #1e8449 #e67e22 #5d6d7e'
len0(k) = 6 + 6*(k - 1)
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
plot for [k=1:np] data skip 1 using len0(k):len0(k)+1:len0(k)+2:xtic(2) lc rgb word(colours,k) title title_of(word(names,k))
set format x '%g'
set ylabel 'cost: executed − planned (%)'
plot for [k=1:np] data skip 1 using len0(k)+3:len0(k)+4:len0(k)+5:xtic(2) lc rgb word(colours,k) title title_of(word(names,k))
unset multiplot
