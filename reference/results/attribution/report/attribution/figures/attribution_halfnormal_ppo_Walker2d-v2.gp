set terminal svg size 672,470 dynamic enhanced font 'Helvetica,12' background rgb 'white'
set encoding utf8
set output 'attribution_halfnormal_ppo_Walker2d-v2.svg'
set title 'PPO on Walker2d-v2: half-normal plot of all 127 contrasts' noenhanced
set xlabel 'half-normal quantile'
set ylabel '|effect| (final5 score, episode return)' noenhanced
set grid lc rgb '#dddddd'
set border 3
set tics nomirror
set key at graph 0.98, graph 0.55 right top noenhanced font ',11'
set xrange [0:*]
set yrange [0:*]
set lmargin 9
set rmargin 3
set label 1 '1  ratio clipping (+1387)' at graph 0.03, graph 0.950 left noenhanced font ',10'
set label 2 '2  observation normalization (+538)' at graph 0.03, graph 0.895 left noenhanced font ',10'
set label 3 '3  ratio clipping × observation normalization (+477)' at graph 0.03, graph 0.840 left noenhanced font ',10'
set label 4 '4  value clipping (-399)' at graph 0.03, graph 0.785 left noenhanced font ',10'
set label 5 '5  reward scaling (+328)' at graph 0.03, graph 0.730 left noenhanced font ',10'
set label 6 '6  ratio clipping × value clipping (-312)' at graph 0.03, graph 0.675 left noenhanced font ',10'
set label 7 '7  value clipping × reward scaling (+309)' at graph 0.03, graph 0.620 left noenhanced font ',10'
set label 8 '8  ratio clipping × reward scaling (+274)' at graph 0.03, graph 0.565 left noenhanced font ',10'
plot 'attribution_halfnormal_ppo_Walker2d-v2.dat' using 1:2:4 with points pt 7 ps 0.8 lc rgb variable notitle, \
     'attribution_halfnormal_ppo_Walker2d-v2.dat' using 1:2:3 with labels right offset -0.6,0.3 font ',10' notitle, \
     89.567032277733077*x with lines dt 2 lc rgb 'black' title 'noise: SE × quantile', \
     178.5486156196888 with lines dt 3 lw 1.5 lc rgb '#d62728' title 'margin (CI half-width)'
