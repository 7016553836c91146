# The risk-aware plans of the regret study over the queries (docs/design.md
# §4.4, §4.8): A* after the full survey on the posterior's upper quantile
# mu + kappa*sigma (kappa 0: the paper's plan on the mean), over the hard
# queries: the share of plans safe on the truth (left) and the median regret
# of the safe ones (right), one line per kernel.
# Columns of regret_risk.csv by name: queries,kernel,kappa,n,safe,margin,unsafe,unsolved,good,median_safe_relative_regret.
# Usage: gnuplot -e "data='reports/data/regret_risk.csv'; out='reports/figures/regret_risk.png'" scripts/plot_risk.gp
if (!exists("data")) data = 'reports/data/regret_risk.csv'
if (!exists("out")) out = 'reports/figures/regret_risk.png'
if (out[strlen(out)-2:] eq 'svg') { set terminal svg size 1100,460 dynamic font 'sans,11' } else { set terminal pngcairo size 1100,460 font 'sans,11' }
set output out
set termoption noenhanced
set datafile separator ','
set datafile missing 'nan'
set grid
kernels = system(sprintf("awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next } $c[\"queries\"] == \"hard\" && !seen[$c[\"kernel\"]]++ { printf \"%%s \", $c[\"kernel\"] }' '%s'", data))
# kappa, safe share, median regret (%) of one kernel's hard-query rows
# (a kernel without a safe plan at some kappa has no median: "nan", a gap, never 0)
rows(k) = sprintf("< awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next } $c[\"queries\"] == \"hard\" && $c[\"kernel\"] == \"%s\" { m = $c[\"median_safe_relative_regret\"]; print $c[\"kappa\"] \",\" $c[\"safe\"] / $c[\"n\"] \",\" (m == \"nan\" ? \"nan\" : 100 * m) }' '%s'", k, data)
if (strlen(kernels) == 0) { set label 1 'no hard query in the regret study' at graph 0.5, 0.5 center; set xrange [0:1]; set yrange [0:1]; plot 2 notitle; exit }
set multiplot layout 1,2 title 'Risk-aware plans: A* on mu + kappa*sigma after the full survey, hard queries'
set xlabel 'kappa (0: the plan on the mean)'
set ylabel 'share of plans safe on the truth'
set yrange [0:1]
set key bottom right
plot for [k in kernels] rows(k) using 1:2 with linespoints pt 7 title k
set ylabel 'median regret of the safe plans (%)'
set yrange [*:*]
set key top left
plot for [k in kernels] rows(k) using 1:3 with linespoints pt 7 title k
unset multiplot
