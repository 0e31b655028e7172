# Shared settings of the quad_sim figures. Each script is called as
#   gnuplot -e "csv='run.csv'; png='out.png'; dir='data/plots'" script.gp
set datafile separator comma
set datafile columnheaders
set datafile commentschars "#"
set terminal pngcairo size 1400,900 enhanced font "DejaVu Sans,12" linewidth 1.5
set output png
set grid lc rgb "#dddddd"
set key box opaque top right width 1
ref_style = "dt 2 lw 2 lc rgb '#d62728'"
# What quad_sim passes: label (vehicle, path, plant, rate), voltages (1: DC motors), speed_max
# (rad/s) and thrust_coeff (N s^2); paper = 1 adds the paper's figure numbers (data/paper_figures.sh).
if (!exists("label")) label = ""
if (!exists("voltages")) voltages = 1
if (!exists("speed_max")) speed_max = 0
if (!exists("thrust_coeff")) thrust_coeff = 0
if (!exists("paper")) paper = 0
titled(what, figure) = what . (label eq "" ? "" : ": " . label) . (paper && figure ne "" ? " (paper Fig. " . figure . ")" : "")
