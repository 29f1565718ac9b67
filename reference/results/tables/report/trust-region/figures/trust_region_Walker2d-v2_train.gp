set terminal svg size 1700,460 dynamic enhanced font 'Helvetica,12' background rgb 'white'
set output 'trust_region_Walker2d-v2_train.svg'
set multiplot layout 1,4 title 'Walker2d-v2: trust-region diagnostics, train batch' noenhanced
set grid
set key top left noenhanced font ',9'
set xlabel 'iteration'
set autoscale xfix
set title 'mean reward'
set ylabel 'mean episode return'
plot 'trust_region_Walker2d-v2_train_reward.dat' index 0 using 1:2 with lines lw 0.8 lc rgb '#1f77b4' title 'PPO (10 agents)', \
     'trust_region_Walker2d-v2_train_reward.dat' index 1 using 1:2 with lines lw 0.8 lc rgb '#ff7f0e' title 'PPO-M (10 agents)', \
     'trust_region_Walker2d-v2_train_reward.dat' index 2 using 1:2 with lines lw 0.8 lc rgb '#d62728' title 'TRPO (10 agents)'
set title 'max ratio'
set ylabel 'max_i {/Symbol p}_{new}/{/Symbol p}_{old}'
set logscale y
plot 'trust_region_Walker2d-v2_train_diag.dat' index 0 using 1:2 with lines lw 0.8 lc rgb '#1f77b4' notitle, \
     'trust_region_Walker2d-v2_train_diag.dat' index 1 using 1:2 with lines lw 0.8 lc rgb '#ff7f0e' notitle, \
     'trust_region_Walker2d-v2_train_diag.dat' index 2 using 1:2 with lines lw 0.8 lc rgb '#d62728' notitle, \
     1.2 with lines dt 2 lc rgb 'black' lw 2 title '1+eps = 1.2'
unset logscale y
set title 'mean KL'
set ylabel 'mean_i KL(old||new)'
plot 'trust_region_Walker2d-v2_train_diag.dat' index 0 using 1:3 with lines lw 0.8 lc rgb '#1f77b4' notitle, \
     'trust_region_Walker2d-v2_train_diag.dat' index 1 using 1:3 with lines lw 0.8 lc rgb '#ff7f0e' notitle, \
     'trust_region_Walker2d-v2_train_diag.dat' index 2 using 1:3 with lines lw 0.8 lc rgb '#d62728' notitle, \
     0.04 with lines dt 3 lc rgb 'black' lw 1.5 title 'TRPO bound 0.04'
set title 'max KL vs mean KL'
set xlabel 'mean KL'
set ylabel 'max KL'
set logscale xy
plot 'trust_region_Walker2d-v2_train_diag.dat' index 0 using 3:4 with points pt 7 ps 0.35 lc rgb '#1f77b4' notitle, \
     'trust_region_Walker2d-v2_train_diag.dat' index 1 using 3:4 with points pt 7 ps 0.35 lc rgb '#ff7f0e' notitle, \
     'trust_region_Walker2d-v2_train_diag.dat' index 2 using 3:4 with points pt 7 ps 0.35 lc rgb '#d62728' notitle
unset logscale xy
unset multiplot
