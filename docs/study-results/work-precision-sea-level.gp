# "Work-precision to sea level: every formulation, integrator and schedule (not in the thesis)": plots, drawn by nutate study "configs/studies/work-precision-sea-level.ini".
# In this directory: gnuplot "work-precision-sea-level.gp" (SVG), gnuplot -e "fmt='png'" "work-precision-sea-level.gp" (PNG).
if (!exists("fmt")) fmt = 'svg'
# PNG: libgd's png terminal (small files), else pngcairo.
pngterm = strstrt(' '.GPVAL_TERMINALS.' ', ' png ') ? 'png' : 'pngcairo'
term(w, h) = fmt eq 'png' ? sprintf("set terminal %s size %d,%d font 'sans,9'", pngterm, w * 4 / 5, h * 4 / 5) : sprintf("set terminal svg size %d,%d dynamic font 'sans,11'", w, h)
common = "set grid; set key font ',9'"

# "steep-low": error against right-hand-side evaluations
eval term(1000, 500)
set output "work-precision-sea-level-steep-low.".fmt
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
set origin 0.0000,0.1920
set size 0.5000,0.7360
set ylabel 'position error (ft)'
plot "work-precision-sea-level.dat" index 0 using 1:2 with linespoints pt 4 ps 0.8 lc '#1f77b4' notitle, \
     "work-precision-sea-level.dat" index 1 using 1:2 with linespoints pt 5 ps 0.8 lc '#d62728' notitle, \
     "work-precision-sea-level.dat" index 2 using 1:2 with linespoints pt 6 ps 0.8 lc '#2ca02c' notitle, \
     "work-precision-sea-level.dat" index 3 using 1:2 with linespoints pt 7 ps 0.8 lc '#ff7f0e' notitle, \
     "work-precision-sea-level.dat" index 4 using 1:2 with linespoints pt 8 ps 0.8 lc '#9467bd' notitle, \
     "work-precision-sea-level.dat" index 5 using 1:2 with linespoints pt 9 ps 0.8 lc '#8c564b' notitle, \
     "work-precision-sea-level.dat" index 6 using 1:2 with points pt 7 ps 1.8 lc '#e377c2' notitle, \
     "work-precision-sea-level.dat" index 7 using 1:2 with points pt 9 ps 1.8 lc '#17becf' notitle, \
     "work-precision-sea-level.dat" index 8 using 1:2 with points pt 11 ps 1.8 lc '#7f7f7f' notitle, \
     "work-precision-sea-level.dat" index 9 using 1:2 with points pt 13 ps 1.8 lc '#bcbd22' notitle, \
     "work-precision-sea-level.dat" index 10 using 1:2 with points pt 5 ps 1.8 lc '#000000' notitle
set origin 0.5000,0.1920
set size 0.5000,0.7360
set ylabel 'attitude error, roll included (deg)'
plot "work-precision-sea-level.dat" index 0 using 1:3 with linespoints pt 4 ps 0.8 lc '#1f77b4' notitle, \
     "work-precision-sea-level.dat" index 1 using 1:3 with linespoints pt 5 ps 0.8 lc '#d62728' notitle, \
     "work-precision-sea-level.dat" index 2 using 1:3 with linespoints pt 6 ps 0.8 lc '#2ca02c' notitle, \
     "work-precision-sea-level.dat" index 3 using 1:3 with linespoints pt 7 ps 0.8 lc '#ff7f0e' notitle, \
     "work-precision-sea-level.dat" index 4 using 1:3 with linespoints pt 8 ps 0.8 lc '#9467bd' notitle, \
     "work-precision-sea-level.dat" index 5 using 1:3 with linespoints pt 9 ps 0.8 lc '#8c564b' notitle, \
     "work-precision-sea-level.dat" index 6 using 1:3 with points pt 7 ps 1.8 lc '#e377c2' notitle, \
     "work-precision-sea-level.dat" index 7 using 1:3 with points pt 9 ps 1.8 lc '#17becf' notitle, \
     "work-precision-sea-level.dat" index 8 using 1:3 with points pt 11 ps 1.8 lc '#7f7f7f' notitle, \
     "work-precision-sea-level.dat" index 9 using 1:3 with points pt 13 ps 1.8 lc '#bcbd22' notitle, \
     "work-precision-sea-level.dat" index 10 using 1:3 with points pt 5 ps 1.8 lc '#000000' notitle
