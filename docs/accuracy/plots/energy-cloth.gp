# Energy of cloth; run `gnuplot energy-cloth.gp` in this folder.
set terminal pngcairo size 900,500 font ',10'
set output 'energy-cloth.png.tmp'
set datafile separator ','
set key autotitle columnhead bottom left font ',9'
set grid
set xlabel 'simulated time (s)'
set ylabel 'total energy'
set title 'cloth: kinetic + potential energy'
plot '../energy/cloth.csv' using 1:2 with lines lw 1.5 dt 1, \
     '../energy/cloth.csv' using 1:3 with lines lw 1.5 dt 1, \
     '../energy/cloth.csv' using 1:4 with lines lw 1.5 dt 1, \
     '../energy/cloth.csv' using 1:5 with lines lw 3 dt 2
