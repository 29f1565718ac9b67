set terminal svg size 320,538 dynamic enhanced font 'Helvetica,11' background rgb 'white'
set output 'forest_table2.svg'
set multiplot
set grid xtics lc rgb '#dddddd'
set border 3
set tics nomirror
set ytics scale 0
set bars 0.6
set tics font ',10'
set lmargin at screen 0.200
set rmargin at screen 0.96
set tmargin at screen 0.8357
set bmargin at screen 0.6543
set yrange [-0.6:3.6]
set ytics ('PPO' 3, 'PPO-M' 2, 'TRPO *' 1, 'TRPO+' 0)
set xrange [2500:3500]
set xtics 500
set title 'Walker2d-v2' noenhanced offset 0,-0.6 font ',10'
set xlabel '' noenhanced
set key at screen 0.5, screen 0.992565 center top vertical noenhanced samplen 1 font ',10'
plot 'forest_table2.dat' index 0 using 2:1:3:4 with xerrorbars pt 7 ps 0.7 lw 1.5 lc rgb '#1f77b4' title 'ours (n=48-80)', \
     'forest_table2.dat' index 0 using 6:5:7:8 with xerrorbars pt 5 ps 0.6 lw 1.5 lc rgb '#d95f02' title 'paper', \
     keyentry title '* disjoint'
set tmargin at screen 0.5569
set bmargin at screen 0.3755
set yrange [-0.6:3.6]
set ytics ('PPO' 3, 'PPO-M' 2, 'TRPO' 1, 'TRPO+' 0)
set xrange [1800:2800]
set xtics 200
set title 'Hopper-v2' noenhanced offset 0,-0.6 font ',10'
set xlabel '' noenhanced
unset key
plot 'forest_table2.dat' index 1 using 2:1:3:4 with xerrorbars pt 7 ps 0.7 lw 1.5 lc rgb '#1f77b4' title 'ours (n=48-80)', \
     'forest_table2.dat' index 1 using 6:5:7:8 with xerrorbars pt 5 ps 0.6 lw 1.5 lc rgb '#d95f02' title 'paper'
set tmargin at screen 0.2781
set bmargin at screen 0.0967
set yrange [-0.6:3.6]
set ytics ('PPO' 3, 'PPO-M' 2, 'TRPO' 1, 'TRPO+' 0)
set xrange [400:1200]
set xtics 200
set title 'Humanoid-v2' noenhanced offset 0,-0.6 font ',10'
set xlabel 'final5 score (mean episode return)' noenhanced
unset key
plot 'forest_table2.dat' index 2 using 2:1:3:4 with xerrorbars pt 7 ps 0.7 lw 1.5 lc rgb '#1f77b4' title 'ours (n=48-80)', \
     'forest_table2.dat' index 2 using 6:5:7:8 with xerrorbars pt 5 ps 0.6 lw 1.5 lc rgb '#d95f02' title 'paper'
unset multiplot