set origin 0,0
set size 1,0.1920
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
     NaN with linespoints pt 6 ps 0.8 lc '#2ca02c' title "RK4 quaternion-rate", \
     NaN with linespoints pt 7 ps 0.8 lc '#ff7f0e' title "dopri5 unmodified", \
     NaN with linespoints pt 8 ps 0.8 lc '#9467bd' title "dop853 unmodified", \
     NaN with linespoints pt 9 ps 0.8 lc '#8c564b' title "dop853 angular-momentum", \
     NaN with points pt 7 ps 1.8 lc '#e377c2' title "Hybrid method 1 (thesis)", \
     NaN with points pt 9 ps 1.8 lc '#17becf' title "Hybrid method 2 (thesis)", \
     NaN with points pt 11 ps 1.8 lc '#7f7f7f' title "Variable steps (thesis)", \
     NaN with points pt 13 ps 1.8 lc '#bcbd22' title "Efficient bands (nutate)", \
     NaN with points pt 5 ps 1.8 lc '#000000' title "Adaptive dopri5 (nutate)"
unset multiplot

# "steep-low": error against the step
eval term(1000, 800)
set output "work-precision-sea-level-step-steep-low.".fmt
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
set yrange [1e-08:10000]
plot "work-precision-sea-level.dat" index 0 using 7:2 with linespoints pt 4 ps 0.8 lc '#1f77b4' notitle, \
     "work-precision-sea-level.dat" index 0 using 7:($8 > 0 ? 10000 : NaN) with points pt 3 ps 1.6 lc '#1f77b4' notitle, \
     "work-precision-sea-level.dat" index 1 using 7:2 with linespoints pt 5 ps 0.8 lc '#d62728' notitle, \
     "work-precision-sea-level.dat" index 1 using 7:($8 > 0 ? 3333.33 : NaN) with points pt 3 ps 1.6 lc '#d62728' notitle, \
     "work-precision-sea-level.dat" index 2 using 7:2 with linespoints pt 6 ps 0.8 lc '#2ca02c' notitle, \
     "work-precision-sea-level.dat" index 2 using 7:($8 > 0 ? 1111.11 : NaN) with points pt 3 ps 1.6 lc '#2ca02c' notitle
set origin 0.5000,0.5162
set size 0.5000,0.4462
set ylabel 'velocity error (ft/s)'
set yrange [1e-08:10000]
plot "work-precision-sea-level.dat" index 0 using 7:4 with linespoints pt 4 ps 0.8 lc '#1f77b4' notitle, \
     "work-precision-sea-level.dat" index 0 using 7:($8 > 0 ? 10000 : NaN) with points pt 3 ps 1.6 lc '#1f77b4' notitle, \
     "work-precision-sea-level.dat" index 1 using 7:4 with linespoints pt 5 ps 0.8 lc '#d62728' notitle, \
     "work-precision-sea-level.dat" index 1 using 7:($8 > 0 ? 3333.33 : NaN) with points pt 3 ps 1.6 lc '#d62728' notitle, \
     "work-precision-sea-level.dat" index 2 using 7:4 with linespoints pt 6 ps 0.8 lc '#2ca02c' notitle, \
     "work-precision-sea-level.dat" index 2 using 7:($8 > 0 ? 1111.11 : NaN) with points pt 3 ps 1.6 lc '#2ca02c' notitle
set origin 0.0000,0.0700
set size 0.5000,0.4462
set ylabel 'nose-pointing error (deg)'
set yrange [1e-10:100]
plot "work-precision-sea-level.dat" index 0 using 7:5 with linespoints pt 4 ps 0.8 lc '#1f77b4' notitle, \
     "work-precision-sea-level.dat" index 0 using 7:($8 > 0 ? 100 : NaN) with points pt 3 ps 1.6 lc '#1f77b4' notitle, \
     "work-precision-sea-level.dat" index 1 using 7:5 with linespoints pt 5 ps 0.8 lc '#d62728' notitle, \
     "work-precision-sea-level.dat" index 1 using 7:($8 > 0 ? 33.3333 : NaN) with points pt 3 ps 1.6 lc '#d62728' notitle, \
     "work-precision-sea-level.dat" index 2 using 7:5 with linespoints pt 6 ps 0.8 lc '#2ca02c' notitle, \
     "work-precision-sea-level.dat" index 2 using 7:($8 > 0 ? 11.1111 : NaN) with points pt 3 ps 1.6 lc '#2ca02c' notitle
