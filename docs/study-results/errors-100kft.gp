# Errors and execution time at 100,000 ft (thesis Tables 5.1-5.3, B.1-B.3, B.7-B.9, B.13-B.15): work-precision plots (gnuplot errors-100kft.gp, in this directory)
set terminal svg size 1000,430 dynamic font 'sans,11'
set logscale xy
set grid
set key top right font ',9'
set format y '%.0e'
set xlabel 'right-hand-side evaluations'

set output 'errors-100kft-steep-low.svg'
set multiplot layout 1,2 title 'Steep dive, low velocity (-75 deg, 12,000 ft/s)'
set ylabel 'position error (ft)'
plot 'errors-100kft.dat' index 0 using 1:2 with linespoints pt 4 title 'Unmodified', \
     'errors-100kft.dat' index 1 using 1:2 with linespoints pt 5 title 'Alternative 1', \
     'errors-100kft.dat' index 2 using 1:2 with linespoints pt 6 title 'Alternative 2'
set ylabel 'attitude error (deg)'
plot 'errors-100kft.dat' index 0 using 1:3 with linespoints pt 4 title 'Unmodified', \
     'errors-100kft.dat' index 1 using 1:3 with linespoints pt 5 title 'Alternative 1', \
     'errors-100kft.dat' index 2 using 1:3 with linespoints pt 6 title 'Alternative 2'
unset multiplot

set output 'errors-100kft-steep-high.svg'
set multiplot layout 1,2 title 'Steep dive, high velocity (-75 deg, 15,000 ft/s)'
set ylabel 'position error (ft)'
plot 'errors-100kft.dat' index 3 using 1:2 with linespoints pt 4 title 'Unmodified', \
     'errors-100kft.dat' index 4 using 1:2 with linespoints pt 5 title 'Alternative 1', \
     'errors-100kft.dat' index 5 using 1:2 with linespoints pt 6 title 'Alternative 2'
set ylabel 'attitude error (deg)'
plot 'errors-100kft.dat' index 3 using 1:3 with linespoints pt 4 title 'Unmodified', \
     'errors-100kft.dat' index 4 using 1:3 with linespoints pt 5 title 'Alternative 1', \
     'errors-100kft.dat' index 5 using 1:3 with linespoints pt 6 title 'Alternative 2'
unset multiplot

set output 'errors-100kft-shallow-low.svg'
set multiplot layout 1,2 title 'Shallow dive, low velocity (-45 deg, 12,000 ft/s)'
set ylabel 'position error (ft)'
plot 'errors-100kft.dat' index 6 using 1:2 with linespoints pt 4 title 'Unmodified', \
     'errors-100kft.dat' index 7 using 1:2 with linespoints pt 5 title 'Alternative 1', \
     'errors-100kft.dat' index 8 using 1:2 with linespoints pt 6 title 'Alternative 2'
set ylabel 'attitude error (deg)'
plot 'errors-100kft.dat' index 6 using 1:3 with linespoints pt 4 title 'Unmodified', \
     'errors-100kft.dat' index 7 using 1:3 with linespoints pt 5 title 'Alternative 1', \
     'errors-100kft.dat' index 8 using 1:3 with linespoints pt 6 title 'Alternative 2'
unset multiplot

set output 'errors-100kft-shallow-high.svg'
set multiplot layout 1,2 title 'Shallow dive, high velocity (-45 deg, 15,000 ft/s)'
set ylabel 'position error (ft)'
plot 'errors-100kft.dat' index 9 using 1:2 with linespoints pt 4 title 'Unmodified', \
     'errors-100kft.dat' index 10 using 1:2 with linespoints pt 5 title 'Alternative 1', \
     'errors-100kft.dat' index 11 using 1:2 with linespoints pt 6 title 'Alternative 2'
set ylabel 'attitude error (deg)'
plot 'errors-100kft.dat' index 9 using 1:3 with linespoints pt 4 title 'Unmodified', \
     'errors-100kft.dat' index 10 using 1:3 with linespoints pt 5 title 'Alternative 1', \
     'errors-100kft.dat' index 11 using 1:3 with linespoints pt 6 title 'Alternative 2'
unset multiplot
