# Work-precision plot of arenstorf; run `gnuplot arenstorf.gp` in this folder.
set terminal pngcairo size 1400,560 font ',10'
set output 'arenstorf.png.tmp'
set multiplot layout 1,2 title 'arenstorf: Arenstorf orbit (restricted three-body, rotating frame), one period'
set logscale xy
set format x '10^{%L}'
set format y '10^{%L}'
set grid
set key bottom left font ',9'
set ylabel 'error: |x(T) - x(0)|, return to the start'
set xlabel 'wall time (s)'
plot 'arenstorf.dat' index 0 using 1:3 with linespoints pt 1 title "euler", \
     'arenstorf.dat' index 1 using 1:3 with linespoints pt 2 title "heun", \
     'arenstorf.dat' index 2 using 1:3 with linespoints pt 3 title "midpoint", \
     'arenstorf.dat' index 3 using 1:3 with linespoints pt 4 title "rk4", \
     'arenstorf.dat' index 4 using 1:3 with linespoints pt 5 title "symplectic-euler", \
     'arenstorf.dat' index 5 using 1:3 with linespoints pt 6 title "velocity-verlet", \
     'arenstorf.dat' index 6 using 1:3 with linespoints pt 7 title "dopri5-fixed", \
     'arenstorf.dat' index 7 using 1:3 with linespoints pt 8 title "dopri5", \
     'arenstorf.dat' index 8 using 1:3 with linespoints pt 9 title "implicit-euler"
set xlabel 'force evaluations'
plot 'arenstorf.dat' index 0 using 2:3 with linespoints pt 1 title "euler", \
     'arenstorf.dat' index 1 using 2:3 with linespoints pt 2 title "heun", \
     'arenstorf.dat' index 2 using 2:3 with linespoints pt 3 title "midpoint", \
     'arenstorf.dat' index 3 using 2:3 with linespoints pt 4 title "rk4", \
     'arenstorf.dat' index 4 using 2:3 with linespoints pt 5 title "symplectic-euler", \
     'arenstorf.dat' index 5 using 2:3 with linespoints pt 6 title "velocity-verlet", \
     'arenstorf.dat' index 6 using 2:3 with linespoints pt 7 title "dopri5-fixed", \
     'arenstorf.dat' index 7 using 2:3 with linespoints pt 8 title "dopri5", \
     'arenstorf.dat' index 8 using 2:3 with linespoints pt 9 title "implicit-euler"
unset multiplot
