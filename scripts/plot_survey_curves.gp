# The online survey study (docs/design.md §4.11): against the survey distance
# (a share of the full lawnmower's on the same field), the relative regret
# of the A* plan on the truth (median and quartile band over fields; a plan
# that is not safe, or none, has no finite regret and is drawn off the top),
# the share of fields with a good plan, and the share whose plan crosses a
# truth obstacle. One line per strategy; the lawnmower's curve is also the
# truncated lawnmower's. Columns of survey_curves.csv are read by position:
# kernel,strategy,fraction,fields,regret_q25,regret_median,regret_q75,good_rate,unsafe_rate.
# Usage: gnuplot -e "data='reports/data/survey_curves.csv'; out='reports/figures/survey_curves.png'" scripts/plot_survey_curves.gp
if (!exists("data")) data = 'reports/data/survey_curves.csv'
if (!exists("out")) out = 'reports/figures/survey_curves.png'
if (out[strlen(out)-2:] eq 'svg') { set terminal svg size 1500,500 dynamic font 'sans,11' } else { set terminal pngcairo size 1500,500 font 'sans,11' }
set output out
set termoption noenhanced
set datafile separator ','
set grid
set style fill transparent solid 0.18 noborder
distinct(c) = system(sprintf("awk -F, 'NR > 1 && !seen[$%d]++ { printf \"%%s \", $%d }' '%s'", c, c, data))
kernel = word(distinct(1), 1)
strategies = distinct(2)
color(s) = s eq 'lawnmower' ? '#555555' : s eq 'variance' ? '#1f77b4' : s eq 'path_aware' ? '#d62728' : '#2ca02c'
rows(s) = sprintf("< awk -F, 'NR > 1 && $1 == \"%s\" && $2 == \"%s\"' '%s'", kernel, s, data)
set xlabel 'survey distance (share of the full lawnmower)'
set xrange [0:100]
set format x '%g %%'
set multiplot layout 1,3 title sprintf('Online surveys, kernel %s: the plan on the truth as the survey goes on (over fields)', kernel)
set ylabel 'relative regret of the plan (above 10 %: worse, or failed)'
set yrange [0:10]
set format y '%g %%'
set key top right
plot for [s in strategies] rows(s) using ($3*100):($5*100):($7*100) with filledcurves lc rgb color(s) notitle, \
     for [s in strategies] rows(s) using ($3*100):($6*100) with lines lw 2.5 lc rgb color(s) title s.' (median, quartiles)'
set ylabel 'fields with a good plan (safe, within 2 % of the oracle)'
set yrange [0:100]
set key bottom right
plot for [s in strategies] rows(s) using ($3*100):($8*100) with lines lw 2.5 lc rgb color(s) title s
set ylabel 'fields whose plan crosses a truth obstacle'
set yrange [0:*]
set key top right
plot for [s in strategies] rows(s) using ($3*100):($9*100) with lines lw 2.5 lc rgb color(s) title s
unset multiplot
