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
# Input: alpha_summary.csv (planner, alpha, alpha_index, length_m, mean_c,
# max_c, complexity_gp, then <metric>_min, <metric>_max for those four metrics
# in that order) and planners.csv beside it.
# Usage: gnuplot -e "data='reports/data/alpha_summary.csv'; out='reports/figures/alpha.png'" scripts/plot_alpha.gp
if (!exists("data")) data = 'reports/data/alpha_summary.csv'
if (!exists("out")) out = 'reports/figures/alpha.png'
if (out[strlen(out)-2:] eq 'svg') { set terminal svg size 1000,540 dynamic font 'sans,12' } else { set terminal pngcairo size 1000,540 font 'sans,12' }
set output out
set datafile separator ','
set datafile missing 'nan'
rows(p) = sprintf("< awk -F, 'NR>1 && $1==\"%s\"' %s", p, data)
# The planners of the study and their titles (planners.csv beside the data).
if (!exists("planners")) planners = data[1:strstrt(data, 'alpha_summary.csv') - 1].'planners.csv'
names = system(sprintf("awk -F, 'NR>1{printf \"%%s \", $1}' %s", planners))
title_of(p) = system(sprintf("awk -F, '$1==\"%s\"{print $2}' %s", p, planners))
np = words(names)
colours = '#1f77b4 #d62728 #2ca02c #ff7f0e #7f7f7f'
# Planner k is drawn at alpha_index + off(k): spread symmetrically around each α.
dx = 0.12
off(k) = (k - 0.5 * (np + 1)) * 2 * dx / (np > 1 ? np - 1 : 1)
p(k) = word(names, k)
c(k) = word(colours, k)
stats data skip 1 using 3 nooutput
ncat = STATS_max + 1
# The range of the length error bars (before any axis range is set).
stats data skip 1 using 8 nooutput
len_min = STATS_min
stats data skip 1 using 9 nooutput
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
plot rows(p(1)) using 3:(NaN):xtic(2) notitle, \
     for [k=1:np] rows(p(k)) using ($3+off(k)):5:10:11 with yerrorbars pt 7 ps 1 lc rgb c(k) title title_of(p(k)).' mean c', \
     for [k=1:np] rows(p(k)) using ($3+off(k)):6:12:13 with yerrorbars pt 5 ps 1 lc rgb c(k) title title_of(p(k)).' max c'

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
plot rows(p(1)) using 3:(NaN):xtic(2) notitle, \
     for [k=1:np] rows(p(k)) using ($3+off(k)):4:8:9 with yerrorbars pt 9 ps 1.2 lc rgb c(k) title title_of(p(k)).' length'
unset multiplot
