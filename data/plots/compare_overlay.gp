# quad_sim compare: the circle flown by every controller from hover at its start, seen from above.
#   gnuplot -e "files='a.csv b.csv'; titles='smc pid'; png='circle.png'; vehicle='Crazyflie'; dir='data/plots'" compare_overlay.gp
load dir."/common.gp"
set terminal pngcairo size 1000,1000 enhanced font "DejaVu Sans,12" linewidth 1.5
set output png
# one colour per controller, in the order given, the same in both compare figures
set linetype 1 lc rgb "#1f77b4"
set linetype 2 lc rgb "#2ca02c"
set linetype 3 lc rgb "#ff7f0e"
set linetype 4 lc rgb "#9467bd"
set linetype 5 lc rgb "#8c564b"
set linetype 6 lc rgb "#e377c2"
set title "The 1 m circle at 0.2 Hz from hover at its start, 25 s: ".vehicle noenhanced
set xlabel "x (m)"
set ylabel "y (m)"
set size ratio -1
set key outside right top vertical noenhanced
plot for [i=1:words(files)] word(files, i) using "x":"y" with lines lt i lw 2 title word(titles, i), \
     word(files, 1) using "x_ref":"y_ref" with lines dt 2 lw 1.5 lc rgb "#000000" title "reference"
