# Per-scenario bars for one α and one metric: A* and RRT*, planned (blue,
# red) and executed by the vessel (yellow, purple), the paper's Figs. 5–7.
# A bar is the mean over seeds; its error bar spans the seeds' min to max
# (it collapses onto the bar with one seed).
# Usage: gnuplot -e "data='reports/data/paths_wide_a0.75.csv'; metric='cost'; alpha='0.75'; out='reports/figures/bars_cost_a0.75.png'" scripts/plot_path_bars.gp
# metric: cost | complexity_gp | length_m
if (!exists("metric")) metric = 'cost'
if (!exists("alpha")) alpha = '0.75'
if (!exists("data")) data = sprintf('reports/data/paths_wide_a%s.csv', alpha)
if (!exists("out")) out = sprintf('reports/figures/bars_%s_a%s.png', metric, alpha)
if (out[strlen(out)-2:] eq 'svg') { set terminal svg size 900,520 dynamic font 'sans,12' } else { set terminal pngcairo size 900,520 font 'sans,12' }
set output out
set datafile separator ','
set datafile missing 'nan'
# Columns of paths_wide_a<α>.csv: scenario, the 12 means (metric × series),
# then a min and a max per mean in the same order.
m = metric eq 'cost' ? 0 : metric eq 'complexity_gp' ? 1 : 2
col0 = 2 + 4*m
lo(k) = 14 + 2*(4*m + k)
name = metric eq 'cost' ? sprintf('path cost g = l + %s χ', alpha) : metric eq 'complexity_gp' ? 'accumulated complexity χ (GP field)' : 'path length (m)'
set title sprintf('%s, α = %s', name, alpha)
set ylabel name
set xlabel 'scenario'
set style data histograms
set style histogram errorbars gap 1 lw 1
set style fill solid 0.9 border -1
set boxwidth 0.9
set grid ytics
set key outside bottom center horizontal
# A bar's height is its value, so the axis starts at zero (a cropped axis
# would make a 1 % difference look like a factor); the tables give the digits.
stats data skip 1 using col0 nooutput
set xrange [-0.6:STATS_records - 0.4]
set yrange [0:*]
plot data skip 1 using col0:lo(0):lo(0)+1:xtic(1) lc rgb '#1f4e9c' title 'A* planned', \
     '' skip 1 using col0+1:lo(1):lo(1)+1 lc rgb '#c0392b' title 'RRT* planned', \
     '' skip 1 using col0+2:lo(2):lo(2)+1 lc rgb '#f1c40f' title 'A* executed', \
     '' skip 1 using col0+3:lo(3):lo(3)+1 lc rgb '#7d3c98' title 'RRT* executed'
