# Planned vs executed path of the vessel simulator (bench/follow).
# Usage:
#   gnuplot -e "planned='planned.csv'; executed='executed.csv'; out='follow.png'" scripts/plot_follow.gp
# Optional: title='...', xmax=256, ymax=256 (field size in metres; default: autoscale).
# planned: CSV with header x_m,y_m; executed: follow's trajectory CSV; both read by column name (x_m, y_m).
if (!exists("planned") || !exists("executed")) {
  print "plot_follow.gp: set planned='...' and executed='...' with -e"; exit status 1
}
if (!exists("out")) out = 'follow.png'
if (!exists("title")) title = 'Planned vs executed path'
set terminal pngcairo size 900,900 enhanced font 'Sans,11'
set output out
set datafile separator ','
set datafile columnheaders  # the first line names the columns: `using` reads them by name
set title title
set xlabel 'x (m)'
set ylabel 'y (m)'
set size ratio -1
set grid
set key top left box opaque
if (exists("xmax")) set xrange [0:xmax]
if (exists("ymax")) set yrange [0:ymax]
plot planned using "x_m":"y_m" with linespoints lw 2 pt 7 ps 0.4 lc rgb '#1f77b4' title 'planned', \
     executed using "x_m":"y_m" with lines lw 2 lc rgb '#d62728' title 'executed'
