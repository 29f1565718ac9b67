set terminal svg size 672,560 dynamic enhanced font 'Helvetica,12' background rgb 'white'
set encoding utf8
set output 'trust_region_Humanoid-v2_heldout.svg'
set multiplot title 'Humanoid-v2, heldout batch' noenhanced font ',13'
set grid lc rgb '#dddddd'
set tics font ',11'
set border 3
set tics nomirror
unset key
set xlabel 'iteration' offset 0,0.6
set autoscale xfix
set xtics 100
set lmargin at screen 0.11
set rmargin at screen 0.47
set tmargin at screen 0.825
set bmargin at screen 0.525
set title 'mean reward' offset 0,-0.6
set ylabel 'mean episode return' offset 1,0
plot 'trust_region_Humanoid-v2_heldout.dat' index 3 using 1:2 with lines lw 0.8 lc rgb '#911f77b4' notitle, \
     'trust_region_Humanoid-v2_heldout.dat' index 5 using 1:2 with lines lw 0.8 lc rgb '#911f77b4' notitle, \
     'trust_region_Humanoid-v2_heldout.dat' index 7 using 1:2 with lines lw 0.8 lc rgb '#911f77b4' notitle, \
     'trust_region_Humanoid-v2_heldout.dat' index 12 using 1:2 with lines lw 0.8 lc rgb '#91ff7f0e' notitle, \
     'trust_region_Humanoid-v2_heldout.dat' index 14 using 1:2 with lines lw 0.8 lc rgb '#91ff7f0e' notitle, \
     'trust_region_Humanoid-v2_heldout.dat' index 16 using 1:2 with lines lw 0.8 lc rgb '#91ff7f0e' notitle, \
     'trust_region_Humanoid-v2_heldout.dat' index 21 using 1:2 with lines lw 0.8 lc rgb '#912ca02c' notitle, \
     'trust_region_Humanoid-v2_heldout.dat' index 23 using 1:2 with lines lw 0.8 lc rgb '#912ca02c' notitle, \
     'trust_region_Humanoid-v2_heldout.dat' index 25 using 1:2 with lines lw 0.8 lc rgb '#912ca02c' notitle, \
     'trust_region_Humanoid-v2_heldout.dat' index 0 using 1:3:4 with filledcurves fc rgb '#1f77b4' fs transparent solid 0.22 noborder notitle, \
     'trust_region_Humanoid-v2_heldout.dat' index 0 using 1:2 with lines lw 2 lc rgb '#1f77b4' notitle, \
     'trust_region_Humanoid-v2_heldout.dat' index 9 using 1:3:4 with filledcurves fc rgb '#ff7f0e' fs transparent solid 0.22 noborder notitle, \
     'trust_region_Humanoid-v2_heldout.dat' index 9 using 1:2 with lines lw 2 lc rgb '#ff7f0e' notitle, \
     'trust_region_Humanoid-v2_heldout.dat' index 18 using 1:3:4 with filledcurves fc rgb '#2ca02c' fs transparent solid 0.22 noborder notitle, \
     'trust_region_Humanoid-v2_heldout.dat' index 18 using 1:2 with lines lw 2 lc rgb '#2ca02c' notitle
set lmargin at screen 0.62
set rmargin at screen 0.96
set tmargin at screen 0.825
set bmargin at screen 0.525
set title 'max ratio' offset 0,-0.6
set ylabel 'max_i π_{new}/π_{old}' offset 1,0
set logscale y
set format y '%g'
plot 'trust_region_Humanoid-v2_heldout.dat' index 4 using 1:2 with lines lw 0.8 lc rgb '#691f77b4' notitle, \
     'trust_region_Humanoid-v2_heldout.dat' index 6 using 1:2 with lines lw 0.8 lc rgb '#691f77b4' notitle, \
     'trust_region_Humanoid-v2_heldout.dat' index 8 using 1:2 with lines lw 0.8 lc rgb '#691f77b4' notitle, \
     'trust_region_Humanoid-v2_heldout.dat' index 13 using 1:2 with lines lw 0.8 lc rgb '#69ff7f0e' notitle, \
     'trust_region_Humanoid-v2_heldout.dat' index 15 using 1:2 with lines lw 0.8 lc rgb '#69ff7f0e' notitle, \
     'trust_region_Humanoid-v2_heldout.dat' index 17 using 1:2 with lines lw 0.8 lc rgb '#69ff7f0e' notitle, \
     'trust_region_Humanoid-v2_heldout.dat' index 22 using 1:2 with lines lw 0.8 lc rgb '#692ca02c' notitle, \
     'trust_region_Humanoid-v2_heldout.dat' index 24 using 1:2 with lines lw 0.8 lc rgb '#692ca02c' notitle, \
     'trust_region_Humanoid-v2_heldout.dat' index 26 using 1:2 with lines lw 0.8 lc rgb '#692ca02c' notitle, \
     'trust_region_Humanoid-v2_heldout.dat' index 1 using 1:3:4 with filledcurves fc rgb '#1f77b4' fs transparent solid 0.22 noborder notitle, \
     'trust_region_Humanoid-v2_heldout.dat' index 1 using 1:2 with lines lw 2 lc rgb '#1f77b4' notitle, \
     'trust_region_Humanoid-v2_heldout.dat' index 10 using 1:3:4 with filledcurves fc rgb '#ff7f0e' fs transparent solid 0.22 noborder notitle, \
     'trust_region_Humanoid-v2_heldout.dat' index 10 using 1:2 with lines lw 2 lc rgb '#ff7f0e' notitle, \
     'trust_region_Humanoid-v2_heldout.dat' index 19 using 1:3:4 with filledcurves fc rgb '#2ca02c' fs transparent solid 0.22 noborder notitle, \
     'trust_region_Humanoid-v2_heldout.dat' index 19 using 1:2 with lines lw 2 lc rgb '#2ca02c' notitle, \
     1.2 with lines dt 2 lw 1.5 lc rgb 'black' notitle
