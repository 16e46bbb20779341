# "Work-precision to sea level: the splitting integrators (not in the thesis)": plots, drawn by nutate study "configs/studies/splitting.ini".
# In this directory: gnuplot "splitting.gp" (SVG), gnuplot -e "fmt='png'" "splitting.gp" (PNG).
if (!exists("fmt")) fmt = 'svg'
# PNG: libgd's png terminal (small files), else pngcairo.
pngterm = strstrt(' '.GPVAL_TERMINALS.' ', ' png ') ? 'png' : 'pngcairo'
term(w, h) = fmt eq 'png' ? sprintf("set terminal %s size %d,%d font 'sans,9'", pngterm, w * 4 / 5, h * 4 / 5) : sprintf("set terminal svg size %d,%d dynamic font 'sans,11'", w, h)
common = "set grid; set key font ',9'"

# "steep-low": error against right-hand-side evaluations
eval term(1000, 480)
set output "splitting-steep-low.".fmt
reset
eval common
set logscale xy
set mxtics 1
set mytics 1
set format x '10^{%L}'
set format y '10^{%L}'
set xlabel 'right-hand-side evaluations'
unset key
set multiplot title "Steep dive, low velocity (-75 deg, 12,000 ft/s)"
set origin 0.0000,0.1583
set size 0.5000,0.7667
set ylabel 'position error (ft)'
plot "splitting.dat" index 0 using 1:2 with linespoints pt 4 ps 0.8 lc '#1f77b4' notitle, \
     "splitting.dat" index 1 using 1:2 with linespoints pt 5 ps 0.8 lc '#d62728' notitle, \
     "splitting.dat" index 2 using 1:2 with linespoints pt 6 ps 0.8 lc '#2ca02c' notitle, \
     "splitting.dat" index 3 using 1:2 with linespoints pt 7 ps 0.8 lc '#ff7f0e' notitle, \
     "splitting.dat" index 4 using 1:2 with linespoints pt 8 ps 0.8 lc '#9467bd' notitle, \
     "splitting.dat" index 5 using 1:2 with linespoints pt 9 ps 0.8 lc '#8c564b' notitle, \
     "splitting.dat" index 6 using 1:2 with points pt 7 ps 1.8 lc '#e377c2' notitle, \
     "splitting.dat" index 7 using 1:2 with points pt 9 ps 1.8 lc '#17becf' notitle, \
     "splitting.dat" index 8 using 1:2 with points pt 11 ps 1.8 lc '#7f7f7f' notitle
set origin 0.5000,0.1583
set size 0.5000,0.7667
set ylabel 'attitude error, roll included (deg)'
plot "splitting.dat" index 0 using 1:3 with linespoints pt 4 ps 0.8 lc '#1f77b4' notitle, \
     "splitting.dat" index 1 using 1:3 with linespoints pt 5 ps 0.8 lc '#d62728' notitle, \
     "splitting.dat" index 2 using 1:3 with linespoints pt 6 ps 0.8 lc '#2ca02c' notitle, \
     "splitting.dat" index 3 using 1:3 with linespoints pt 7 ps 0.8 lc '#ff7f0e' notitle, \
     "splitting.dat" index 4 using 1:3 with linespoints pt 8 ps 0.8 lc '#9467bd' notitle, \
     "splitting.dat" index 5 using 1:3 with linespoints pt 9 ps 0.8 lc '#8c564b' notitle, \
     "splitting.dat" index 6 using 1:3 with points pt 7 ps 1.8 lc '#e377c2' notitle, \
     "splitting.dat" index 7 using 1:3 with points pt 9 ps 1.8 lc '#17becf' notitle, \
     "splitting.dat" index 8 using 1:3 with points pt 11 ps 1.8 lc '#7f7f7f' notitle
set origin 0,0
set size 1,0.1583
unset border
unset tics
unset grid
unset xlabel
unset ylabel
unset logscale
set xrange [0:1]
set yrange [0:1]
set key center center horizontal maxcols 3 samplen 2 font ',9'
plot NaN with linespoints pt 4 ps 0.8 lc '#1f77b4' title "RK4 unmodified", \
     NaN with linespoints pt 5 ps 0.8 lc '#d62728' title "RK4 angular-momentum", \
     NaN with linespoints pt 6 ps 0.8 lc '#2ca02c' title "strang free-rigid-body, one step", \
     NaN with linespoints pt 7 ps 0.8 lc '#ff7f0e' title "yoshida free-rigid-body, one step", \
     NaN with linespoints pt 8 ps 0.8 lc '#9467bd' title "dopri5 unmodified", \
     NaN with linespoints pt 9 ps 0.8 lc '#8c564b' title "dop853 unmodified", \
     NaN with points pt 7 ps 1.8 lc '#e377c2' title "strang bands (configs/splitting)", \
     NaN with points pt 9 ps 1.8 lc '#17becf' title "Efficient bands (angular-momentum, RK4)", \
     NaN with points pt 11 ps 1.8 lc '#7f7f7f' title "Adaptive dopri5 (angular-momentum)"
unset multiplot

