set terminal svg size 900,520 dynamic enhanced font 'Helvetica,12' background rgb 'white'
set output 'learning_Walker2d-v2.svg'
set title 'Walker2d-v2: mean over agents of the per-iteration mean return' noenhanced
set xlabel 'env steps'
set ylabel 'mean episode return'
set grid
set autoscale xfix
set key left top noenhanced
set style fill transparent solid 0.2 noborder
plot 'learning_Walker2d-v2.dat' index 0 using 1:3:4 with filledcurves fc rgb '#d62728' notitle, \
     'learning_Walker2d-v2.dat' index 0 using 1:2 with lines lc rgb '#d62728' lw 2 title 'TRPO (sigma_as_variance=false) (n=8)', \
     'learning_Walker2d-v2.dat' index 1 using 1:3:4 with filledcurves fc rgb '#d62728' notitle, \
     'learning_Walker2d-v2.dat' index 1 using 1:2 with lines lc rgb '#d62728' lw 2 title 'TRPO (sigma_as_variance=true) (n=8)'
