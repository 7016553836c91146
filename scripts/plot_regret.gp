# One scenario's regret study (A*, α = 0.75, planned paths, by default), two
# panels sharing the survey-turn axis, one colour per kernel:
#  top:    safety-first relative regret of the path planned on the kernel's GP
#          field (0 = the oracle, the same planner on the ground truth), in %:
#          mean over the seeds with a safe, solved plan, min–max band. Where no
#          seed has one the value is NaN and the line and band break there:
#          nothing is drawn across a checkpoint without data.
#  bottom: unsafe rate, the % of seeds whose planned path crosses a truth
#          obstacle, and (open triangles, only where not 0) the % of seeds
#          with no plan; points dodged sideways per kernel so that equal rates
#          stay visible.
# Input: kernel_regret_summary.csv, read by column name (scenario, kernel,
# alpha, turn, planner, phase, regret_mean, regret_min, regret_max,
# unsafe_rate, unsolved_rate); kernel_labels.csv and planners.csv beside it
# for the legend and the title.
# Usage: gnuplot -e "summary='reports/data/kernel_regret_summary.csv'; scenario='b'; out='reports/figures/regret_b.png'" scripts/plot_regret.gp
if (!exists("summary")) summary = 'reports/data/kernel_regret_summary.csv'
# The planner's title from the path study's planners.csv beside the summary, else its name.
if (!exists("planners")) planners = summary[1:strstrt(summary, 'kernel_regret_summary.csv') - 1].'planners.csv'
set loadpath 'scripts' '.'  # from the repository's root, as the pipeline runs it, or from scripts/
load 'planners.gp'           # planner_names(f), planner_title(f, p)
title_of(p) = planner_title(planners, p)
if (!exists("scenario")) scenario = 'b'
if (!exists("alpha")) alpha = '0.75'
if (!exists("planner")) planner = 'astar'
if (!exists("phase")) phase = 'planned'
if (!exists("out")) out = sprintf('reports/figures/regret_%s.png', scenario)

if (out[strlen(out)-2:] eq 'svg') { set terminal svg size 900,760 dynamic font 'sans,12' } else { set terminal pngcairo size 900,760 font 'sans,12' }
set output out
set datafile separator ','

# Every column the figure reads must be in the header: say which are not, once.
missing = system(sprintf("awk -F, -v need='scenario kernel alpha turn planner phase regret_mean regret_min regret_max unsafe_rate unsolved_rate' 'NR == 1 { for (i = 1; i <= NF; i++) have[$i] = 1; n = split(need, w, \" \"); for (j = 1; j <= n; j++) if (!(w[j] in have)) printf \"%%s \", w[j]; exit }' '%s'", summary))
if (missing ne '') { print sprintf('plot_regret.gp: %s lacks the column(s) %s', summary, missing); exit status 1 }
# The rows of one kernel, columns picked by name in the order given in `want`
# (comma-separated on output). A row with a NaN in any of them becomes an
# empty line, which breaks lines and bands there. A missing column stops the
# figure with a message.
pick = 'NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; n = split(want " scenario kernel alpha planner phase", w, " "); ' . \
       'for (j = 1; j <= n; j++) if (!(w[j] in col)) { print "plot_regret.gp: no column " w[j] " in " FILENAME > "/dev/stderr"; exit 1 } ' . \
       'n = split(want, w, " "); next } ' . \
       '$col["scenario"] == s && $col["kernel"] == k && $col["alpha"] == a && $col["planner"] == p && $col["phase"] == ph { ' . \
       'line = ""; for (j = 1; j <= n; j++) { v = $col[w[j]]; if (tolower(v) ~ /nan/) { line = ""; break } line = line (j > 1 ? "," : "") v } print line }'
rows(k, want) = sprintf("< awk -F, -v s='%s' -v k='%s' -v a='%s' -v p='%s' -v ph='%s' -v want='%s' '%s' '%s'", \
                        scenario, k, alpha, planner, phase, want, pick, summary)