# "steep-low": error against the step
eval term(1000, 800)
set output "splitting-step-steep-low.".fmt
reset
eval common
set logscale xy
set mxtics 1
set mytics 1
set format x '%g'
set format y '10^{%L}'
set xlabel 'step (s)'
unset key
set multiplot title "Steep dive, low velocity (-75 deg, 12,000 ft/s)"
set origin 0.0000,0.5162
set size 0.5000,0.4462
set ylabel 'position error (ft)'
set yrange [1e-08:1000]
plot "splitting.dat" index 0 using 7:2 with linespoints pt 4 ps 0.8 lc '#1f77b4' notitle, \
     "splitting.dat" index 0 using 7:($8 > 0 ? 1000 : NaN) with points pt 3 ps 1.6 lc '#1f77b4' notitle, \
     "splitting.dat" index 1 using 7:2 with linespoints pt 5 ps 0.8 lc '#d62728' notitle, \
     "splitting.dat" index 1 using 7:($8 > 0 ? 333.333 : NaN) with points pt 3 ps 1.6 lc '#d62728' notitle, \
     "splitting.dat" index 2 using 7:2 with linespoints pt 6 ps 0.8 lc '#2ca02c' notitle, \
     "splitting.dat" index 2 using 7:($8 > 0 ? 111.111 : NaN) with points pt 3 ps 1.6 lc '#2ca02c' notitle, \
     "splitting.dat" index 3 using 7:2 with linespoints pt 7 ps 0.8 lc '#ff7f0e' notitle, \
     "splitting.dat" index 3 using 7:($8 > 0 ? 37.037 : NaN) with points pt 3 ps 1.6 lc '#ff7f0e' notitle
set origin 0.5000,0.5162
set size 0.5000,0.4462
set ylabel 'velocity error (ft/s)'
set yrange [1e-08:1000]
plot "splitting.dat" index 0 using 7:4 with linespoints pt 4 ps 0.8 lc '#1f77b4' notitle, \
     "splitting.dat" index 0 using 7:($8 > 0 ? 1000 : NaN) with points pt 3 ps 1.6 lc '#1f77b4' notitle, \
     "splitting.dat" index 1 using 7:4 with linespoints pt 5 ps 0.8 lc '#d62728' notitle, \
     "splitting.dat" index 1 using 7:($8 > 0 ? 333.333 : NaN) with points pt 3 ps 1.6 lc '#d62728' notitle, \
     "splitting.dat" index 2 using 7:4 with linespoints pt 6 ps 0.8 lc '#2ca02c' notitle, \
     "splitting.dat" index 2 using 7:($8 > 0 ? 111.111 : NaN) with points pt 3 ps 1.6 lc '#2ca02c' notitle, \
     "splitting.dat" index 3 using 7:4 with linespoints pt 7 ps 0.8 lc '#ff7f0e' notitle, \
     "splitting.dat" index 3 using 7:($8 > 0 ? 37.037 : NaN) with points pt 3 ps 1.6 lc '#ff7f0e' notitle
set origin 0.0000,0.0700
set size 0.5000,0.4462
set ylabel 'nose-pointing error (deg)'
set yrange [1e-10:10]
plot "splitting.dat" index 0 using 7:5 with linespoints pt 4 ps 0.8 lc '#1f77b4' notitle, \
     "splitting.dat" index 0 using 7:($8 > 0 ? 10 : NaN) with points pt 3 ps 1.6 lc '#1f77b4' notitle, \
     "splitting.dat" index 1 using 7:5 with linespoints pt 5 ps 0.8 lc '#d62728' notitle, \
     "splitting.dat" index 1 using 7:($8 > 0 ? 3.33333 : NaN) with points pt 3 ps 1.6 lc '#d62728' notitle, \
     "splitting.dat" index 2 using 7:5 with linespoints pt 6 ps 0.8 lc '#2ca02c' notitle, \
     "splitting.dat" index 2 using 7:($8 > 0 ? 1.11111 : NaN) with points pt 3 ps 1.6 lc '#2ca02c' notitle, \
     "splitting.dat" index 3 using 7:5 with linespoints pt 7 ps 0.8 lc '#ff7f0e' notitle, \
     "splitting.dat" index 3 using 7:($8 > 0 ? 0.37037 : NaN) with points pt 3 ps 1.6 lc '#ff7f0e' notitle
set origin 0.5000,0.0700
set size 0.5000,0.4462
set ylabel 'attitude error, roll included (deg)'
set yrange [1e-09:10000]
plot "splitting.dat" index 0 using 7:3 with linespoints pt 4 ps 0.8 lc '#1f77b4' notitle, \
     "splitting.dat" index 0 using 7:($8 > 0 ? 10000 : NaN) with points pt 3 ps 1.6 lc '#1f77b4' notitle, \
     "splitting.dat" index 1 using 7:3 with linespoints pt 5 ps 0.8 lc '#d62728' notitle, \
     "splitting.dat" index 1 using 7:($8 > 0 ? 3333.33 : NaN) with points pt 3 ps 1.6 lc '#d62728' notitle, \
     "splitting.dat" index 2 using 7:3 with linespoints pt 6 ps 0.8 lc '#2ca02c' notitle, \
     "splitting.dat" index 2 using 7:($8 > 0 ? 1111.11 : NaN) with points pt 3 ps 1.6 lc '#2ca02c' notitle, \
     "splitting.dat" index 3 using 7:3 with linespoints pt 7 ps 0.8 lc '#ff7f0e' notitle, \
     "splitting.dat" index 3 using 7:($8 > 0 ? 370.37 : NaN) with points pt 3 ps 1.6 lc '#ff7f0e' notitle
