# The unsurveyed cells of a coverage grid (ESRI ASCII, 1 = surveyed) as a few
# rectangles, for gnuplot to veil with `with boxxy` fill transparent: one
# rectangle per run of unsurveyed cells along a row, and rows whose runs are
# the same merged into one, so a lawnmower's unsurveyed band is a rectangle or
# two instead of one translucent image pixel per cell (which pngcairo draws
# about ten times slower than an opaque palette image). Output rows:
#   x y xlow xhigh ylow yhigh
# in the figure's cell coordinates: cell (i, j) is [i-0.5, i+0.5] x [j-0.5, j+0.5],
# j = 0 the northern row (the first of the file), as plot_extrapolation.gp draws.
function flush(   k, n, parts, lo, hi) {
  if (prev == "") return
  n = split(prev, parts, " ")
  for (k = 1; k + 1 <= n; k += 2) {
    lo = parts[k]; hi = parts[k + 1]
    printf "%g %g %g %g %g %g\n", (lo + hi) / 2, (top + row - 1) / 2, lo - 0.5, hi + 0.5, top - 0.5, row - 1 + 0.5
  }
}
tolower($1) ~ /^(ncols|nrows|xllcorner|yllcorner|xllcenter|yllcenter|cellsize|nodata_value)$/ { next }
{
  runs = ""; start = -1
  for (i = 1; i <= NF + 1; i++) {
    open = i <= NF && $i < 0.5
    if (open && start < 0) start = i - 1
    if (!open && start >= 0) { runs = runs (runs == "" ? "" : " ") start " " (i - 2); start = -1 }
  }
  if (runs != prev) { flush(); prev = runs; top = row }
  row++
}
END { flush() }
