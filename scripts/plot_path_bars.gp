# Per-scenario bars for one α and one metric: every planner of the study
# (planners.csv beside the data: A*, RRT*, ...), planned (blue, red, green)
# and executed by the vessel (yellow, purple, teal), the paper's Figs. 5–7.
# A bar is the mean over seeds; its error bar spans the seeds' min to max
# (it collapses onto the bar with one seed).
# Usage: gnuplot -e "data='reports/data/paths_wide_a0.75.csv'; metric='cost'; alpha='0.75'; out='reports/figures/bars_cost_a0.75.png'" scripts/plot_path_bars.gp
# metric: cost | complexity_gp | length_m
# Units (docs/design.md §4.6): length l in m; accumulated complexity
# χ = ∫ c ds in m, since the complexity c is dimensionless; the cost
# g = l + α χ is then in m as well.
if (!exists("metric")) metric = 'cost'
if (!exists("alpha")) alpha = '0.75'
if (!exists("data")) data = sprintf('reports/data/paths_wide_a%s.csv', alpha)
if (!exists("out")) out = sprintf('reports/figures/bars_%s_a%s.png', metric, alpha)
if (out[strlen(out)-2:] eq 'svg') { set terminal svg size 900,520 dynamic font 'sans,12' } else { set terminal pngcairo size 900,520 font 'sans,12' }
set output out
set datafile separator ','
set datafile missing 'nan'
set datafile columnheaders  # the first line names the columns: `using` reads them by name
if (!exists("planners")) planners = data[1:strstrt(data, 'paths_wide_a') - 1].'planners.csv'
set loadpath 'scripts' '.'  # from the repository's root, as the pipeline runs it, or from scripts/
load 'planners.gp'           # planner_names(f), planner_title(f, p)
names = planner_names(planners)
title_of(p) = planner_title(planners, p)
np = words(names)
ns = 2*np
planned_colour = planner_colours
executed_colour = '#f1c40f #7d3c98 #48c9b0 #f5b7b1 #abb2b9'
# Series k of paths_wide_a<α>.csv, by name: <metric>_<planner>_<planned|executed>,
# every planner planned, then every planner executed; its min and max beside it.
series(k) = sprintf('%s_%s_%s', metric, word(names, (k % np) + 1), k < np ? 'planned' : 'executed')
colour(k) = k < np ? word(planned_colour, k + 1) : word(executed_colour, k - np + 1)
label(k) = title_of(word(names, (k % np) + 1)).(k < np ? ' planned' : ' executed')
name = metric eq 'cost' ? sprintf('path cost g = l + %s χ', alpha) : metric eq 'complexity_gp' ? 'accumulated complexity χ = ∫ c ds (GP field)' : 'path length l'
set title sprintf('%s, α = %s (mean over seeds, min–max bars)', name, alpha)
set ylabel (metric eq 'cost' ? 'cost g' : metric eq 'complexity_gp' ? 'accumulated complexity χ' : 'length l').' (m)'
set xlabel 'scenario'
set style data histograms
set style histogram errorbars gap 1 lw 1
set style fill solid 0.9 border -1
set boxwidth 0.9
set grid ytics
set key outside bottom center horizontal
# A bar's height is its value, so the axis starts at zero (a cropped axis
# would make a 1 % difference look like a factor); the tables give the digits.
stats data using series(0) nooutput
set xrange [-0.6:STATS_records - 0.4]
set yrange [0:*]
plot for [k=0:ns-1] data using series(k):series(k).'_min':series(k).'_max':xtic(strcol("scenario")) lc rgb colour(k) title label(k)
