set terminal svg size 672,490 dynamic enhanced font 'Helvetica,12' background rgb 'white'
set encoding utf8
set output 'attribution_pareto_ppo_Hopper-v2.svg'
set title 'PPO on Hopper-v2: the 20 largest effects' noenhanced
set xlabel '|effect| (final5 score, episode return)' noenhanced
set grid xtics lc rgb '#dddddd'
set border 3
set tics nomirror
set ytics scale 0 font ',10' noenhanced
set key bottom right noenhanced font ',11'
set style fill solid 0.85 noborder
set style textbox opaque noborder margins 1,1
set lmargin at screen 0.5
set rmargin at screen 0.97
set yrange [20.6:0.4]
set xrange [0:*]
set offsets 0, graph 0.1, 0, 0
set arrow 1 from first 152.45018467543247, graph 0 to first 152.45018467543247, graph 1 nohead dt 2 lw 1.5 lc rgb 'black'
set arrow 2 from first 264.06882349628, graph 0 to first 264.06882349628, graph 1 nohead dt 3 lw 1.5 lc rgb 'black'
plot 'attribution_pareto_ppo_Hopper-v2.dat' using ($2/2):1:(0):2:($1-0.4):($1+0.4):4:ytic(3) with boxxyerror lc rgb variable notitle, \
     'attribution_pareto_ppo_Hopper-v2.dat' using 2:1:5 with labels left offset 0.4,0 boxed font ',10' notitle, \
     'attribution_pareto_ppo_Hopper-v2.dat' using (264.06882349628):1 with points ps 0 notitle, \
     keyentry with lines dt 2 lc rgb 'black' lw 1.5 title 'margin (CI half-width)', \
     keyentry with lines dt 3 lc rgb 'black' lw 1.5 title 'simultaneous margin'