set origin 0,0
set size 1,0.0700
unset border
unset tics
unset grid
unset xlabel
unset ylabel
unset logscale
set xrange [0:1]
set yrange [0:1]
set key center center horizontal maxcols 3 samplen 2 font ',9'
plot NaN with linespoints pt 4 ps 0.8 lc '#1f77b4' title "RK4 unmodified", \
     NaN with linespoints pt 5 ps 0.8 lc '#d62728' title "RK4 angular-momentum", \
     NaN with linespoints pt 6 ps 0.8 lc '#2ca02c' title "strang free-rigid-body, one step", \
     NaN with linespoints pt 7 ps 0.8 lc '#ff7f0e' title "yoshida free-rigid-body, one step", \
     NaN with points pt 3 ps 1.6 lc 'black' title 'unstable (drawn under the top edge)'
unset multiplot

# "steep-high": error against right-hand-side evaluations
eval term(1000, 480)
set output "splitting-steep-high.".fmt
reset
eval common
set logscale xy
set mxtics 1
set mytics 1
set format x '10^{%L}'
set format y '10^{%L}'
set xlabel 'right-hand-side evaluations'
unset key
set multiplot title "Steep dive, high velocity (-75 deg, 15,000 ft/s)"
set origin 0.0000,0.1583
set size 0.5000,0.7667
set ylabel 'position error (ft)'
plot "splitting.dat" index 9 using 1:2 with linespoints pt 4 ps 0.8 lc '#1f77b4' notitle, \
     "splitting.dat" index 10 using 1:2 with linespoints pt 5 ps 0.8 lc '#d62728' notitle, \
     "splitting.dat" index 11 using 1:2 with linespoints pt 6 ps 0.8 lc '#2ca02c' notitle, \
     "splitting.dat" index 12 using 1:2 with linespoints pt 7 ps 0.8 lc '#ff7f0e' notitle, \
     "splitting.dat" index 13 using 1:2 with linespoints pt 8 ps 0.8 lc '#9467bd' notitle, \
     "splitting.dat" index 14 using 1:2 with linespoints pt 9 ps 0.8 lc '#8c564b' notitle, \
     "splitting.dat" index 15 using 1:2 with points pt 7 ps 1.8 lc '#e377c2' notitle, \
     "splitting.dat" index 16 using 1:2 with points pt 9 ps 1.8 lc '#17becf' notitle, \
     "splitting.dat" index 17 using 1:2 with points pt 11 ps 1.8 lc '#7f7f7f' notitle
set origin 0.5000,0.1583
set size 0.5000,0.7667
set ylabel 'attitude error, roll included (deg)'
plot "splitting.dat" index 9 using 1:3 with linespoints pt 4 ps 0.8 lc '#1f77b4' notitle, \
     "splitting.dat" index 10 using 1:3 with linespoints pt 5 ps 0.8 lc '#d62728' notitle, \
     "splitting.dat" index 11 using 1:3 with linespoints pt 6 ps 0.8 lc '#2ca02c' notitle, \
     "splitting.dat" index 12 using 1:3 with linespoints pt 7 ps 0.8 lc '#ff7f0e' notitle, \
     "splitting.dat" index 13 using 1:3 with linespoints pt 8 ps 0.8 lc '#9467bd' notitle, \
     "splitting.dat" index 14 using 1:3 with linespoints pt 9 ps 0.8 lc '#8c564b' notitle, \
     "splitting.dat" index 15 using 1:3 with points pt 7 ps 1.8 lc '#e377c2' notitle, \
     "splitting.dat" index 16 using 1:3 with points pt 9 ps 1.8 lc '#17becf' notitle, \
     "splitting.dat" index 17 using 1:3 with points pt 11 ps 1.8 lc '#7f7f7f' notitle
set origin 0,0
set size 1,0.1583
unset border
unset tics
unset grid
unset xlabel
unset ylabel
unset logscale
set xrange [0:1]
set yrange [0:1]
set key center center horizontal maxcols 3 samplen 2 font ',9'
plot NaN with linespoints pt 4 ps 0.8 lc '#1f77b4' title "RK4 unmodified", \
     NaN with linespoints pt 5 ps 0.8 lc '#d62728' title "RK4 angular-momentum", \
     NaN with linespoints pt 6 ps 0.8 lc '#2ca02c' title "strang free-rigid-body, one step", \
     NaN with linespoints pt 7 ps 0.8 lc '#ff7f0e' title "yoshida free-rigid-body, one step", \
     NaN with linespoints pt 8 ps 0.8 lc '#9467bd' title "dopri5 unmodified", \
     NaN with linespoints pt 9 ps 0.8 lc '#8c564b' title "dop853 unmodified", \
     NaN with points pt 7 ps 1.8 lc '#e377c2' title "strang bands (configs/splitting)", \
     NaN with points pt 9 ps 1.8 lc '#17becf' title "Efficient bands (angular-momentum, RK4)", \
     NaN with points pt 11 ps 1.8 lc '#7f7f7f' title "Adaptive dopri5 (angular-momentum)"
unset multiplot

