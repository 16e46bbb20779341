# "Errors and execution time at 100,000 ft (thesis Tables 5.1-5.3, B.1-B.3, B.7-B.9, B.13-B.15)": plots, drawn by nutate study "configs/studies/errors-100kft.ini".
# In this directory: gnuplot "errors-100kft.gp" (SVG), gnuplot -e "fmt='png'" "errors-100kft.gp" (PNG).
if (!exists("fmt")) fmt = 'svg'
# PNG: libgd's png terminal (small files), else pngcairo.
pngterm = strstrt(' '.GPVAL_TERMINALS.' ', ' png ') ? 'png' : 'pngcairo'
term(w, h) = fmt eq 'png' ? sprintf("set terminal %s size %d,%d font 'sans,9'", pngterm, w * 4 / 5, h * 4 / 5) : sprintf("set terminal svg size %d,%d dynamic font 'sans,11'", w, h)
common = "set grid; set key font ',9'"

# "steep-low": error against right-hand-side evaluations
eval term(1000, 440)
set output "errors-100kft-steep-low.".fmt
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
set origin 0.0000,0.0818
set size 0.5000,0.8364
set ylabel 'position error (ft)'
plot "errors-100kft.dat" index 0 using 1:2 with linespoints pt 4 ps 0.8 lc '#1f77b4' notitle, \
     "errors-100kft.dat" index 1 using 1:2 with linespoints pt 5 ps 0.8 lc '#d62728' notitle, \
     "errors-100kft.dat" index 2 using 1:2 with linespoints pt 6 ps 0.8 lc '#2ca02c' notitle
set origin 0.5000,0.0818
set size 0.5000,0.8364
set ylabel 'attitude error, roll included (deg)'
plot "errors-100kft.dat" index 0 using 1:3 with linespoints pt 4 ps 0.8 lc '#1f77b4' notitle, \
     "errors-100kft.dat" index 1 using 1:3 with linespoints pt 5 ps 0.8 lc '#d62728' notitle, \
     "errors-100kft.dat" index 2 using 1:3 with linespoints pt 6 ps 0.8 lc '#2ca02c' notitle
set origin 0,0
set size 1,0.0818
unset border
unset tics
unset grid
unset xlabel
unset ylabel
unset logscale
set xrange [0:1]
set yrange [0:1]
set key center center horizontal maxcols 3 samplen 2 font ',9'
plot NaN with linespoints pt 4 ps 0.8 lc '#1f77b4' title "Unmodified", \
     NaN with linespoints pt 5 ps 0.8 lc '#d62728' title "Alternative 1", \
     NaN with linespoints pt 6 ps 0.8 lc '#2ca02c' title "Alternative 2"
unset multiplot

# "steep-low": error against the step
eval term(1000, 800)
set output "errors-100kft-step-steep-low.".fmt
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
set yrange [1e-08:10]
plot "errors-100kft.dat" index 0 using 7:2 with linespoints pt 4 ps 0.8 lc '#1f77b4' notitle, \
     "errors-100kft.dat" index 0 using 7:($8 > 0 ? 10 : NaN) with points pt 3 ps 1.6 lc '#1f77b4' notitle, \
     "errors-100kft.dat" index 1 using 7:2 with linespoints pt 5 ps 0.8 lc '#d62728' notitle, \
     "errors-100kft.dat" index 1 using 7:($8 > 0 ? 3.33333 : NaN) with points pt 3 ps 1.6 lc '#d62728' notitle, \
     "errors-100kft.dat" index 2 using 7:2 with linespoints pt 6 ps 0.8 lc '#2ca02c' notitle, \
     "errors-100kft.dat" index 2 using 7:($8 > 0 ? 1.11111 : NaN) with points pt 3 ps 1.6 lc '#2ca02c' notitle
set origin 0.5000,0.5162
set size 0.5000,0.4462
set ylabel 'velocity error (ft/s)'
set yrange [1e-09:10]
plot "errors-100kft.dat" index 0 using 7:4 with linespoints pt 4 ps 0.8 lc '#1f77b4' notitle, \
     "errors-100kft.dat" index 0 using 7:($8 > 0 ? 10 : NaN) with points pt 3 ps 1.6 lc '#1f77b4' notitle, \
     "errors-100kft.dat" index 1 using 7:4 with linespoints pt 5 ps 0.8 lc '#d62728' notitle, \
     "errors-100kft.dat" index 1 using 7:($8 > 0 ? 3.33333 : NaN) with points pt 3 ps 1.6 lc '#d62728' notitle, \
     "errors-100kft.dat" index 2 using 7:4 with linespoints pt 6 ps 0.8 lc '#2ca02c' notitle, \
     "errors-100kft.dat" index 2 using 7:($8 > 0 ? 1.11111 : NaN) with points pt 3 ps 1.6 lc '#2ca02c' notitle
