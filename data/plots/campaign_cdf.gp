# A campaign's CDF of the RMS position error over every flight that did not diverge
# (flights lost to divergence or a left tracking envelope keep the curve below 1).
#   gnuplot -e "csv='cdf.csv'; png='cdf_rms.png'; dir='data/plots'" campaign_cdf.gp
load dir."/common.gp"
set terminal pngcairo size 1100,700 enhanced font "DejaVu Sans,12" linewidth 1.5
set output png
set title "Campaign: distribution of the RMS position error over the flights"
set xlabel "RMS position error over t >= settle time (m)"
set ylabel "fraction of the flights"
set logscale x
set format x "10^{%L}"
set yrange [0:1.02]
set key bottom right
plot csv using "rms_position":"fraction" with steps lw 2 lc rgb "#1f77b4" title "all grid points"