# "steep-high": error against the step
eval term(1000, 800)
set output "splitting-step-steep-high.".fmt
reset
eval common
set logscale xy
set mxtics 1
set mytics 1
set format x '%g'
set format y '10^{%L}'
set xlabel 'step (s)'
unset key
set multiplot title "Steep dive, high velocity (-75 deg, 15,000 ft/s)"
set origin 0.0000,0.5162
set size 0.5000,0.4462
set ylabel 'position error (ft)'
set yrange [1e-08:1000]
plot "splitting.dat" index 9 using 7:2 with linespoints pt 4 ps 0.8 lc '#1f77b4' notitle, \
     "splitting.dat" index 9 using 7:($8 > 0 ? 1000 : NaN) with points pt 3 ps 1.6 lc '#1f77b4' notitle, \
     "splitting.dat" index 10 using 7:2 with linespoints pt 5 ps 0.8 lc '#d62728' notitle, \
     "splitting.dat" index 10 using 7:($8 > 0 ? 333.333 : NaN) with points pt 3 ps 1.6 lc '#d62728' notitle, \
     "splitting.dat" index 11 using 7:2 with linespoints pt 6 ps 0.8 lc '#2ca02c' notitle, \
     "splitting.dat" index 11 using 7:($8 > 0 ? 111.111 : NaN) with points pt 3 ps 1.6 lc '#2ca02c' notitle, \
     "splitting.dat" index 12 using 7:2 with linespoints pt 7 ps 0.8 lc '#ff7f0e' notitle, \
     "splitting.dat" index 12 using 7:($8 > 0 ? 37.037 : NaN) with points pt 3 ps 1.6 lc '#ff7f0e' notitle
set origin 0.5000,0.5162
set size 0.5000,0.4462
set ylabel 'velocity error (ft/s)'
set yrange [1e-08:1000]
plot "splitting.dat" index 9 using 7:4 with linespoints pt 4 ps 0.8 lc '#1f77b4' notitle, \
     "splitting.dat" index 9 using 7:($8 > 0 ? 1000 : NaN) with points pt 3 ps 1.6 lc '#1f77b4' notitle, \
     "splitting.dat" index 10 using 7:4 with linespoints pt 5 ps 0.8 lc '#d62728' notitle, \
     "splitting.dat" index 10 using 7:($8 > 0 ? 333.333 : NaN) with points pt 3 ps 1.6 lc '#d62728' notitle, \
     "splitting.dat" index 11 using 7:4 with linespoints pt 6 ps 0.8 lc '#2ca02c' notitle, \
     "splitting.dat" index 11 using 7:($8 > 0 ? 111.111 : NaN) with points pt 3 ps 1.6 lc '#2ca02c' notitle, \
     "splitting.dat" index 12 using 7:4 with linespoints pt 7 ps 0.8 lc '#ff7f0e' notitle, \
     "splitting.dat" index 12 using 7:($8 > 0 ? 37.037 : NaN) with points pt 3 ps 1.6 lc '#ff7f0e' notitle
set origin 0.0000,0.0700
set size 0.5000,0.4462
set ylabel 'nose-pointing error (deg)'
set yrange [1e-10:10]
plot "splitting.dat" index 9 using 7:5 with linespoints pt 4 ps 0.8 lc '#1f77b4' notitle, \
     "splitting.dat" index 9 using 7:($8 > 0 ? 10 : NaN) with points pt 3 ps 1.6 lc '#1f77b4' notitle, \
     "splitting.dat" index 10 using 7:5 with linespoints pt 5 ps 0.8 lc '#d62728' notitle, \
     "splitting.dat" index 10 using 7:($8 > 0 ? 3.33333 : NaN) with points pt 3 ps 1.6 lc '#d62728' notitle, \
     "splitting.dat" index 11 using 7:5 with linespoints pt 6 ps 0.8 lc '#2ca02c' notitle, \
     "splitting.dat" index 11 using 7:($8 > 0 ? 1.11111 : NaN) with points pt 3 ps 1.6 lc '#2ca02c' notitle, \
     "splitting.dat" index 12 using 7:5 with linespoints pt 7 ps 0.8 lc '#ff7f0e' notitle, \
     "splitting.dat" index 12 using 7:($8 > 0 ? 0.37037 : NaN) with points pt 3 ps 1.6 lc '#ff7f0e' notitle
set origin 0.5000,0.0700
set size 0.5000,0.4462
set ylabel 'attitude error, roll included (deg)'
set yrange [1e-10:1000]
plot "splitting.dat" index 9 using 7:3 with linespoints pt 4 ps 0.8 lc '#1f77b4' notitle, \
     "splitting.dat" index 9 using 7:($8 > 0 ? 1000 : NaN) with points pt 3 ps 1.6 lc '#1f77b4' notitle, \
     "splitting.dat" index 10 using 7:3 with linespoints pt 5 ps 0.8 lc '#d62728' notitle, \
     "splitting.dat" index 10 using 7:($8 > 0 ? 333.333 : NaN) with points pt 3 ps 1.6 lc '#d62728' notitle, \
     "splitting.dat" index 11 using 7:3 with linespoints pt 6 ps 0.8 lc '#2ca02c' notitle, \
     "splitting.dat" index 11 using 7:($8 > 0 ? 111.111 : NaN) with points pt 3 ps 1.6 lc '#2ca02c' notitle, \
     "splitting.dat" index 12 using 7:3 with linespoints pt 7 ps 0.8 lc '#ff7f0e' notitle, \
     "splitting.dat" index 12 using 7:($8 > 0 ? 37.037 : NaN) with points pt 3 ps 1.6 lc '#ff7f0e' notitle
set origin 0,0
set size 1,0.0700
unset border
unset tics
unset grid
unset xlabel
unset ylabel
unset logscale
set xrange [0:1]
set yrange [0:1]
set key center center horizontal maxcols 3 samplen 2 font ',9'
plot NaN with linespoints pt 4 ps 0.8 lc '#1f77b4' title "RK4 unmodified", \
     NaN with linespoints pt 5 ps 0.8 lc '#d62728' title "RK4 angular-momentum", \
     NaN with linespoints pt 6 ps 0.8 lc '#2ca02c' title "strang free-rigid-body, one step", \
     NaN with linespoints pt 7 ps 0.8 lc '#ff7f0e' title "yoshida free-rigid-body, one step", \
     NaN with points pt 3 ps 1.6 lc 'black' title 'unstable (drawn under the top edge)'