set origin 0.0000,0.0700
set size 0.5000,0.4462
set ylabel 'nose-pointing error (deg)'
set yrange [1e-07:100]
plot "errors-100kft.dat" index 0 using 7:5 with linespoints pt 4 ps 0.8 lc '#1f77b4' notitle, \
     "errors-100kft.dat" index 0 using 7:($8 > 0 ? 100 : NaN) with points pt 3 ps 1.6 lc '#1f77b4' notitle, \
     "errors-100kft.dat" index 1 using 7:5 with linespoints pt 5 ps 0.8 lc '#d62728' notitle, \
     "errors-100kft.dat" index 1 using 7:($8 > 0 ? 33.3333 : NaN) with points pt 3 ps 1.6 lc '#d62728' notitle, \
     "errors-100kft.dat" index 2 using 7:5 with linespoints pt 6 ps 0.8 lc '#2ca02c' notitle, \
     "errors-100kft.dat" index 2 using 7:($8 > 0 ? 11.1111 : NaN) with points pt 3 ps 1.6 lc '#2ca02c' notitle
set origin 0.5000,0.0700
set size 0.5000,0.4462
set ylabel 'attitude error, roll included (deg)'
set yrange [1e-07:1000]
plot "errors-100kft.dat" index 0 using 7:3 with linespoints pt 4 ps 0.8 lc '#1f77b4' notitle, \
     "errors-100kft.dat" index 0 using 7:($8 > 0 ? 1000 : NaN) with points pt 3 ps 1.6 lc '#1f77b4' notitle, \
     "errors-100kft.dat" index 1 using 7:3 with linespoints pt 5 ps 0.8 lc '#d62728' notitle, \
     "errors-100kft.dat" index 1 using 7:($8 > 0 ? 333.333 : NaN) with points pt 3 ps 1.6 lc '#d62728' notitle, \
     "errors-100kft.dat" index 2 using 7:3 with linespoints pt 6 ps 0.8 lc '#2ca02c' notitle, \
     "errors-100kft.dat" index 2 using 7:($8 > 0 ? 111.111 : NaN) with points pt 3 ps 1.6 lc '#2ca02c' notitle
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
plot NaN with linespoints pt 4 ps 0.8 lc '#1f77b4' title "Unmodified", \
     NaN with linespoints pt 5 ps 0.8 lc '#d62728' title "Alternative 1", \
     NaN with linespoints pt 6 ps 0.8 lc '#2ca02c' title "Alternative 2", \
     NaN with points pt 3 ps 1.6 lc 'black' title 'unstable (drawn under the top edge)'
unset multiplot

# "steep-high": error against right-hand-side evaluations
eval term(1000, 440)
set output "errors-100kft-steep-high.".fmt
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
set origin 0.0000,0.0818
set size 0.5000,0.8364
set ylabel 'position error (ft)'
plot "errors-100kft.dat" index 3 using 1:2 with linespoints pt 4 ps 0.8 lc '#1f77b4' notitle, \
     "errors-100kft.dat" index 4 using 1:2 with linespoints pt 5 ps 0.8 lc '#d62728' notitle, \
     "errors-100kft.dat" index 5 using 1:2 with linespoints pt 6 ps 0.8 lc '#2ca02c' notitle
set origin 0.5000,0.0818
set size 0.5000,0.8364
set ylabel 'attitude error, roll included (deg)'
plot "errors-100kft.dat" index 3 using 1:3 with linespoints pt 4 ps 0.8 lc '#1f77b4' notitle, \
     "errors-100kft.dat" index 4 using 1:3 with linespoints pt 5 ps 0.8 lc '#d62728' notitle, \
     "errors-100kft.dat" index 5 using 1:3 with linespoints pt 6 ps 0.8 lc '#2ca02c' notitle
set origin 0,0
set size 1,0.0818
unset border
unset tics
unset grid
unset xlabel
unset ylabel
unset logscale
set xrange [0:1]
set yrange [0:1]
set key center center horizontal maxcols 3 samplen 2 font ',9'
plot NaN with linespoints pt 4 ps 0.8 lc '#1f77b4' title "Unmodified", \
     NaN with linespoints pt 5 ps 0.8 lc '#d62728' title "Alternative 1", \
     NaN with linespoints pt 6 ps 0.8 lc '#2ca02c' title "Alternative 2"
