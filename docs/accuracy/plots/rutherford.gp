# Work-precision plot of rutherford; run `gnuplot rutherford.gp` in this folder.
set terminal pngcairo size 1400,560 font ',10'
set output 'rutherford.png.tmp'
set multiplot layout 1,2 title 'rutherford: Coulomb close encounter: C 200, speed 50, impact parameter 0.1, closest approach 0.205399 from 10'
set logscale xy
set format x '10^{%L}'
set format y '10^{%L}'
set grid
set key bottom left font ',9'
set ylabel 'error: |deflection - 2 atan(kappa / (v^2 b))| in radians'
set xlabel 'wall time (s)'
plot 'rutherford.dat' index 0 using 1:3 with linespoints pt 1 title "euler", \
     'rutherford.dat' index 1 using 1:3 with linespoints pt 2 title "heun", \
     'rutherford.dat' index 2 using 1:3 with linespoints pt 3 title "midpoint", \
     'rutherford.dat' index 3 using 1:3 with linespoints pt 4 title "rk4", \
     'rutherford.dat' index 4 using 1:3 with linespoints pt 5 title "symplectic-euler", \
     'rutherford.dat' index 5 using 1:3 with linespoints pt 6 title "velocity-verlet", \
     'rutherford.dat' index 6 using 1:3 with linespoints pt 7 title "dopri5-fixed", \
     'rutherford.dat' index 7 using 1:3 with linespoints pt 8 title "dopri5", \
     'rutherford.dat' index 8 using 1:3 with linespoints pt 9 title "implicit-euler"
set xlabel 'force evaluations'
plot 'rutherford.dat' index 0 using 2:3 with linespoints pt 1 title "euler", \
     'rutherford.dat' index 1 using 2:3 with linespoints pt 2 title "heun", \
     'rutherford.dat' index 2 using 2:3 with linespoints pt 3 title "midpoint", \
     'rutherford.dat' index 3 using 2:3 with linespoints pt 4 title "rk4", \
     'rutherford.dat' index 4 using 2:3 with linespoints pt 5 title "symplectic-euler", \
     'rutherford.dat' index 5 using 2:3 with linespoints pt 6 title "velocity-verlet", \
     'rutherford.dat' index 6 using 2:3 with linespoints pt 7 title "dopri5-fixed", \
     'rutherford.dat' index 7 using 2:3 with linespoints pt 8 title "dopri5", \
     'rutherford.dat' index 8 using 2:3 with linespoints pt 9 title "implicit-euler"
unset multiplot
