# The choice of α (the paper's Fig. 4): planned paths at each α, mean over
# scenarios, two panels: left, the mean and the max complexity c along the
# path (dimensionless, axis from 0); right, the path length (m). α is a
# category, not a scale: the values sit at evenly spaced positions labelled
# by α, as points with error bars and no line between them. The error bars
# span the seeds' min to max of each seed's own mean over the same scenarios
# (they collapse onto the points with one seed); the planners sit side by
# side around each α (A* left), so that the bars do not hide each other. The
# length axis is fitted to the data; when it does not start at 0 a break mark
# on the axis and its label say so.
# Input: alpha_summary.csv (columns read by name: planner, alpha, alpha_index,
# length_m, mean_c, max_c and each one's _min and _max) and planners.csv
# (planner, title) beside it.
# Usage: gnuplot -e "data='reports/data/alpha_summary.csv'; out='reports/figures/alpha.png'" scripts/plot_alpha.gp
if (!exists("data")) data = 'reports/data/alpha_summary.csv'
if (!exists("out")) out = 'reports/figures/alpha.png'
if (out[strlen(out)-2:] eq 'svg') { set terminal svg size 1000,540 dynamic font 'sans,12' } else { set terminal pngcairo size 1000,540 font 'sans,12' }
set output out
set datafile separator ','
set datafile missing 'nan'
set datafile columnheaders  # every file's first line names its columns: `using` reads them by name
H = 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i }'
# One planner's rows, under the header.
rows(p) = sprintf("< awk -F, '%s NR == 1 || $c[\"planner\"] == \"%s\"' %s", H, p, data)
# The planners of the study and their titles (planners.csv beside the data).
if (!exists("planners")) planners = data[1:strstrt(data, 'alpha_summary.csv') - 1].'planners.csv'
set loadpath 'scripts' '.'  # from the repository's root, as the pipeline runs it, or from scripts/
load 'planners.gp'           # planner_names(f), planner_title(f, p)
names = planner_names(planners)
title_of(p) = planner_title(planners, p)
np = words(names)
colours = '#1f77b4 #d62728 #2ca02c #ff7f0e #7f7f7f'
# Planner k is drawn at alpha_index + off(k): spread symmetrically around each α.
dx = 0.12
off(k) = (k - 0.5 * (np + 1)) * 2 * dx / (np > 1 ? np - 1 : 1)
p(k) = word(names, k)
c(k) = word(colours, k)
stats data using "alpha_index" nooutput
ncat = STATS_max + 1
# The range of the length error bars (before any axis range is set).
stats data using "length_m_min" nooutput
len_min = STATS_min
stats data using "length_m_max" nooutput
len_max = STATS_max
set xrange [-0.5:ncat - 0.5]
set xtics nomirror
set xlabel 'α (weight of accumulated complexity, a category)'
set grid ytics
set bars 0.6
set key outside bottom center horizontal font ',10'

set multiplot layout 1,2 title 'Planned paths vs α (mean over scenarios; error bars: min–max over seeds; complexity of the GP field)'
# Left: mean and max complexity; the first element only places the α labels.
set ylabel 'complexity c along the path (dimensionless)'
set yrange [0:*]
plot rows(p(1)) using "alpha_index":(NaN):xtic(strcol("alpha")) notitle, \
     for [k=1:np] rows(p(k)) using (column("alpha_index")+off(k)):"mean_c":"mean_c_min":"mean_c_max" with yerrorbars pt 7 ps 1 lc rgb c(k) title title_of(p(k)).' mean c', \
     for [k=1:np] rows(p(k)) using (column("alpha_index")+off(k)):"max_c":"max_c_min":"max_c_max" with yerrorbars pt 5 ps 1 lc rgb c(k) title title_of(p(k)).' max c'

# Right: length, the axis fitted to the data with a margin of a tenth of the
# span (at least 5 m) on each side, in whole 5 m.
span = len_max - len_min
pad = span / 10 > 5 ? span / 10 : 5
lo = 5 * floor((len_min - pad) / 5)
hi = 5 * ceil((len_max + pad) / 5)
if (lo < 0) lo = 0
set yrange [lo:hi]
if (lo > 0) {
  set ylabel sprintf('path length (m; axis broken, starts at %g m)', lo)
  # Two slanted strokes across the y axis near its foot: the break mark.
  set arrow 1 from graph -0.025, graph 0.025 to graph 0.025, graph 0.055 nohead lw 2 front
  set arrow 2 from graph -0.025, graph 0.055 to graph 0.025, graph 0.085 nohead lw 2 front
} else {
  set ylabel 'path length (m)'
}
plot rows(p(1)) using "alpha_index":(NaN):xtic(strcol("alpha")) notitle, \
     for [k=1:np] rows(p(k)) using (column("alpha_index")+off(k)):"length_m":"length_m_min":"length_m_max" with yerrorbars pt 9 ps 1.2 lc rgb c(k) title title_of(p(k)).' length'
unset multiplot
