# The online survey study (docs/design.md §4.11): per field, the survey
# distance at each strategy's stop as a share of the full lawnmower's; a
# filled point is a good plan there (safe on the truth, within 2 % of the
# oracle's cost), an open one is not; a cross marks a strategy that never
# stopped within its budget. The dashed line is the goal's 50 %.
# Columns of survey_saved.csv by position: kernel,field,index,strategy,fraction_at_stop,stopped,good.
# Usage: gnuplot -e "data='reports/data/survey_saved.csv'; out='reports/figures/survey_saved.png'" scripts/plot_survey_saved.gp
if (!exists("data")) data = 'reports/data/survey_saved.csv'
if (!exists("out")) out = 'reports/figures/survey_saved.png'
if (out[strlen(out)-2:] eq 'svg') { set terminal svg size 1260,520 dynamic font 'sans,11' } else { set terminal pngcairo size 1260,520 font 'sans,11' }
set output out
set termoption noenhanced
set datafile separator ','
set grid ytics
distinct(c) = system(sprintf("awk -F, 'NR > 1 && !seen[$%d]++ { printf \"%%s \", $%d }' '%s'", c, c, data))
kernel = word(distinct(1), 1)
strategies = distinct(4)
nf = words(distinct(2))
color(s) = s eq 'lawnmower_stop' ? '#555555' : s eq 'variance' ? '#1f77b4' : s eq 'path_aware' ? '#d62728' : '#2ca02c'
rows(s, stopped, good) = sprintf("< awk -F, 'NR > 1 && $1 == \"%s\" && $4 == \"%s\" && $6 == %d && ($7 == %d || %d < 0)' '%s'", kernel, s, stopped, good, good, data)
ns = words(strategies)
off(i) = (i - (ns + 1) / 2.0) * 0.18
set xrange [-0.7:nf - 0.3]
set yrange [0:100]
set ylabel 'survey distance at the stop (% of the full lawnmower)'
set xtics rotate by 60 right font ',9'
# One tic per field, named.
eval system(sprintf("awk -F, 'NR > 1 && !seen[$3]++ { t = t (t == \"\" ? \"\" : \", \") \"\\\"\" $2 \"\\\" \" $3 } END { print \"set xtics (\" t \")\" }' '%s'", data))
set key outside top center horizontal
set arrow from graph 0, first 50 to graph 1, first 50 nohead dt 2 lw 1.5 lc rgb '#444444'
set title sprintf('Online surveys, kernel %s: where each strategy stopped, per field (filled: a good plan there)', kernel)
plot for [i=1:ns] rows(word(strategies, i), 1, 1) using ($3 + off(i)):($5*100) with points pt 7 ps 1.2 lc rgb color(word(strategies, i)) title word(strategies, i), \
     for [i=1:ns] rows(word(strategies, i), 1, 0) using ($3 + off(i)):($5*100) with points pt 6 ps 1.2 lw 1.5 lc rgb color(word(strategies, i)) notitle, \
     for [i=1:ns] rows(word(strategies, i), 0, -1) using ($3 + off(i)):($5*100) with points pt 2 ps 1.2 lw 1.5 lc rgb color(word(strategies, i)) notitle
