# speed vs accuracy: mc.extract_ms against err.rms_world per dataset
set xlabel "mc: surface production time (ms), log scale" noenhanced
set ylabel "err: RMS distance (world units), log scale" noenhanced
set logscale x
set logscale y
set format x "%g"
set format y "%g"
set grid lc rgb '#dddddd'
set border lc rgb '#555555'
set key outside right top noenhanced box lc rgb '#cccccc' title "dataset"
set errorbars small
set pointsize 1.3
set yrange [0.0002698955492694218:*]
set bmargin 6
set label 99 "1 point(s) with y <= 0 drawn at the bottom (log axis), ringed; Pareto fronts per dataset; bars: min–max over the repeats" at screen 0.01,0.02 font ',9' noenhanced
set terminal pngcairo size 1000,640 noenhanced font 'DejaVu Sans,10'
set output 'chart.png'
set title "Marching cubes on analytic fields: time vs surface error" noenhanced font ',13'
plot "chart.dat" index 0 using 1:2:3:4 with xerrorbars lc rgb '#332288' pt 7 title "sphere", \
  "chart.dat" index 1 using 1:2:3:4 with xerrorbars lc rgb '#CC6677' pt 5 title "torus", \
  "chart.dat" index 2 using 1:2:3:4 with xerrorbars lc rgb '#117733' pt 9 title "cube", \
  "chart.dat" index 3 using 1:2:3:4 with xerrorbars lc rgb '#DDCC77' pt 11 title "hydrogen", \
  "chart.dat" index 4 using 1:2:3:4 with xerrorbars lc rgb '#88CCEE' pt 13 title "blobs", \
  "chart.dat" index 5 using 1:2 with points pt 6 ps 2.6 lc rgb '#555555' title 'value <= 0 (log axis)', \
  "chart.dat" index 6 using 1:2 with steps lw 1.5 lc rgb '#332288' dt 2 notitle, \
  "chart.dat" index 7 using 1:2 with steps lw 1.5 lc rgb '#CC6677' dt 2 notitle, \
  "chart.dat" index 8 using 1:2 with steps lw 1.5 lc rgb '#DDCC77' dt 2 notitle, \
  "chart.dat" index 9 using 1:2 with steps lw 1.5 lc rgb '#88CCEE' dt 2 notitle, \
  NaN with lines lw 1.5 lc rgb '#444444' dt 2 title 'Pareto front (per group)'
set terminal svg size 1000,640 noenhanced font 'DejaVu Sans,10'
set output 'chart.svg'
set title "Marching cubes on analytic fields: time vs surface error" noenhanced font ',13'
plot "chart.dat" index 0 using 1:2:3:4 with xerrorbars lc rgb '#332288' pt 7 title "sphere", \
  "chart.dat" index 1 using 1:2:3:4 with xerrorbars lc rgb '#CC6677' pt 5 title "torus", \
  "chart.dat" index 2 using 1:2:3:4 with xerrorbars lc rgb '#117733' pt 9 title "cube", \
  "chart.dat" index 3 using 1:2:3:4 with xerrorbars lc rgb '#DDCC77' pt 11 title "hydrogen", \
  "chart.dat" index 4 using 1:2:3:4 with xerrorbars lc rgb '#88CCEE' pt 13 title "blobs", \
  "chart.dat" index 5 using 1:2 with points pt 6 ps 2.6 lc rgb '#555555' title 'value <= 0 (log axis)', \
  "chart.dat" index 6 using 1:2 with steps lw 1.5 lc rgb '#332288' dt 2 notitle, \
  "chart.dat" index 7 using 1:2 with steps lw 1.5 lc rgb '#CC6677' dt 2 notitle, \
  "chart.dat" index 8 using 1:2 with steps lw 1.5 lc rgb '#DDCC77' dt 2 notitle, \
  "chart.dat" index 9 using 1:2 with steps lw 1.5 lc rgb '#88CCEE' dt 2 notitle, \
  NaN with lines lw 1.5 lc rgb '#444444' dt 2 title 'Pareto front (per group)'