unset multiplot

# "steep-high": error against the step
eval term(1000, 800)
set output "errors-100kft-step-steep-high.".fmt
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
set yrange [1e-09:10]
plot "errors-100kft.dat" index 3 using 7:2 with linespoints pt 4 ps 0.8 lc '#1f77b4' notitle, \
     "errors-100kft.dat" index 3 using 7:($8 > 0 ? 10 : NaN) with points pt 3 ps 1.6 lc '#1f77b4' notitle, \
     "errors-100kft.dat" index 4 using 7:2 with linespoints pt 5 ps 0.8 lc '#d62728' notitle, \
     "errors-100kft.dat" index 4 using 7:($8 > 0 ? 3.33333 : NaN) with points pt 3 ps 1.6 lc '#d62728' notitle, \
     "errors-100kft.dat" index 5 using 7:2 with linespoints pt 6 ps 0.8 lc '#2ca02c' notitle, \
     "errors-100kft.dat" index 5 using 7:($8 > 0 ? 1.11111 : NaN) with points pt 3 ps 1.6 lc '#2ca02c' notitle
set origin 0.5000,0.5162
set size 0.5000,0.4462
set ylabel 'velocity error (ft/s)'
set yrange [1e-09:10]
plot "errors-100kft.dat" index 3 using 7:4 with linespoints pt 4 ps 0.8 lc '#1f77b4' notitle, \
     "errors-100kft.dat" index 3 using 7:($8 > 0 ? 10 : NaN) with points pt 3 ps 1.6 lc '#1f77b4' notitle, \
     "errors-100kft.dat" index 4 using 7:4 with linespoints pt 5 ps 0.8 lc '#d62728' notitle, \
     "errors-100kft.dat" index 4 using 7:($8 > 0 ? 3.33333 : NaN) with points pt 3 ps 1.6 lc '#d62728' notitle, \
     "errors-100kft.dat" index 5 using 7:4 with linespoints pt 6 ps 0.8 lc '#2ca02c' notitle, \
     "errors-100kft.dat" index 5 using 7:($8 > 0 ? 1.11111 : NaN) with points pt 3 ps 1.6 lc '#2ca02c' notitle
set origin 0.0000,0.0700
set size 0.5000,0.4462
set ylabel 'nose-pointing error (deg)'
set yrange [1e-07:100]
plot "errors-100kft.dat" index 3 using 7:5 with linespoints pt 4 ps 0.8 lc '#1f77b4' notitle, \
     "errors-100kft.dat" index 3 using 7:($8 > 0 ? 100 : NaN) with points pt 3 ps 1.6 lc '#1f77b4' notitle, \
     "errors-100kft.dat" index 4 using 7:5 with linespoints pt 5 ps 0.8 lc '#d62728' notitle, \
     "errors-100kft.dat" index 4 using 7:($8 > 0 ? 33.3333 : NaN) with points pt 3 ps 1.6 lc '#d62728' notitle, \
     "errors-100kft.dat" index 5 using 7:5 with linespoints pt 6 ps 0.8 lc '#2ca02c' notitle, \
     "errors-100kft.dat" index 5 using 7:($8 > 0 ? 11.1111 : NaN) with points pt 3 ps 1.6 lc '#2ca02c' notitle
set origin 0.5000,0.0700
set size 0.5000,0.4462
set ylabel 'attitude error, roll included (deg)'
set yrange [1e-07:1000]
plot "errors-100kft.dat" index 3 using 7:3 with linespoints pt 4 ps 0.8 lc '#1f77b4' notitle, \
     "errors-100kft.dat" index 3 using 7:($8 > 0 ? 1000 : NaN) with points pt 3 ps 1.6 lc '#1f77b4' notitle, \
     "errors-100kft.dat" index 4 using 7:3 with linespoints pt 5 ps 0.8 lc '#d62728' notitle, \
     "errors-100kft.dat" index 4 using 7:($8 > 0 ? 333.333 : NaN) with points pt 3 ps 1.6 lc '#d62728' notitle, \
     "errors-100kft.dat" index 5 using 7:3 with linespoints pt 6 ps 0.8 lc '#2ca02c' notitle, \
     "errors-100kft.dat" index 5 using 7:($8 > 0 ? 111.111 : NaN) with points pt 3 ps 1.6 lc '#2ca02c' notitle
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
plot NaN with linespoints pt 4 ps 0.8 lc '#1f77b4' title "Unmodified", \
     NaN with linespoints pt 5 ps 0.8 lc '#d62728' title "Alternative 1", \
     NaN with linespoints pt 6 ps 0.8 lc '#2ca02c' title "Alternative 2", \
     NaN with points pt 3 ps 1.6 lc 'black' title 'unstable (drawn under the top edge)'