set origin 0.5000,0.0700
set size 0.5000,0.4462
set ylabel 'attitude error, roll included (deg)'
set yrange [1e-09:10000]
plot "work-precision-sea-level.dat" index 0 using 7:3 with linespoints pt 4 ps 0.8 lc '#1f77b4' notitle, \
     "work-precision-sea-level.dat" index 0 using 7:($8 > 0 ? 10000 : NaN) with points pt 3 ps 1.6 lc '#1f77b4' notitle, \
     "work-precision-sea-level.dat" index 1 using 7:3 with linespoints pt 5 ps 0.8 lc '#d62728' notitle, \
     "work-precision-sea-level.dat" index 1 using 7:($8 > 0 ? 3333.33 : NaN) with points pt 3 ps 1.6 lc '#d62728' notitle, \
     "work-precision-sea-level.dat" index 2 using 7:3 with linespoints pt 6 ps 0.8 lc '#2ca02c' notitle, \
     "work-precision-sea-level.dat" index 2 using 7:($8 > 0 ? 1111.11 : NaN) with points pt 3 ps 1.6 lc '#2ca02c' notitle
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
     NaN with linespoints pt 6 ps 0.8 lc '#2ca02c' title "RK4 quaternion-rate", \
     NaN with points pt 3 ps 1.6 lc 'black' title 'unstable (drawn under the top edge)'
unset multiplot

# "steep-high": error against right-hand-side evaluations
eval term(1000, 500)
set output "work-precision-sea-level-steep-high.".fmt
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
set origin 0.0000,0.1920
set size 0.5000,0.7360
set ylabel 'position error (ft)'
plot "work-precision-sea-level.dat" index 11 using 1:2 with linespoints pt 4 ps 0.8 lc '#1f77b4' notitle, \
     "work-precision-sea-level.dat" index 12 using 1:2 with linespoints pt 5 ps 0.8 lc '#d62728' notitle, \
     "work-precision-sea-level.dat" index 13 using 1:2 with linespoints pt 6 ps 0.8 lc '#2ca02c' notitle, \
     "work-precision-sea-level.dat" index 14 using 1:2 with linespoints pt 7 ps 0.8 lc '#ff7f0e' notitle, \
     "work-precision-sea-level.dat" index 15 using 1:2 with linespoints pt 8 ps 0.8 lc '#9467bd' notitle, \
     "work-precision-sea-level.dat" index 16 using 1:2 with linespoints pt 9 ps 0.8 lc '#8c564b' notitle, \
     "work-precision-sea-level.dat" index 17 using 1:2 with points pt 7 ps 1.8 lc '#e377c2' notitle, \
     "work-precision-sea-level.dat" index 18 using 1:2 with points pt 9 ps 1.8 lc '#17becf' notitle, \
     "work-precision-sea-level.dat" index 19 using 1:2 with points pt 11 ps 1.8 lc '#7f7f7f' notitle, \
     "work-precision-sea-level.dat" index 20 using 1:2 with points pt 13 ps 1.8 lc '#bcbd22' notitle, \
     "work-precision-sea-level.dat" index 21 using 1:2 with points pt 5 ps 1.8 lc '#000000' notitle
set origin 0.5000,0.1920
set size 0.5000,0.7360
set ylabel 'attitude error, roll included (deg)'
plot "work-precision-sea-level.dat" index 11 using 1:3 with linespoints pt 4 ps 0.8 lc '#1f77b4' notitle, \
     "work-precision-sea-level.dat" index 12 using 1:3 with linespoints pt 5 ps 0.8 lc '#d62728' notitle, \
     "work-precision-sea-level.dat" index 13 using 1:3 with linespoints pt 6 ps 0.8 lc '#2ca02c' notitle, \
     "work-precision-sea-level.dat" index 14 using 1:3 with linespoints pt 7 ps 0.8 lc '#ff7f0e' notitle, \
     "work-precision-sea-level.dat" index 15 using 1:3 with linespoints pt 8 ps 0.8 lc '#9467bd' notitle, \
     "work-precision-sea-level.dat" index 16 using 1:3 with linespoints pt 9 ps 0.8 lc '#8c564b' notitle, \
     "work-precision-sea-level.dat" index 17 using 1:3 with points pt 7 ps 1.8 lc '#e377c2' notitle, \
     "work-precision-sea-level.dat" index 18 using 1:3 with points pt 9 ps 1.8 lc '#17becf' notitle, \
     "work-precision-sea-level.dat" index 19 using 1:3 with points pt 11 ps 1.8 lc '#7f7f7f' notitle, \
     "work-precision-sea-level.dat" index 20 using 1:3 with points pt 13 ps 1.8 lc '#bcbd22' notitle, \
     "work-precision-sea-level.dat" index 21 using 1:3 with points pt 5 ps 1.8 lc '#000000' notitle
set origin 0,0
set size 1,0.1920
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
     NaN with linespoints pt 6 ps 0.8 lc '#2ca02c' title "RK4 quaternion-rate", \
     NaN with linespoints pt 7 ps 0.8 lc '#ff7f0e' title "dopri5 unmodified", \
     NaN with linespoints pt 8 ps 0.8 lc '#9467bd' title "dop853 unmodified", \
     NaN with linespoints pt 9 ps 0.8 lc '#8c564b' title "dop853 angular-momentum", \
     NaN with points pt 7 ps 1.8 lc '#e377c2' title "Hybrid method 1 (thesis)", \
     NaN with points pt 9 ps 1.8 lc '#17becf' title "Hybrid method 2 (thesis)", \
     NaN with points pt 11 ps 1.8 lc '#7f7f7f' title "Variable steps (thesis)", \
     NaN with points pt 13 ps 1.8 lc '#bcbd22' title "Efficient bands (nutate)", \
     NaN with points pt 5 ps 1.8 lc '#000000' title "Adaptive dopri5 (nutate)"
