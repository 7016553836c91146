# Metres the vessel drove through ground-truth obstacles (truth cells above the
# obstacle threshold) when following the path planned on each kernel's GP
# field, vs survey turn (A*, alpha = 0.75, executed; mean over seeds), one panel
# per scenario. Columns of kernel_regret_summary.csv are read by name
# (scenario, kernel, alpha, turn, planner, phase, unsafe_m_mean, unsafe_m_min,
# unsafe_m_max); a NaN breaks the line there.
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
# Every column the figure reads must be in the header: say which are not, once.
missing = system(sprintf("awk -F, -v need='scenario kernel alpha turn planner phase unsafe_m_mean unsafe_m_min unsafe_m_max' 'NR == 1 { for (i = 1; i <= NF; i++) have[$i] = 1; n = split(need, w, \" \"); for (j = 1; j <= n; j++) if (!(w[j] in have)) printf \"%%s \", w[j]; exit }' '%s'", summary))
if (missing ne '') { print sprintf('plot_unsafe.gp: %s lacks the column(s) %s', summary, missing); exit status 1 }
# The values of column c in order of first appearance.
distinct(c) = system(sprintf("awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; next } !seen[$col[\"%s\"]]++ { printf \"%%s \", $col[\"%s\"] }' '%s'", c, c, summary))
scenarios = distinct('scenario')
kernels = distinct('kernel')
# Legend text: the kernel's label (lib/safepath/gp/kernels.def, or derived for an
# expression) from the kernel_labels.csv kernel_rmse writes beside the summary;
# the kernel's name if there is none.
if (!exists("labels")) labels = system(sprintf("dirname '%s'", summary)) . '/kernel_labels.csv'
set loadpath 'scripts' '.'  # from the repository's root, as the pipeline runs it, or from scripts/
load 'kernels.gp'            # color(k), label(k)
# The rows of one scenario and kernel, the columns in `want` picked by name
# (a row with a NaN among them becomes an empty line: a break in the line).
pick = 'NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; n = split(want " scenario kernel alpha planner phase", w, " "); ' . \
       'for (j = 1; j <= n; j++) if (!(w[j] in col)) { print "plot_unsafe.gp: no column " w[j] " in " FILENAME > "/dev/stderr"; exit 1 } ' . \
       'n = split(want, w, " "); next } ' . \
       '$col["scenario"] == s && $col["kernel"] == k && $col["alpha"] == a && $col["planner"] == p && $col["phase"] == "executed" { ' . \
       'line = ""; for (j = 1; j <= n; j++) { v = $col[w[j]]; if (tolower(v) ~ /nan/) { line = ""; break } line = line (j > 1 ? "," : "") v } print line }'
rows(s, k) = sprintf("< awk -F, -v s='%s' -v k='%s' -v a='%s' -v p='%s' -v want='turn unsafe_m_mean unsafe_m_min unsafe_m_max' '%s' '%s'", s, k, alpha, planner, pick, summary)
n = words(scenarios)
set multiplot layout (n > 3 ? 2 : 1), (n > 3 ? (n + 1) / 2 : n) title sprintf('Metres driven through ground-truth obstacles vs survey turn (%s, α = %s, executed)', title_of(planner), alpha)
do for [i = 1:n] {
  s = word(scenarios, i)
  set title sprintf('scenario %s', s)
  set xlabel 'lawnmower turns completed (turns)'
  set ylabel 'distance in obstacles (m)'
  set yrange [0:*]
  if (i == 1) { set key top right } else { unset key }
  plot for [k in kernels] rows(s, k) using 1:3:4 with filledcurves lc rgb color(k) notitle, \
       for [k in kernels] rows(s, k) using 1:2 with linespoints pt 7 ps 0.5 lw 2 lc rgb color(k) title label(k)
}
unset multiplot
