# "Trajectory histories: altitude, angle of attack, amplitudes and phases": plots, drawn by nutate study "configs/studies/trajectories.ini".
# In this directory: gnuplot "trajectories.gp" (SVG), gnuplot -e "fmt='png'" "trajectories.gp" (PNG).
if (!exists("fmt")) fmt = 'svg'
# PNG: libgd's png terminal (small files), else pngcairo.
pngterm = strstrt(' '.GPVAL_TERMINALS.' ', ' png ') ? 'png' : 'pngcairo'
term(w, h) = fmt eq 'png' ? sprintf("set terminal %s size %d,%d font 'sans,9'", pngterm, w * 4 / 5, h * 4 / 5) : sprintf("set terminal svg size %d,%d dynamic font 'sans,11'", w, h)
common = "set grid; set key font ',9'"

# "steep-low": histories
eval term(1000, 1100)
set output "trajectories-histories-steep-low.".fmt
reset
eval common
set xlabel 'time (s)'
set key bottom left Left reverse samplen 2
set multiplot layout 4,2 title "Steep dive, low velocity (-75 deg, 12,000 ft/s)"
set ylabel 'altitude (ft)'
plot "trajectories-histories.dat" index 0 using 1:2 with lines lw 1.2 lc '#1f77b4' title "converged (dop853, rtol 1e-10)", \
     "trajectories-histories.dat" index 1 using 1:2 with lines lw 1.2 lc '#d62728' title "unmodified at 1/16 s (the thesis' reference)", \
     "trajectories-histories.dat" index 2 using 1:2 with lines lw 1.2 lc '#2ca02c' title "hybrid method 1 (thesis)", \
     "trajectories-histories.dat" index 3 using 1:2 with lines lw 1.2 lc '#ff7f0e' title "efficient bands (nutate)"

set ylabel 'angle of attack (deg)'
plot "trajectories-histories.dat" index 0 using 1:3 with lines lw 1.2 lc '#1f77b4' notitle, \
     "trajectories-histories.dat" index 1 using 1:3 with lines lw 1.2 lc '#d62728' notitle, \
     "trajectories-histories.dat" index 2 using 1:3 with lines lw 1.2 lc '#2ca02c' notitle, \
     "trajectories-histories.dat" index 3 using 1:3 with lines lw 1.2 lc '#ff7f0e' notitle

set ylabel 'A1 = |(q1, q4)|'
plot "trajectories-histories.dat" index 0 using 1:4 with lines lw 1.2 lc '#1f77b4' notitle, \
     "trajectories-histories.dat" index 1 using 1:4 with lines lw 1.2 lc '#d62728' notitle, \
     "trajectories-histories.dat" index 2 using 1:4 with lines lw 1.2 lc '#2ca02c' notitle, \
     "trajectories-histories.dat" index 3 using 1:4 with lines lw 1.2 lc '#ff7f0e' notitle

set ylabel 'P1 = atan2(q1, q4) (rad)'
plot "trajectories-histories.dat" index 0 using 1:7 with lines lw 1.2 lc '#1f77b4' notitle, \
     "trajectories-histories.dat" index 1 using 1:7 with lines lw 1.2 lc '#d62728' notitle, \
     "trajectories-histories.dat" index 2 using 1:7 with lines lw 1.2 lc '#2ca02c' notitle, \
     "trajectories-histories.dat" index 3 using 1:7 with lines lw 1.2 lc '#ff7f0e' notitle

set ylabel 'A2 = |(q2, q3)|'
plot "trajectories-histories.dat" index 0 using 1:5 with lines lw 1.2 lc '#1f77b4' notitle, \
     "trajectories-histories.dat" index 1 using 1:5 with lines lw 1.2 lc '#d62728' notitle, \
     "trajectories-histories.dat" index 2 using 1:5 with lines lw 1.2 lc '#2ca02c' notitle, \
     "trajectories-histories.dat" index 3 using 1:5 with lines lw 1.2 lc '#ff7f0e' notitle

