# boxplot_total.gp: renders boxplot_total.png and boxplot_total.svg; rerun with `gnuplot boxplot_total.gp` in this folder.
set datafile separator ','
set terminal pngcairo size 720,480 enhanced font 'Liberation Sans,11'
set output 'boxplot_total.png'
set title 'Drawing time on the arm per input'
set xlabel 'planner variant'
set ylabel 'drawing time (s)'
set grid ytics
set yrange [0:*]
set xrange [0.4:3.6]
set boxwidth 0.45
set style fill empty
set key top right
plot 'boxplot_total.csv' using 1:4:3:7:6:xticlabels(2) with candlesticks whiskerbars 0.5 lw 1.5 lc rgb '#1f77b4' title 'p25–p75 box, p10–p90 whiskers', \
     '' using 1:5:5:5:5 with candlesticks lw 3 lc rgb '#d62728' title 'median'
set terminal svg size 720,480 dynamic enhanced font 'Liberation Sans,11'
set output 'boxplot_total.svg'
replot
unset output
