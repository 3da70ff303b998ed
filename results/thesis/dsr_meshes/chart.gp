# speed vs accuracy: dsr.render_ms against several columns
set xlabel "ray casting and shading (ms), log scale" noenhanced
set ylabel "mean |depth - true depth| (voxels), log scale" noenhanced
set logscale x
set logscale y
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
set title "Render time against mean hit-distance error (voxels) on voxelised"."\n"."meshes" noenhanced font ',13'
plot "chart.dat" index 0 using 1:2 with points lc rgb '#332288' pt 7 title "DSR, eq. 4.14", \
  "chart.dat" index 1 using 1:2 with points lc rgb '#CC6677' pt 5 title "DSR, exact root", \
  "chart.dat" index 2 using 1:2 with points lc rgb '#117733' pt 9 title "grey-level gradient, 26 neighbours", \
  "chart.dat" index 3 using 1:2 with steps lw 1.5 lc rgb '#444444' dt 2 notitle, \
  "chart.dat" index 4 using 1:2 with steps lw 1.5 lc rgb '#444444' dt 2 notitle, \
  "chart.dat" index 5 using 1:2 with steps lw 1.5 lc rgb '#444444' dt 2 notitle, \
  "chart.dat" index 6 using 1:2 with steps lw 1.5 lc rgb '#444444' dt 2 notitle, \
  NaN with lines lw 1.5 lc rgb '#444444' dt 2 title 'Pareto front (per group)'
set terminal svg size 1000,640 noenhanced font 'DejaVu Sans,10'
set output 'chart.svg'
set title "Render time against mean hit-distance error (voxels) on voxelised"."\n"."meshes" noenhanced font ',13'
plot "chart.dat" index 0 using 1:2 with points lc rgb '#332288' pt 7 title "DSR, eq. 4.14", \
  "chart.dat" index 1 using 1:2 with points lc rgb '#CC6677' pt 5 title "DSR, exact root", \
  "chart.dat" index 2 using 1:2 with points lc rgb '#117733' pt 9 title "grey-level gradient, 26 neighbours", \
  "chart.dat" index 3 using 1:2 with steps lw 1.5 lc rgb '#444444' dt 2 notitle, \
  "chart.dat" index 4 using 1:2 with steps lw 1.5 lc rgb '#444444' dt 2 notitle, \
  "chart.dat" index 5 using 1:2 with steps lw 1.5 lc rgb '#444444' dt 2 notitle, \
  "chart.dat" index 6 using 1:2 with steps lw 1.5 lc rgb '#444444' dt 2 notitle, \
  NaN with lines lw 1.5 lc rgb '#444444' dt 2 title 'Pareto front (per group)'
