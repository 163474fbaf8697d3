set terminal svg size 760,480 dynamic font 'Helvetica,13' background rgb 'white'
set datafile separator ','
set key top left
set grid lc rgb '#dddddd'
set output 'accuracy.svg'
set title 'What accuracy costs: time per ray and wrong answers, by kernel and method'
set logscale x
set xlabel 'ns per ray on the paper workload (n = 1000, log scale)'
set ylabel 'wrong answers (all workloads)'
set offsets 0, 0, 2, 0
set key off
plot 'accuracy.csv' using 4:5 with points pt 7 ps 1.5, '' using 4:5:1 with labels offset 0,1 font ',10'
