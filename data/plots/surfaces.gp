# Sliding surfaces S = edot + lambda e of the six laws.
load dir."/common.gp"
set multiplot layout 2,1 title titled("Sliding surfaces S = edot + lambda e", "") noenhanced
set xlabel "t (s)"
set ylabel "S (m/s)"
plot csv using "t":"S_x" with lines title "S_x", csv using "t":"S_y" with lines title "S_y", \
     csv using "t":"S_z" with lines title "S_z"
set ylabel "S (rad/s)"
plot csv using "t":"S_psi" with lines title "S_{/Symbol y}", csv using "t":"S_theta" with lines title "S_{/Symbol q}", \
     csv using "t":"S_phi" with lines title "S_{/Symbol f}"
unset multiplot