unset logscale y
set format y '% h'
set lmargin at screen 0.11
set rmargin at screen 0.47
set tmargin at screen 0.4
set bmargin at screen 0.1
set title 'mean KL' offset 0,-0.6
set ylabel 'mean_i KL(old‖new)' offset 1,0
set yrange [0:0.436592]
plot 'trust_region_Humanoid-v2_heldout.dat' index 4 using 1:3 with lines lw 0.8 lc rgb '#691f77b4' notitle, \
     'trust_region_Humanoid-v2_heldout.dat' index 6 using 1:3 with lines lw 0.8 lc rgb '#691f77b4' notitle, \
     'trust_region_Humanoid-v2_heldout.dat' index 8 using 1:3 with lines lw 0.8 lc rgb '#691f77b4' notitle, \
     'trust_region_Humanoid-v2_heldout.dat' index 13 using 1:3 with lines lw 0.8 lc rgb '#69ff7f0e' notitle, \
     'trust_region_Humanoid-v2_heldout.dat' index 15 using 1:3 with lines lw 0.8 lc rgb '#69ff7f0e' notitle, \
     'trust_region_Humanoid-v2_heldout.dat' index 17 using 1:3 with lines lw 0.8 lc rgb '#69ff7f0e' notitle, \
     'trust_region_Humanoid-v2_heldout.dat' index 22 using 1:3 with lines lw 0.8 lc rgb '#692ca02c' notitle, \
     'trust_region_Humanoid-v2_heldout.dat' index 24 using 1:3 with lines lw 0.8 lc rgb '#692ca02c' notitle, \
     'trust_region_Humanoid-v2_heldout.dat' index 26 using 1:3 with lines lw 0.8 lc rgb '#692ca02c' notitle, \
     'trust_region_Humanoid-v2_heldout.dat' index 1 using 1:6:7 with filledcurves fc rgb '#1f77b4' fs transparent solid 0.22 noborder notitle, \
     'trust_region_Humanoid-v2_heldout.dat' index 1 using 1:5 with lines lw 2 lc rgb '#1f77b4' notitle, \
     'trust_region_Humanoid-v2_heldout.dat' index 10 using 1:6:7 with filledcurves fc rgb '#ff7f0e' fs transparent solid 0.22 noborder notitle, \
     'trust_region_Humanoid-v2_heldout.dat' index 10 using 1:5 with lines lw 2 lc rgb '#ff7f0e' notitle, \
     'trust_region_Humanoid-v2_heldout.dat' index 19 using 1:6:7 with filledcurves fc rgb '#2ca02c' fs transparent solid 0.22 noborder notitle, \
     'trust_region_Humanoid-v2_heldout.dat' index 19 using 1:5 with lines lw 2 lc rgb '#2ca02c' notitle
set yrange [*:*]
set lmargin at screen 0.62
set rmargin at screen 0.96
set tmargin at screen 0.4
set bmargin at screen 0.1
set title 'max KL vs mean KL' offset 0,-0.6
set xlabel 'mean KL' offset 0,0.6
set ylabel 'max KL' offset 1,0
set logscale xy
set format xy '%g'
set autoscale x
set xtics autofreq
plot 'trust_region_Humanoid-v2_heldout.dat' index 2 using 1:2 with points pt 7 ps 0.3 lc rgb '#911f77b4' notitle, \
     'trust_region_Humanoid-v2_heldout.dat' index 11 using 1:2 with points pt 7 ps 0.3 lc rgb '#91ff7f0e' notitle, \
     'trust_region_Humanoid-v2_heldout.dat' index 20 using 1:2 with points pt 7 ps 0.3 lc rgb '#912ca02c' notitle
unset arrow 1
unset title
unset xlabel
unset ylabel
unset logscale xy
unset border
unset tics
unset grid
set xrange [0:1]
set yrange [0:1]
set lmargin at screen 0.02
set rmargin at screen 0.98
set key center center horizontal maxrows 1 noenhanced samplen 2.5 font ',11' width 1
set tmargin at screen 0.955
set bmargin at screen 0.915
plot NaN notitle, \
     keyentry with lines lw 2 lc rgb '#1f77b4' title 'PPO (n=48)', \
     keyentry with lines lw 2 lc rgb '#ff7f0e' title 'PPO-M (n=48)', \
     keyentry with lines lw 2 lc rgb '#2ca02c' title 'PPO-NoClip (n=34)'
set tmargin at screen 0.915
set bmargin at screen 0.875
plot NaN notitle, \
     keyentry with lines dt 2 lw 1.5 lc rgb 'black' title 'PPO clip 1+ε = 1.2'
unset multiplot
