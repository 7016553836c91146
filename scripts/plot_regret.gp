# Relative regret of the path planned on each kernel's GP field vs survey turn
# (A*, alpha = 0.75, planned): (C - C*) / C* in %, mean over seeds with a
# min-max band when there are several. Zero is the oracle, the same planner on
# the ground truth; below zero the path is cheaper than the oracle's because it
# runs where the oracle keeps its distance (see the unsafe-metres figure).
# Usage: gnuplot -e "summary='reports/data/kernel_regret_summary.csv'; scenario='b'; out='reports/figures/regret_b.png'" scripts/plot_regret.gp
if (!exists("summary")) summary = 'reports/data/kernel_regret_summary.csv'
# The planner's title from the path study's planners.csv beside the summary, else its name.
if (!exists("planners")) planners = summary[1:strstrt(summary, 'kernel_regret_summary.csv') - 1].'planners.csv'
title_of(p) = (tt = system(sprintf("awk -F, '$1==\"%s\"{print $2}' %s 2>/dev/null", p, planners)), tt eq '' ? p : tt)
if (!exists("scenario")) scenario = 'b'
if (!exists("alpha")) alpha = '0.75'
if (!exists("planner")) planner = 'astar'
if (!exists("out")) out = sprintf('reports/figures/regret_%s.png', scenario)

if (out[strlen(out)-2:] eq 'svg') { set terminal svg size 900,560 dynamic font 'sans,12' } else { set terminal pngcairo size 900,560 font 'sans,12' }
set output out
set datafile separator ','
set datafile missing 'nan'
set title sprintf('Scenario %s: regret of the planned path vs survey turn (%s, α = %s)', scenario, title_of(planner), alpha)
set xlabel 'lawnmower turns completed'
set ylabel 'relative regret (C − C*) / C* (%)'
set grid
set key outside bottom center horizontal
set xzeroaxis lt -1
set style fill transparent solid 0.18 noborder

kernels = system(sprintf("awk -F, 'NR>1 && $1==\"%s\" && !seen[$2]++ {printf \"%%s \", $2}' %s", scenario, summary))
color(k) = k eq 'se' ? '#d62728' : k eq 'matern3' ? '#1f77b4' : k eq 'matern5' ? '#2ca02c' : k eq 'nn' ? '#9467bd' : k eq 'matern_add' ? '#ff7f0e' : k eq 'matern1' ? '#8c564b' : '#17becf'
# Legend text: the kernel's label (lib/gp/kernels.def, or derived for an
# expression) from the kernel_labels.csv kernel_rmse writes beside the summary;
# the kernel's name if there is none.
if (!exists("labels")) labels = system(sprintf("dirname '%s'", summary)) . '/kernel_labels.csv'
label(k) = system(sprintf("test -f '%s' && awk -F, 'NR>1 && $1==\"%s\" {l=$2} END {print (l != \"\" ? l : \"%s\")}' '%s' || echo '%s'", labels, k, k, labels, k))
# Columns: scenario, kernel, alpha, turn, planner, phase, n_seeds, rmse, rel mean, min, max, unsafe mean, min, max.
rows(k) = sprintf("< awk -F, 'NR>1 && $1==\"%s\" && $2==\"%s\" && $3==\"%s\" && $5==\"%s\" && $6==\"planned\"' %s", scenario, k, alpha, planner, summary)
plot for [k in kernels] rows(k) using 4:(100*$10):(100*$11) with filledcurves lc rgb color(k) notitle, \
     for [k in kernels] rows(k) using 4:(100*$9) with linespoints pt 7 ps 0.6 lw 2 lc rgb color(k) title label(k)
