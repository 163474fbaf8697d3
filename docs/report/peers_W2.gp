set terminal svg size 760,480 dynamic font 'Helvetica,13' background rgb 'white'
set datafile separator ','
set key top left
set grid lc rgb '#dddddd'
set output 'peers_W2.svg'
set title 'W2 dense: ns per ray, one thread'
set logscale xy
set xlabel 'n'
set ylabel 'ns per ray'
set datafile missing 'nan'
plot 'peers_W2.csv' using 1:2 with linespoints title 'TR1 epick (exact)', '' using 1:3 with linespoints title 'TR1 double', '' using 1:4 with linespoints title 'exact grid, epick', '' using 1:5 with linespoints title 'hybrid, epick', '' using 1:6 with linespoints lw 3 title 'auto, epick (exact)', '' using 1:7 with linespoints title 'auto, double', '' using 1:8 with linespoints title 'grid + DDA (double)', '' using 1:9 with linespoints title 'Boost rtree path query', '' using 1:10 with linespoints title 'Embree 3, boxes (float)', '' using 1:11 with linespoints title 'Embree 3, quads (float)'