unset multiplot

# "shallow-low": error against right-hand-side evaluations
eval term(1000, 480)
set output "splitting-shallow-low.".fmt
reset
eval common
set logscale xy
set mxtics 1
set mytics 1
set format x '10^{%L}'
set format y '10^{%L}'
set xlabel 'right-hand-side evaluations'
unset key
set multiplot title "Shallow dive, low velocity (-45 deg, 12,000 ft/s)"
set origin 0.0000,0.1583
set size 0.5000,0.7667
set ylabel 'position error (ft)'
plot "splitting.dat" index 18 using 1:2 with linespoints pt 4 ps 0.8 lc '#1f77b4' notitle, \
     "splitting.dat" index 19 using 1:2 with linespoints pt 5 ps 0.8 lc '#d62728' notitle, \
     "splitting.dat" index 20 using 1:2 with linespoints pt 6 ps 0.8 lc '#2ca02c' notitle, \
     "splitting.dat" index 21 using 1:2 with linespoints pt 7 ps 0.8 lc '#ff7f0e' notitle, \
     "splitting.dat" index 22 using 1:2 with linespoints pt 8 ps 0.8 lc '#9467bd' notitle, \
     "splitting.dat" index 23 using 1:2 with linespoints pt 9 ps 0.8 lc '#8c564b' notitle, \
     "splitting.dat" index 24 using 1:2 with points pt 7 ps 1.8 lc '#e377c2' notitle, \
     "splitting.dat" index 25 using 1:2 with points pt 9 ps 1.8 lc '#17becf' notitle, \
     "splitting.dat" index 26 using 1:2 with points pt 11 ps 1.8 lc '#7f7f7f' notitle
set origin 0.5000,0.1583
set size 0.5000,0.7667
set ylabel 'attitude error, roll included (deg)'
plot "splitting.dat" index 18 using 1:3 with linespoints pt 4 ps 0.8 lc '#1f77b4' notitle, \
     "splitting.dat" index 19 using 1:3 with linespoints pt 5 ps 0.8 lc '#d62728' notitle, \
     "splitting.dat" index 20 using 1:3 with linespoints pt 6 ps 0.8 lc '#2ca02c' notitle, \
     "splitting.dat" index 21 using 1:3 with linespoints pt 7 ps 0.8 lc '#ff7f0e' notitle, \
     "splitting.dat" index 22 using 1:3 with linespoints pt 8 ps 0.8 lc '#9467bd' notitle, \
     "splitting.dat" index 23 using 1:3 with linespoints pt 9 ps 0.8 lc '#8c564b' notitle, \
     "splitting.dat" index 24 using 1:3 with points pt 7 ps 1.8 lc '#e377c2' notitle, \
     "splitting.dat" index 25 using 1:3 with points pt 9 ps 1.8 lc '#17becf' notitle, \
     "splitting.dat" index 26 using 1:3 with points pt 11 ps 1.8 lc '#7f7f7f' notitle
set origin 0,0
set size 1,0.1583
unset border
unset tics
unset grid
unset xlabel
unset ylabel
unset logscale
set xrange [0:1]
set yrange [0:1]
set key center center horizontal maxcols 3 samplen 2 font ',9'
plot NaN with linespoints pt 4 ps 0.8 lc '#1f77b4' title "RK4 unmodified", \
     NaN with linespoints pt 5 ps 0.8 lc '#d62728' title "RK4 angular-momentum", \
     NaN with linespoints pt 6 ps 0.8 lc '#2ca02c' title "strang free-rigid-body, one step", \
     NaN with linespoints pt 7 ps 0.8 lc '#ff7f0e' title "yoshida free-rigid-body, one step", \
     NaN with linespoints pt 8 ps 0.8 lc '#9467bd' title "dopri5 unmodified", \
     NaN with linespoints pt 9 ps 0.8 lc '#8c564b' title "dop853 unmodified", \
     NaN with points pt 7 ps 1.8 lc '#e377c2' title "strang bands (configs/splitting)", \
     NaN with points pt 9 ps 1.8 lc '#17becf' title "Efficient bands (angular-momentum, RK4)", \
     NaN with points pt 11 ps 1.8 lc '#7f7f7f' title "Adaptive dopri5 (angular-momentum)"
unset multiplot

