# "Hybrid methods to sea level (thesis Tables 5.4, B.4, B.10, B.16)": plots, drawn by nutate study "configs/studies/hybrid.ini".
# In this directory: gnuplot "hybrid.gp" (SVG), gnuplot -e "fmt='png'" "hybrid.gp" (PNG).
if (!exists("fmt")) fmt = 'svg'
# PNG: libgd's png terminal (small files), else pngcairo.
pngterm = strstrt(' '.GPVAL_TERMINALS.' ', ' png ') ? 'png' : 'pngcairo'
term(w, h) = fmt eq 'png' ? sprintf("set terminal %s size %d,%d font 'sans,9'", pngterm, w * 4 / 5, h * 4 / 5) : sprintf("set terminal svg size %d,%d dynamic font 'sans,11'", w, h)
common = "set grid; set key font ',9'"

# "steep-low": error against right-hand-side evaluations
eval term(1000, 460)
set output "hybrid-steep-low.".fmt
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
set origin 0.0000,0.1217
set size 0.5000,0.8000
set ylabel 'position error (ft)'
plot "hybrid.dat" index 0 using 1:2 with points pt 5 ps 1.8 lc '#1f77b4' notitle, \
     "hybrid.dat" index 1 using 1:2 with points pt 7 ps 1.8 lc '#d62728' notitle, \
     "hybrid.dat" index 2 using 1:2 with points pt 9 ps 1.8 lc '#2ca02c' notitle, \
     "hybrid.dat" index 3 using 1:2 with points pt 11 ps 1.8 lc '#ff7f0e' notitle
set origin 0.5000,0.1217
set size 0.5000,0.8000
set ylabel 'attitude error, roll included (deg)'
plot "hybrid.dat" index 0 using 1:3 with points pt 5 ps 1.8 lc '#1f77b4' notitle, \
     "hybrid.dat" index 1 using 1:3 with points pt 7 ps 1.8 lc '#d62728' notitle, \
     "hybrid.dat" index 2 using 1:3 with points pt 9 ps 1.8 lc '#2ca02c' notitle, \
     "hybrid.dat" index 3 using 1:3 with points pt 11 ps 1.8 lc '#ff7f0e' notitle
set origin 0,0
set size 1,0.1217
unset border
unset tics
unset grid
unset xlabel
unset ylabel
unset logscale
set xrange [0:1]
set yrange [0:1]
set key center center horizontal maxcols 3 samplen 2 font ',9'
plot NaN with points pt 5 ps 1.8 lc '#1f77b4' title "Hybrid method 1", \
     NaN with points pt 7 ps 1.8 lc '#d62728' title "Hybrid method 2", \
     NaN with points pt 9 ps 1.8 lc '#2ca02c' title "Unmodified formulation", \
     NaN with points pt 11 ps 1.8 lc '#ff7f0e' title "Unmodified at 1/16 s"
unset multiplot

# "steep-high": error against right-hand-side evaluations
eval term(1000, 460)
set output "hybrid-steep-high.".fmt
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
set origin 0.0000,0.1217
set size 0.5000,0.8000
set ylabel 'position error (ft)'
plot "hybrid.dat" index 4 using 1:2 with points pt 5 ps 1.8 lc '#1f77b4' notitle, \
     "hybrid.dat" index 5 using 1:2 with points pt 7 ps 1.8 lc '#d62728' notitle, \
     "hybrid.dat" index 6 using 1:2 with points pt 9 ps 1.8 lc '#2ca02c' notitle, \
     "hybrid.dat" index 7 using 1:2 with points pt 11 ps 1.8 lc '#ff7f0e' notitle
set origin 0.5000,0.1217
set size 0.5000,0.8000
set ylabel 'attitude error, roll included (deg)'
plot "hybrid.dat" index 4 using 1:3 with points pt 5 ps 1.8 lc '#1f77b4' notitle, \
     "hybrid.dat" index 5 using 1:3 with points pt 7 ps 1.8 lc '#d62728' notitle, \
     "hybrid.dat" index 6 using 1:3 with points pt 9 ps 1.8 lc '#2ca02c' notitle, \
     "hybrid.dat" index 7 using 1:3 with points pt 11 ps 1.8 lc '#ff7f0e' notitle
