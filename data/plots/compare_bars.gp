# quad_sim compare: the median RMS position error of every scenario, one bar per controller.
#   gnuplot -e "csv='bars_crazyflie.csv'; png='rms_crazyflie.png'; vehicle='Crazyflie'; controllers='4'; dir='data/plots'" compare_bars.gp
load dir."/common.gp"
set terminal pngcairo size 1400,800 enhanced font "DejaVu Sans,12" linewidth 1.5
set output png
# one colour per controller, in the order given, the same in both compare figures
set linetype 1 lc rgb "#1f77b4"
set linetype 2 lc rgb "#2ca02c"
set linetype 3 lc rgb "#ff7f0e"
set linetype 4 lc rgb "#9467bd"
set linetype 5 lc rgb "#8c564b"
set linetype 6 lc rgb "#e377c2"
set title "Median RMS position error over the flights, per scenario: ".vehicle noenhanced
set ylabel "RMS position error over t >= 5 s (mm)"
set style data histograms
set style histogram clustered gap 1
set style fill solid 0.85 border -1
set boxwidth 0.9
set logscale y
set yrange [0.001:*]
set xtics noenhanced
set key top left noenhanced
set grid ytics
n = int(controllers)
plot for [i=2:n+1] csv using i:xtic(1) lt (i - 1) title columnheader(i)