set ylabel 'P2 = atan2(q3, q2) (rad)'
plot "trajectories-histories.dat" index 0 using 1:8 with lines lw 1.2 lc '#1f77b4' notitle, \
     "trajectories-histories.dat" index 1 using 1:8 with lines lw 1.2 lc '#d62728' notitle, \
     "trajectories-histories.dat" index 2 using 1:8 with lines lw 1.2 lc '#2ca02c' notitle, \
     "trajectories-histories.dat" index 3 using 1:8 with lines lw 1.2 lc '#ff7f0e' notitle

set ylabel 'Ah = |(H2, H3)| (slug ft^2/s)'
plot "trajectories-histories.dat" index 0 using 1:6 with lines lw 1.2 lc '#1f77b4' notitle, \
     "trajectories-histories.dat" index 1 using 1:6 with lines lw 1.2 lc '#d62728' notitle, \
     "trajectories-histories.dat" index 2 using 1:6 with lines lw 1.2 lc '#2ca02c' notitle, \
     "trajectories-histories.dat" index 3 using 1:6 with lines lw 1.2 lc '#ff7f0e' notitle

set ylabel 'Ph = atan2(H2, H3) (rad)'
plot "trajectories-histories.dat" index 0 using 1:9 with lines lw 1.2 lc '#1f77b4' notitle, \
     "trajectories-histories.dat" index 1 using 1:9 with lines lw 1.2 lc '#d62728' notitle, \
     "trajectories-histories.dat" index 2 using 1:9 with lines lw 1.2 lc '#2ca02c' notitle, \
     "trajectories-histories.dat" index 3 using 1:9 with lines lw 1.2 lc '#ff7f0e' notitle
unset multiplot

# "steep-high": histories
eval term(1000, 1100)
set output "trajectories-histories-steep-high.".fmt
reset
eval common
set xlabel 'time (s)'
set key bottom left Left reverse samplen 2
set multiplot layout 4,2 title "Steep dive, high velocity (-75 deg, 15,000 ft/s)"
set ylabel 'altitude (ft)'
plot "trajectories-histories.dat" index 4 using 1:2 with lines lw 1.2 lc '#1f77b4' title "converged (dop853, rtol 1e-10)", \
     "trajectories-histories.dat" index 5 using 1:2 with lines lw 1.2 lc '#d62728' title "unmodified at 1/16 s (the thesis' reference)", \
     "trajectories-histories.dat" index 6 using 1:2 with lines lw 1.2 lc '#2ca02c' title "hybrid method 1 (thesis)", \
     "trajectories-histories.dat" index 7 using 1:2 with lines lw 1.2 lc '#ff7f0e' title "efficient bands (nutate)"

set ylabel 'angle of attack (deg)'
plot "trajectories-histories.dat" index 4 using 1:3 with lines lw 1.2 lc '#1f77b4' notitle, \
     "trajectories-histories.dat" index 5 using 1:3 with lines lw 1.2 lc '#d62728' notitle, \
     "trajectories-histories.dat" index 6 using 1:3 with lines lw 1.2 lc '#2ca02c' notitle, \
     "trajectories-histories.dat" index 7 using 1:3 with lines lw 1.2 lc '#ff7f0e' notitle

set ylabel 'A1 = |(q1, q4)|'
plot "trajectories-histories.dat" index 4 using 1:4 with lines lw 1.2 lc '#1f77b4' notitle, \
     "trajectories-histories.dat" index 5 using 1:4 with lines lw 1.2 lc '#d62728' notitle, \
     "trajectories-histories.dat" index 6 using 1:4 with lines lw 1.2 lc '#2ca02c' notitle, \
     "trajectories-histories.dat" index 7 using 1:4 with lines lw 1.2 lc '#ff7f0e' notitle

set ylabel 'P1 = atan2(q1, q4) (rad)'
plot "trajectories-histories.dat" index 4 using 1:7 with lines lw 1.2 lc '#1f77b4' notitle, \
     "trajectories-histories.dat" index 5 using 1:7 with lines lw 1.2 lc '#d62728' notitle, \
     "trajectories-histories.dat" index 6 using 1:7 with lines lw 1.2 lc '#2ca02c' notitle, \
     "trajectories-histories.dat" index 7 using 1:7 with lines lw 1.2 lc '#ff7f0e' notitle

