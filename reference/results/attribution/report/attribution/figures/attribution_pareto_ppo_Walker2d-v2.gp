set terminal svg size 1000,520 dynamic enhanced font 'Helvetica,12' background rgb 'white'
set output 'attribution_pareto_ppo_Walker2d-v2.svg'
set title 'PPO on Walker2d-v2: Pareto chart of effects' noenhanced
set ylabel '|effect| (final5 score)' noenhanced
set grid ytics
set key right top noenhanced
set style fill solid 0.85 noborder
set boxwidth 0.8
set xtics rotate by -60 font ',9'
set xrange [0.4:30.6]
set yrange [0:*]
plot 'attribution_pareto_ppo_Walker2d-v2.dat' using 1:2:4:xtic(3) with boxes lc rgb variable notitle, \
     178.5486156196888 with lines dt 2 lc rgb 'black' lw 1.5 title 'margin (CI half-width)', \
     309.27560346326612 with lines dt 3 lc rgb 'black' lw 1.5 title 'simultaneous margin'
