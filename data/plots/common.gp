# Shared settings of the quad_sim figures. Each script is called as
#   gnuplot -e "csv='run.csv'; png='out.png'; dir='data/plots'" script.gp
set datafile separator comma
set datafile columnheaders
set datafile commentschars "#"
set terminal pngcairo size 1400,900 enhanced font "DejaVu Sans,12" linewidth 1.5
set output png
set grid lc rgb "#dddddd"
set key box opaque top right
ref_style = "dt 2 lw 2 lc rgb '#d62728'"
