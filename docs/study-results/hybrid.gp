# Hybrid methods to sea level (thesis Tables 5.4, B.4, B.10, B.16): work-precision plots (gnuplot hybrid.gp, in this directory)
set terminal svg size 1000,430 dynamic font 'sans,11'
set logscale xy
set grid
set key top right font ',9'
set format y '%.0e'
set xlabel 'right-hand-side evaluations'

set output 'hybrid-steep-low.svg'
set multiplot layout 1,2 title 'Steep dive, low velocity (-75 deg, 12,000 ft/s)'
set ylabel 'position error (ft)'
plot 'hybrid.dat' index 0 using 1:2 with linespoints pt 4 title 'Hybrid method 1', \
     'hybrid.dat' index 1 using 1:2 with linespoints pt 5 title 'Hybrid method 2', \
     'hybrid.dat' index 2 using 1:2 with linespoints pt 6 title 'Unmodified formulation'
set ylabel 'attitude error (deg)'
plot 'hybrid.dat' index 0 using 1:3 with linespoints pt 4 title 'Hybrid method 1', \
     'hybrid.dat' index 1 using 1:3 with linespoints pt 5 title 'Hybrid method 2', \
     'hybrid.dat' index 2 using 1:3 with linespoints pt 6 title 'Unmodified formulation'
unset multiplot

set output 'hybrid-steep-high.svg'
set multiplot layout 1,2 title 'Steep dive, high velocity (-75 deg, 15,000 ft/s)'
set ylabel 'position error (ft)'
plot 'hybrid.dat' index 3 using 1:2 with linespoints pt 4 title 'Hybrid method 1', \
     'hybrid.dat' index 4 using 1:2 with linespoints pt 5 title 'Hybrid method 2', \
     'hybrid.dat' index 5 using 1:2 with linespoints pt 6 title 'Unmodified formulation'
set ylabel 'attitude error (deg)'
plot 'hybrid.dat' index 3 using 1:3 with linespoints pt 4 title 'Hybrid method 1', \
     'hybrid.dat' index 4 using 1:3 with linespoints pt 5 title 'Hybrid method 2', \
     'hybrid.dat' index 5 using 1:3 with linespoints pt 6 title 'Unmodified formulation'
unset multiplot

set output 'hybrid-shallow-low.svg'
set multiplot layout 1,2 title 'Shallow dive, low velocity (-45 deg, 12,000 ft/s)'
set ylabel 'position error (ft)'
plot 'hybrid.dat' index 6 using 1:2 with linespoints pt 4 title 'Hybrid method 1', \
     'hybrid.dat' index 7 using 1:2 with linespoints pt 5 title 'Hybrid method 2', \
     'hybrid.dat' index 8 using 1:2 with linespoints pt 6 title 'Unmodified formulation'
set ylabel 'attitude error (deg)'
plot 'hybrid.dat' index 6 using 1:3 with linespoints pt 4 title 'Hybrid method 1', \
     'hybrid.dat' index 7 using 1:3 with linespoints pt 5 title 'Hybrid method 2', \
     'hybrid.dat' index 8 using 1:3 with linespoints pt 6 title 'Unmodified formulation'
unset multiplot

set output 'hybrid-shallow-high.svg'
set multiplot layout 1,2 title 'Shallow dive, high velocity (-45 deg, 15,000 ft/s)'
set ylabel 'position error (ft)'
plot 'hybrid.dat' index 9 using 1:2 with linespoints pt 4 title 'Hybrid method 1', \
     'hybrid.dat' index 10 using 1:2 with linespoints pt 5 title 'Hybrid method 2', \
     'hybrid.dat' index 11 using 1:2 with linespoints pt 6 title 'Unmodified formulation'
set ylabel 'attitude error (deg)'
plot 'hybrid.dat' index 9 using 1:3 with linespoints pt 4 title 'Hybrid method 1', \
     'hybrid.dat' index 10 using 1:3 with linespoints pt 5 title 'Hybrid method 2', \
     'hybrid.dat' index 11 using 1:3 with linespoints pt 6 title 'Unmodified formulation'
unset multiplot