unset multiplot

# "steep-high": error against the step
eval term(1000, 800)
set output "work-precision-sea-level-step-steep-high.".fmt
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
set yrange [1e-08:10000]
plot "work-precision-sea-level.dat" index 11 using 7:2 with linespoints pt 4 ps 0.8 lc '#1f77b4' notitle, \
     "work-precision-sea-level.dat" index 11 using 7:($8 > 0 ? 10000 : NaN) with points pt 3 ps 1.6 lc '#1f77b4' notitle, \
     "work-precision-sea-level.dat" index 12 using 7:2 with linespoints pt 5 ps 0.8 lc '#d62728' notitle, \
     "work-precision-sea-level.dat" index 12 using 7:($8 > 0 ? 3333.33 : NaN) with points pt 3 ps 1.6 lc '#d62728' notitle, \
     "work-precision-sea-level.dat" index 13 using 7:2 with linespoints pt 6 ps 0.8 lc '#2ca02c' notitle, \
     "work-precision-sea-level.dat" index 13 using 7:($8 > 0 ? 1111.11 : NaN) with points pt 3 ps 1.6 lc '#2ca02c' notitle
set origin 0.5000,0.5162
set size 0.5000,0.4462
set ylabel 'velocity error (ft/s)'
set yrange [1e-08:10000]
plot "work-precision-sea-level.dat" index 11 using 7:4 with linespoints pt 4 ps 0.8 lc '#1f77b4' notitle, \
     "work-precision-sea-level.dat" index 11 using 7:($8 > 0 ? 10000 : NaN) with points pt 3 ps 1.6 lc '#1f77b4' notitle, \
     "work-precision-sea-level.dat" index 12 using 7:4 with linespoints pt 5 ps 0.8 lc '#d62728' notitle, \
     "work-precision-sea-level.dat" index 12 using 7:($8 > 0 ? 3333.33 : NaN) with points pt 3 ps 1.6 lc '#d62728' notitle, \
     "work-precision-sea-level.dat" index 13 using 7:4 with linespoints pt 6 ps 0.8 lc '#2ca02c' notitle, \
     "work-precision-sea-level.dat" index 13 using 7:($8 > 0 ? 1111.11 : NaN) with points pt 3 ps 1.6 lc '#2ca02c' notitle
set origin 0.0000,0.0700
set size 0.5000,0.4462
set ylabel 'nose-pointing error (deg)'
set yrange [1e-10:100]
plot "work-precision-sea-level.dat" index 11 using 7:5 with linespoints pt 4 ps 0.8 lc '#1f77b4' notitle, \
     "work-precision-sea-level.dat" index 11 using 7:($8 > 0 ? 100 : NaN) with points pt 3 ps 1.6 lc '#1f77b4' notitle, \
     "work-precision-sea-level.dat" index 12 using 7:5 with linespoints pt 5 ps 0.8 lc '#d62728' notitle, \
     "work-precision-sea-level.dat" index 12 using 7:($8 > 0 ? 33.3333 : NaN) with points pt 3 ps 1.6 lc '#d62728' notitle, \
     "work-precision-sea-level.dat" index 13 using 7:5 with linespoints pt 6 ps 0.8 lc '#2ca02c' notitle, \
     "work-precision-sea-level.dat" index 13 using 7:($8 > 0 ? 11.1111 : NaN) with points pt 3 ps 1.6 lc '#2ca02c' notitle
set origin 0.5000,0.0700
set size 0.5000,0.4462
set ylabel 'attitude error, roll included (deg)'
set yrange [1e-10:1000]
plot "work-precision-sea-level.dat" index 11 using 7:3 with linespoints pt 4 ps 0.8 lc '#1f77b4' notitle, \
     "work-precision-sea-level.dat" index 11 using 7:($8 > 0 ? 1000 : NaN) with points pt 3 ps 1.6 lc '#1f77b4' notitle, \
     "work-precision-sea-level.dat" index 12 using 7:3 with linespoints pt 5 ps 0.8 lc '#d62728' notitle, \
     "work-precision-sea-level.dat" index 12 using 7:($8 > 0 ? 333.333 : NaN) with points pt 3 ps 1.6 lc '#d62728' notitle, \
     "work-precision-sea-level.dat" index 13 using 7:3 with linespoints pt 6 ps 0.8 lc '#2ca02c' notitle, \
     "work-precision-sea-level.dat" index 13 using 7:($8 > 0 ? 111.111 : NaN) with points pt 3 ps 1.6 lc '#2ca02c' notitle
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
     NaN with linespoints pt 6 ps 0.8 lc '#2ca02c' title "RK4 quaternion-rate", \
     NaN with points pt 3 ps 1.6 lc 'black' title 'unstable (drawn under the top edge)'
