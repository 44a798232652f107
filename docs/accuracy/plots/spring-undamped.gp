# Work-precision plot of spring-undamped; run `gnuplot spring-undamped.gp` in this folder.
set terminal pngcairo size 1400,560 font ',10'
set output 'spring-undamped.png.tmp'
set multiplot layout 1,2 title 'spring-undamped: undamped spring, omega 1, zeta 0, 10 periods'
set logscale xy
set format x '10^{%L}'
set format y '10^{%L}'
set grid
set key bottom left font ',9'
set ylabel 'error: max over the steps of max(|x - x_exact|, |v - v_exact| / omega), unit amplitude'
set xlabel 'wall time (s)'
plot 'spring-undamped.dat' index 0 using 1:3 with linespoints pt 1 title "euler", \
     'spring-undamped.dat' index 1 using 1:3 with linespoints pt 2 title "heun", \
     'spring-undamped.dat' index 2 using 1:3 with linespoints pt 3 title "midpoint", \
     'spring-undamped.dat' index 3 using 1:3 with linespoints pt 4 title "rk4", \
     'spring-undamped.dat' index 4 using 1:3 with linespoints pt 5 title "symplectic-euler", \
     'spring-undamped.dat' index 5 using 1:3 with linespoints pt 6 title "velocity-verlet", \
     'spring-undamped.dat' index 6 using 1:3 with linespoints pt 7 title "dopri5-fixed", \
     'spring-undamped.dat' index 7 using 1:3 with linespoints pt 8 title "dopri5", \
     'spring-undamped.dat' index 8 using 1:3 with linespoints pt 9 title "implicit-euler"
set xlabel 'force evaluations'
plot 'spring-undamped.dat' index 0 using 2:3 with linespoints pt 1 title "euler", \
     'spring-undamped.dat' index 1 using 2:3 with linespoints pt 2 title "heun", \
     'spring-undamped.dat' index 2 using 2:3 with linespoints pt 3 title "midpoint", \
     'spring-undamped.dat' index 3 using 2:3 with linespoints pt 4 title "rk4", \
     'spring-undamped.dat' index 4 using 2:3 with linespoints pt 5 title "symplectic-euler", \
     'spring-undamped.dat' index 5 using 2:3 with linespoints pt 6 title "velocity-verlet", \
     'spring-undamped.dat' index 6 using 2:3 with linespoints pt 7 title "dopri5-fixed", \
     'spring-undamped.dat' index 7 using 2:3 with linespoints pt 8 title "dopri5", \
     'spring-undamped.dat' index 8 using 2:3 with linespoints pt 9 title "implicit-euler"
unset multiplot
