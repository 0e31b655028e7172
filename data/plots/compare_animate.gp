# Several flights of one reference as one animated GIF, 25 frames per second of playback (quad_sim
# compare --animate). quad_sim writes the frames and calls
#   gnuplot -e "dir='data/plots'; gif='out.gif.partial'; scene='..'; vehicle='..'; path='..'; label='..'" compare_animate.gp
# scene: n_frames, n_flights, scale, names (space-separated), frame_time[1..n_frames] (s) and the
# ranges; vehicle: per frame (gnuplot index) every flight's arms and rotor discs as "x y z colour";
# path: index 0 the reference, index f flight f, "t x y z" per frame.
set terminal gif animate delay 4 size 800,640 font "DejaVu Sans,10"
set output gif
load scene
set linetype 1 lc rgb "#1f77b4"
set linetype 2 lc rgb "#2ca02c"
set linetype 3 lc rgb "#ff7f0e"
set linetype 4 lc rgb "#9467bd"
set linetype 5 lc rgb "#8c564b"
set linetype 6 lc rgb "#e377c2"
set xlabel "x (m)"
set ylabel "y (m)"
set zlabel "z (m)" rotate parallel
set view 60, 30
set view equal xyz
set xyplane 0
set grid lc rgb "#dddddd"
set key bottom right opaque box noenhanced
do for [k = 0:n_frames - 1] {
  set title sprintf("%s\nt = %.2f s, vehicles drawn %.0fx their size", label, frame_time[k + 1], scale) noenhanced
  splot path index 0 using 2:3:4 with lines dt 2 lw 1.5 lc rgb "#000000" title "desired", \
        for [f = 1:n_flights] path index f every ::0::k using 2:3:4 with lines lt f lw 2 title word(names, f), \
        vehicle index k using 1:2:3:4 with lines lw 2 lc rgb variable notitle
}
set output