unset multiplot

# "shallow-low": error against right-hand-side evaluations
eval term(1000, 500)
set output "work-precision-sea-level-shallow-low.".fmt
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
set origin 0.0000,0.1920
set size 0.5000,0.7360
set ylabel 'position error (ft)'
plot "work-precision-sea-level.dat" index 22 using 1:2 with linespoints pt 4 ps 0.8 lc '#1f77b4' notitle, \
     "work-precision-sea-level.dat" index 23 using 1:2 with linespoints pt 5 ps 0.8 lc '#d62728' notitle, \
     "work-precision-sea-level.dat" index 24 using 1:2 with linespoints pt 6 ps 0.8 lc '#2ca02c' notitle, \
     "work-precision-sea-level.dat" index 25 using 1:2 with linespoints pt 7 ps 0.8 lc '#ff7f0e' notitle, \
     "work-precision-sea-level.dat" index 26 using 1:2 with linespoints pt 8 ps 0.8 lc '#9467bd' notitle, \
     "work-precision-sea-level.dat" index 27 using 1:2 with linespoints pt 9 ps 0.8 lc '#8c564b' notitle, \
     "work-precision-sea-level.dat" index 28 using 1:2 with points pt 7 ps 1.8 lc '#e377c2' notitle, \
     "work-precision-sea-level.dat" index 29 using 1:2 with points pt 9 ps 1.8 lc '#17becf' notitle, \
     "work-precision-sea-level.dat" index 30 using 1:2 with points pt 11 ps 1.8 lc '#7f7f7f' notitle, \
     "work-precision-sea-level.dat" index 31 using 1:2 with points pt 13 ps 1.8 lc '#bcbd22' notitle, \
     "work-precision-sea-level.dat" index 32 using 1:2 with points pt 5 ps 1.8 lc '#000000' notitle
set origin 0.5000,0.1920
set size 0.5000,0.7360
set ylabel 'attitude error, roll included (deg)'
plot "work-precision-sea-level.dat" index 22 using 1:3 with linespoints pt 4 ps 0.8 lc '#1f77b4' notitle, \
     "work-precision-sea-level.dat" index 23 using 1:3 with linespoints pt 5 ps 0.8 lc '#d62728' notitle, \
     "work-precision-sea-level.dat" index 24 using 1:3 with linespoints pt 6 ps 0.8 lc '#2ca02c' notitle, \
     "work-precision-sea-level.dat" index 25 using 1:3 with linespoints pt 7 ps 0.8 lc '#ff7f0e' notitle, \
     "work-precision-sea-level.dat" index 26 using 1:3 with linespoints pt 8 ps 0.8 lc '#9467bd' notitle, \
     "work-precision-sea-level.dat" index 27 using 1:3 with linespoints pt 9 ps 0.8 lc '#8c564b' notitle, \
     "work-precision-sea-level.dat" index 28 using 1:3 with points pt 7 ps 1.8 lc '#e377c2' notitle, \
     "work-precision-sea-level.dat" index 29 using 1:3 with points pt 9 ps 1.8 lc '#17becf' notitle, \
     "work-precision-sea-level.dat" index 30 using 1:3 with points pt 11 ps 1.8 lc '#7f7f7f' notitle, \
     "work-precision-sea-level.dat" index 31 using 1:3 with points pt 13 ps 1.8 lc '#bcbd22' notitle, \
     "work-precision-sea-level.dat" index 32 using 1:3 with points pt 5 ps 1.8 lc '#000000' notitle
set origin 0,0
set size 1,0.1920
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
     NaN with linespoints pt 6 ps 0.8 lc '#2ca02c' title "RK4 quaternion-rate", \
     NaN with linespoints pt 7 ps 0.8 lc '#ff7f0e' title "dopri5 unmodified", \
     NaN with linespoints pt 8 ps 0.8 lc '#9467bd' title "dop853 unmodified", \
     NaN with linespoints pt 9 ps 0.8 lc '#8c564b' title "dop853 angular-momentum", \
     NaN with points pt 7 ps 1.8 lc '#e377c2' title "Hybrid method 1 (thesis)", \
     NaN with points pt 9 ps 1.8 lc '#17becf' title "Hybrid method 2 (thesis)", \
     NaN with points pt 11 ps 1.8 lc '#7f7f7f' title "Variable steps (thesis)", \
     NaN with points pt 13 ps 1.8 lc '#bcbd22' title "Efficient bands (nutate)", \
     NaN with points pt 5 ps 1.8 lc '#000000' title "Adaptive dopri5 (nutate)"
