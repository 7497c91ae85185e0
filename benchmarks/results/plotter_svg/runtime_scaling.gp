# runtime_scaling.gp: renders runtime_scaling.png and runtime_scaling.svg; rerun with `gnuplot runtime_scaling.gp` in this folder.
set datafile separator ','
set terminal pngcairo size 720,480 enhanced font 'Liberation Sans,11'
set output 'runtime_scaling.png'
set title 'Planning runtime against the number of strokes'
set xlabel 'strokes planned'
set ylabel 'planning runtime (ms)'
set grid
set key outside right top
variants = 'greedy ours'
plot for [i=1:words(variants)] 'runtime_scaling.csv' using 2:(strcol(1) eq word(variants, i) ? $3 : NaN) with points pt 7 ps 0.6 title word(variants, i)
set terminal svg size 720,480 dynamic enhanced font 'Liberation Sans,11'
set output 'runtime_scaling.svg'
replot
unset output
