# speed vs accuracy: mc.extract_ms against several columns
set xlabel "surface production time (ms), log scale" noenhanced
set ylabel "root-mean-square vertex distance (voxels), log scale" noenhanced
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
set label 99 "Pareto fronts per dataset, dataset.dims; bars: min–max over the repeats" at screen 0.01,0.02 font ',9' noenhanced
set terminal pngcairo size 1000,640 noenhanced font 'DejaVu Sans,10'
set output 'chart.png'
set title "Extraction time against RMS vertex error (voxels), all fields and"."\n"."resolutions" noenhanced font ',13'
plot "chart.dat" index 0 using 1:2:3:4 with xerrorbars lc rgb '#332288' pt 7 title "marching cubes", \
  "chart.dat" index 1 using 1:2:3:4 with xerrorbars lc rgb '#CC6677' pt 5 title "MC facial average", \
  "chart.dat" index 2 using 1:2:3:4 with xerrorbars lc rgb '#117733' pt 9 title "MC asymptotic decider", \
  "chart.dat" index 3 using 1:2:3:4 with xerrorbars lc rgb '#DDCC77' pt 11 title "tetrahedra (5)", \
  "chart.dat" index 4 using 1:2:3:4 with xerrorbars lc rgb '#88CCEE' pt 13 title "tetrahedra (6)", \
  "chart.dat" index 5 using 1:2:3:4 with xerrorbars lc rgb '#882255' pt 15 title "MC33", \
  "chart.dat" index 6 using 1:2:3:4 with xerrorbars lc rgb '#44AA99' pt 4 title "iso.fast", \
  "chart.dat" index 7 using 1:2:3:4 with xerrorbars lc rgb '#999933' pt 6 title "iso.fast (MC33)", \
  "chart.dat" index 8 using 1:2 with steps lw 1.5 lc rgb '#444444' dt 2 notitle, \
  NaN with lines lw 1.5 lc rgb '#444444' dt 2 title 'Pareto front (per group)'
set terminal svg size 1000,640 noenhanced font 'DejaVu Sans,10'
set output 'chart.svg'
set title "Extraction time against RMS vertex error (voxels), all fields and"."\n"."resolutions" noenhanced font ',13'
plot "chart.dat" index 0 using 1:2:3:4 with xerrorbars lc rgb '#332288' pt 7 title "marching cubes", \
  "chart.dat" index 1 using 1:2:3:4 with xerrorbars lc rgb '#CC6677' pt 5 title "MC facial average", \
  "chart.dat" index 2 using 1:2:3:4 with xerrorbars lc rgb '#117733' pt 9 title "MC asymptotic decider", \
  "chart.dat" index 3 using 1:2:3:4 with xerrorbars lc rgb '#DDCC77' pt 11 title "tetrahedra (5)", \
  "chart.dat" index 4 using 1:2:3:4 with xerrorbars lc rgb '#88CCEE' pt 13 title "tetrahedra (6)", \
  "chart.dat" index 5 using 1:2:3:4 with xerrorbars lc rgb '#882255' pt 15 title "MC33", \
  "chart.dat" index 6 using 1:2:3:4 with xerrorbars lc rgb '#44AA99' pt 4 title "iso.fast", \
  "chart.dat" index 7 using 1:2:3:4 with xerrorbars lc rgb '#999933' pt 6 title "iso.fast (MC33)", \
  "chart.dat" index 8 using 1:2 with steps lw 1.5 lc rgb '#444444' dt 2 notitle, \
  NaN with lines lw 1.5 lc rgb '#444444' dt 2 title 'Pareto front (per group)'
