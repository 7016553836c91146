# Planned and executed paths of every planner of the study (planners.csv in
# the data folder above paths/) over the GP-predicted field for four values
# of α (the paper's Fig. 8, scenario c).
# Usage: gnuplot -e "field='reports/data/fields/c_matern_add_seed1_final.asc'; paths='reports/data/paths'; scenario='c'; seed='1'; out='reports/figures/paths_c.png'" scripts/plot_paths_scenario.gp
if (!exists("scenario")) scenario = 'c'
if (!exists("seed")) seed = '1'
if (!exists("alphas")) alphas = '0 0.75 2 1000'
if (!exists("out")) out = sprintf('reports/figures/paths_%s.png', scenario)
if (out[strlen(out)-2:] eq 'svg') { set terminal svg size 1200,1200 dynamic font 'sans,12' } else { set terminal pngcairo size 1200,1200 font 'sans,12' }
set output out
set palette defined (0 '#352a87', 0.15 '#0363e1', 0.35 '#1485d4', 0.55 '#06a7c6', 0.7 '#38b99e', 0.85 '#c4b95c', 1 '#f9fb0e')
set cbrange [0:1]
set size ratio -1
set autoscale xfix
set autoscale yfix
set tics out
set key outside bottom center horizontal font ',10' maxrows 2
n = system(sprintf("awk 'tolower($1)==\"nrows\"{print $2}' %s", field)) + 0
cell = system(sprintf("awk 'tolower($1)==\"cellsize\"{print $2}' %s", field)) + 0
set datafile separator whitespace
# Path CSVs are comma-separated, the .asc grid is not: read paths through tr.
f(a, p, ph) = sprintf("< tr , ' ' < %s/%s_%s_a%s_seed%s_%s.csv", paths, scenario, p, a, seed, ph)
if (!exists("planners")) planners = paths.'/../planners.csv'
names = system(sprintf("awk -F, 'NR>1{printf \"%%s \", $1}' %s", planners))
title_of(p) = system(sprintf("awk -F, '$1==\"%s\"{print $2}' %s", p, planners))
planned_colour = '#1f4e9c #c0392b #1e8449 #e67e22 #5d6d7e'
executed_colour = '#f1c40f #7d3c98 #48c9b0 #f5b7b1 #abb2b9'
np = words(names)
set multiplot layout 2,2 title sprintf('Scenario %s: planned and executed paths over the GP-predicted complexity', scenario)
do for [i=1:words(alphas)] {
  a = word(alphas, i)
  set title sprintf('α = %s', a)
  plot field matrix skip 5 using (($1+0.5)*cell):((n-$2-0.5)*cell):3 with image notitle, \
       for [k=1:np] f(a,word(names,k),'planned') using 1:2 every ::1 with lines lw 2.5 lc rgb word(planned_colour,k) title title_of(word(names,k)).' planned', \
       for [k=1:np] f(a,word(names,k),'executed') using 1:2 every ::1 with lines lw 1.5 dt 2 lc rgb word(executed_colour,k) title title_of(word(names,k)).' executed'
}
unset multiplot
