# plot.gp - one PNG per NESC case with reference data: nutate's deviation
# from the NASA tools' median (dark, with points) beside the tools' own
# spread, max - min (the same colour, light), per second, on a log scale.  Driven by
# tests/nesc/plot.sh, which sets dat (the test's caseNN.dat), png (the
# output file) and title.  Points where nutate equals the median exactly
# (0) cannot be drawn on a log scale and are left out.
set terminal png size 900,820 font "DejaVuSans,8" noenhanced
set output png
set datafile missing "NaN"
set logscale y
set format y "1e%L"
set grid ytics xtics lc rgb "#dddddd"
set xrange [0:30]
set key tmargin center horizontal samplen 2 font ",7"
set xlabel "t [s]"
a(x) = abs(x) > 0 ? abs(x) : NaN
# column of quantity q (0-based, the order of test_nesc.c): deviation, spread
d(q) = 2 + 2 * q
s(q) = 3 + 2 * q
dark(k) = word("#0b3d91 #b22222 #1e7b1e", k)
light(k) = word("#9db9ff #ffa0a0 #8fdc8f", k)
set multiplot layout 3,2 title title font ",10"
set title "altitude [ft]"
plot dat u 1:(a(column(d(0)))) w lp pt 7 ps 0.5 lw 2 lc rgb dark(1) \
         t "altitude", \
     dat u 1:(a(column(s(0)))) w l lw 2 lc rgb light(1) t "spread"
set title "latitude, longitude [deg]"
plot dat u 1:(a(column(d(1)))) w lp pt 7 ps 0.5 lw 2 lc rgb dark(1) \
         t "latitude", \
     dat u 1:(a(column(s(1)))) w l lw 2 lc rgb light(1) notitle, \
     dat u 1:(a(column(d(2)))) w lp pt 7 ps 0.5 lw 2 lc rgb dark(2) \
         t "longitude", \
     dat u 1:(a(column(s(2)))) w l lw 2 lc rgb light(2) notitle
set title "earth-relative velocity, NED [ft/s]"
plot for [k=1:3] dat u 1:(a(column(d(k+2)))) w lp pt 7 ps 0.5 lw 2 \
         lc rgb dark(k) t word("V_N V_E V_D", k), \
     for [k=1:3] dat u 1:(a(column(s(k+2)))) w l lw 2 lc rgb light(k) \
         notitle
set title "Euler angles [deg]"
plot for [k=1:3] dat u 1:(a(column(d(k+5)))) w lp pt 7 ps 0.5 lw 2 \
         lc rgb dark(k) t word("yaw pitch roll", k), \
     for [k=1:3] dat u 1:(a(column(s(k+5)))) w l lw 2 lc rgb light(k) \
         notitle
set title "body rates wrt inertial [deg/s]"
plot for [k=1:3] dat u 1:(a(column(d(k+8)))) w lp pt 7 ps 0.5 lw 2 \
         lc rgb dark(k) t word("p q r", k), \
     for [k=1:3] dat u 1:(a(column(s(k+8)))) w l lw 2 lc rgb light(k) \
         notitle
unset multiplot
