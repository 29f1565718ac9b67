set terminal svg size 900,520 dynamic enhanced font 'Helvetica,12' background rgb 'white'
set output 'learning_Hopper-v2.svg'
set title 'Hopper-v2: mean over agents of the per-iteration mean return' noenhanced
set xlabel 'env steps'
set ylabel 'mean episode return'
set grid
set autoscale xfix
set key left top noenhanced
set style fill transparent solid 0.2 noborder
plot 'learning_Hopper-v2.dat' index 0 using 1:3:4 with filledcurves fc rgb '#1f77b4' notitle, \
     'learning_Hopper-v2.dat' index 0 using 1:2 with lines lc rgb '#1f77b4' lw 2 title 'PPO (n=10)', \
     'learning_Hopper-v2.dat' index 1 using 1:3:4 with filledcurves fc rgb '#ff7f0e' notitle, \
     'learning_Hopper-v2.dat' index 1 using 1:2 with lines lc rgb '#ff7f0e' lw 2 title 'PPO-M (n=10)', \
     'learning_Hopper-v2.dat' index 2 using 1:3:4 with filledcurves fc rgb '#d62728' notitle, \
     'learning_Hopper-v2.dat' index 2 using 1:2 with lines lc rgb '#d62728' lw 2 title 'TRPO (n=10)'
