# Each scenario family's realisations side by side: a row per family, a column
# per realisation (1 = the committed grid of Fig. 1). docs/design.md §4.1.
# Usage: gnuplot -e "dir='reports/data/scenarios'; committed='scenarios'; realisations='1 2 3 4 5'; out='...png'" scripts/plot_realisations.gp
if (!exists("dir")) dir = 'reports/data/scenarios'
if (!exists("committed")) committed = 'scenarios'
if (!exists("out")) out = 'reports/figures/realisations.png'
if (!exists("ids")) ids = 'a b c d e f'
if (!exists("realisations")) realisations = '1 2 3 4 5'

nr = words(realisations)
nf = words(ids)
if (out[strlen(out)-2:] eq 'svg') {
  set terminal svg size 260*nr+120,250*nf+60 dynamic font 'sans,10'
} else {
  set terminal pngcairo size 260*nr+120,250*nf+60 font 'sans,10'
}
set output out
set palette defined (0 '#352a87', 0.15 '#0363e1', 0.35 '#1485d4', 0.55 '#06a7c6', 0.7 '#38b99e', 0.85 '#c4b95c', 1 '#f9fb0e')
set cbrange [0:1]
set size ratio -1
unset colorbox
unset key
unset xtics
unset ytics
set multiplot layout nf,nr title 'Scenario families: one row per family, one column per realisation (study seed k runs on realisation k; colour: complexity 0-1)'
do for [i=1:nf] {
  id = word(ids, i)
  do for [j=1:nr] {
    r = word(realisations, j)
    f = (r eq '1') ? sprintf('%s/%s.asc', committed, id) : sprintf('%s/%s_r%s.asc', dir, id, r)
    nrows = system(sprintf("awk 'tolower($1)==\"nrows\"{print $2}' %s", f)) + 0
    set xrange [-0.5:nrows-0.5]
    set yrange [nrows-0.5:-0.5]
    set title sprintf('%s #%s', id, r)
    plot f matrix skip 5 using 1:2:3 with image
  }
}
unset multiplot
