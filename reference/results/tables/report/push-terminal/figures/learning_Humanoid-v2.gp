set terminal svg size 640,420 dynamic enhanced font 'Helvetica,12' background rgb 'white'
set output 'learning_Humanoid-v2.svg'
set title 'Humanoid-v2: mean over agents of the per-iteration mean return' noenhanced
set xlabel 'env steps'
set ylabel 'mean episode return'
set grid
set xtics ('0' 0, '0.2M' 0.2, '0.4M' 0.4, '0.6M' 0.6, '0.8M' 0.8, '1M' 1)
set xrange [0:1]
set key left top noenhanced font ',11'
set style fill transparent solid 0.2 noborder
plot 'learning_Humanoid-v2.dat' index 0 using ($1/1e+06):3:4 with filledcurves fc rgb '#1f77b4' notitle, \
     'learning_Humanoid-v2.dat' index 0 using ($1/1e+06):2 with lines lc rgb '#1f77b4' lw 2 title 'PPO (push_terminal_observation=true) (n=48)', \
     'learning_Humanoid-v2.dat' index 1 using ($1/1e+06):3:4 with filledcurves fc rgb '#1f77b4' notitle, \
     'learning_Humanoid-v2.dat' index 1 using ($1/1e+06):2 with lines lc rgb '#1f77b4' lw 2 title 'PPO (push_terminal_observation=false) (n=16)', \
     'learning_Humanoid-v2.dat' index 2 using ($1/1e+06):3:4 with filledcurves fc rgb '#ff7f0e' notitle, \
     'learning_Humanoid-v2.dat' index 2 using ($1/1e+06):2 with lines lc rgb '#ff7f0e' lw 2 title 'PPO-M (push_terminal_observation=true) (n=48)', \
     'learning_Humanoid-v2.dat' index 3 using ($1/1e+06):3:4 with filledcurves fc rgb '#ff7f0e' notitle, \
     'learning_Humanoid-v2.dat' index 3 using ($1/1e+06):2 with lines lc rgb '#ff7f0e' lw 2 title 'PPO-M (push_terminal_observation=false) (n=16)', \
     'learning_Humanoid-v2.dat' index 4 using ($1/1e+06):3:4 with filledcurves fc rgb '#d62728' notitle, \
     'learning_Humanoid-v2.dat' index 4 using ($1/1e+06):2 with lines lc rgb '#d62728' lw 2 title 'TRPO (push_terminal_observation=true) (n=48)', \
     'learning_Humanoid-v2.dat' index 5 using ($1/1e+06):3:4 with filledcurves fc rgb '#d62728' notitle, \
     'learning_Humanoid-v2.dat' index 5 using ($1/1e+06):2 with lines lc rgb '#d62728' lw 2 title 'TRPO (push_terminal_observation=false) (n=16)', \
     'learning_Humanoid-v2.dat' index 6 using ($1/1e+06):3:4 with filledcurves fc rgb '#9467bd' notitle, \
     'learning_Humanoid-v2.dat' index 6 using ($1/1e+06):2 with lines lc rgb '#9467bd' lw 2 title 'TRPO+ (push_terminal_observation=true) (n=48)', \
     'learning_Humanoid-v2.dat' index 7 using ($1/1e+06):3:4 with filledcurves fc rgb '#9467bd' notitle, \
     'learning_Humanoid-v2.dat' index 7 using ($1/1e+06):2 with lines lc rgb '#9467bd' lw 2 title 'TRPO+ (push_terminal_observation=false) (n=16)', \
     'learning_Humanoid-v2.dat' index 8 using ($1/1e+06):3:4 with filledcurves fc rgb '#2ca02c' notitle, \
     'learning_Humanoid-v2.dat' index 8 using ($1/1e+06):2 with lines lc rgb '#2ca02c' lw 2 title 'PPO-NoClip (push_terminal_observation=true) (n=34)', \
     'learning_Humanoid-v2.dat' index 9 using ($1/1e+06):3:4 with filledcurves fc rgb '#2ca02c' notitle, \
     'learning_Humanoid-v2.dat' index 9 using ($1/1e+06):2 with lines lc rgb '#2ca02c' lw 2 title 'PPO-NoClip (push_terminal_observation=false) (n=16)'
