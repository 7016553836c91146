# RMSE vs lawnmower turn beyond the 5 m bins: per kernel one panel, the
# paper's exact GP on 5 m bins beside Vecchia on 1 m bins and on every sonar
# sample (log scale: every sample takes the error down by orders of magnitude
# once the field is covered). Data: scripts/vecchia_table.py's long CSV.
# Usage: gnuplot -e "data='reports/data/vecchia_rmse.csv'; scenario='b'; out='reports/figures/vecchia_rmse_b.png'" scripts/plot_vecchia_rmse.gp
if (!exists("data")) data = 'reports/data/vecchia_rmse.csv'
if (!exists("scenario")) scenario = 'b'
if (!exists("out")) out = sprintf('reports/figures/vecchia_rmse_%s.png', scenario)

set terminal pngcairo size 1350,800 font 'sans,11'
set output out
set datafile separator ','
kernels = system(sprintf("awk -F, 'NR>1 && $1==\"%s\" && !seen[$2]++ {printf \"%%s \", $2}' %s", scenario, data))
methods = system(sprintf("awk -F, 'NR>1 && !seen[$3]++ {printf \"%%s \", $3}' %s", data))
label(m) = m eq 'exact_bin5' ? 'exact GP on bins (the paper)' : m eq 'vecchia_bin1' ? 'Vecchia m = 30, 1 m bins' : m eq 'vecchia_raw' ? 'Vecchia m = 30, every sample' : m
color(m) = m eq 'exact_bin5' ? '#444444' : m eq 'vecchia_bin1' ? '#1f77b4' : '#d62728'
rows(k, m) = sprintf("< awk -F, 'NR>1 && $1==\"%s\" && $2==\"%s\" && $3==\"%s\"' %s", scenario, k, m, data)

set multiplot layout 2,3 title sprintf('Scenario %s: RMSE of the predicted field vs survey turn, binned exact GP and Vecchia on finer data', scenario)
set logscale y
set format y '10^{%L}'
set grid
set xlabel 'lawnmower turns completed'
set ylabel 'RMSE'
first = 1
do for [k in kernels] {
  set title k noenhanced
  if (first) { set key bottom left box opaque font ',10' } else { unset key }
  plot for [m in methods] rows(k, m) using 4:6 with linespoints pt 7 ps 0.4 lw 2 lc rgb color(m) title label(m)
  first = 0
}
unset multiplot
