# The six scenario fields side by side (paper Fig. 1).
# Usage: gnuplot -e "dir='scenarios'; out='reports/figures/scenarios.png'" scripts/plot_scenarios.gp
if (!exists("dir")) dir = 'scenarios'
if (!exists("out")) out = 'reports/figures/scenarios.png'
if (!exists("ids")) ids = 'a b c d e f'
if (!exists("title")) title = 'Synthetic seabed-complexity scenarios (colour: complexity 0-1; axes in m)'
if (!exists("layout_rows")) layout_rows = 2

if (out[strlen(out)-2:] eq 'svg') {
  set terminal svg size 1500,500*layout_rows dynamic font 'sans,12'
} else {
  set terminal pngcairo size 1500,500*layout_rows font 'sans,12'
}
set output out
# Parula-like map: deep blue (low complexity) to yellow (high), as the paper.
set palette defined (0 '#352a87', 0.15 '#0363e1', 0.35 '#1485d4', 0.55 '#06a7c6', 0.7 '#38b99e', 0.85 '#c4b95c', 1 '#f9fb0e')
set cbrange [0:1]
set size ratio -1
set tics out
unset key
set multiplot layout layout_rows,3 title title
do for [i=1:words(ids)] {
  id = word(ids, i)
  f = sprintf('%s/%s.asc', dir, id)
  # Header: 5 lines; rows are north first; cells are 1 m. Cells are drawn at
  # their (column, row) indices, the axes placed so that cell (i, j) covers
  # [i, i+1] x [n-j-1, n-j] m: a plain `using 1:2:3` image, five times faster
  # than coordinates computed per cell.
  nrows = system(sprintf("awk 'tolower($1)==\"nrows\"{print $2}' %s", f)) + 0
  set xrange [-0.5:nrows-0.5]
  set yrange [nrows-0.5:-0.5]
  set xtics ()
  set for [v=0:nrows:64] xtics add (sprintf('%d', v) v - 0.5)
  set ytics ()
  set for [v=0:nrows:64] ytics add (sprintf('%d', v) nrows - v - 0.5)
  name = system(sprintf("sed -n 's/.*\"name\": \"\\(.*\\)\".*/\\1/p' %s/%s.json", dir, id))
  set title sprintf('%s) %s', id, name)
  plot f matrix skip 5 using 1:2:3 with image
}
unset multiplot