# "shallow-low": error against the step
eval term(1000, 800)
set output "splitting-step-shallow-low.".fmt
reset
eval common
set logscale xy
set mxtics 1
set mytics 1
set format x '%g'
set format y '10^{%L}'
set xlabel 'step (s)'
unset key
set multiplot title "Shallow dive, low velocity (-45 deg, 12,000 ft/s)"
set origin 0.0000,0.5162
set size 0.5000,0.4462
set ylabel 'position error (ft)'
set yrange [1e-07:1000]
plot "splitting.dat" index 18 using 7:2 with linespoints pt 4 ps 0.8 lc '#1f77b4' notitle, \
     "splitting.dat" index 18 using 7:($8 > 0 ? 1000 : NaN) with points pt 3 ps 1.6 lc '#1f77b4' notitle, \
     "splitting.dat" index 19 using 7:2 with linespoints pt 5 ps 0.8 lc '#d62728' notitle, \
     "splitting.dat" index 19 using 7:($8 > 0 ? 333.333 : NaN) with points pt 3 ps 1.6 lc '#d62728' notitle, \
     "splitting.dat" index 20 using 7:2 with linespoints pt 6 ps 0.8 lc '#2ca02c' notitle, \
     "splitting.dat" index 20 using 7:($8 > 0 ? 111.111 : NaN) with points pt 3 ps 1.6 lc '#2ca02c' notitle, \
     "splitting.dat" index 21 using 7:2 with linespoints pt 7 ps 0.8 lc '#ff7f0e' notitle, \
     "splitting.dat" index 21 using 7:($8 > 0 ? 37.037 : NaN) with points pt 3 ps 1.6 lc '#ff7f0e' notitle
set origin 0.5000,0.5162
set size 0.5000,0.4462
set ylabel 'velocity error (ft/s)'
set yrange [1e-07:1000]
plot "splitting.dat" index 18 using 7:4 with linespoints pt 4 ps 0.8 lc '#1f77b4' notitle, \
     "splitting.dat" index 18 using 7:($8 > 0 ? 1000 : NaN) with points pt 3 ps 1.6 lc '#1f77b4' notitle, \
     "splitting.dat" index 19 using 7:4 with linespoints pt 5 ps 0.8 lc '#d62728' notitle, \
     "splitting.dat" index 19 using 7:($8 > 0 ? 333.333 : NaN) with points pt 3 ps 1.6 lc '#d62728' notitle, \
     "splitting.dat" index 20 using 7:4 with linespoints pt 6 ps 0.8 lc '#2ca02c' notitle, \
     "splitting.dat" index 20 using 7:($8 > 0 ? 111.111 : NaN) with points pt 3 ps 1.6 lc '#2ca02c' notitle, \
     "splitting.dat" index 21 using 7:4 with linespoints pt 7 ps 0.8 lc '#ff7f0e' notitle, \
     "splitting.dat" index 21 using 7:($8 > 0 ? 37.037 : NaN) with points pt 3 ps 1.6 lc '#ff7f0e' notitle
set origin 0.0000,0.0700
set size 0.5000,0.4462
set ylabel 'nose-pointing error (deg)'
set yrange [1e-09:10]
plot "splitting.dat" index 18 using 7:5 with linespoints pt 4 ps 0.8 lc '#1f77b4' notitle, \
     "splitting.dat" index 18 using 7:($8 > 0 ? 10 : NaN) with points pt 3 ps 1.6 lc '#1f77b4' notitle, \
     "splitting.dat" index 19 using 7:5 with linespoints pt 5 ps 0.8 lc '#d62728' notitle, \
     "splitting.dat" index 19 using 7:($8 > 0 ? 3.33333 : NaN) with points pt 3 ps 1.6 lc '#d62728' notitle, \
     "splitting.dat" index 20 using 7:5 with linespoints pt 6 ps 0.8 lc '#2ca02c' notitle, \
     "splitting.dat" index 20 using 7:($8 > 0 ? 1.11111 : NaN) with points pt 3 ps 1.6 lc '#2ca02c' notitle, \
     "splitting.dat" index 21 using 7:5 with linespoints pt 7 ps 0.8 lc '#ff7f0e' notitle, \
     "splitting.dat" index 21 using 7:($8 > 0 ? 0.37037 : NaN) with points pt 3 ps 1.6 lc '#ff7f0e' notitle
set origin 0.5000,0.0700
set size 0.5000,0.4462
set ylabel 'attitude error, roll included (deg)'
set yrange [1e-09:1000]
plot "splitting.dat" index 18 using 7:3 with linespoints pt 4 ps 0.8 lc '#1f77b4' notitle, \
     "splitting.dat" index 18 using 7:($8 > 0 ? 1000 : NaN) with points pt 3 ps 1.6 lc '#1f77b4' notitle, \
     "splitting.dat" index 19 using 7:3 with linespoints pt 5 ps 0.8 lc '#d62728' notitle, \
     "splitting.dat" index 19 using 7:($8 > 0 ? 333.333 : NaN) with points pt 3 ps 1.6 lc '#d62728' notitle, \
     "splitting.dat" index 20 using 7:3 with linespoints pt 6 ps 0.8 lc '#2ca02c' notitle, \
     "splitting.dat" index 20 using 7:($8 > 0 ? 111.111 : NaN) with points pt 3 ps 1.6 lc '#2ca02c' notitle, \
     "splitting.dat" index 21 using 7:3 with linespoints pt 7 ps 0.8 lc '#ff7f0e' notitle, \
     "splitting.dat" index 21 using 7:($8 > 0 ? 37.037 : NaN) with points pt 3 ps 1.6 lc '#ff7f0e' notitle
set origin 0,0
set size 1,0.0700
unset border
unset tics
unset grid
unset xlabel
unset ylabel
unset logscale
set xrange [0:1]
set yrange [0:1]
set key center center horizontal maxcols 3 samplen 2 font ',9'
plot NaN with linespoints pt 4 ps 0.8 lc '#1f77b4' title "RK4 unmodified", \
     NaN with linespoints pt 5 ps 0.8 lc '#d62728' title "RK4 angular-momentum", \
     NaN with linespoints pt 6 ps 0.8 lc '#2ca02c' title "strang free-rigid-body, one step", \
     NaN with linespoints pt 7 ps 0.8 lc '#ff7f0e' title "yoshida free-rigid-body, one step", \
     NaN with points pt 3 ps 1.6 lc 'black' title 'unstable (drawn under the top edge)'
