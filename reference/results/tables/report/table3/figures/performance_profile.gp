set terminal svg size 672,440 dynamic enhanced font 'Helvetica,12' background rgb 'white'
set output 'performance_profile.svg'
set title 'Performance profiles over 3 tasks' noenhanced
set encoding utf8
set xlabel 'normalised score τ'
set ylabel 'fraction of agents with score > τ'
set grid
set yrange [0:1]
set autoscale xfix
set key right top noenhanced
set style fill transparent solid 0.2 noborder
plot 'performance_profile.dat' index 0 using 1:3:4 with filledcurves fc rgb '#1f77b4' notitle, \
     'performance_profile.dat' index 0 using 1:2 with steps lc rgb '#1f77b4' lw 2 title 'PPO (208 agents)', \
     'performance_profile.dat' index 1 using 1:3:4 with filledcurves fc rgb '#ff7f0e' notitle, \
     'performance_profile.dat' index 1 using 1:2 with steps lc rgb '#ff7f0e' lw 2 title 'PPO-M (208 agents)', \
     'performance_profile.dat' index 2 using 1:3:4 with filledcurves fc rgb '#2ca02c' notitle, \
     'performance_profile.dat' index 2 using 1:2 with steps lc rgb '#2ca02c' lw 2 title 'PPO-NoClip (194 agents)'
