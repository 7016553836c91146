# The online survey study's calibration (docs/design.md §4.11): the stopping
# rule's stated probability that a plan enters an obstacle within the
# dilation, binned, against the share of those plans that entered the dilated
# truth's obstacles; at the stops and at every leg. A calibrated rule lies on
# the diagonal; a point's label is its bin's count of plans.
# Columns of survey_calibration.csv by name: reading,bin_lo,bin_hi,n,mean_stated,entered_share,unsafe_share.
# Usage: gnuplot -e "data='reports/data/survey_calibration.csv'; out='reports/figures/survey_calibration.png'" scripts/plot_survey_calibration.gp
if (!exists("data")) data = 'reports/data/survey_calibration.csv'
if (!exists("out")) out = 'reports/figures/survey_calibration.png'
if (out[strlen(out)-2:] eq 'svg') { set terminal svg size 760,620 dynamic font 'sans,11' } else { set terminal pngcairo size 760,620 font 'sans,11' }
set output out
set termoption noenhanced
set datafile separator ','
set grid
set size square
set xrange [0:1]
set yrange [0:1]
set xlabel 'stated probability of entering an obstacle (bin mean)'
set ylabel 'share of plans that entered the dilated truth'
set key bottom right
set title 'Is the stopping rule calibrated? (online survey study)'
rows(reading) = sprintf("< awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next } $c[\"reading\"] == \"%s\" { print $c[\"mean_stated\"] \",\" $c[\"entered_share\"] \",\" $c[\"n\"] }' '%s'", reading, data)
plot x with lines dt 2 lc rgb '#444444' title 'calibrated', \
     rows('every_leg') using 1:2 with linespoints pt 7 ps 1.2 lc rgb '#1f77b4' title 'every leg', \
     rows('every_leg') using 1:2:(sprintf('%d', $3)) with labels offset 0,1 font ',9' tc rgb '#1f77b4' notitle, \
     rows('stops') using 1:2 with points pt 5 ps 1.6 lc rgb '#d62728' title 'at the stops', \
     rows('stops') using 1:2:(sprintf('%d', $3)) with labels offset 0,-1 font ',9' tc rgb '#d62728' notitle
