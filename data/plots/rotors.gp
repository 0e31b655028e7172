# Rotor speeds, and the voltages of DC motors or, for other rotor models, each rotor's share of
# its maximum thrust (w / w_max)^2 (its thrust in N where no maximum speed is known).
load dir."/common.gp"
set multiplot layout 2,1 title titled("Rotors", "") noenhanced
set xlabel "t (s)"
set ylabel "rotor speed (rad/s)"
plot for [i=1:4] csv using "t":(column("w".i)) with lines title "w".i
if (voltages) {
  set ylabel "voltage (V)"
  plot for [i=1:4] csv using "t":(column("V".i)) with lines title "V".i
} else {
  if (speed_max > 0) {
    set ylabel "thrust share F_i / F_{max}"
    set yrange [0:1.05]
    plot for [i=1:4] csv using "t":((column("w".i) / speed_max)**2) with lines title "rotor ".i, \
         1 with lines dt 3 lc rgb "#888888" title "F_{max}"
  } else {
    set ylabel "rotor thrust (N)"
    plot for [i=1:4] csv using "t":(thrust_coeff * column("w".i)**2) with lines title "F".i
  }
}
unset multiplot
