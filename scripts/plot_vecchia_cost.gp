# Final RMSE against the GP's compute time per survey unit, every scenario
# and kernel, one colour per method (log-log): what finer data costs and buys.
# Data: scripts/vecchia_table.py's cost CSV.
# Usage: gnuplot -e "data='reports/data/vecchia_cost.csv'; out='reports/figures/vecchia_cost.png'" scripts/plot_vecchia_cost.gp
if (!exists("data")) data = 'reports/data/vecchia_cost.csv'
if (!exists("out")) out = 'reports/figures/vecchia_cost.png'

set terminal pngcairo size 900,600 font 'sans,12'
set output out
set datafile separator ','
methods = system(sprintf("awk -F, 'NR>1 && !seen[$3]++ {printf \"%%s \", $3}' %s", data))
label(m) = m eq 'exact_bin5' ? 'exact GP on bins (the paper)' : m eq 'vecchia_bin1' ? 'Vecchia m = 30, 1 m bins' : m eq 'vecchia_raw' ? 'Vecchia m = 30, every sample' : m
color(m) = m eq 'exact_bin5' ? '#444444' : m eq 'vecchia_bin1' ? '#1f77b4' : '#d62728'
rows(m) = sprintf("< awk -F, 'NR>1 && $3==\"%s\"' %s", m, data)
set title 'Final RMSE vs GP seconds per survey (all scenarios and kernels)'
set logscale xy
set format y '10^{%L}'
set xlabel 'GP seconds per survey (estimation, conditioning, prediction at the recorded turns)'
set ylabel 'RMSE after the last turn'
set grid
set key top right box opaque
plot for [m in methods] rows(m) using 7:6 with points pt 7 ps 1.2 lc rgb color(m) title label(m)
