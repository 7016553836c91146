# How the executed-vs-planned gap depends on the hull and the LOS acceptance
# distance R (and the dilation), at α = 0.75, for every planner of the study,
# three panels over the same settings:
#  1. executed minus planned length, in % of planned;
#  2. executed minus planned cost, in % of planned
#     (a bar: the mean over seeds of the mean over the scenarios where both
#     paths exist; its error bar spans the seeds' min to max);
#  3. how many executed runs reached the goal: % of the runs, each bar
#     labelled "reached/runs" (runs: executed rows not `not_run`, counted
#     over every scenario and seed, as tables/sensitivity.md counts them).
# Inputs: sensitivity_wide.csv (read by column name: vessel_length_m,
# switch_distance_m, dilation_m, <planner>_{length,cost}_gap_pct_{mean,min,max}),
# and beside it planners.csv and paths_sensitivity.csv (the runs, for the
# counts: vessel_length_m, switch_distance_m, dilation_m, planner, phase,
# status, by name).
# Usage: gnuplot -e "data='reports/data/sensitivity_wide.csv'; out='reports/figures/sensitivity.png'" scripts/plot_sensitivity.gp
if (!exists("data")) data = 'reports/data/sensitivity_wide.csv'
if (!exists("out")) out = 'reports/figures/sensitivity.png'
dir = data[1:strstrt(data, 'sensitivity_wide.csv') - 1]
if (!exists("planners")) planners = dir.'planners.csv'
if (!exists("runs")) runs = dir.'paths_sensitivity.csv'
if (out[strlen(out)-2:] eq 'svg') { set terminal svg size 1000,1050 dynamic font 'sans,11' } else { set terminal pngcairo size 1000,1050 font 'sans,11' }
set output out
set datafile separator ','
set datafile missing 'nan'
set datafile columnheaders
set loadpath 'scripts' '.'  # from the repository's root, as the pipeline runs it, or from scripts/
load 'planners.gp'           # planner_names(f), planner_title(f, p), planner_colours
names = planner_names(planners)
title_of(p) = planner_title(planners, p)
np = words(names)
colours = planner_colours

# The study's own dilation is the one most settings share; a setting with
# another one says so in its tick.
main_dilation = system(sprintf("awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == \"dilation_m\") c = i; next } { n[$c + 0]++ } END { for (d in n) if (n[d] > best) { best = n[d]; m = d } print m }' '%s'", data)) + 0
tick(l, r, d) = sprintf("%g m hull\nR = %g m", l, r).(d == main_dilation ? '' : sprintf("\ndilation %g m", d))
gap(p, m, stat) = column(p.'_'.m.'_gap_pct_'.stat)

# Per setting (in the order of sensitivity_wide.csv, matched on hull, R and
# dilation) and planner: reached and runs. Output: setting index, planner
# index, reached (arrived: reached or captured), runs.
count_prog = 'FNR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; next } ' . \
             'NR == FNR { key = ($col["vessel_length_m"] + 0) "/" ($col["switch_distance_m"] + 0) "/" ($col["dilation_m"] + 0); index_of[key] = FNR - 2; next } ' . \
             '$col["phase"] == "executed" && $col["status"] != "not_run" { ' . \
             'key = ($col["vessel_length_m"] + 0) "/" ($col["switch_distance_m"] + 0) "/" ($col["dilation_m"] + 0); ' . \
             'if (!(key in index_of)) next; k = index_of[key] SUBSEP $col["planner"]; n[k]++; r[k] += ($col["status"] == "reached" || $col["status"] == "captured") } ' . \
             'END { np = split(names, p, " "); for (key in index_of) for (j = 1; j <= np; j++) { k = index_of[key] SUBSEP p[j]; if (k in n) print index_of[key] "," j "," r[k] + 0 "," n[k] } }'
counts = sprintf("< { echo setting,planner,reached,runs; awk -F, -v names='%s' '%s' '%s' '%s' | sort -t, -k1,1n -k2,2n; }", names, count_prog, data, runs)
have_runs = system(sprintf("test -r '%s' && echo 1 || echo 0", runs)) + 0

stats data using 1 nooutput
nset = STATS_records
set xrange [-0.6:nset - 0.4]
# Bar j of np in a cluster (histogram style, gap 1) sits at this offset.
bar_x(i, j) = i + (j - 0.5 * (np + 1)) / (np + 1)
set style data histograms
set style histogram errorbars gap 1 lw 1
set style fill solid 0.9 border -1
set boxwidth 0.9
set grid ytics
set key top left
# Zero is the planned path: bars above it are executed longer / costlier.
set xzeroaxis lt -1 lw 1.5
set lmargin 11
set rmargin 3

set multiplot title 'Executed vs planned paths at α = 0.75, by hull length and LOS acceptance distance R'
set origin 0, 0.68
set size 1, 0.29
set ylabel 'length: executed − planned (%)'
# The settings are named under the bottom panel only.
set xtics 0, 1, nset - 1 format '' nomirror
set bmargin 1
plot for [k=1:np] data using (gap(word(names,k),'length','mean')):(gap(word(names,k),'length','min')):(gap(word(names,k),'length','max')) \
     lc rgb word(colours,k) title title_of(word(names,k))
set origin 0, 0.40
set size 1, 0.29
set ylabel 'cost: executed − planned (%)'
unset key
plot for [k=1:np] data using (gap(word(names,k),'cost','mean')):(gap(word(names,k),'cost','min')):(gap(word(names,k),'cost','max')) \
     lc rgb word(colours,k) title title_of(word(names,k))

# Bottom: goal reached, bars at the same places as the histograms' above.
set origin 0, 0
set size 1, 0.41
set xtics format '%g'
set bmargin 5
set title 'executed runs that reached the goal (label: reached / runs)' font ',10' offset 0, -0.7
set ylabel 'goal reached (% of runs)'
set yrange [0:128]
set ytics 0, 25, 100
unset xzeroaxis
set style data boxes
set boxwidth 0.9 / (np + 1)
if (have_runs) {
  plot data using 0:(NaN):xtic(tick(column('vessel_length_m'), column('switch_distance_m'), column('dilation_m'))) notitle, \
       for [k=1:np] counts using (bar_x($1, $2)):($2 == k ? 100 * $3 / $4 : NaN) with boxes lc rgb word(colours,k) notitle, \
       counts using (bar_x($1, $2)):(100 * $3 / $4 + 3):(sprintf('%d/%d', $3, $4)) with labels rotate by 90 left font ',8' notitle
} else {
  set label 1 sprintf('no %s: counts not drawn', runs) at graph 0.5, graph 0.5 center noenhanced
  plot data using 0:(NaN):xtic(tick(column('vessel_length_m'), column('switch_distance_m'), column('dilation_m'))) notitle
}
unset multiplot