unset multiplot

# "shallow-low": error against the step
eval term(1000, 800)
set output "work-precision-sea-level-step-shallow-low.".fmt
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
set yrange [1e-07:10000]
plot "work-precision-sea-level.dat" index 22 using 7:2 with linespoints pt 4 ps 0.8 lc '#1f77b4' notitle, \
     "work-precision-sea-level.dat" index 22 using 7:($8 > 0 ? 10000 : NaN) with points pt 3 ps 1.6 lc '#1f77b4' notitle, \
     "work-precision-sea-level.dat" index 23 using 7:2 with linespoints pt 5 ps 0.8 lc '#d62728' notitle, \
     "work-precision-sea-level.dat" index 23 using 7:($8 > 0 ? 3333.33 : NaN) with points pt 3 ps 1.6 lc '#d62728' notitle, \
     "work-precision-sea-level.dat" index 24 using 7:2 with linespoints pt 6 ps 0.8 lc '#2ca02c' notitle, \
     "work-precision-sea-level.dat" index 24 using 7:($8 > 0 ? 1111.11 : NaN) with points pt 3 ps 1.6 lc '#2ca02c' notitle
set origin 0.5000,0.5162
set size 0.5000,0.4462
set ylabel 'velocity error (ft/s)'
set yrange [1e-07:1000]
plot "work-precision-sea-level.dat" index 22 using 7:4 with linespoints pt 4 ps 0.8 lc '#1f77b4' notitle, \
     "work-precision-sea-level.dat" index 22 using 7:($8 > 0 ? 1000 : NaN) with points pt 3 ps 1.6 lc '#1f77b4' notitle, \
     "work-precision-sea-level.dat" index 23 using 7:4 with linespoints pt 5 ps 0.8 lc '#d62728' notitle, \
     "work-precision-sea-level.dat" index 23 using 7:($8 > 0 ? 333.333 : NaN) with points pt 3 ps 1.6 lc '#d62728' notitle, \
     "work-precision-sea-level.dat" index 24 using 7:4 with linespoints pt 6 ps 0.8 lc '#2ca02c' notitle, \
     "work-precision-sea-level.dat" index 24 using 7:($8 > 0 ? 111.111 : NaN) with points pt 3 ps 1.6 lc '#2ca02c' notitle
set origin 0.0000,0.0700
set size 0.5000,0.4462
set ylabel 'nose-pointing error (deg)'
set yrange [1e-09:10]
plot "work-precision-sea-level.dat" index 22 using 7:5 with linespoints pt 4 ps 0.8 lc '#1f77b4' notitle, \
     "work-precision-sea-level.dat" index 22 using 7:($8 > 0 ? 10 : NaN) with points pt 3 ps 1.6 lc '#1f77b4' notitle, \
     "work-precision-sea-level.dat" index 23 using 7:5 with linespoints pt 5 ps 0.8 lc '#d62728' notitle, \
     "work-precision-sea-level.dat" index 23 using 7:($8 > 0 ? 3.33333 : NaN) with points pt 3 ps 1.6 lc '#d62728' notitle, \
     "work-precision-sea-level.dat" index 24 using 7:5 with linespoints pt 6 ps 0.8 lc '#2ca02c' notitle, \
     "work-precision-sea-level.dat" index 24 using 7:($8 > 0 ? 1.11111 : NaN) with points pt 3 ps 1.6 lc '#2ca02c' notitle
set origin 0.5000,0.0700
set size 0.5000,0.4462
set ylabel 'attitude error, roll included (deg)'
set yrange [1e-09:1000]
plot "work-precision-sea-level.dat" index 22 using 7:3 with linespoints pt 4 ps 0.8 lc '#1f77b4' notitle, \
     "work-precision-sea-level.dat" index 22 using 7:($8 > 0 ? 1000 : NaN) with points pt 3 ps 1.6 lc '#1f77b4' notitle, \
     "work-precision-sea-level.dat" index 23 using 7:3 with linespoints pt 5 ps 0.8 lc '#d62728' notitle, \
     "work-precision-sea-level.dat" index 23 using 7:($8 > 0 ? 333.333 : NaN) with points pt 3 ps 1.6 lc '#d62728' notitle, \
     "work-precision-sea-level.dat" index 24 using 7:3 with linespoints pt 6 ps 0.8 lc '#2ca02c' notitle, \
     "work-precision-sea-level.dat" index 24 using 7:($8 > 0 ? 111.111 : NaN) with points pt 3 ps 1.6 lc '#2ca02c' notitle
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
     NaN with linespoints pt 6 ps 0.8 lc '#2ca02c' title "RK4 quaternion-rate", \
     NaN with points pt 3 ps 1.6 lc 'black' title 'unstable (drawn under the top edge)'
