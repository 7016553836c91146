# Draws planned (or executed) paths over a complexity field.
#
#   gnuplot -e "field='scenarios/c.asc'; paths='a.csv r.csv'; titles='A* RRT*'; out='paths.png'" \
#           scripts/plot_paths.gp
#
# field : ESRI ASCII grid (.asc, north row first), values in [0,1]
# paths : space-separated list of path CSVs with a header line and x_m,y_m columns
# titles: optional, one word per path (default: the file names)
# out   : PNG to write (pngcairo); default paths.png
# title : optional plot title
# The field is in greys (light = low complexity) and each path in a saturated
# colour over a white outline, so that it stays visible over the whole map.
if (!exists("field")) { print "plot_paths.gp: set field='file.asc' with -e"; exit status 2 }
if (!exists("paths")) { paths = "" }
if (!exists("titles")) { titles = paths }
if (!exists("out")) { out = "paths.png" }
if (!exists("title")) { title = "" }

# Header of the .asc: ncols, nrows, xll*, yll*, cellsize (keys in any case).
hdr(key) = system(sprintf("awk 'tolower($1)==\"%s\"{print $2; exit}' '%s'", key, field))
ncols = int(hdr("ncols"))
nrows = int(hdr("nrows"))
cell = real(hdr("cellsize"))
# Lower-left corner; a *center header gives the centre of the lower-left cell.
x0 = (hdr("xllcorner") ne "") ? real(hdr("xllcorner")) : real(hdr("xllcenter")) - cell / 2
y0 = (hdr("yllcorner") ne "") ? real(hdr("yllcorner")) : real(hdr("yllcenter")) - cell / 2
nheader = int(system(sprintf("awk 'NF && $1 ~ /^[A-Za-z]/{n=NR} END{print n}' '%s'", field)))

set terminal pngcairo size 900,800 enhanced font "Sans,11"
set output out
set size ratio -1
set xrange [x0:x0 + ncols * cell]
set yrange [y0:y0 + nrows * cell]
set xlabel "x (m)"
set ylabel "y (m)"
set cblabel "complexity c (dimensionless)"
set cbrange [0:1]
set palette defined (0 "#f7f7f7", 1 "#4a4a4a")
colour = "#0050d0 #d0201a #00965a #e08a00 #b0309a #00a0c0"
set key outside bottom center horizontal
set title title noenhanced

# Matrix row 0 is the northernmost row of the file. White outlines of all
# paths first, then the paths.
path(i) = sprintf("< tr ',' ' ' < '%s'", word(paths, i))
plot field skip nheader matrix using (x0 + ($1 + 0.5) * cell):(y0 + (nrows - 0.5 - $2) * cell):3 \
       with image notitle, \
     for [i=1:words(paths)] path(i) skip 1 using 1:2 with lines lw 5 lc rgb "white" notitle, \
     for [i=1:words(paths)] path(i) skip 1 using 1:2 \
       with lines lw 2 lc rgb word(colour, (i - 1) % words(colour) + 1) title word(titles, i) noenhanced
