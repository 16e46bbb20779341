# Variable steps above 300,000 ft (thesis Tables 5.5, B.5, B.11, B.17): work-precision plots (gnuplot variable-300kft.gp, in this directory)
set terminal svg size 1000,430 dynamic font 'sans,11'
set logscale xy
set grid
set key top right font ',9'
set format y '%.0e'
set xlabel 'right-hand-side evaluations'

set output 'variable-300kft-steep-low.svg'
set multiplot layout 1,2 title 'Steep dive, low velocity (-75 deg, 12,000 ft/s)'
set ylabel 'position error (ft)'
plot 'variable-300kft.dat' index 0 using 1:2 with linespoints pt 4 title 'Step size of 12.0', \
     'variable-300kft.dat' index 1 using 1:2 with linespoints pt 5 title 'Step size of 16.0'
set ylabel 'attitude error (deg)'
plot 'variable-300kft.dat' index 0 using 1:3 with linespoints pt 4 title 'Step size of 12.0', \
     'variable-300kft.dat' index 1 using 1:3 with linespoints pt 5 title 'Step size of 16.0'
unset multiplot

set output 'variable-300kft-steep-high.svg'
set multiplot layout 1,2 title 'Steep dive, high velocity (-75 deg, 15,000 ft/s)'
set ylabel 'position error (ft)'
plot 'variable-300kft.dat' index 2 using 1:2 with linespoints pt 4 title 'Step size of 12.0', \
     'variable-300kft.dat' index 3 using 1:2 with linespoints pt 5 title 'Step size of 16.0'
set ylabel 'attitude error (deg)'
plot 'variable-300kft.dat' index 2 using 1:3 with linespoints pt 4 title 'Step size of 12.0', \
     'variable-300kft.dat' index 3 using 1:3 with linespoints pt 5 title 'Step size of 16.0'
unset multiplot

set output 'variable-300kft-shallow-low.svg'
set multiplot layout 1,2 title 'Shallow dive, low velocity (-45 deg, 12,000 ft/s)'
set ylabel 'position error (ft)'
plot 'variable-300kft.dat' index 4 using 1:2 with linespoints pt 4 title 'Step size of 12.0', \
     'variable-300kft.dat' index 5 using 1:2 with linespoints pt 5 title 'Step size of 16.0'
set ylabel 'attitude error (deg)'
plot 'variable-300kft.dat' index 4 using 1:3 with linespoints pt 4 title 'Step size of 12.0', \
     'variable-300kft.dat' index 5 using 1:3 with linespoints pt 5 title 'Step size of 16.0'
unset multiplot

set output 'variable-300kft-shallow-high.svg'
set multiplot layout 1,2 title 'Shallow dive, high velocity (-45 deg, 15,000 ft/s)'
set ylabel 'position error (ft)'
plot 'variable-300kft.dat' index 6 using 1:2 with linespoints pt 4 title 'Step size of 12.0', \
     'variable-300kft.dat' index 7 using 1:2 with linespoints pt 5 title 'Step size of 16.0'
set ylabel 'attitude error (deg)'
plot 'variable-300kft.dat' index 6 using 1:3 with linespoints pt 4 title 'Step size of 12.0', \
     'variable-300kft.dat' index 7 using 1:3 with linespoints pt 5 title 'Step size of 16.0'
unset multiplot
