set terminal svg size 900,560 dynamic enhanced font 'Helvetica,12' background rgb 'white'
set output 'attribution_halfnormal_ppo_Walker2d-v2.svg'
set title 'PPO on Walker2d-v2: half-normal plot of all 127 contrasts' noenhanced
set xlabel 'half-normal quantile'
set ylabel '|effect| (final5 score)' noenhanced
set grid
set key left top noenhanced
set xrange [0:*]
set yrange [0:*]
plot 'attribution_halfnormal_ppo_Walker2d-v2.dat' using 1:2:4 with points pt 7 ps 1.0 lc rgb variable notitle, \
     'attribution_halfnormal_ppo_Walker2d-v2.dat' using 1:2:3 with labels left offset 0.7,0.5 font ',10' notitle, \
     89.567032277733077*x with lines dt 2 lc rgb 'black' title 'noise: SE x quantile', \
     178.5486156196888 with lines dt 3 lc rgb '#d62728' title 'margin (CI half-width)'
