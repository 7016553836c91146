# The choice of α: mean and max complexity (left axis) and path length (right
# axis) of the planned paths vs α, mean over scenarios (the paper's Fig. 4).
# Error bars span the seeds' min to max of each seed's own mean over the same
# scenarios (they collapse onto the points with one seed); the planners are drawn
# side by side around each α (A* left), so the bars do not hide each other.
# Usage: gnuplot -e "data='reports/data/alpha_summary.csv'; out='reports/figures/alpha.png'" scripts/plot_alpha.gp
if (!exists("data")) data = 'reports/data/alpha_summary.csv'
if (!exists("out")) out = 'reports/figures/alpha.png'
if (out[strlen(out)-2:] eq 'svg') { set terminal svg size 900,560 dynamic font 'sans,12' } else { set terminal pngcairo size 900,560 font 'sans,12' }
set output out
set datafile separator ','
set datafile missing 'nan'
set title 'Planned paths vs α (mean over scenarios, min–max over seeds; complexity of the GP field)'
set xlabel 'α (weight of accumulated complexity)'
set ylabel 'complexity along the path'
set y2label 'path length (m)'
set ytics nomirror
set y2tics
set grid
set key outside bottom center horizontal maxrows 2
set offsets 0.2, 0.2, 0, 0
set bars 0.5
# Columns: planner, alpha, alpha_index, length_m, mean_c, max_c, complexity_gp,
# then <metric>_min, <metric>_max for those four metrics in that order.
rows(p) = sprintf("< awk -F, 'NR>1 && $1==\"%s\"' %s", p, data)
# The planners of the study and their titles (planners.csv beside the data).
if (!exists("planners")) planners = data[1:strstrt(data, 'alpha_summary.csv') - 1].'planners.csv'
names = system(sprintf("awk -F, 'NR>1{printf \"%%s \", $1}' %s", planners))
title_of(p) = system(sprintf("awk -F, '$1==\"%s\"{print $2}' %s", p, planners))
np = words(names)
colours = '#1f77b4 #d62728 #2ca02c #ff7f0e #7f7f7f'
# Planner k is drawn at alpha_index + off(k): spread symmetrically around each α.
dx = 0.06
off(k) = (k - 0.5 * (np + 1)) * 2 * dx / (np > 1 ? np - 1 : 1)
p(k) = word(names, k)
c(k) = word(colours, k)
# Error bars first, so that the markers sit on top of them; the first
# element only places the α labels.
plot rows(p(1)) using 3:(NaN):xtic(2) notitle, \
     for [k=1:np] rows(p(k)) using ($3+off(k)):5:10:11 with yerrorbars ps 0 lc rgb c(k) notitle, \
     for [k=1:np] rows(p(k)) using ($3+off(k)):5 with linespoints lw 2 pt 7 lc rgb c(k) title title_of(p(k)).' mean c', \
     for [k=1:np] rows(p(k)) using ($3+off(k)):6:12:13 with yerrorbars ps 0 lc rgb c(k) notitle, \
     for [k=1:np] rows(p(k)) using ($3+off(k)):6 with linespoints lw 2 pt 5 dt 2 lc rgb c(k) title title_of(p(k)).' max c', \
     for [k=1:np] rows(p(k)) using ($3+off(k)):4:8:9 axes x1y2 with yerrorbars ps 0 lc rgb c(k) notitle, \
     for [k=1:np] rows(p(k)) using ($3+off(k)):4 axes x1y2 with linespoints lw 2 pt 9 dt 3 lc rgb c(k) title title_of(p(k)).' length'
