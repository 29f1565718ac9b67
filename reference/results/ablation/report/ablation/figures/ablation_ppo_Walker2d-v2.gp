set terminal svg size 672,255 dynamic enhanced font 'Helvetica,12' background rgb 'white'
set encoding utf8
set output 'ablation_ppo_Walker2d-v2.svg'
set multiplot title 'PPO on Walker2d-v2: best policy_lr per combination' noenhanced font ',12'
set style fill transparent solid 0.5 noborder
set boxwidth 210.256
set grid ytics lc rgb '#dddddd'
set border 3
set tics nomirror
set tics font ',10'
set key top left Left reverse noenhanced samplen 1 font ',10' spacing 1.1
set yrange [0:19]
set xtics ('0' 0, '2k' 2000, '4k' 4000, '6k' 6000)
set xrange [0:6000]
set xlabel 'max score (episode return)' noenhanced offset 0,0.7 font ',10'
set label 99 'agents' at screen 0.018, screen 0.5 center rotate by 90 font ',11'
set lmargin at screen 0.0923
set rmargin at screen 0.2775
set tmargin at screen 0.7333
set bmargin at screen 0.1647
set title 'Value clipping' noenhanced offset 0,-0.4 font ',11'
plot 'ablation_ppo_Walker2d-v2.dat' index 0 using 1:2 with boxes lc rgb '#1f77b4' title 'on (n=40)', \
     'ablation_ppo_Walker2d-v2.dat' index 1 using 1:2 with boxes lc rgb '#ff7f0e' title 'off (n=40)'
unset label 99
set lmargin at screen 0.3281
set rmargin at screen 0.5134
set tmargin at screen 0.7333
set bmargin at screen 0.1647
set title 'Reward scaling' noenhanced offset 0,-0.4 font ',11'
plot 'ablation_ppo_Walker2d-v2.dat' index 2 using 1:2 with boxes lc rgb '#1f77b4' title 'on (n=40)', \
     'ablation_ppo_Walker2d-v2.dat' index 3 using 1:2 with boxes lc rgb '#ff7f0e' title 'off (n=40)'
set lmargin at screen 0.5640
set rmargin at screen 0.7493
set tmargin at screen 0.7333
set bmargin at screen 0.1647
set title 'Orthogonal initialization' noenhanced offset 0,-0.4 font ',11'
plot 'ablation_ppo_Walker2d-v2.dat' index 4 using 1:2 with boxes lc rgb '#1f77b4' title 'on (n=40)', \
     'ablation_ppo_Walker2d-v2.dat' index 5 using 1:2 with boxes lc rgb '#ff7f0e' title 'off (n=40)'
set lmargin at screen 0.7999
set rmargin at screen 0.9851
set tmargin at screen 0.7333
set bmargin at screen 0.1647
set title 'Learning-rate annealing' noenhanced offset 0,-0.4 font ',11'
plot 'ablation_ppo_Walker2d-v2.dat' index 6 using 1:2 with boxes lc rgb '#1f77b4' title 'on (n=40)', \
     'ablation_ppo_Walker2d-v2.dat' index 7 using 1:2 with boxes lc rgb '#ff7f0e' title 'off (n=40)'
unset multiplot