unset multiplot

# "shallow-high": error against right-hand-side evaluations
eval term(1000, 480)
set output "splitting-shallow-high.".fmt
reset
eval common
set logscale xy
set mxtics 1
set mytics 1
set format x '10^{%L}'
set format y '10^{%L}'
set xlabel 'right-hand-side evaluations'
unset key
set multiplot title "Shallow dive, high velocity (-45 deg, 15,000 ft/s)"
set origin 0.0000,0.1583
set size 0.5000,0.7667
set ylabel 'position error (ft)'
plot "splitting.dat" index 27 using 1:2 with linespoints pt 4 ps 0.8 lc '#1f77b4' notitle, \
     "splitting.dat" index 28 using 1:2 with linespoints pt 5 ps 0.8 lc '#d62728' notitle, \
     "splitting.dat" index 29 using 1:2 with linespoints pt 6 ps 0.8 lc '#2ca02c' notitle, \
     "splitting.dat" index 30 using 1:2 with linespoints pt 7 ps 0.8 lc '#ff7f0e' notitle, \
     "splitting.dat" index 31 using 1:2 with linespoints pt 8 ps 0.8 lc '#9467bd' notitle, \
     "splitting.dat" index 32 using 1:2 with linespoints pt 9 ps 0.8 lc '#8c564b' notitle, \
     "splitting.dat" index 33 using 1:2 with points pt 7 ps 1.8 lc '#e377c2' notitle, \
     "splitting.dat" index 34 using 1:2 with points pt 9 ps 1.8 lc '#17becf' notitle, \
     "splitting.dat" index 35 using 1:2 with points pt 11 ps 1.8 lc '#7f7f7f' notitle
set origin 0.5000,0.1583
set size 0.5000,0.7667
set ylabel 'attitude error, roll included (deg)'
plot "splitting.dat" index 27 using 1:3 with linespoints pt 4 ps 0.8 lc '#1f77b4' notitle, \
     "splitting.dat" index 28 using 1:3 with linespoints pt 5 ps 0.8 lc '#d62728' notitle, \
     "splitting.dat" index 29 using 1:3 with linespoints pt 6 ps 0.8 lc '#2ca02c' notitle, \
     "splitting.dat" index 30 using 1:3 with linespoints pt 7 ps 0.8 lc '#ff7f0e' notitle, \
     "splitting.dat" index 31 using 1:3 with linespoints pt 8 ps 0.8 lc '#9467bd' notitle, \
     "splitting.dat" index 32 using 1:3 with linespoints pt 9 ps 0.8 lc '#8c564b' notitle, \
     "splitting.dat" index 33 using 1:3 with points pt 7 ps 1.8 lc '#e377c2' notitle, \
     "splitting.dat" index 34 using 1:3 with points pt 9 ps 1.8 lc '#17becf' notitle, \
     "splitting.dat" index 35 using 1:3 with points pt 11 ps 1.8 lc '#7f7f7f' notitle
set origin 0,0
set size 1,0.1583
unset border
unset tics
unset grid
unset xlabel
unset ylabel
unset logscale
set xrange [0:1]
set yrange [0:1]
set key center center horizontal maxcols 3 samplen 2 font ',9'
plot NaN with linespoints pt 4 ps 0.8 lc '#1f77b4' title "RK4 unmodified", \
     NaN with linespoints pt 5 ps 0.8 lc '#d62728' title "RK4 angular-momentum", \
     NaN with linespoints pt 6 ps 0.8 lc '#2ca02c' title "strang free-rigid-body, one step", \
     NaN with linespoints pt 7 ps 0.8 lc '#ff7f0e' title "yoshida free-rigid-body, one step", \
     NaN with linespoints pt 8 ps 0.8 lc '#9467bd' title "dopri5 unmodified", \
     NaN with linespoints pt 9 ps 0.8 lc '#8c564b' title "dop853 unmodified", \
     NaN with points pt 7 ps 1.8 lc '#e377c2' title "strang bands (configs/splitting)", \
     NaN with points pt 9 ps 1.8 lc '#17becf' title "Efficient bands (angular-momentum, RK4)", \
     NaN with points pt 11 ps 1.8 lc '#7f7f7f' title "Adaptive dopri5 (angular-momentum)"
unset multiplot

# "shallow-high": error against the step
eval term(1000, 800)
set output "splitting-step-shallow-high.".fmt
reset
eval common
set logscale xy
set mxtics 1
set mytics 1
set format x '%g'
set format y '10^{%L}'
set xlabel 'step (s)'
unset key
set multiplot title "Shallow dive, high velocity (-45 deg, 15,000 ft/s)"
set origin 0.0000,0.5162
set size 0.5000,0.4462
set ylabel 'position error (ft)'
set yrange [1e-07:1000]
plot "splitting.dat" index 27 using 7:2 with linespoints pt 4 ps 0.8 lc '#1f77b4' notitle, \
     "splitting.dat" index 27 using 7:($8 > 0 ? 1000 : NaN) with points pt 3 ps 1.6 lc '#1f77b4' notitle, \
     "splitting.dat" index 28 using 7:2 with linespoints pt 5 ps 0.8 lc '#d62728' notitle, \
     "splitting.dat" index 28 using 7:($8 > 0 ? 333.333 : NaN) with points pt 3 ps 1.6 lc '#d62728' notitle, \
     "splitting.dat" index 29 using 7:2 with linespoints pt 6 ps 0.8 lc '#2ca02c' notitle, \
     "splitting.dat" index 29 using 7:($8 > 0 ? 111.111 : NaN) with points pt 3 ps 1.6 lc '#2ca02c' notitle, \
     "splitting.dat" index 30 using 7:2 with linespoints pt 7 ps 0.8 lc '#ff7f0e' notitle, \
     "splitting.dat" index 30 using 7:($8 > 0 ? 37.037 : NaN) with points pt 3 ps 1.6 lc '#ff7f0e' notitle