set ylabel 'A2 = |(q2, q3)|'
plot "trajectories-histories.dat" index 4 using 1:5 with lines lw 1.2 lc '#1f77b4' notitle, \
     "trajectories-histories.dat" index 5 using 1:5 with lines lw 1.2 lc '#d62728' notitle, \
     "trajectories-histories.dat" index 6 using 1:5 with lines lw 1.2 lc '#2ca02c' notitle, \
     "trajectories-histories.dat" index 7 using 1:5 with lines lw 1.2 lc '#ff7f0e' notitle

set ylabel 'P2 = atan2(q3, q2) (rad)'
plot "trajectories-histories.dat" index 4 using 1:8 with lines lw 1.2 lc '#1f77b4' notitle, \
     "trajectories-histories.dat" index 5 using 1:8 with lines lw 1.2 lc '#d62728' notitle, \
     "trajectories-histories.dat" index 6 using 1:8 with lines lw 1.2 lc '#2ca02c' notitle, \
     "trajectories-histories.dat" index 7 using 1:8 with lines lw 1.2 lc '#ff7f0e' notitle

set ylabel 'Ah = |(H2, H3)| (slug ft^2/s)'
plot "trajectories-histories.dat" index 4 using 1:6 with lines lw 1.2 lc '#1f77b4' notitle, \
     "trajectories-histories.dat" index 5 using 1:6 with lines lw 1.2 lc '#d62728' notitle, \
     "trajectories-histories.dat" index 6 using 1:6 with lines lw 1.2 lc '#2ca02c' notitle, \
     "trajectories-histories.dat" index 7 using 1:6 with lines lw 1.2 lc '#ff7f0e' notitle

set ylabel 'Ph = atan2(H2, H3) (rad)'
plot "trajectories-histories.dat" index 4 using 1:9 with lines lw 1.2 lc '#1f77b4' notitle, \
     "trajectories-histories.dat" index 5 using 1:9 with lines lw 1.2 lc '#d62728' notitle, \
     "trajectories-histories.dat" index 6 using 1:9 with lines lw 1.2 lc '#2ca02c' notitle, \
     "trajectories-histories.dat" index 7 using 1:9 with lines lw 1.2 lc '#ff7f0e' notitle
unset multiplot

# "shallow-low": histories
eval term(1000, 1100)
set output "trajectories-histories-shallow-low.".fmt
reset
eval common
set xlabel 'time (s)'
set key bottom left Left reverse samplen 2
set multiplot layout 4,2 title "Shallow dive, low velocity (-45 deg, 12,000 ft/s)"
set ylabel 'altitude (ft)'
plot "trajectories-histories.dat" index 8 using 1:2 with lines lw 1.2 lc '#1f77b4' title "converged (dop853, rtol 1e-10)", \
     "trajectories-histories.dat" index 9 using 1:2 with lines lw 1.2 lc '#d62728' title "unmodified at 1/16 s (the thesis' reference)", \
     "trajectories-histories.dat" index 10 using 1:2 with lines lw 1.2 lc '#2ca02c' title "hybrid method 1 (thesis)", \
     "trajectories-histories.dat" index 11 using 1:2 with lines lw 1.2 lc '#ff7f0e' title "efficient bands (nutate)"

set ylabel 'angle of attack (deg)'
plot "trajectories-histories.dat" index 8 using 1:3 with lines lw 1.2 lc '#1f77b4' notitle, \
     "trajectories-histories.dat" index 9 using 1:3 with lines lw 1.2 lc '#d62728' notitle, \
     "trajectories-histories.dat" index 10 using 1:3 with lines lw 1.2 lc '#2ca02c' notitle, \
     "trajectories-histories.dat" index 11 using 1:3 with lines lw 1.2 lc '#ff7f0e' notitle

