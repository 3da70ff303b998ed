# speed vs accuracy: dense.time_ms against several columns
set xlabel "stage time (ms), log scale" noenhanced
set ylabel "largest |distance − exact| over the checked voxels" noenhanced
set logscale x
set format x "%g"
set format y "%g"
set grid lc rgb '#dddddd'
set border lc rgb '#555555'
set key outside right top noenhanced box lc rgb '#cccccc'
set errorbars small
set pointsize 1.3
set bmargin 6
set label 99 "Pareto fronts per dataset" at screen 0.01,0.02 font ',9' noenhanced
set terminal pngcairo size 1000,640 noenhanced font 'DejaVu Sans,10'
set output 'chart.png'
set title "bunny.ply 128^3-512^3: voxelisation time against the largest band"."\n"."distance error (voxels)" noenhanced font ',13'
plot "chart.dat" index 0 using 1:2 with points lc rgb '#332288' pt 7 title "dense", \
  "chart.dat" index 1 using 1:2 with points lc rgb '#CC6677' pt 5 title "sparse", \
  "chart.dat" index 2 using 1:2 with steps lw 1.5 lc rgb '#444444' dt 2 notitle, \
  NaN with lines lw 1.5 lc rgb '#444444' dt 2 title 'Pareto front (per group)'
set terminal svg size 1000,640 noenhanced font 'DejaVu Sans,10'
set output 'chart.svg'
set title "bunny.ply 128^3-512^3: voxelisation time against the largest band"."\n"."distance error (voxels)" noenhanced font ',13'
plot "chart.dat" index 0 using 1:2 with points lc rgb '#332288' pt 7 title "dense", \
  "chart.dat" index 1 using 1:2 with points lc rgb '#CC6677' pt 5 title "sparse", \
  "chart.dat" index 2 using 1:2 with steps lw 1.5 lc rgb '#444444' dt 2 notitle, \
  NaN with lines lw 1.5 lc rgb '#444444' dt 2 title 'Pareto front (per group)'
