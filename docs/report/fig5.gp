set terminal svg size 760,480 dynamic font 'Helvetica,13' background rgb 'white'
set datafile separator ','
set key top left
set grid lc rgb '#dddddd'
set output 'fig5.svg'
set title 'Fig. 5: total time of the 45 x 45 rays (epick, one thread)'
set logscale xy
set xlabel 'n (rectangles)'
set ylabel 'ms for 2025 rays (median over scenes)'
plot 'fig5.csv' using 1:2 with linespoints lw 2 title 'TR1 (staircase partition)', '' using 1:3 with linespoints lw 2 title 'TR2 (brute force)', '' using 1:4 with linespoints lw 2 title 'TR3 (sorted lists)'
