# Work-precision plot of cloth-ks20000; run `gnuplot cloth-ks20000.gp` in this folder.
set terminal pngcairo size 1400,560 font ',10'
set output 'cloth-ks20000.png.tmp'
set multiplot layout 1,2 title 'cloth-ks20000: the thesis''s cloth (5.2.5) with ks = 20000, 2 s from rest'
set logscale xy
set format x '10^{%L}'
set format y '10^{%L}'
set grid
set key bottom left font ',9'
set ylabel 'error: max particle distance from a dopri5 reference (tolerance 1e-10) / size'
set xlabel 'wall time (s)'
plot 'cloth-ks20000.dat' index 0 using 1:3 with linespoints pt 1 title "euler", \
     'cloth-ks20000.dat' index 1 using 1:3 with linespoints pt 2 title "heun", \
     'cloth-ks20000.dat' index 2 using 1:3 with linespoints pt 3 title "midpoint", \
     'cloth-ks20000.dat' index 3 using 1:3 with linespoints pt 4 title "rk4", \
     'cloth-ks20000.dat' index 4 using 1:3 with linespoints pt 5 title "symplectic-euler", \
     'cloth-ks20000.dat' index 5 using 1:3 with linespoints pt 6 title "velocity-verlet", \
     'cloth-ks20000.dat' index 6 using 1:3 with linespoints pt 7 title "dopri5-fixed", \
     'cloth-ks20000.dat' index 7 using 1:3 with linespoints pt 8 title "dopri5", \
     'cloth-ks20000.dat' index 8 using 1:3 with linespoints pt 9 title "implicit-euler"
set xlabel 'force evaluations'
plot 'cloth-ks20000.dat' index 0 using 2:3 with linespoints pt 1 title "euler", \
     'cloth-ks20000.dat' index 1 using 2:3 with linespoints pt 2 title "heun", \
     'cloth-ks20000.dat' index 2 using 2:3 with linespoints pt 3 title "midpoint", \
     'cloth-ks20000.dat' index 3 using 2:3 with linespoints pt 4 title "rk4", \
     'cloth-ks20000.dat' index 4 using 2:3 with linespoints pt 5 title "symplectic-euler", \
     'cloth-ks20000.dat' index 5 using 2:3 with linespoints pt 6 title "velocity-verlet", \
     'cloth-ks20000.dat' index 6 using 2:3 with linespoints pt 7 title "dopri5-fixed", \
     'cloth-ks20000.dat' index 7 using 2:3 with linespoints pt 8 title "dopri5", \
     'cloth-ks20000.dat' index 8 using 2:3 with linespoints pt 9 title "implicit-euler"
unset multiplot
