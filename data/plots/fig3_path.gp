# The 3-D path against the desired one (paper Fig. 3).
load dir."/common.gp"
set title titled("3-D path, flown against desired", "3") noenhanced
set xlabel "x (m)" offset 0,-1
set ylabel "y (m)" offset 0,-1
set zlabel "z (m)" rotate parallel
set view 60, 30
set xyplane 0
splot csv using "x":"y":"z" with lines lw 3 lc rgb "#1f77b4" title "flown", \
      csv using "x_ref":"y_ref":"z_ref" with lines dt 2 lw 2 lc rgb "#d62728" title "desired"
