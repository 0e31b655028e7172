# Rotor speeds and voltages.
load dir."/common.gp"
set multiplot layout 2,1 title "Rotors"
set xlabel "t (s)"
set ylabel "rotor speed (rad/s)"
plot for [i=1:4] csv using "t":(column("w".i)) with lines title "w".i
set ylabel "voltage (V)"
plot for [i=1:4] csv using "t":(column("V".i)) with lines title "V".i
unset multiplot
