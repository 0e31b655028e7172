# One flight as an animated GIF, 25 frames per second of playback (quad_sim --animate). quad_sim
# writes the frames and calls
#   gnuplot -e "dir='data/plots'; gif='out.gif.partial'; scene='..'; vehicle='..'; path='..'; label='..'" animate.gp
# scene: n_frames, scale, frame_time[1..n_frames] (s) and the ranges; vehicle: per frame (gnuplot index) the arms and rotor
# discs as "x y z colour"; path: per frame "t x y z x_ref y_ref z_ref".
set terminal gif animate delay 4 size 800,640 font "DejaVu Sans,10"
set output gif
load scene
set xlabel "x (m)"
set ylabel "y (m)"
set zlabel "z (m)" rotate parallel
set view 60, 30
set view equal xyz
set xyplane 0
set grid lc rgb "#dddddd"
set key bottom right opaque box
do for [k = 0:n_frames - 1] {
  set title sprintf("%s\nt = %.2f s, vehicle drawn %.0fx its size (front rotors red)", label, frame_time[k + 1], scale) noenhanced
  splot path using 5:6:7 with lines dt 2 lw 1.5 lc rgb "#d62728" title "desired", \
        path every ::0::k using 2:3:4 with lines lw 2 lc rgb "#1f77b4" title "flown", \
        vehicle index k using 1:2:3:4 with lines lw 2 lc rgb variable notitle
}
set output
