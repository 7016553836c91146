# What more clusters would buy (docs/design.md §4.7, Clusters): each claim's
# 95 % interval width over fields against the number of clusters, the
# clusters drawn with replacement from the claim's own (kind "resampled"),
# and the run's own width at its own count (kind "observed", a dot). One
# panel per study: the kernel claims, the path claims, the regret claim.
# Columns of <study>_fields_widths.csv by name: claim,kind,clusters,width.
# Usage: gnuplot -e "tables='reports/tables'; out='reports/figures/interval_width.png'" scripts/plot_interval_width.gp
if (!exists("tables")) tables = 'reports/tables'
if (!exists("out")) out = 'reports/figures/interval_width.png'
if (out[strlen(out)-2:] eq 'svg') { set terminal svg size 1400,460 dynamic font 'sans,11' } else { set terminal pngcairo size 1400,460 font 'sans,11' }
set output out
set termoption noenhanced
set datafile separator ','
set grid
# The claims of one study's widths file, in file order.
claims(f) = system(sprintf("awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next } !seen[$c[\"claim\"]]++ { printf \"%%s \", $c[\"claim\"] }' '%s' 2>/dev/null", f))
# clusters,width of one claim's rows of one kind
rows(f, k, kind) = sprintf("< awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next } $c[\"claim\"] == \"%s\" && $c[\"kind\"] == \"%s\" { print $c[\"clusters\"] \",\" $c[\"width\"] }' '%s'", k, kind, f)
set multiplot layout 1,3 title 'Width of the 95 % interval over fields against the number of independent clusters'
set xlabel 'clusters (families and real rasters)'
set ylabel 'interval width'
set xrange [0:41]
set yrange [0:1]
set key top right
do for [study in "kernel path regret"] {
  f = sprintf('%s/%s_fields_widths.csv', tables, study)
  cs = claims(f)
  set title study . ' claims'
  if (strlen(cs) == 0) {
    set label 1 'no claim judged over several clusters' at graph 0.5, 0.5 center
    plot 2 notitle
    unset label 1
  } else {
    plot for [i = 1:words(cs)] rows(f, word(cs, i), 'resampled') using 1:2 with lines lw 2 lc i title word(cs, i), \
         for [i = 1:words(cs)] rows(f, word(cs, i), 'observed') using 1:2 with points pt 7 ps 1.3 lc i notitle
  }
}
unset multiplot