unset multiplot

# "shallow-high": error against right-hand-side evaluations
eval term(1000, 500)
set output "work-precision-sea-level-shallow-high.".fmt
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
set origin 0.0000,0.1920
set size 0.5000,0.7360
set ylabel 'position error (ft)'
plot "work-precision-sea-level.dat" index 33 using 1:2 with linespoints pt 4 ps 0.8 lc '#1f77b4' notitle, \
     "work-precision-sea-level.dat" index 34 using 1:2 with linespoints pt 5 ps 0.8 lc '#d62728' notitle, \
     "work-precision-sea-level.dat" index 35 using 1:2 with linespoints pt 6 ps 0.8 lc '#2ca02c' notitle, \
     "work-precision-sea-level.dat" index 36 using 1:2 with linespoints pt 7 ps 0.8 lc '#ff7f0e' notitle, \
     "work-precision-sea-level.dat" index 37 using 1:2 with linespoints pt 8 ps 0.8 lc '#9467bd' notitle, \
     "work-precision-sea-level.dat" index 38 using 1:2 with linespoints pt 9 ps 0.8 lc '#8c564b' notitle, \
     "work-precision-sea-level.dat" index 39 using 1:2 with points pt 7 ps 1.8 lc '#e377c2' notitle, \
     "work-precision-sea-level.dat" index 40 using 1:2 with points pt 9 ps 1.8 lc '#17becf' notitle, \
     "work-precision-sea-level.dat" index 41 using 1:2 with points pt 11 ps 1.8 lc '#7f7f7f' notitle, \
     "work-precision-sea-level.dat" index 42 using 1:2 with points pt 13 ps 1.8 lc '#bcbd22' notitle, \
     "work-precision-sea-level.dat" index 43 using 1:2 with points pt 5 ps 1.8 lc '#000000' notitle
set origin 0.5000,0.1920
set size 0.5000,0.7360
set ylabel 'attitude error, roll included (deg)'
plot "work-precision-sea-level.dat" index 33 using 1:3 with linespoints pt 4 ps 0.8 lc '#1f77b4' notitle, \
     "work-precision-sea-level.dat" index 34 using 1:3 with linespoints pt 5 ps 0.8 lc '#d62728' notitle, \
     "work-precision-sea-level.dat" index 35 using 1:3 with linespoints pt 6 ps 0.8 lc '#2ca02c' notitle, \
     "work-precision-sea-level.dat" index 36 using 1:3 with linespoints pt 7 ps 0.8 lc '#ff7f0e' notitle, \
     "work-precision-sea-level.dat" index 37 using 1:3 with linespoints pt 8 ps 0.8 lc '#9467bd' notitle, \
     "work-precision-sea-level.dat" index 38 using 1:3 with linespoints pt 9 ps 0.8 lc '#8c564b' notitle, \
     "work-precision-sea-level.dat" index 39 using 1:3 with points pt 7 ps 1.8 lc '#e377c2' notitle, \
     "work-precision-sea-level.dat" index 40 using 1:3 with points pt 9 ps 1.8 lc '#17becf' notitle, \
     "work-precision-sea-level.dat" index 41 using 1:3 with points pt 11 ps 1.8 lc '#7f7f7f' notitle, \
     "work-precision-sea-level.dat" index 42 using 1:3 with points pt 13 ps 1.8 lc '#bcbd22' notitle, \
     "work-precision-sea-level.dat" index 43 using 1:3 with points pt 5 ps 1.8 lc '#000000' notitle
set origin 0,0
set size 1,0.1920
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
     NaN with linespoints pt 6 ps 0.8 lc '#2ca02c' title "RK4 quaternion-rate", \
     NaN with linespoints pt 7 ps 0.8 lc '#ff7f0e' title "dopri5 unmodified", \
     NaN with linespoints pt 8 ps 0.8 lc '#9467bd' title "dop853 unmodified", \
     NaN with linespoints pt 9 ps 0.8 lc '#8c564b' title "dop853 angular-momentum", \
     NaN with points pt 7 ps 1.8 lc '#e377c2' title "Hybrid method 1 (thesis)", \
     NaN with points pt 9 ps 1.8 lc '#17becf' title "Hybrid method 2 (thesis)", \
     NaN with points pt 11 ps 1.8 lc '#7f7f7f' title "Variable steps (thesis)", \
     NaN with points pt 13 ps 1.8 lc '#bcbd22' title "Efficient bands (nutate)", \
     NaN with points pt 5 ps 1.8 lc '#000000' title "Adaptive dopri5 (nutate)"
