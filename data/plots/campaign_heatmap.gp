# A two-parameter campaign's failure rate per grid point.
#   gnuplot -e "csv='heatmap.csv'; png='failure_map.png'; xname='gains.lambda[0]'; yname='gains.k[0]'; dir='data/plots'" campaign_heatmap.gp
load dir."/common.gp"
set terminal pngcairo size 1000,800 enhanced font "DejaVu Sans,12" linewidth 1.5
set output png
set title "Campaign: failure rate per grid point" noenhanced
set xlabel xname noenhanced
set ylabel yname noenhanced
set cblabel "failure rate"
set cbrange [0:1]
set palette defined (0 "#f7fbff", 0.05 "#c6dbef", 0.2 "#6baed6", 0.5 "#2171b5", 1 "#08306b")
unset key
set offsets graph 0.1, graph 0.1, graph 0.1, graph 0.1
set grid front lc rgb "#eeeeee"
plot csv using 1:2:3 with points pt 5 ps 7 palette, \
     csv using 1:2:(sprintf("%.0f%%", 100*column(3))) with labels font ",10" offset 0,-2.2
