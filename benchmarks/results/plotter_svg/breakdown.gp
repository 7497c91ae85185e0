# breakdown.gp: renders breakdown.png and breakdown.svg; rerun with `gnuplot breakdown.gp` in this folder.
set datafile separator ','
set terminal pngcairo size 760,480 enhanced font 'Liberation Sans,11'
set output 'breakdown.png'
set title 'Where the time goes (medians per part)'
set xlabel 'planner variant'
set ylabel 'median time (s)'
set grid ytics
set yrange [0:*]
set key outside right top
set style data histograms
set style histogram rowstacked
set style fill solid 0.85 border -1
set boxwidth 0.6
plot 'breakdown.csv' using 2:xtic(1) title 'pen down (drawing)' lc rgb '#1f77b4', \
     '' using 3 title 'pen-up travel' lc rgb '#ff7f0e', \
     '' using 4 title 'lifts and drops' lc rgb '#2ca02c'
set terminal svg size 760,480 dynamic enhanced font 'Liberation Sans,11'
set output 'breakdown.svg'
replot
unset output
