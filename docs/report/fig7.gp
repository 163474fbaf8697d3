set terminal svg size 760,480 dynamic font 'Helvetica,13' background rgb 'white'
set datafile separator ','
set key top left
set grid lc rgb '#dddddd'
set output 'fig7.svg'
set title 'Fig. 7: preprocessing time of one quadrant (epick)'
set logscale xy
set xlabel 'n (rectangles)'
set ylabel 'ms'
plot 'fig7.csv' using 1:2 with linespoints lw 2 title 'partition (keys, AL1, AL2, Mf)', '' using 1:3 with linespoints lw 2 title 'point location (anchor grid)', '' using 1:4 with linespoints lw 2 title 'stabbing grid (t = 0 answers)', '' using 1:5 with lines dt 2 lc rgb 'gray' title 'n log n through the first point'
