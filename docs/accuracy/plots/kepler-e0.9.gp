# Work-precision plot of kepler-e0.9; run `gnuplot kepler-e0.9.gp` in this folder.
set terminal pngcairo size 1400,560 font ',10'
set output 'kepler-e0.9.png.tmp'
set multiplot layout 1,2 title 'kepler-e0.9: Kepler ellipse, eccentricity 0.9, one orbit'
set logscale xy
set format x '10^{%L}'
set format y '10^{%L}'
set grid
set key bottom left font ',9'
set ylabel 'error: |x(T) - x(0)| / a after one orbit'
set xlabel 'wall time (s)'
plot 'kepler-e0.9.dat' index 0 using 1:3 with linespoints pt 1 title "euler", \
     'kepler-e0.9.dat' index 1 using 1:3 with linespoints pt 2 title "heun", \
     'kepler-e0.9.dat' index 2 using 1:3 with linespoints pt 3 title "midpoint", \
     'kepler-e0.9.dat' index 3 using 1:3 with linespoints pt 4 title "rk4", \
     'kepler-e0.9.dat' index 4 using 1:3 with linespoints pt 5 title "symplectic-euler", \
     'kepler-e0.9.dat' index 5 using 1:3 with linespoints pt 6 title "velocity-verlet", \
     'kepler-e0.9.dat' index 6 using 1:3 with linespoints pt 7 title "dopri5-fixed", \
     'kepler-e0.9.dat' index 7 using 1:3 with linespoints pt 8 title "dopri5", \
     'kepler-e0.9.dat' index 8 using 1:3 with linespoints pt 9 title "implicit-euler"
set xlabel 'force evaluations'
plot 'kepler-e0.9.dat' index 0 using 2:3 with linespoints pt 1 title "euler", \
     'kepler-e0.9.dat' index 1 using 2:3 with linespoints pt 2 title "heun", \
     'kepler-e0.9.dat' index 2 using 2:3 with linespoints pt 3 title "midpoint", \
     'kepler-e0.9.dat' index 3 using 2:3 with linespoints pt 4 title "rk4", \
     'kepler-e0.9.dat' index 4 using 2:3 with linespoints pt 5 title "symplectic-euler", \
     'kepler-e0.9.dat' index 5 using 2:3 with linespoints pt 6 title "velocity-verlet", \
     'kepler-e0.9.dat' index 6 using 2:3 with linespoints pt 7 title "dopri5-fixed", \
     'kepler-e0.9.dat' index 7 using 2:3 with linespoints pt 8 title "dopri5", \
     'kepler-e0.9.dat' index 8 using 2:3 with linespoints pt 9 title "implicit-euler"
unset multiplot
