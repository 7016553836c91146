# Metres the vessel drove through ground-truth obstacles (truth cells above the
# obstacle threshold) when following the path planned on each kernel's GP
# field, vs survey turn (A*, alpha = 0.75, executed; mean over seeds), one panel
# per scenario.
# Usage: gnuplot -e "summary='reports/data/kernel_regret_summary.csv'; out='reports/figures/unsafe.png'" scripts/plot_unsafe.gp
if (!exists("summary")) summary = 'reports/data/kernel_regret_summary.csv'
# The planner's title from the path study's planners.csv beside the summary, else its name.
if (!exists("planners")) planners = summary[1:strstrt(summary, 'kernel_regret_summary.csv') - 1].'planners.csv'
title_of(p) = (tt = system(sprintf("awk -F, '$1==\"%s\"{print $2}' %s 2>/dev/null", p, planners)), tt eq '' ? p : tt)
if (!exists("alpha")) alpha = '0.75'
if (!exists("planner")) planner = 'astar'
if (!exists("out")) out = 'reports/figures/unsafe.png'

if (out[strlen(out)-2:] eq 'svg') { set terminal svg size 1200,720 dynamic font 'sans,11' } else { set terminal pngcairo size 1200,720 font 'sans,11' }
set output out
set datafile separator ','
set datafile missing 'nan'
set grid
set style fill transparent solid 0.18 noborder
scenarios = system(sprintf("awk -F, 'NR>1 && !seen[$1]++ {printf \"%%s \", $1}' %s", summary))
kernels = system(sprintf("awk -F, 'NR>1 && !seen[$2]++ {printf \"%%s \", $2}' %s", summary))
color(k) = k eq 'se' ? '#d62728' : k eq 'matern3' ? '#1f77b4' : k eq 'matern5' ? '#2ca02c' : k eq 'nn' ? '#9467bd' : k eq 'matern_add' ? '#ff7f0e' : k eq 'matern1' ? '#8c564b' : '#17becf'
# Legend text: the kernel's label (lib/gp/kernels.def, or derived for an
# expression) from the kernel_labels.csv kernel_rmse writes beside the summary;
# the kernel's name if there is none.
if (!exists("labels")) labels = system(sprintf("dirname '%s'", summary)) . '/kernel_labels.csv'
label(k) = system(sprintf("test -f '%s' && awk -F, 'NR>1 && $1==\"%s\" {l=$2} END {print (l != \"\" ? l : \"%s\")}' '%s' || echo '%s'", labels, k, k, labels, k))
rows(s, k) = sprintf("< awk -F, 'NR>1 && $1==\"%s\" && $2==\"%s\" && $3==\"%s\" && $5==\"%s\" && $6==\"executed\"' %s", s, k, alpha, planner, summary)
n = words(scenarios)
set multiplot layout (n > 3 ? 2 : 1), (n > 3 ? (n + 1) / 2 : n) title sprintf('Metres driven through ground-truth obstacles vs survey turn (%s, α = %s, executed)', title_of(planner), alpha)
do for [i = 1:n] {
  s = word(scenarios, i)
  set title sprintf('scenario %s', s)
  set xlabel 'turns'
  set ylabel 'unsafe metres'
  set yrange [0:*]
  if (i == 1) { set key top right } else { unset key }
  plot for [k in kernels] rows(s, k) using 4:13:14 with filledcurves lc rgb color(k) notitle, \
       for [k in kernels] rows(s, k) using 4:12 with linespoints pt 7 ps 0.5 lw 2 lc rgb color(k) title label(k)
}
unset multiplot
