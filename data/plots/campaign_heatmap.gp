# A two-parameter campaign's failure rate per grid point: one cell per point, placed at the
# ranks of its swept values (columns x_cell, y_cell), the ticks at the swept values.
#   gnuplot -e "csv='heatmap.csv'; png='failure_map.png'; xname='gains.lambda[0]'; yname='gains.k[0]'; xcells='5'; ycells='5'; dir='data/plots'" campaign_heatmap.gp
load dir."/common.gp"
set terminal pngcairo size 1000,800 enhanced font "DejaVu Sans,12" linewidth 1.5
set output png
set title "Campaign: failure rate per grid point" noenhanced
set xlabel xname noenhanced
set ylabel yname noenhanced
set cblabel "failure rate (%)"
set cbrange [0:100]
set palette defined (0 "#f7fbff", 5 "#c6dbef", 20 "#6baed6", 50 "#2171b5", 100 "#08306b")
unset key
unset grid
set xrange [-0.5:real(xcells) - 0.5]
set yrange [-0.5:real(ycells) - 0.5]
set tics out nomirror
set style fill solid 1.0 noborder
# the label is dark on light cells and light on dark ones
ink(rate) = rate > 0.35 ? 0xffffff : 0x000000
plot csv using 1:2:(0.5):(0.5):(100*column(5)):xtic(stringcolumn(3)):ytic(stringcolumn(4)) with boxxyerror palette, \
     csv using 1:2:(sprintf("%.0f%%", 100*column(5))):(ink(column(5))) with labels font ",13" tc rgb variable
