#!/bin/sh
# Regenerates the figures of the paper's section 7 from data/paper.toml:
#   Figs. 3-6 from a clean run, Fig. 7 from the same run with IMU noise on roll, pitch, yaw.
# usage: data/paper_figures.sh [QUAD_SIM] [OUT_DIR]      (defaults: build/apps/quad_sim, out/paper)
set -eu
here=$(cd "$(dirname "$0")" && pwd)
sim=${1:-build/apps/quad_sim}
out=${2:-out/paper}
noise=0.01   # rad, standard deviation of the IMU angle noise (about 0.6 degree)
mkdir -p "$out"
label="paper vehicle, helix, paper model, DC rotors, 1000 Hz"
"$sim" --config "$here/paper.toml" --out "$out/paper_clean.csv"
"$sim" --config "$here/paper.toml" --out "$out/paper_noise.csv" --noise-attitude "$noise" --seed 7
# the single-run figures as quad_sim --plot draws them, with the paper's figure numbers
for figure in fig3_path fig4_tracking fig5_errors fig6_attitude rotors surfaces; do
  gnuplot -e "csv='$out/paper_clean.csv'; png='$out/$figure.png'; dir='$here/plots'; label='$label'; paper=1" \
    "$here/plots/$figure.gp"
done
gnuplot -e "csv='$out/paper_noise.csv'; clean='$out/paper_clean.csv'; png='$out/fig7_noise.png'; dir='$here/plots'; label='$label'; paper=1" \
  "$here/plots/fig7_noise.gp"
echo "figures in $out:"
ls "$out"/*.png
