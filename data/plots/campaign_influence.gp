# A campaign's RMS position error against its most influential uncertain parameter.
#   gnuplot -e "csv='influence.csv'; png='error_vs_parameter.png'; parameter='plant.mass_error'; rho='0.8'; dir='data/plots'" campaign_influence.gp
load dir."/common.gp"
set terminal pngcairo size 1100,700 enhanced font "DejaVu Sans,12" linewidth 1.5
set output png
set title "Campaign: RMS position error against ".parameter." (Spearman rho ".rho.")" noenhanced
set xlabel parameter noenhanced
set ylabel "RMS position error (m)"
set logscale y
set format y "10^{%L}"
unset key
plot csv using 1:2 with points pt 7 ps 0.35 lc rgb "#1f77b4"
