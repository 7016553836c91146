# The candidate kernel (the first of --kernels) against the best baseline,
# field by field (lib/safepath/study/analysis/kernel_paired.hpp): one panel per quantity, one
# dot per field at its difference candidate − baseline (jittered sideways;
# blue below 0, the candidate better; red above, worse; grey equal), the
# median difference as a thick line and 0 as a thin black one. Both
# quantities are lower-is-better:
#  left:  the RMSE at the last recorded turn;
#  right: the safety-first outcome of the A* plans compared cell by cell in
#         the pair, averaged over the field's checkpoints: −1 = the
#         candidate's plan the better at every checkpoint, +1 = the baseline's.
# The baseline of each panel is the one with the lowest mean over fields of
# that quantity, so the two panels may name different baselines.
# Input: kernel_paired_fields.csv, read by column name (quantity, candidate,
# baseline, field, difference); kernel_labels.csv beside it for the names.
# Usage: gnuplot -e "fields='reports/compare-kernels/data/kernel_paired_fields.csv'; out='reports/compare-kernels/figures/paired.png'" scripts/plot_paired.gp
if (!exists("fields")) fields = 'reports/compare-kernels/data/kernel_paired_fields.csv'
if (!exists("out")) out = 'reports/compare-kernels/figures/paired.png'

if (out[strlen(out)-2:] eq 'svg') { set terminal svg size 1100,600 dynamic font 'sans,12' } else { set terminal pngcairo size 1100,600 font 'sans,12' }
set output out
set datafile separator ','

# Every column the figure reads must be in the header: say which are not, once.
missing = system(sprintf("awk -F, -v need='quantity candidate baseline field difference' 'NR == 1 { for (i = 1; i <= NF; i++) have[$i] = 1; n = split(need, w, \" \"); for (j = 1; j <= n; j++) if (!(w[j] in have)) printf \"%%s \", w[j]; exit }' '%s'", fields))
if (missing ne '') { print sprintf('plot_paired.gp: %s lacks the column(s) %s', fields, missing); exit status 1 }
# Column `c` of the first row of quantity q ('' if none).
first(q, c) = system(sprintf("awk -F, -v q='%s' -v c='%s' 'NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; next } $col[\"quantity\"] == q { print $col[c]; exit }' '%s'", q, c, fields))
# The fields of quantity q as "jitter,difference,colour": the jitter spreads
# the k-th dot by the golden ratio's fractional multiples, so dots never stack
# and a rerun draws the same figure.
rows(q) = sprintf("< awk -F, -v q='%s' 'NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; next } $col[\"quantity\"] == q { k++; d = $col[\"difference\"] + 0; x = (k * 0.6180339887) %% 1 - 0.5; printf \"%%.4f,%%s,%%d\\n\", 0.6 * x, $col[\"difference\"], (d < 0 ? 2062260 : (d > 0 ? 14034728 : 8355711)) }' '%s'", q, fields)
# "better / equal / worse" counts of quantity q.
counts(q) = system(sprintf("awk -F, -v q='%s' 'NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; next } $col[\"quantity\"] == q { d = $col[\"difference\"] + 0; b += d < 0; e += d == 0; w += d > 0 } END { printf \"%%d better, %%d equal, %%d worse\", b, e, w }' '%s'", q, fields))
n_of(q) = int(system(sprintf("awk -F, -v q='%s' 'NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; next } $col[\"quantity\"] == q { n++ } END { print n + 0 }' '%s'", q, fields)))
if (n_of('final_rmse') + n_of('outcome') == 0) { print sprintf('plot_paired.gp: no fields in %s (one kernel only: no baseline)', fields); exit status 1 }
# Legend text: the kernel's label from the kernel_labels.csv kernel_rmse
# writes beside the data; the kernel's name if there is none.
if (!exists("labels")) labels = system(sprintf("dirname '%s'", fields)) . '/kernel_labels.csv'
set loadpath 'scripts' '.'  # from the repository's root, as the pipeline runs it, or from scripts/
load 'kernels.gp'            # color(k), label(k)

candidate = first('outcome', 'candidate')
if (candidate eq '') { candidate = first('final_rmse', 'candidate') }
set multiplot layout 1, 2 title sprintf('%s against the best baseline, field by field (a dot per field, spread sideways; below 0: %s better)', label(candidate), candidate)
set grid ytics
set xrange [-0.5:0.5]
unset xtics
unset xlabel
set key below font ',10'
do for [q in 'final_rmse outcome'] {
  n = n_of(q)
  base = first(q, 'baseline')
  if (q eq 'final_rmse') {
    set title sprintf("final RMSE against %s\nat the last recorded turn (a fixed field: mean over the seeds it ran)\n%s", base eq '' ? '–' : label(base), n > 0 ? counts(q) : 'no RMSE rows') font ',11'
    set ylabel 'RMSE difference, candidate − baseline'
  } else {
    set title sprintf("safety-first outcome against %s\n−1: the candidate's plan better at every checkpoint, +1: worse\n%s", base eq '' ? '–' : label(base), n > 0 ? counts(q) : 'no outcome rows') font ',11'
    set ylabel 'outcome difference, candidate − baseline'
    set yrange [-1.1:1.1]
  }
  if (n > 0) {
    stats rows(q) using 2 nooutput
    m = STATS_median
    # The RMSE axis spans the dots and 0 with a margin (an all-zero panel some height around 0).
    if (q eq 'final_rmse') {
      lo = STATS_min < 0 ? STATS_min : 0
      hi = STATS_max > 0 ? STATS_max : 0
      pad = hi > lo ? 0.08 * (hi - lo) : 1e-3
      set yrange [lo - pad:hi + pad]
    }
    plot m with lines lw 3 lc rgb '#ff7f0e' title sprintf('median %.3g', m), \
         0 with lines lt -1 lw 1 title 'zero', \
         rows(q) using 1:2:3 with points pt 7 ps 1.0 lc rgb variable notitle
  } else {
    set yrange [-1:1]
    plot 0 with lines lt -1 lw 1 title 'zero'
  }
}
unset multiplot
