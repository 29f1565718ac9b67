set terminal svg size 320,268 dynamic enhanced font 'Helvetica,11' background rgb 'white'
set output 'forest_table2_metrics.svg'
set multiplot
set grid xtics lc rgb '#dddddd'
set border 3
set tics nomirror
set ytics scale 0
set bars 0.6
set tics font ',10'
set lmargin at screen 0.370
set rmargin at screen 0.96
set tmargin at screen 0.7537
set bmargin at screen 0.1940
set yrange [-0.6:5.6]
set ytics ('AAI Walker2d-v2' 5, 'ACLI Walker2d-v2 *' 4, 'AAI Hopper-v2' 3, 'ACLI Hopper-v2' 2, 'AAI Humanoid-v2' 1, 'ACLI Humanoid-v2' 0)
set xrange [0:600]
set xtics 200
unset title
set xlabel 'max |contrast| (mean episode return)' noenhanced
set key at screen 0.5, screen 0.985075 center top vertical noenhanced samplen 1 font ',10'
plot 'forest_table2_metrics.dat' index 0 using 2:1:3:4 with xerrorbars pt 7 ps 0.7 lw 1.5 lc rgb '#1f77b4' title 'ours', \
     'forest_table2_metrics.dat' index 0 using 6:5:7:8 with xerrorbars pt 5 ps 0.6 lw 1.5 lc rgb '#d95f02' title 'paper', \
     keyentry title '* disjoint'
unset multiplot
