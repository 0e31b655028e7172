# Paper Fig. 7: robustness to IMU noise on roll, pitch and yaw. Two runs of the same
# scenario: csv with noise, clean without.
#   gnuplot -e "csv='noisy.csv'; clean='clean.csv'; png='fig7.png'; dir='data/plots'" fig7_noise.gp
load dir."/common.gp"
set multiplot layout 2,2 title titled("Robustness to IMU noise on roll, pitch and yaw", "7") noenhanced
set xlabel "t (s)"
set ylabel "{/Symbol f} roll (rad)"
plot csv using "t":"phi" with lines lc rgb "#ff7f0e" title "with noise", \
     clean using "t":"phi" with lines lw 2 lc rgb "#1f77b4" title "without noise"
set ylabel "{/Symbol q} pitch (rad)"
plot csv using "t":"theta" with lines lc rgb "#ff7f0e" title "with noise", \
     clean using "t":"theta" with lines lw 2 lc rgb "#1f77b4" title "without noise"
set ylabel "{/Symbol y} yaw (rad)"
plot csv using "t":"psi" with lines lc rgb "#ff7f0e" title "with noise", \
     clean using "t":"psi" with lines lw 2 lc rgb "#1f77b4" title "without noise"
set ylabel "position error (m)"
perr(a,b,c) = sqrt(a**2 + b**2 + c**2)
plot csv using "t":(perr(column("x_ref")-column("x"), column("y_ref")-column("y"), column("z_ref")-column("z"))) \
       with lines lc rgb "#ff7f0e" title "with noise", \
     clean using "t":(perr(column("x_ref")-column("x"), column("y_ref")-column("y"), column("z_ref")-column("z"))) \
       with lines lw 2 lc rgb "#1f77b4" title "without noise"
unset multiplot
