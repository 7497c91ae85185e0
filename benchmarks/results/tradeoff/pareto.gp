# pareto.gp: renders pareto.png and pareto.svg; rerun with `gnuplot pareto.gp` in this folder.
set datafile separator ','
set terminal pngcairo size 800,540 enhanced font 'Liberation Sans,11'
set output 'pareto.png'
set title 'Fidelity against drawing time'
set xlabel 'drawing time on the arm (s)'
set ylabel 'fidelity F (strokes against sketch, 1 px)'
set grid
set key bottom right
set xrange [36.5301:40.7268]
set yrange [0.947911:0.973742]
plot 'pareto_portraits.csv' using 1:2 with points pt 7 ps 0.3 lc rgb '#c8c8c8' title 'one input at one setting', \
     'pareto_settings.csv' using 1:2 with points pt 7 ps 1.2 lc rgb '#1f77b4' title 'a setting, corpus median (number: summary.md row)', \
     '' using 1:2:3 with labels offset 1.2,0.8 font ',9' notitle, \
     'pareto_front.csv' using 1:2 with linespoints lw 2 pt 6 ps 1.8 lc rgb '#d62728' title 'Pareto front of the medians'
set terminal svg size 800,540 dynamic enhanced font 'Liberation Sans,11'
set output 'pareto.svg'
replot
unset output
