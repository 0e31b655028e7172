# Tracking errors, reference minus flown (paper Fig. 5).
load dir."/common.gp"
set multiplot layout 2,2 title titled("Tracking errors, reference minus flown", "5") noenhanced
set xlabel "t (s)"
set ylabel "e_{/Symbol y} (rad)"
wrap(a) = a - 2*pi*floor((a + pi)/(2*pi))
plot csv using "t":(wrap(column("psi_ref") - column("psi"))) with lines lc rgb "#1f77b4" title "yaw error"
set ylabel "e_x (m)"
plot csv using "t":(column("x_ref") - column("x")) with lines lc rgb "#1f77b4" title "x error"
set ylabel "e_y (m)"
plot csv using "t":(column("y_ref") - column("y")) with lines lc rgb "#1f77b4" title "y error"
set ylabel "e_z (m)"
plot csv using "t":(column("z_ref") - column("z")) with lines lc rgb "#1f77b4" title "z error"
unset multiplot
