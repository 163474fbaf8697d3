set terminal svg size 760,480 dynamic font 'Helvetica,13' background rgb 'white'
set datafile separator ','
set key top left
set grid lc rgb '#dddddd'
set output 'fig6.svg'
set title 'Fig. 6: TR1 time per ray versus sqrt(n) (epick)'
set xlabel 'sqrt(n)'
set ylabel 'ns per ray'
set y2label 'regions crossed per ray'
set y2tics
set ytics nomirror
plot 'fig6.csv' using 2:3 with linespoints lw 2 title 'TR1 total', '' using 2:5 with linespoints lw 2 title 'traversal', '' using 2:4 with linespoints lw 2 title 'point location', '' using 2:6 axes x1y2 with linespoints dt 2 title 'regions/ray (right axis)'