set ylabel 'A1 = |(q1, q4)|'
plot "trajectories-histories.dat" index 8 using 1:4 with lines lw 1.2 lc '#1f77b4' notitle, \
     "trajectories-histories.dat" index 9 using 1:4 with lines lw 1.2 lc '#d62728' notitle, \
     "trajectories-histories.dat" index 10 using 1:4 with lines lw 1.2 lc '#2ca02c' notitle, \
     "trajectories-histories.dat" index 11 using 1:4 with lines lw 1.2 lc '#ff7f0e' notitle

set ylabel 'P1 = atan2(q1, q4) (rad)'
plot "trajectories-histories.dat" index 8 using 1:7 with lines lw 1.2 lc '#1f77b4' notitle, \
     "trajectories-histories.dat" index 9 using 1:7 with lines lw 1.2 lc '#d62728' notitle, \
     "trajectories-histories.dat" index 10 using 1:7 with lines lw 1.2 lc '#2ca02c' notitle, \
     "trajectories-histories.dat" index 11 using 1:7 with lines lw 1.2 lc '#ff7f0e' notitle

set ylabel 'A2 = |(q2, q3)|'
plot "trajectories-histories.dat" index 8 using 1:5 with lines lw 1.2 lc '#1f77b4' notitle, \
     "trajectories-histories.dat" index 9 using 1:5 with lines lw 1.2 lc '#d62728' notitle, \
     "trajectories-histories.dat" index 10 using 1:5 with lines lw 1.2 lc '#2ca02c' notitle, \
     "trajectories-histories.dat" index 11 using 1:5 with lines lw 1.2 lc '#ff7f0e' notitle

set ylabel 'P2 = atan2(q3, q2) (rad)'
plot "trajectories-histories.dat" index 8 using 1:8 with lines lw 1.2 lc '#1f77b4' notitle, \
     "trajectories-histories.dat" index 9 using 1:8 with lines lw 1.2 lc '#d62728' notitle, \
     "trajectories-histories.dat" index 10 using 1:8 with lines lw 1.2 lc '#2ca02c' notitle, \
     "trajectories-histories.dat" index 11 using 1:8 with lines lw 1.2 lc '#ff7f0e' notitle

set ylabel 'Ah = |(H2, H3)| (slug ft^2/s)'
plot "trajectories-histories.dat" index 8 using 1:6 with lines lw 1.2 lc '#1f77b4' notitle, \
     "trajectories-histories.dat" index 9 using 1:6 with lines lw 1.2 lc '#d62728' notitle, \
     "trajectories-histories.dat" index 10 using 1:6 with lines lw 1.2 lc '#2ca02c' notitle, \
     "trajectories-histories.dat" index 11 using 1:6 with lines lw 1.2 lc '#ff7f0e' notitle

set ylabel 'Ph = atan2(H2, H3) (rad)'
plot "trajectories-histories.dat" index 8 using 1:9 with lines lw 1.2 lc '#1f77b4' notitle, \
     "trajectories-histories.dat" index 9 using 1:9 with lines lw 1.2 lc '#d62728' notitle, \
     "trajectories-histories.dat" index 10 using 1:9 with lines lw 1.2 lc '#2ca02c' notitle, \
     "trajectories-histories.dat" index 11 using 1:9 with lines lw 1.2 lc '#ff7f0e' notitle
unset multiplot

# "shallow-high": histories
eval term(1000, 1100)
set output "trajectories-histories-shallow-high.".fmt
reset
eval common
set xlabel 'time (s)'
set key bottom left Left reverse samplen 2
set multiplot layout 4,2 title "Shallow dive, high velocity (-45 deg, 15,000 ft/s)"
set ylabel 'altitude (ft)'
plot "trajectories-histories.dat" index 12 using 1:2 with lines lw 1.2 lc '#1f77b4' title "converged (dop853, rtol 1e-10)", \
     "trajectories-histories.dat" index 13 using 1:2 with lines lw 1.2 lc '#d62728' title "unmodified at 1/16 s (the thesis' reference)", \
     "trajectories-histories.dat" index 14 using 1:2 with lines lw 1.2 lc '#2ca02c' title "hybrid method 1 (thesis)", \
     "trajectories-histories.dat" index 15 using 1:2 with lines lw 1.2 lc '#ff7f0e' title "efficient bands (nutate)"

