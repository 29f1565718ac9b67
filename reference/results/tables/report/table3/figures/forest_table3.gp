set terminal svg size 320,466 dynamic enhanced font 'Helvetica,11' background rgb 'white'
set output 'forest_table3.svg'
set multiplot
set grid xtics lc rgb '#dddddd'
set border 3
set tics nomirror
set ytics scale 0
set bars 0.6
set tics font ',10'
set lmargin at screen 0.225
set rmargin at screen 0.96
set tmargin at screen 0.8102
set bmargin at screen 0.6524
set yrange [-0.6:2.6]
set ytics ('PPO' 2, 'PPO-M' 1, 'PPO-NoClip' 0)
set xrange [2500:3500]
set xtics 500
set title 'Walker2d-v2' noenhanced offset 0,-0.6 font ',10'
set xlabel '' noenhanced
set key at screen 0.5, screen 0.991416 center top vertical noenhanced samplen 1 font ',10'
plot 'forest_table3.dat' index 0 using 2:1:3:4 with xerrorbars pt 7 ps 0.7 lw 1.5 lc rgb '#1f77b4' title 'ours (n=34-80)', \
     'forest_table3.dat' index 0 using 6:5:7:8 with xerrorbars pt 5 ps 0.6 lw 1.5 lc rgb '#d95f02' title 'paper'
set tmargin at screen 0.5398
set bmargin at screen 0.3820
set yrange [-0.6:2.6]
set ytics ('PPO' 2, 'PPO-M' 1, 'PPO-NoClip' 0)
set xrange [2000:2800]
set xtics 200
set title 'Hopper-v2' noenhanced offset 0,-0.6 font ',10'
set xlabel '' noenhanced
unset key
plot 'forest_table3.dat' index 1 using 2:1:3:4 with xerrorbars pt 7 ps 0.7 lw 1.5 lc rgb '#1f77b4' title 'ours (n=34-80)', \
     'forest_table3.dat' index 1 using 6:5:7:8 with xerrorbars pt 5 ps 0.6 lw 1.5 lc rgb '#d95f02' title 'paper'
set tmargin at screen 0.2694
set bmargin at screen 0.1116
set yrange [-0.6:2.6]
set ytics ('PPO' 2, 'PPO-M' 1, 'PPO-NoClip' 0)
set xrange [600:1000]
set xtics 100
set title 'Humanoid-v2' noenhanced offset 0,-0.6 font ',10'
set xlabel 'final5 score (mean episode return)' noenhanced
unset key
plot 'forest_table3.dat' index 2 using 2:1:3:4 with xerrorbars pt 7 ps 0.7 lw 1.5 lc rgb '#1f77b4' title 'ours (n=34-80)', \
     'forest_table3.dat' index 2 using 6:5:7:8 with xerrorbars pt 5 ps 0.6 lw 1.5 lc rgb '#d95f02' title 'paper'
unset multiplot
