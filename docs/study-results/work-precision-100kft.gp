# Work-precision to 100,000 ft: RK4 against the error-controlled dopri5 and dop853 (not in the thesis): work-precision plots (gnuplot work-precision-100kft.gp, in this directory)
set terminal svg size 1000,430 dynamic font 'sans,11'
set logscale xy
set grid
set key top right font ',9'
set format y '%.0e'
set xlabel 'right-hand-side evaluations'

set output 'work-precision-100kft-steep-low.svg'
set multiplot layout 1,2 title 'Steep dive, low velocity (-75 deg, 12,000 ft/s)'
set ylabel 'position error (ft)'
plot 'work-precision-100kft.dat' index 0 using 1:2 with linespoints pt 4 title 'RK4 unmodified', \
     'work-precision-100kft.dat' index 1 using 1:2 with linespoints pt 5 title 'RK4 angular-momentum', \
     'work-precision-100kft.dat' index 2 using 1:2 with linespoints pt 6 title 'dopri5 unmodified', \
     'work-precision-100kft.dat' index 3 using 1:2 with linespoints pt 7 title 'dop853 unmodified', \
     'work-precision-100kft.dat' index 4 using 1:2 with linespoints pt 8 title 'dop853 angular-momentum'
set ylabel 'attitude error (deg)'
plot 'work-precision-100kft.dat' index 0 using 1:3 with linespoints pt 4 title 'RK4 unmodified', \
     'work-precision-100kft.dat' index 1 using 1:3 with linespoints pt 5 title 'RK4 angular-momentum', \
     'work-precision-100kft.dat' index 2 using 1:3 with linespoints pt 6 title 'dopri5 unmodified', \
     'work-precision-100kft.dat' index 3 using 1:3 with linespoints pt 7 title 'dop853 unmodified', \
     'work-precision-100kft.dat' index 4 using 1:3 with linespoints pt 8 title 'dop853 angular-momentum'
unset multiplot

set output 'work-precision-100kft-steep-high.svg'
set multiplot layout 1,2 title 'Steep dive, high velocity (-75 deg, 15,000 ft/s)'
set ylabel 'position error (ft)'
plot 'work-precision-100kft.dat' index 5 using 1:2 with linespoints pt 4 title 'RK4 unmodified', \
     'work-precision-100kft.dat' index 6 using 1:2 with linespoints pt 5 title 'RK4 angular-momentum', \
     'work-precision-100kft.dat' index 7 using 1:2 with linespoints pt 6 title 'dopri5 unmodified', \
     'work-precision-100kft.dat' index 8 using 1:2 with linespoints pt 7 title 'dop853 unmodified', \
     'work-precision-100kft.dat' index 9 using 1:2 with linespoints pt 8 title 'dop853 angular-momentum'
set ylabel 'attitude error (deg)'
plot 'work-precision-100kft.dat' index 5 using 1:3 with linespoints pt 4 title 'RK4 unmodified', \
     'work-precision-100kft.dat' index 6 using 1:3 with linespoints pt 5 title 'RK4 angular-momentum', \
     'work-precision-100kft.dat' index 7 using 1:3 with linespoints pt 6 title 'dopri5 unmodified', \
     'work-precision-100kft.dat' index 8 using 1:3 with linespoints pt 7 title 'dop853 unmodified', \
     'work-precision-100kft.dat' index 9 using 1:3 with linespoints pt 8 title 'dop853 angular-momentum'
unset multiplot

set output 'work-precision-100kft-shallow-low.svg'
set multiplot layout 1,2 title 'Shallow dive, low velocity (-45 deg, 12,000 ft/s)'
set ylabel 'position error (ft)'
plot 'work-precision-100kft.dat' index 10 using 1:2 with linespoints pt 4 title 'RK4 unmodified', \
     'work-precision-100kft.dat' index 11 using 1:2 with linespoints pt 5 title 'RK4 angular-momentum', \
     'work-precision-100kft.dat' index 12 using 1:2 with linespoints pt 6 title 'dopri5 unmodified', \
     'work-precision-100kft.dat' index 13 using 1:2 with linespoints pt 7 title 'dop853 unmodified', \
     'work-precision-100kft.dat' index 14 using 1:2 with linespoints pt 8 title 'dop853 angular-momentum'
set ylabel 'attitude error (deg)'
plot 'work-precision-100kft.dat' index 10 using 1:3 with linespoints pt 4 title 'RK4 unmodified', \
     'work-precision-100kft.dat' index 11 using 1:3 with linespoints pt 5 title 'RK4 angular-momentum', \
     'work-precision-100kft.dat' index 12 using 1:3 with linespoints pt 6 title 'dopri5 unmodified', \
     'work-precision-100kft.dat' index 13 using 1:3 with linespoints pt 7 title 'dop853 unmodified', \
     'work-precision-100kft.dat' index 14 using 1:3 with linespoints pt 8 title 'dop853 angular-momentum'
unset multiplot

set output 'work-precision-100kft-shallow-high.svg'
set multiplot layout 1,2 title 'Shallow dive, high velocity (-45 deg, 15,000 ft/s)'
set ylabel 'position error (ft)'
plot 'work-precision-100kft.dat' index 15 using 1:2 with linespoints pt 4 title 'RK4 unmodified', \
     'work-precision-100kft.dat' index 16 using 1:2 with linespoints pt 5 title 'RK4 angular-momentum', \
     'work-precision-100kft.dat' index 17 using 1:2 with linespoints pt 6 title 'dopri5 unmodified', \
     'work-precision-100kft.dat' index 18 using 1:2 with linespoints pt 7 title 'dop853 unmodified', \
     'work-precision-100kft.dat' index 19 using 1:2 with linespoints pt 8 title 'dop853 angular-momentum'
set ylabel 'attitude error (deg)'
plot 'work-precision-100kft.dat' index 15 using 1:3 with linespoints pt 4 title 'RK4 unmodified', \
     'work-precision-100kft.dat' index 16 using 1:3 with linespoints pt 5 title 'RK4 angular-momentum', \
     'work-precision-100kft.dat' index 17 using 1:3 with linespoints pt 6 title 'dopri5 unmodified', \
     'work-precision-100kft.dat' index 18 using 1:3 with linespoints pt 7 title 'dop853 unmodified', \
     'work-precision-100kft.dat' index 19 using 1:3 with linespoints pt 8 title 'dop853 angular-momentum'
unset multiplot