unset multiplot

# "shallow-low": error against right-hand-side evaluations
eval term(1000, 440)
set output "errors-100kft-shallow-low.".fmt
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
set origin 0.0000,0.0818
set size 0.5000,0.8364
set ylabel 'position error (ft)'
plot "errors-100kft.dat" index 6 using 1:2 with linespoints pt 4 ps 0.8 lc '#1f77b4' notitle, \
     "errors-100kft.dat" index 7 using 1:2 with linespoints pt 5 ps 0.8 lc '#d62728' notitle, \
     "errors-100kft.dat" index 8 using 1:2 with linespoints pt 6 ps 0.8 lc '#2ca02c' notitle
set origin 0.5000,0.0818
set size 0.5000,0.8364
set ylabel 'attitude error, roll included (deg)'
plot "errors-100kft.dat" index 6 using 1:3 with linespoints pt 4 ps 0.8 lc '#1f77b4' notitle, \
     "errors-100kft.dat" index 7 using 1:3 with linespoints pt 5 ps 0.8 lc '#d62728' notitle, \
     "errors-100kft.dat" index 8 using 1:3 with linespoints pt 6 ps 0.8 lc '#2ca02c' notitle
set origin 0,0
set size 1,0.0818
unset border
unset tics
unset grid
unset xlabel
unset ylabel
unset logscale
set xrange [0:1]
set yrange [0:1]
set key center center horizontal maxcols 3 samplen 2 font ',9'
plot NaN with linespoints pt 4 ps 0.8 lc '#1f77b4' title "Unmodified", \
     NaN with linespoints pt 5 ps 0.8 lc '#d62728' title "Alternative 1", \
     NaN with linespoints pt 6 ps 0.8 lc '#2ca02c' title "Alternative 2"
unset multiplot

# "shallow-low": error against the step
eval term(1000, 800)
set output "errors-100kft-step-shallow-low.".fmt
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
set yrange [1e-08:10]
plot "errors-100kft.dat" index 6 using 7:2 with linespoints pt 4 ps 0.8 lc '#1f77b4' notitle, \
     "errors-100kft.dat" index 6 using 7:($8 > 0 ? 10 : NaN) with points pt 3 ps 1.6 lc '#1f77b4' notitle, \
     "errors-100kft.dat" index 7 using 7:2 with linespoints pt 5 ps 0.8 lc '#d62728' notitle, \
     "errors-100kft.dat" index 7 using 7:($8 > 0 ? 3.33333 : NaN) with points pt 3 ps 1.6 lc '#d62728' notitle, \
     "errors-100kft.dat" index 8 using 7:2 with linespoints pt 6 ps 0.8 lc '#2ca02c' notitle, \
     "errors-100kft.dat" index 8 using 7:($8 > 0 ? 1.11111 : NaN) with points pt 3 ps 1.6 lc '#2ca02c' notitle
set origin 0.5000,0.5162
set size 0.5000,0.4462
set ylabel 'velocity error (ft/s)'
set yrange [1e-09:10]
plot "errors-100kft.dat" index 6 using 7:4 with linespoints pt 4 ps 0.8 lc '#1f77b4' notitle, \
     "errors-100kft.dat" index 6 using 7:($8 > 0 ? 10 : NaN) with points pt 3 ps 1.6 lc '#1f77b4' notitle, \
     "errors-100kft.dat" index 7 using 7:4 with linespoints pt 5 ps 0.8 lc '#d62728' notitle, \
     "errors-100kft.dat" index 7 using 7:($8 > 0 ? 3.33333 : NaN) with points pt 3 ps 1.6 lc '#d62728' notitle, \
     "errors-100kft.dat" index 8 using 7:4 with linespoints pt 6 ps 0.8 lc '#2ca02c' notitle, \
     "errors-100kft.dat" index 8 using 7:($8 > 0 ? 1.11111 : NaN) with points pt 3 ps 1.6 lc '#2ca02c' notitle