set origin 0.5000,0.5162
set size 0.5000,0.4462
set ylabel 'velocity error (ft/s)'
set yrange [1e-07:1000]
plot "splitting.dat" index 27 using 7:4 with linespoints pt 4 ps 0.8 lc '#1f77b4' notitle, \
     "splitting.dat" index 27 using 7:($8 > 0 ? 1000 : NaN) with points pt 3 ps 1.6 lc '#1f77b4' notitle, \
     "splitting.dat" index 28 using 7:4 with linespoints pt 5 ps 0.8 lc '#d62728' notitle, \
     "splitting.dat" index 28 using 7:($8 > 0 ? 333.333 : NaN) with points pt 3 ps 1.6 lc '#d62728' notitle, \
     "splitting.dat" index 29 using 7:4 with linespoints pt 6 ps 0.8 lc '#2ca02c' notitle, \
     "splitting.dat" index 29 using 7:($8 > 0 ? 111.111 : NaN) with points pt 3 ps 1.6 lc '#2ca02c' notitle, \
     "splitting.dat" index 30 using 7:4 with linespoints pt 7 ps 0.8 lc '#ff7f0e' notitle, \
     "splitting.dat" index 30 using 7:($8 > 0 ? 37.037 : NaN) with points pt 3 ps 1.6 lc '#ff7f0e' notitle
set origin 0.0000,0.0700
set size 0.5000,0.4462
set ylabel 'nose-pointing error (deg)'
set yrange [1e-08:10]
plot "splitting.dat" index 27 using 7:5 with linespoints pt 4 ps 0.8 lc '#1f77b4' notitle, \
     "splitting.dat" index 27 using 7:($8 > 0 ? 10 : NaN) with points pt 3 ps 1.6 lc '#1f77b4' notitle, \
     "splitting.dat" index 28 using 7:5 with linespoints pt 5 ps 0.8 lc '#d62728' notitle, \
     "splitting.dat" index 28 using 7:($8 > 0 ? 3.33333 : NaN) with points pt 3 ps 1.6 lc '#d62728' notitle, \
     "splitting.dat" index 29 using 7:5 with linespoints pt 6 ps 0.8 lc '#2ca02c' notitle, \
     "splitting.dat" index 29 using 7:($8 > 0 ? 1.11111 : NaN) with points pt 3 ps 1.6 lc '#2ca02c' notitle, \
     "splitting.dat" index 30 using 7:5 with linespoints pt 7 ps 0.8 lc '#ff7f0e' notitle, \
     "splitting.dat" index 30 using 7:($8 > 0 ? 0.37037 : NaN) with points pt 3 ps 1.6 lc '#ff7f0e' notitle
set origin 0.5000,0.0700
set size 0.5000,0.4462
set ylabel 'attitude error, roll included (deg)'
set yrange [1e-08:10000]
plot "splitting.dat" index 27 using 7:3 with linespoints pt 4 ps 0.8 lc '#1f77b4' notitle, \
     "splitting.dat" index 27 using 7:($8 > 0 ? 10000 : NaN) with points pt 3 ps 1.6 lc '#1f77b4' notitle, \
     "splitting.dat" index 28 using 7:3 with linespoints pt 5 ps 0.8 lc '#d62728' notitle, \
     "splitting.dat" index 28 using 7:($8 > 0 ? 3333.33 : NaN) with points pt 3 ps 1.6 lc '#d62728' notitle, \
     "splitting.dat" index 29 using 7:3 with linespoints pt 6 ps 0.8 lc '#2ca02c' notitle, \
     "splitting.dat" index 29 using 7:($8 > 0 ? 1111.11 : NaN) with points pt 3 ps 1.6 lc '#2ca02c' notitle, \
     "splitting.dat" index 30 using 7:3 with linespoints pt 7 ps 0.8 lc '#ff7f0e' notitle, \
     "splitting.dat" index 30 using 7:($8 > 0 ? 370.37 : NaN) with points pt 3 ps 1.6 lc '#ff7f0e' notitle
set origin 0,0
set size 1,0.0700
unset border
unset tics
unset grid
unset xlabel
unset ylabel
unset logscale
set xrange [0:1]
set yrange [0:1]
set key center center horizontal maxcols 3 samplen 2 font ',9'
plot NaN with linespoints pt 4 ps 0.8 lc '#1f77b4' title "RK4 unmodified", \
     NaN with linespoints pt 5 ps 0.8 lc '#d62728' title "RK4 angular-momentum", \
     NaN with linespoints pt 6 ps 0.8 lc '#2ca02c' title "strang free-rigid-body, one step", \
     NaN with linespoints pt 7 ps 0.8 lc '#ff7f0e' title "yoshida free-rigid-body, one step", \
     NaN with points pt 3 ps 1.6 lc 'black' title 'unstable (drawn under the top edge)'
unset multiplot
