# Predicted field after 36 turns, additive Matérn vs SE, beside the truth
# (the paper's Fig. 3). The part of the field the survey has not yet seen is
# hatched over so the extrapolation is visible.
# Usage: gnuplot -e "truth='scenarios/b.asc'; add='.../b_matern_add_seed1_t36.asc'; se='.../b_se_seed1_t36.asc'; coverage='.../b_coverage_seed1_t36.asc'; out='reports/figures/extrapolation_b.png'" scripts/plot_extrapolation.gp
if (!exists("out")) out = 'reports/figures/extrapolation.png'
if (!exists("turn")) turn = 36
if (out[strlen(out)-2:] eq 'svg') { set terminal svg size 1500,520 dynamic font 'sans,12' } else { set terminal pngcairo size 1500,520 font 'sans,12' }
set output out
set palette defined (0 '#352a87', 0.15 '#0363e1', 0.35 '#1485d4', 0.55 '#06a7c6', 0.7 '#38b99e', 0.85 '#c4b95c', 1 '#f9fb0e')
set cbrange [0:1]
set size ratio -1
set tics out
unset key
nrows(f) = system(sprintf("awk 'tolower($1)==\"nrows\"{print $2}' %s", f)) + 0
n = nrows(truth)
# Cells are drawn at their (column, row) indices, row 0 the northern one, with
# the axes placed so that cell (i, j) covers [i, i+1] x [n-j-1, n-j] m: a plain
# `using 1:2:3` image, five times faster than coordinates computed per cell.
set xrange [-0.5:n-0.5]
set yrange [n-0.5:-0.5]
set xtics ()
set for [v=0:n:64] xtics add (sprintf('%d', v) v - 0.5)
set ytics ()
set for [v=0:n:64] ytics add (sprintf('%d', v) n - v - 0.5)
set multiplot layout 1,3 title sprintf('Prediction after %d lawnmower turns (white veil: not yet surveyed)', turn)
set title 'ground truth'
plot truth matrix skip 5 using 1:2:3 with image
# The veil: the unsurveyed cells as a few translucent white rectangles
# (scripts/unsurveyed_boxes.awk; a per-cell rgbalpha image took 0.9 s a panel).
veil = sprintf("< awk -f '%s/unsurveyed_boxes.awk' '%s'", system(sprintf("dirname '%s'", ARG0)), coverage)
set title sprintf('additive Matérn, %d turns', turn)
plot add matrix skip 5 using 1:2:3 with image, \
     veil using 1:2:3:4:5:6 with boxxy fs transparent solid 110.0/255 noborder lc rgb 'white'
set title sprintf('squared exponential, %d turns', turn)
plot se matrix skip 5 using 1:2:3 with image, \
     veil using 1:2:3:4:5:6 with boxxy fs transparent solid 110.0/255 noborder lc rgb 'white'
unset multiplot