kernels = system(sprintf("awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; next } $col[\"scenario\"] == \"%s\" && !seen[$col[\"kernel\"]]++ { printf \"%%s \", $col[\"kernel\"] }' '%s'", scenario, summary))
turns = system(sprintf("awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; next } $col[\"scenario\"] == \"%s\" && !seen[$col[\"turn\"]]++ { printf \"%%s \", $col[\"turn\"] }' '%s'", scenario, summary))
if (words(kernels) == 0) { print sprintf("plot_regret.gp: no rows for scenario %s in %s", scenario, summary); exit status 1 }
# Legend text: the kernel's label (lib/safepath/gp/kernels.def, or derived for an
# expression) from the kernel_labels.csv kernel_rmse writes beside the summary;
# the kernel's name if there is none.
if (!exists("labels")) labels = system(sprintf("dirname '%s'", summary)) . '/kernel_labels.csv'
set loadpath 'scripts' '.'  # from the repository's root, as the pipeline runs it, or from scripts/
load 'kernels.gp'            # color(k), label(k)

# The x axis: the checkpoints only, a tick at each of them (labelled in the
# bottom panel only).
last = 0
do for [t in turns] { if (t + 0 > last) { last = t + 0 } }
set xrange [0:last + 1]
set grid
set style fill transparent solid 0.18 noborder
nk = words(kernels)
# Sideways offset of kernel i in the unsafe panel, in turns.
dodge(i) = (i - 0.5 * (nk + 1)) * 0.45

set multiplot title sprintf('Scenario %s: paths planned on each kernel''s GP field vs survey turn (%s, α = %s, %s)', scenario, title_of(planner), alpha, phase)
set lmargin 10
set rmargin 3
# Top panel: regret.
set origin 0, 0.50
set size 1, 0.46
set xtics () nomirror
do for [t in turns] { set xtics add ('' t + 0) }
set title 'relative regret: mean and min–max over the seeds with a safe, solved plan (a gap: no seed had one)' font ',11'
set ylabel 'relative regret (C − C*) / C* (%)'
# Regret is >= 0 for A*: the axis starts at (just below) 0 unless the data go below, and
# spans at least 1 % (gnuplot would centre an all-zero panel on 0).
yr = system(sprintf("awk -F, -v s='%s' -v a='%s' -v p='%s' -v ph='%s' 'NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; next } $col[\"scenario\"] == s && $col[\"alpha\"] == a && $col[\"planner\"] == p && $col[\"phase\"] == ph { lo = $col[\"regret_min\"]; hi = $col[\"regret_max\"]; if (tolower(lo) !~ /nan/ && 100 * lo < ymin) ymin = 100 * lo; if (tolower(hi) !~ /nan/ && 100 * hi > ymax) ymax = 100 * hi } END { print ymin + 0, ymax + 0 }' '%s'", scenario, alpha, planner, phase, summary))
ylo = real(word(yr, 1))
yhi = real(word(yr, 2))
yhi = yhi > 1 ? 1.05 * yhi : 1
# A little room below 0 so that points at 0 are not hidden by the border.
set yrange [ylo < 0 ? 1.05 * ylo : -0.03 * yhi : yhi]
set xzeroaxis lt -1
unset key
plot for [k in kernels] rows(k, 'turn regret_min regret_max') using 1:(100*$2):(100*$3) with filledcurves lc rgb color(k) notitle, \
     for [k in kernels] rows(k, 'turn regret_mean') using 1:(100*$2) with linespoints pt 7 ps 0.7 lw 2 lc rgb color(k) notitle
# Bottom panel: unsafe rate, and the seeds without a plan where there are any.
set origin 0, 0
set size 1, 0.52
set xtics () nomirror
do for [t in turns] { set xtics add (t t + 0) }
set title 'plans crossing a truth obstacle (●, solid) and seeds without a plan (▽, where any)' font ',11'
set xlabel 'lawnmower turns completed (turns)'
set ylabel 'share of seeds (%)'
set yrange [-5:105]
set ytics 0, 25, 100
set key outside bottom center horizontal font ',10'
plot for [i = 1:nk] rows(word(kernels, i), 'turn unsafe_rate') using ($1 + dodge(i)):(100*$2) with linespoints pt 7 ps 0.8 lw 1.5 lc rgb color(word(kernels, i)) title label(word(kernels, i)), \
     for [i = 1:nk] rows(word(kernels, i), 'turn unsolved_rate') using ($1 + dodge(i)):($2 > 0 ? 100*$2 : NaN) with points pt 10 ps 1.2 lc rgb color(word(kernels, i)) notitle
unset multiplot
