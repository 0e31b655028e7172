# A campaign's RMS position error against its most influential uncertain parameter; flights lost
# to divergence or a left tracking envelope ("lost" in the data) are drawn in red along the top.
#   gnuplot -e "csv='influence.csv'; png='error_vs_parameter.png'; parameter='plant.mass_error'; rho='0.8'; dir='data/plots'" campaign_influence.gp
load dir."/common.gp"
set terminal pngcairo size 1100,700 enhanced font "DejaVu Sans,12" linewidth 1.5
set output png
set title "Campaign: RMS position error against ".parameter." (Spearman rho ".rho.", lost flights ranked worst)" noenhanced
set xlabel parameter noenhanced
set ylabel "RMS position error (m)"
set logscale y
set format y "10^{%L}"
stats csv using 2 nooutput
top = STATS_max * 3
set yrange [:top * 1.5]
set key top left
plot csv using 1:(strcol(2) eq "lost" ? NaN : $2) with points pt 7 ps 0.35 lc rgb "#1f77b4" title "flown", \
     csv using 1:(strcol(2) eq "lost" ? top : NaN) with points pt 2 ps 0.5 lc rgb "#d62728" title "lost (diverged or tracking lost)"