set origin 0.0000,0.0700
set size 0.5000,0.4462
set ylabel 'nose-pointing error (deg)'
set yrange [1e-07:1000]
plot "errors-100kft.dat" index 6 using 7:5 with linespoints pt 4 ps 0.8 lc '#1f77b4' notitle, \
     "errors-100kft.dat" index 6 using 7:($8 > 0 ? 1000 : NaN) with points pt 3 ps 1.6 lc '#1f77b4' notitle, \
     "errors-100kft.dat" index 7 using 7:5 with linespoints pt 5 ps 0.8 lc '#d62728' notitle, \
     "errors-100kft.dat" index 7 using 7:($8 > 0 ? 333.333 : NaN) with points pt 3 ps 1.6 lc '#d62728' notitle, \
     "errors-100kft.dat" index 8 using 7:5 with linespoints pt 6 ps 0.8 lc '#2ca02c' notitle, \
     "errors-100kft.dat" index 8 using 7:($8 > 0 ? 111.111 : NaN) with points pt 3 ps 1.6 lc '#2ca02c' notitle
set origin 0.5000,0.0700
set size 0.5000,0.4462
set ylabel 'attitude error, roll included (deg)'
set yrange [1e-07:10000]
plot "errors-100kft.dat" index 6 using 7:3 with linespoints pt 4 ps 0.8 lc '#1f77b4' notitle, \
     "errors-100kft.dat" index 6 using 7:($8 > 0 ? 10000 : NaN) with points pt 3 ps 1.6 lc '#1f77b4' notitle, \
     "errors-100kft.dat" index 7 using 7:3 with linespoints pt 5 ps 0.8 lc '#d62728' notitle, \
     "errors-100kft.dat" index 7 using 7:($8 > 0 ? 3333.33 : NaN) with points pt 3 ps 1.6 lc '#d62728' notitle, \
     "errors-100kft.dat" index 8 using 7:3 with linespoints pt 6 ps 0.8 lc '#2ca02c' notitle, \
     "errors-100kft.dat" index 8 using 7:($8 > 0 ? 1111.11 : NaN) with points pt 3 ps 1.6 lc '#2ca02c' notitle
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
plot NaN with linespoints pt 4 ps 0.8 lc '#1f77b4' title "Unmodified", \
     NaN with linespoints pt 5 ps 0.8 lc '#d62728' title "Alternative 1", \
     NaN with linespoints pt 6 ps 0.8 lc '#2ca02c' title "Alternative 2", \
     NaN with points pt 3 ps 1.6 lc 'black' title 'unstable (drawn under the top edge)'
unset multiplot

# "shallow-high": error against right-hand-side evaluations
eval term(1000, 440)
set output "errors-100kft-shallow-high.".fmt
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
set origin 0.0000,0.0818
set size 0.5000,0.8364
set ylabel 'position error (ft)'
plot "errors-100kft.dat" index 9 using 1:2 with linespoints pt 4 ps 0.8 lc '#1f77b4' notitle, \
     "errors-100kft.dat" index 10 using 1:2 with linespoints pt 5 ps 0.8 lc '#d62728' notitle, \
     "errors-100kft.dat" index 11 using 1:2 with linespoints pt 6 ps 0.8 lc '#2ca02c' notitle
set origin 0.5000,0.0818
set size 0.5000,0.8364
set ylabel 'attitude error, roll included (deg)'
plot "errors-100kft.dat" index 9 using 1:3 with linespoints pt 4 ps 0.8 lc '#1f77b4' notitle, \
     "errors-100kft.dat" index 10 using 1:3 with linespoints pt 5 ps 0.8 lc '#d62728' notitle, \
     "errors-100kft.dat" index 11 using 1:3 with linespoints pt 6 ps 0.8 lc '#2ca02c' notitle
set origin 0,0
set size 1,0.0818
unset border
unset tics
unset grid
unset xlabel
unset ylabel
unset logscale
set xrange [0:1]
set yrange [0:1]
set key center center horizontal maxcols 3 samplen 2 font ',9'
plot NaN with linespoints pt 4 ps 0.8 lc '#1f77b4' title "Unmodified", \
     NaN with linespoints pt 5 ps 0.8 lc '#d62728' title "Alternative 1", \
     NaN with linespoints pt 6 ps 0.8 lc '#2ca02c' title "Alternative 2"
unset multiplot

