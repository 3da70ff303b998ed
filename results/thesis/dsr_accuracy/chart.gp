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
set label 99 "Pareto fronts per dataset; bars: min–max over the repeats" at screen 0.01,0.02 font ',9' noenhanced
set terminal pngcairo size 1000,640 noenhanced font 'DejaVu Sans,10'
set output 'chart.png'
set title "Render time (ms) against mean depth error (voxels), every field"."\n"."and view" noenhanced font ',13'
plot "chart.dat" index 0 using 1:2:3:4 with xerrorbars lc rgb '#332288' pt 7 title "DSR linear (eq. 4.14)", \
  "chart.dat" index 1 using 1:2:3:4 with xerrorbars lc rgb '#CC6677' pt 5 title "DSR exact (cubic root)", \
  "chart.dat" index 2 using 1:2:3:4 with xerrorbars lc rgb '#117733' pt 9 title "depth only (§4.3.2)", \
  "chart.dat" index 3 using 1:2:3:4 with xerrorbars lc rgb '#DDCC77' pt 11 title "Z-gradient central (§4.3.3)", \
  "chart.dat" index 4 using 1:2:3:4 with xerrorbars lc rgb '#88CCEE' pt 13 title "Z-gradient forward", \
  "chart.dat" index 5 using 1:2:3:4 with xerrorbars lc rgb '#882255' pt 15 title "Z-gradient backward", \
  "chart.dat" index 6 using 1:2:3:4 with xerrorbars lc rgb '#44AA99' pt 4 title "constant / face (§4.3.4)", \
  "chart.dat" index 7 using 1:2:3:4 with xerrorbars lc rgb '#999933' pt 6 title "contextual (§4.3.5)", \
  "chart.dat" index 8 using 1:2:3:4 with xerrorbars lc rgb '#AA4499' pt 8 title "grey-level 6 (eq. 4.11)", \
  "chart.dat" index 9 using 1:2:3:4 with xerrorbars lc rgb '#0072B2' pt 10 title "grey-level 26 (eq. 4.12)", \
  "chart.dat" index 10 using 1:2:3:4 with xerrorbars lc rgb '#E69F00' pt 12 title "adaptive grey-level (§4.3.6)", \
  "chart.dat" index 11 using 1:2 with steps lw 1.5 lc rgb '#444444' dt 2 notitle, \
  "chart.dat" index 12 using 1:2 with steps lw 1.5 lc rgb '#444444' dt 2 notitle, \
  "chart.dat" index 13 using 1:2 with steps lw 1.5 lc rgb '#444444' dt 2 notitle, \
  "chart.dat" index 14 using 1:2 with steps lw 1.5 lc rgb '#444444' dt 2 notitle, \
  NaN with lines lw 1.5 lc rgb '#444444' dt 2 title 'Pareto front (per group)'
set terminal svg size 1000,640 noenhanced font 'DejaVu Sans,10'
set output 'chart.svg'
set title "Render time (ms) against mean depth error (voxels), every field"."\n"."and view" noenhanced font ',13'
plot "chart.dat" index 0 using 1:2:3:4 with xerrorbars lc rgb '#332288' pt 7 title "DSR linear (eq. 4.14)", \
  "chart.dat" index 1 using 1:2:3:4 with xerrorbars lc rgb '#CC6677' pt 5 title "DSR exact (cubic root)", \
  "chart.dat" index 2 using 1:2:3:4 with xerrorbars lc rgb '#117733' pt 9 title "depth only (§4.3.2)", \
  "chart.dat" index 3 using 1:2:3:4 with xerrorbars lc rgb '#DDCC77' pt 11 title "Z-gradient central (§4.3.3)", \
  "chart.dat" index 4 using 1:2:3:4 with xerrorbars lc rgb '#88CCEE' pt 13 title "Z-gradient forward", \
  "chart.dat" index 5 using 1:2:3:4 with xerrorbars lc rgb '#882255' pt 15 title "Z-gradient backward", \
  "chart.dat" index 6 using 1:2:3:4 with xerrorbars lc rgb '#44AA99' pt 4 title "constant / face (§4.3.4)", \
  "chart.dat" index 7 using 1:2:3:4 with xerrorbars lc rgb '#999933' pt 6 title "contextual (§4.3.5)", \
  "chart.dat" index 8 using 1:2:3:4 with xerrorbars lc rgb '#AA4499' pt 8 title "grey-level 6 (eq. 4.11)", \
  "chart.dat" index 9 using 1:2:3:4 with xerrorbars lc rgb '#0072B2' pt 10 title "grey-level 26 (eq. 4.12)", \
  "chart.dat" index 10 using 1:2:3:4 with xerrorbars lc rgb '#E69F00' pt 12 title "adaptive grey-level (§4.3.6)", \
  "chart.dat" index 11 using 1:2 with steps lw 1.5 lc rgb '#444444' dt 2 notitle, \
  "chart.dat" index 12 using 1:2 with steps lw 1.5 lc rgb '#444444' dt 2 notitle, \
  "chart.dat" index 13 using 1:2 with steps lw 1.5 lc rgb '#444444' dt 2 notitle, \
  "chart.dat" index 14 using 1:2 with steps lw 1.5 lc rgb '#444444' dt 2 notitle, \
  NaN with lines lw 1.5 lc rgb '#444444' dt 2 title 'Pareto front (per group)'