set ylabel 'angle of attack (deg)'
plot "trajectories-histories.dat" index 12 using 1:3 with lines lw 1.2 lc '#1f77b4' notitle, \
     "trajectories-histories.dat" index 13 using 1:3 with lines lw 1.2 lc '#d62728' notitle, \
     "trajectories-histories.dat" index 14 using 1:3 with lines lw 1.2 lc '#2ca02c' notitle, \
     "trajectories-histories.dat" index 15 using 1:3 with lines lw 1.2 lc '#ff7f0e' notitle

set ylabel 'A1 = |(q1, q4)|'
plot "trajectories-histories.dat" index 12 using 1:4 with lines lw 1.2 lc '#1f77b4' notitle, \
     "trajectories-histories.dat" index 13 using 1:4 with lines lw 1.2 lc '#d62728' notitle, \
     "trajectories-histories.dat" index 14 using 1:4 with lines lw 1.2 lc '#2ca02c' notitle, \
     "trajectories-histories.dat" index 15 using 1:4 with lines lw 1.2 lc '#ff7f0e' notitle

set ylabel 'P1 = atan2(q1, q4) (rad)'
plot "trajectories-histories.dat" index 12 using 1:7 with lines lw 1.2 lc '#1f77b4' notitle, \
     "trajectories-histories.dat" index 13 using 1:7 with lines lw 1.2 lc '#d62728' notitle, \
     "trajectories-histories.dat" index 14 using 1:7 with lines lw 1.2 lc '#2ca02c' notitle, \
     "trajectories-histories.dat" index 15 using 1:7 with lines lw 1.2 lc '#ff7f0e' notitle

set ylabel 'A2 = |(q2, q3)|'
plot "trajectories-histories.dat" index 12 using 1:5 with lines lw 1.2 lc '#1f77b4' notitle, \
     "trajectories-histories.dat" index 13 using 1:5 with lines lw 1.2 lc '#d62728' notitle, \
     "trajectories-histories.dat" index 14 using 1:5 with lines lw 1.2 lc '#2ca02c' notitle, \
     "trajectories-histories.dat" index 15 using 1:5 with lines lw 1.2 lc '#ff7f0e' notitle

set ylabel 'P2 = atan2(q3, q2) (rad)'
plot "trajectories-histories.dat" index 12 using 1:8 with lines lw 1.2 lc '#1f77b4' notitle, \
     "trajectories-histories.dat" index 13 using 1:8 with lines lw 1.2 lc '#d62728' notitle, \
     "trajectories-histories.dat" index 14 using 1:8 with lines lw 1.2 lc '#2ca02c' notitle, \
     "trajectories-histories.dat" index 15 using 1:8 with lines lw 1.2 lc '#ff7f0e' notitle

set ylabel 'Ah = |(H2, H3)| (slug ft^2/s)'
plot "trajectories-histories.dat" index 12 using 1:6 with lines lw 1.2 lc '#1f77b4' notitle, \
     "trajectories-histories.dat" index 13 using 1:6 with lines lw 1.2 lc '#d62728' notitle, \
     "trajectories-histories.dat" index 14 using 1:6 with lines lw 1.2 lc '#2ca02c' notitle, \
     "trajectories-histories.dat" index 15 using 1:6 with lines lw 1.2 lc '#ff7f0e' notitle

set ylabel 'Ph = atan2(H2, H3) (rad)'
plot "trajectories-histories.dat" index 12 using 1:9 with lines lw 1.2 lc '#1f77b4' notitle, \
     "trajectories-histories.dat" index 13 using 1:9 with lines lw 1.2 lc '#d62728' notitle, \
     "trajectories-histories.dat" index 14 using 1:9 with lines lw 1.2 lc '#2ca02c' notitle, \
     "trajectories-histories.dat" index 15 using 1:9 with lines lw 1.2 lc '#ff7f0e' notitle
unset multiplot