set origin 0,0
set size 1,0.1217
unset border
unset tics
unset grid
unset xlabel
unset ylabel
unset logscale
set xrange [0:1]
set yrange [0:1]
set key center center horizontal maxcols 3 samplen 2 font ',9'
plot NaN with points pt 5 ps 1.8 lc '#1f77b4' title "Hybrid method 1", \
     NaN with points pt 7 ps 1.8 lc '#d62728' title "Hybrid method 2", \
     NaN with points pt 9 ps 1.8 lc '#2ca02c' title "Unmodified formulation", \
     NaN with points pt 11 ps 1.8 lc '#ff7f0e' title "Unmodified at 1/16 s"
unset multiplot

# "shallow-low": error against right-hand-side evaluations
eval term(1000, 460)
set output "hybrid-shallow-low.".fmt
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
set origin 0.0000,0.1217
set size 0.5000,0.8000
set ylabel 'position error (ft)'
plot "hybrid.dat" index 8 using 1:2 with points pt 5 ps 1.8 lc '#1f77b4' notitle, \
     "hybrid.dat" index 9 using 1:2 with points pt 7 ps 1.8 lc '#d62728' notitle, \
     "hybrid.dat" index 10 using 1:2 with points pt 9 ps 1.8 lc '#2ca02c' notitle, \
     "hybrid.dat" index 11 using 1:2 with points pt 11 ps 1.8 lc '#ff7f0e' notitle
set origin 0.5000,0.1217
set size 0.5000,0.8000
set ylabel 'attitude error, roll included (deg)'
plot "hybrid.dat" index 8 using 1:3 with points pt 5 ps 1.8 lc '#1f77b4' notitle, \
     "hybrid.dat" index 9 using 1:3 with points pt 7 ps 1.8 lc '#d62728' notitle, \
     "hybrid.dat" index 10 using 1:3 with points pt 9 ps 1.8 lc '#2ca02c' notitle, \
     "hybrid.dat" index 11 using 1:3 with points pt 11 ps 1.8 lc '#ff7f0e' notitle
set origin 0,0
set size 1,0.1217
unset border
unset tics
unset grid
unset xlabel
unset ylabel
unset logscale
set xrange [0:1]
set yrange [0:1]
set key center center horizontal maxcols 3 samplen 2 font ',9'
plot NaN with points pt 5 ps 1.8 lc '#1f77b4' title "Hybrid method 1", \
     NaN with points pt 7 ps 1.8 lc '#d62728' title "Hybrid method 2", \
     NaN with points pt 9 ps 1.8 lc '#2ca02c' title "Unmodified formulation", \
     NaN with points pt 11 ps 1.8 lc '#ff7f0e' title "Unmodified at 1/16 s"
unset multiplot

# "shallow-high": error against right-hand-side evaluations
eval term(1000, 460)
set output "hybrid-shallow-high.".fmt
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
set origin 0.0000,0.1217
set size 0.5000,0.8000
set ylabel 'position error (ft)'
plot "hybrid.dat" index 12 using 1:2 with points pt 5 ps 1.8 lc '#1f77b4' notitle, \
     "hybrid.dat" index 13 using 1:2 with points pt 7 ps 1.8 lc '#d62728' notitle, \
     "hybrid.dat" index 14 using 1:2 with points pt 9 ps 1.8 lc '#2ca02c' notitle, \
     "hybrid.dat" index 15 using 1:2 with points pt 11 ps 1.8 lc '#ff7f0e' notitle
set origin 0.5000,0.1217
set size 0.5000,0.8000
set ylabel 'attitude error, roll included (deg)'
plot "hybrid.dat" index 12 using 1:3 with points pt 5 ps 1.8 lc '#1f77b4' notitle, \
     "hybrid.dat" index 13 using 1:3 with points pt 7 ps 1.8 lc '#d62728' notitle, \
     "hybrid.dat" index 14 using 1:3 with points pt 9 ps 1.8 lc '#2ca02c' notitle, \
     "hybrid.dat" index 15 using 1:3 with points pt 11 ps 1.8 lc '#ff7f0e' notitle
set origin 0,0
set size 1,0.1217
unset border
unset tics
unset grid
unset xlabel
unset ylabel
unset logscale
set xrange [0:1]
set yrange [0:1]
set key center center horizontal maxcols 3 samplen 2 font ',9'
plot NaN with points pt 5 ps 1.8 lc '#1f77b4' title "Hybrid method 1", \
     NaN with points pt 7 ps 1.8 lc '#d62728' title "Hybrid method 2", \
     NaN with points pt 9 ps 1.8 lc '#2ca02c' title "Unmodified formulation", \
     NaN with points pt 11 ps 1.8 lc '#ff7f0e' title "Unmodified at 1/16 s"
unset multiplot
