# Pitch and roll, with the desired angles the controller deduced (paper Fig. 6).
load dir."/common.gp"
set multiplot layout 2,1 title titled("Pitch and roll", "6") noenhanced
set xlabel "t (s)"
set ylabel "{/Symbol q} pitch (rad)"
plot csv using "t":"theta_ref" with lines dt 2 lw 2 lc rgb "#d62728" title "pitch desired", \
     csv using "t":"theta" with lines lc rgb "#1f77b4" title "pitch"
set ylabel "{/Symbol f} roll (rad)"
plot csv using "t":"phi_ref" with lines dt 2 lw 2 lc rgb "#d62728" title "roll desired", \
     csv using "t":"phi" with lines lc rgb "#1f77b4" title "roll"
unset multiplot