unset multiplot

# "shallow-high": error against the step
eval term(1000, 800)
set output "work-precision-sea-level-step-shallow-high.".fmt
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
plot "work-precision-sea-level.dat" index 33 using 7:2 with linespoints pt 4 ps 0.8 lc '#1f77b4' notitle, \
     "work-precision-sea-level.dat" index 33 using 7:($8 > 0 ? 1000 : NaN) with points pt 3 ps 1.6 lc '#1f77b4' notitle, \
     "work-precision-sea-level.dat" index 34 using 7:2 with linespoints pt 5 ps 0.8 lc '#d62728' notitle, \
     "work-precision-sea-level.dat" index 34 using 7:($8 > 0 ? 333.333 : NaN) with points pt 3 ps 1.6 lc '#d62728' notitle, \
     "work-precision-sea-level.dat" index 35 using 7:2 with linespoints pt 6 ps 0.8 lc '#2ca02c' notitle, \
     "work-precision-sea-level.dat" index 35 using 7:($8 > 0 ? 111.111 : NaN) with points pt 3 ps 1.6 lc '#2ca02c' notitle
set origin 0.5000,0.5162
set size 0.5000,0.4462
set ylabel 'velocity error (ft/s)'
set yrange [1e-07:1000]
plot "work-precision-sea-level.dat" index 33 using 7:4 with linespoints pt 4 ps 0.8 lc '#1f77b4' notitle, \
     "work-precision-sea-level.dat" index 33 using 7:($8 > 0 ? 1000 : NaN) with points pt 3 ps 1.6 lc '#1f77b4' notitle, \
     "work-precision-sea-level.dat" index 34 using 7:4 with linespoints pt 5 ps 0.8 lc '#d62728' notitle, \
     "work-precision-sea-level.dat" index 34 using 7:($8 > 0 ? 333.333 : NaN) with points pt 3 ps 1.6 lc '#d62728' notitle, \
     "work-precision-sea-level.dat" index 35 using 7:4 with linespoints pt 6 ps 0.8 lc '#2ca02c' notitle, \
     "work-precision-sea-level.dat" index 35 using 7:($8 > 0 ? 111.111 : NaN) with points pt 3 ps 1.6 lc '#2ca02c' notitle
set origin 0.0000,0.0700
set size 0.5000,0.4462
set ylabel 'nose-pointing error (deg)'
set yrange [1e-08:10]
plot "work-precision-sea-level.dat" index 33 using 7:5 with linespoints pt 4 ps 0.8 lc '#1f77b4' notitle, \
     "work-precision-sea-level.dat" index 33 using 7:($8 > 0 ? 10 : NaN) with points pt 3 ps 1.6 lc '#1f77b4' notitle, \
     "work-precision-sea-level.dat" index 34 using 7:5 with linespoints pt 5 ps 0.8 lc '#d62728' notitle, \
     "work-precision-sea-level.dat" index 34 using 7:($8 > 0 ? 3.33333 : NaN) with points pt 3 ps 1.6 lc '#d62728' notitle, \
     "work-precision-sea-level.dat" index 35 using 7:5 with linespoints pt 6 ps 0.8 lc '#2ca02c' notitle, \
     "work-precision-sea-level.dat" index 35 using 7:($8 > 0 ? 1.11111 : NaN) with points pt 3 ps 1.6 lc '#2ca02c' notitle
set origin 0.5000,0.0700
set size 0.5000,0.4462
set ylabel 'attitude error, roll included (deg)'
set yrange [1e-08:10000]
plot "work-precision-sea-level.dat" index 33 using 7:3 with linespoints pt 4 ps 0.8 lc '#1f77b4' notitle, \
     "work-precision-sea-level.dat" index 33 using 7:($8 > 0 ? 10000 : NaN) with points pt 3 ps 1.6 lc '#1f77b4' notitle, \
     "work-precision-sea-level.dat" index 34 using 7:3 with linespoints pt 5 ps 0.8 lc '#d62728' notitle, \
     "work-precision-sea-level.dat" index 34 using 7:($8 > 0 ? 3333.33 : NaN) with points pt 3 ps 1.6 lc '#d62728' notitle, \
     "work-precision-sea-level.dat" index 35 using 7:3 with linespoints pt 6 ps 0.8 lc '#2ca02c' notitle, \
     "work-precision-sea-level.dat" index 35 using 7:($8 > 0 ? 1111.11 : NaN) with points pt 3 ps 1.6 lc '#2ca02c' notitle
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
     NaN with linespoints pt 6 ps 0.8 lc '#2ca02c' title "RK4 quaternion-rate", \
     NaN with points pt 3 ps 1.6 lc 'black' title 'unstable (drawn under the top edge)'
unset multiplot
