# RMSE vs lawnmower turn, one line per kernel (mean over seeds, min-max band
# when there are several seeds): the paper's Fig. 2 (scenario b) and appendix.
# Usage: gnuplot -e "summary='reports/data/kernel_rmse_summary.csv'; scenario='b'; out='reports/figures/rmse_b.png'" scripts/plot_rmse.gp
if (!exists("summary")) summary = 'reports/data/kernel_rmse_summary.csv'
if (!exists("scenario")) scenario = 'b'
if (!exists("out")) out = sprintf('reports/figures/rmse_%s.png', scenario)
if (!exists("title")) title = sprintf('Scenario %s: GP model error during the lawnmower survey', scenario)

if (out[strlen(out)-2:] eq 'svg') { set terminal svg size 900,560 dynamic font 'sans,12' } else { set terminal pngcairo size 900,560 font 'sans,12' }
set output out
set datafile separator ','
set title title
set xlabel 'lawnmower turns completed'
set ylabel 'RMSE of the predicted field'
set grid
set key top right box opaque
set style fill transparent solid 0.18 noborder

# Kernels in the order they appear in the summary; known ones keep their colours.
kernels = system(sprintf("awk -F, 'NR>1 && $1==\"%s\" && !seen[$2]++ {printf \"%%s \", $2}' %s", scenario, summary))
color(k) = k eq 'se' ? '#d62728' : k eq 'matern3' ? '#1f77b4' : k eq 'matern5' ? '#2ca02c' : k eq 'nn' ? '#9467bd' : k eq 'matern_add' ? '#ff7f0e' : k eq 'matern1' ? '#8c564b' : '#17becf'
# Legend text: the kernel's label (lib/gp/kernels.def, or derived for an
# expression) from the kernel_labels.csv kernel_rmse writes beside the summary;
# the kernel's name if there is none.
if (!exists("labels")) labels = system(sprintf("dirname '%s'", summary)) . '/kernel_labels.csv'
label(k) = system(sprintf("test -f '%s' && awk -F, 'NR>1 && $1==\"%s\" {l=$2} END {print (l != \"\" ? l : \"%s\")}' '%s' || echo '%s'", labels, k, k, labels, k))
rows(k) = sprintf("< awk -F, 'NR>1 && $1==\"%s\" && $2==\"%s\"' %s", scenario, k, summary)
nseeds = system(sprintf("awk -F, 'NR>1 && $1==\"%s\" {print $4; exit}' %s", scenario, summary)) + 0

if (nseeds > 1) {
  plot for [k in kernels] rows(k) using 3:6:7 with filledcurves lc rgb color(k) notitle, \
       for [k in kernels] rows(k) using 3:5 with linespoints pt 7 ps 0.5 lw 2 lc rgb color(k) title label(k)
} else {
  plot for [k in kernels] rows(k) using 3:5 with linespoints pt 7 ps 0.5 lw 2 lc rgb color(k) title label(k)
}
