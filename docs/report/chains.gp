set terminal svg size 760,480 dynamic font 'Helvetica,13' background rgb 'white'
set datafile separator ','
set key top left
set grid lc rgb '#dddddd'
set output 'chains.svg'
set title 'Chains reaching the bottom side, by side-length scale c (sides U(0, c/n))'
set logscale xy
set xlabel 'n'
set ylabel 'count (mean over scenes)'
plot 'chains.csv' using 1:5 with linespoints title 'chains, c = 0 (points)', '' using 1:6 with linespoints title 'c = 0.5', '' using 1:7 with linespoints lw 2 title 'c = 2.5 (paper)', '' using 1:8 with linespoints title 'c = 10', '' using 1:2 with lines dt 2 title 'sqrt(2n) (paper)', '' using 1:4 with lines dt 3 lw 2 title 'BDJ 2 sqrt(n) - 1.7711 n^{1/6}', '' using 1:10 with linespoints dt 4 title 'regions m_b, c = 2.5'
