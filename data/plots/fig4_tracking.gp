# Tracking of psi, x, y and z (paper Fig. 4).
load dir."/common.gp"
set multiplot layout 2,2 title titled("Tracking of yaw and position", "4") noenhanced
set xlabel "t (s)"
set ylabel "psi (rad)"
plot csv using "t":"psi_ref" with lines dt 2 lw 2 lc rgb "#d62728" title "psi desired", \
     csv using "t":"psi" with lines lc rgb "#1f77b4" title "psi"
set ylabel "x (m)"
plot csv using "t":"x_ref" with lines dt 2 lw 2 lc rgb "#d62728" title "x desired", \
     csv using "t":"x" with lines lc rgb "#1f77b4" title "x"
set ylabel "y (m)"
plot csv using "t":"y_ref" with lines dt 2 lw 2 lc rgb "#d62728" title "y desired", \
     csv using "t":"y" with lines lc rgb "#1f77b4" title "y"
set ylabel "z (m)"
plot csv using "t":"z_ref" with lines dt 2 lw 2 lc rgb "#d62728" title "z desired", \
     csv using "t":"z" with lines lc rgb "#1f77b4" title "z"
unset multiplot
