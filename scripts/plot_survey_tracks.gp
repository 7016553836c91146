# The online survey study (docs/design.md §4.11): the legs each strategy flew
# up to its stop, over the truth of two fields, with the A* plan at the stop
# (white-outlined) and the start and goal. One row per field, one panel per
# strategy. Inputs: survey_tracks.csv (...,strategy,leg,from_x,from_y,to_x,to_y,end),
# survey_plans.csv (...,strategy,plan,legs,vertex,x,y) and survey_fields.csv
# (kernel,strategy,scenario,field,stopped,legs,...), each truth's .asc.
# Usage: gnuplot -e "data='reports/data'; tables='reports/tables'; fields='a#1 b#1'; truths='scenarios/a.asc scenarios/b.asc'; out='reports/figures/survey_tracks.png'" scripts/plot_survey_tracks.gp
if (!exists("data")) data = 'reports/data'
if (!exists("tables")) tables = 'reports/tables'
if (!exists("strategies")) strategies = 'lawnmower_stop variance path_aware'
if (!exists("out")) out = 'reports/figures/survey_tracks.png'
nfield = words(fields)
if (out[strlen(out)-2:] eq 'svg') { set terminal svg size 1260,420*nfield+60 dynamic font 'sans,11' } else { set terminal pngcairo size 1260,420*nfield+60 font 'sans,11' }
set output out
set termoption noenhanced
set palette defined (0 '#f7f7f7', 1 '#4a4a4a')
set cbrange [0:1]
unset colorbox
set size ratio -1
set autoscale xfix
set autoscale yfix
set tics out font ',9'
set datafile separator whitespace
kernel = system(sprintf("awk -F, 'NR == 2 { print $1 }' '%s/survey_fields.csv'", tables))
# The strategy's trace: lawnmower_stop reads the lawnmower's legs.
flown(s) = s eq 'lawnmower_stop' ? 'lawnmower' : s
stop_legs(f, s) = system(sprintf("awk -F, '$1 == \"%s\" && $2 == \"%s\" && $4 == \"%s\" { print $6 }' '%s/survey_fields.csv'", kernel, s, f, tables)) + 0
legs(f, s) = sprintf("< awk -F, '$2 == \"%s\" && $4 == \"%s\" && $5 == \"%s\" && $6 <= %d { print $7, $8, $9 - $7, $10 - $8 }' '%s/survey_tracks.csv'", f, kernel, flown(s), stop_legs(f, s), data)
plan(f, s) = sprintf("< awk -F, '$2 == \"%s\" && $4 == \"%s\" && $5 == \"%s\" && $7 == %d { print $9, $10 }' '%s/survey_plans.csv'", f, kernel, flown(s), stop_legs(f, s), data)
set multiplot layout nfield, words(strategies) title sprintf('Online surveys, kernel %s: legs flown up to the stop (arrows) and the plan there (red), over the truth', kernel)
do for [i=1:nfield] {
  f = word(fields, i)
  truth = word(truths, i)
  n = system(sprintf("awk 'tolower($1)==\"nrows\"{print $2}' %s", truth)) + 0
  cell = system(sprintf("awk 'tolower($1)==\"cellsize\"{print $2}' %s", truth)) + 0
  do for [s in strategies] {
    set title sprintf('%s, %s: %d legs', f, s, stop_legs(f, s)) font ',10'
    plot truth matrix skip 6 using (($1+0.5)*cell):((n-$2-0.5)*cell):3 with image notitle, \
         legs(f, s) using 1:2:3:4 with vectors head filled size 3,20 lw 1.2 lc rgb '#1f77b4' notitle, \
         plan(f, s) using 1:2 with lines lw 4.5 lc rgb 'white' notitle, \
         plan(f, s) using 1:2 with lines lw 2.2 lc rgb '#d62728' notitle
  }
}
unset multiplot
