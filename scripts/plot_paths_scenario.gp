# Planned and executed paths of every planner of the study (planners.csv in
# the data folder above paths/) over the GP-predicted field for four values
# of α (the paper's Fig. 8, scenario c).
# The field is drawn in greys (light = low complexity, dark = obstacles) and
# every path in a saturated colour per planner over a white outline, so that
# each path stays visible over any part of the map; planned paths are solid,
# executed ones (the vessel's track) dashed in the same colour.
# Inputs: the final GP field of one seed (.asc), the polylines
# <paths>/<s>_<planner>_a<α>_seed<n>_{planned,executed}.csv (x_m,y_m).
# Usage: gnuplot -e "field='reports/data/fields/c_matern_add_seed1_final.asc'; paths='reports/data/paths'; scenario='c'; seed='1'; out='reports/figures/paths_c.png'" scripts/plot_paths_scenario.gp
if (!exists("scenario")) scenario = 'c'
if (!exists("seed")) seed = '1'
if (!exists("alphas")) alphas = '0 0.75 2 1000'
if (!exists("out")) out = sprintf('reports/figures/paths_%s.png', scenario)
if (out[strlen(out)-2:] eq 'svg') { set terminal svg size 1260,1200 dynamic font 'sans,12' } else { set terminal pngcairo size 1260,1200 font 'sans,12' }
set output out
set palette defined (0 '#f7f7f7', 1 '#4a4a4a')
set cblabel 'predicted complexity c (dimensionless)' font ',10' offset -0.5, 0
set rmargin 11
set cbrange [0:1]
set size ratio -1
set autoscale xfix
set autoscale yfix
set tics out
set xlabel 'x (m)'
set ylabel 'y (m)'
set key outside bottom center horizontal font ',10' maxrows 2
n = system(sprintf("awk 'tolower($1)==\"nrows\"{print $2}' %s", field)) + 0
cell = system(sprintf("awk 'tolower($1)==\"cellsize\"{print $2}' %s", field)) + 0
set datafile separator whitespace
# Path CSVs are comma-separated, the .asc grid is not: read paths through tr.
f(a, p, ph) = sprintf("< tr , ' ' < %s/%s_%s_a%s_seed%s_%s.csv", paths, scenario, p, a, seed, ph)
if (!exists("planners")) planners = paths.'/../planners.csv'
set loadpath 'scripts' '.'  # from the repository's root, as the pipeline runs it, or from scripts/
load 'planners.gp'           # planner_names(f), planner_title(f, p)
names = planner_names(planners)
title_of(p) = planner_title(planners, p)
# One colour per planner, none of them grey, for both phases.
colour = '#0050d0 #d0201a #00965a #e08a00 #b0309a'
np = words(names)
set multiplot layout 2,2 title sprintf('Scenario %s: planned and executed paths over the GP-predicted complexity', scenario)
do for [i=1:words(alphas)] {
  a = word(alphas, i)
  set title sprintf('α = %s', a)
  # White outlines of every path first, then the paths on top of them.
  plot field matrix skip 5 using (($1+0.5)*cell):((n-$2-0.5)*cell):3 with image notitle, \
       for [k=1:np] for [ph in 'planned executed'] f(a,word(names,k),ph) using 1:2 every ::1 with lines lw 5.5 lc rgb 'white' notitle, \
       for [k=1:np] f(a,word(names,k),'planned') using 1:2 every ::1 with lines lw 2.5 lc rgb word(colour,k) title title_of(word(names,k)).' planned', \
       for [k=1:np] f(a,word(names,k),'executed') using 1:2 every ::1 with lines lw 2 dt (14,8) lc rgb word(colour,k) title title_of(word(names,k)).' executed'
}
unset multiplot
