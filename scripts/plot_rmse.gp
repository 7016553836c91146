# RMSE vs lawnmower turn, one line per kernel (mean over seeds, min-max band
# when there are several seeds): the paper's Fig. 2 (scenario b) and appendix.
# The y axis is fitted to the competitive kernels: a kernel whose peak (the
# top of its band) is over `offscale_factor` (1.5) times the highest peak of
# all the others is clipped, marked "off scale" in the legend and annotated
# with its maximum (an arrow at the turn where it peaks). The x axis spans the
# recorded turns. The field is complexity in [0, 1], so RMSE is dimensionless.
# Input: kernel_rmse_summary.csv (columns read by name: scenario, kernel,
# turn, n_seeds, rmse_mean, rmse_min, rmse_max) and kernel_labels.csv beside it.
# Usage: gnuplot -e "summary='reports/data/kernel_rmse_summary.csv'; scenario='b'; out='reports/figures/rmse_b.png'" scripts/plot_rmse.gp
if (!exists("summary")) summary = 'reports/data/kernel_rmse_summary.csv'
if (!exists("scenario")) scenario = 'b'
if (!exists("out")) out = sprintf('reports/figures/rmse_%s.png', scenario)
if (!exists("title")) title = sprintf('Scenario %s: GP model error during the lawnmower survey', scenario)

if (out[strlen(out)-2:] eq 'svg') { set terminal svg size 900,600 dynamic font 'sans,12' } else { set terminal pngcairo size 900,600 font 'sans,12' }
set output out
set datafile separator ','
set title title
set xlabel 'lawnmower turns completed (turns)'
set ylabel 'RMSE of the predicted complexity (dimensionless)'
set grid
set key outside bottom center horizontal font ',11'
set style fill transparent solid 0.18 noborder

# Every awk below reads the summary's columns by their header names.
H = 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }'
mine = sprintf('$c["scenario"] == "%s"', scenario)
# Kernels in the order they appear in the summary; known ones keep their colours.
kernels = system(sprintf("awk -F, '%s %s && !seen[$c[\"kernel\"]]++ {printf \"%%s \", $c[\"kernel\"]}' %s", H, mine, summary))
# Legend text: the kernel's label (lib/safepath/gp/kernels.def, or derived for an
# expression) from the kernel_labels.csv kernel_rmse writes beside the summary;
# the kernel's name if there is none.
if (!exists("labels")) labels = system(sprintf("dirname '%s'", summary)) . '/kernel_labels.csv'
set loadpath 'scripts' '.'  # from the repository's root, as the pipeline runs it, or from scripts/
load 'kernels.gp'            # color(k), label(k)
# One kernel's rows as turn,rmse_mean,rmse_min,rmse_max.
rows(k) = sprintf("< awk -F, '%s %s && $c[\"kernel\"] == \"%s\" {print $c[\"turn\"] \",\" $c[\"rmse_mean\"] \",\" $c[\"rmse_min\"] \",\" $c[\"rmse_max\"]}' %s", H, mine, k, summary)
nseeds = system(sprintf("awk -F, '%s %s {print $c[\"n_seeds\"]; exit}' %s", H, mine, summary)) + 0

# Per kernel: the peak of its band, and the turn and value of its highest mean.
mine_k(k) = sprintf('%s && $c["kernel"] == "%s"', mine, k)
peak(k) = system(sprintf("awk -F, '%s %s && $c[\"rmse_max\"]+0 > m {m = $c[\"rmse_max\"]+0} END {print m+0}' %s", H, mine_k(k), summary)) + 0
top_turn(k) = system(sprintf("awk -F, '%s %s && (n++ == 0 || $c[\"rmse_mean\"]+0 > m) {m = $c[\"rmse_mean\"]+0; t = $c[\"turn\"]} END {print t+0}' %s", H, mine_k(k), summary)) + 0
top_mean(k) = system(sprintf("awk -F, '%s %s && (n++ == 0 || $c[\"rmse_mean\"]+0 > m) {m = $c[\"rmse_mean\"]+0} END {print m+0}' %s", H, mine_k(k), summary)) + 0
last_turn = system(sprintf("awk -F, '%s %s && $c[\"turn\"]+0 > t {t = $c[\"turn\"]+0} END {print t+0}' %s", H, mine, summary)) + 0
if (!exists("offscale_factor")) offscale_factor = 1.5
# A kernel is off scale if its peak exceeds offscale_factor times every other
# kernel's; the y axis then ends a little above the highest of the others.
offscale = ''
ytop = 0
do for [k in kernels] {
  others = 0
  do for [j in kernels] { if (j ne k && peak(j) > others) { others = peak(j) } }
  if (others > 0 && peak(k) > offscale_factor * others) { offscale = offscale.k.' ' } else { if (peak(k) > ytop) { ytop = peak(k) } }
}
is_off(k) = strstrt(' '.offscale, ' '.k.' ') > 0
title_of(k) = label(k).(is_off(k) ? ' (off scale)' : '')
set xrange [0:last_turn + 1]
if (words(offscale) > 0) {
  set yrange [0:1.12 * ytop]
  i = 0
  do for [k in offscale] {
    i = i + 1
    set arrow i from top_turn(k), graph 0.92 to top_turn(k), graph 1 lc rgb color(k) lw 2 filled front
    notes = (exists("notes") ? notes.'; ' : '').sprintf('%s off scale: max %.3g at turn %d (↑), band up to %.3g', label(k), top_mean(k), top_turn(k), peak(k))
  }
  set label 1 notes at graph 0.5, graph 1.025 center tc rgb (words(offscale) == 1 ? color(word(offscale, 1)) : 'black') font ',10'
  set title title offset 0, 0.6
} else {
  set yrange [0:*]
}

if (nseeds > 1) {
  plot for [k in kernels] rows(k) using 1:3:4 with filledcurves lc rgb color(k) notitle, \
       for [k in kernels] rows(k) using 1:2 with linespoints pt 7 ps 0.5 lw 2 lc rgb color(k) title title_of(k)
} else {
  plot for [k in kernels] rows(k) using 1:2 with linespoints pt 7 ps 0.5 lw 2 lc rgb color(k) title title_of(k)
}