# "shallow-high": error against the step
eval term(1000, 800)
set output "errors-100kft-step-shallow-high.".fmt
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
set yrange [1e-09:10]
plot "errors-100kft.dat" index 9 using 7:2 with linespoints pt 4 ps 0.8 lc '#1f77b4' notitle, \
     "errors-100kft.dat" index 9 using 7:($8 > 0 ? 10 : NaN) with points pt 3 ps 1.6 lc '#1f77b4' notitle, \
     "errors-100kft.dat" index 10 using 7:2 with linespoints pt 5 ps 0.8 lc '#d62728' notitle, \
     "errors-100kft.dat" index 10 using 7:($8 > 0 ? 3.33333 : NaN) with points pt 3 ps 1.6 lc '#d62728' notitle, \
     "errors-100kft.dat" index 11 using 7:2 with linespoints pt 6 ps 0.8 lc '#2ca02c' notitle, \
     "errors-100kft.dat" index 11 using 7:($8 > 0 ? 1.11111 : NaN) with points pt 3 ps 1.6 lc '#2ca02c' notitle
set origin 0.5000,0.5162
set size 0.5000,0.4462
set ylabel 'velocity error (ft/s)'
set yrange [1e-09:10]
plot "errors-100kft.dat" index 9 using 7:4 with linespoints pt 4 ps 0.8 lc '#1f77b4' notitle, \
     "errors-100kft.dat" index 9 using 7:($8 > 0 ? 10 : NaN) with points pt 3 ps 1.6 lc '#1f77b4' notitle, \
     "errors-100kft.dat" index 10 using 7:4 with linespoints pt 5 ps 0.8 lc '#d62728' notitle, \
     "errors-100kft.dat" index 10 using 7:($8 > 0 ? 3.33333 : NaN) with points pt 3 ps 1.6 lc '#d62728' notitle, \
     "errors-100kft.dat" index 11 using 7:4 with linespoints pt 6 ps 0.8 lc '#2ca02c' notitle, \
     "errors-100kft.dat" index 11 using 7:($8 > 0 ? 1.11111 : NaN) with points pt 3 ps 1.6 lc '#2ca02c' notitle
set origin 0.0000,0.0700
set size 0.5000,0.4462
set ylabel 'nose-pointing error (deg)'
set yrange [1e-07:1000]
plot "errors-100kft.dat" index 9 using 7:5 with linespoints pt 4 ps 0.8 lc '#1f77b4' notitle, \
     "errors-100kft.dat" index 9 using 7:($8 > 0 ? 1000 : NaN) with points pt 3 ps 1.6 lc '#1f77b4' notitle, \
     "errors-100kft.dat" index 10 using 7:5 with linespoints pt 5 ps 0.8 lc '#d62728' notitle, \
     "errors-100kft.dat" index 10 using 7:($8 > 0 ? 333.333 : NaN) with points pt 3 ps 1.6 lc '#d62728' notitle, \
     "errors-100kft.dat" index 11 using 7:5 with linespoints pt 6 ps 0.8 lc '#2ca02c' notitle, \
     "errors-100kft.dat" index 11 using 7:($8 > 0 ? 111.111 : NaN) with points pt 3 ps 1.6 lc '#2ca02c' notitle
set origin 0.5000,0.0700
set size 0.5000,0.4462
set ylabel 'attitude error, roll included (deg)'
set yrange [1e-07:1000]
plot "errors-100kft.dat" index 9 using 7:3 with linespoints pt 4 ps 0.8 lc '#1f77b4' notitle, \
     "errors-100kft.dat" index 9 using 7:($8 > 0 ? 1000 : NaN) with points pt 3 ps 1.6 lc '#1f77b4' notitle, \
     "errors-100kft.dat" index 10 using 7:3 with linespoints pt 5 ps 0.8 lc '#d62728' notitle, \
     "errors-100kft.dat" index 10 using 7:($8 > 0 ? 333.333 : NaN) with points pt 3 ps 1.6 lc '#d62728' notitle, \
     "errors-100kft.dat" index 11 using 7:3 with linespoints pt 6 ps 0.8 lc '#2ca02c' notitle, \
     "errors-100kft.dat" index 11 using 7:($8 > 0 ? 111.111 : NaN) with points pt 3 ps 1.6 lc '#2ca02c' notitle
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
plot NaN with linespoints pt 4 ps 0.8 lc '#1f77b4' title "Unmodified", \
     NaN with linespoints pt 5 ps 0.8 lc '#d62728' title "Alternative 1", \
     NaN with linespoints pt 6 ps 0.8 lc '#2ca02c' title "Alternative 2", \
     NaN with points pt 3 ps 1.6 lc 'black' title 'unstable (drawn under the top edge)'
unset multiplot
