# speed vs accuracy: vr.render_ms against vr.rmse per vr.sampling
set xlabel "vr: ray casting (ms), log scale" noenhanced
set ylabel "vr: RMS error against the reference render" noenhanced
set logscale x
set format x "%g"
set format y "%g"
set grid lc rgb '#dddddd'
set border lc rgb '#555555'
set key outside right top noenhanced box lc rgb '#cccccc' title "vr.sampling"
set errorbars small
set pointsize 1.3
set bmargin 6
set label 99 "Pareto fronts per dataset; bars: min–max over the repeats" at screen 0.01,0.02 font ',9' noenhanced
set terminal pngcairo size 1000,640 noenhanced font 'DejaVu Sans,10'
set output 'chart.png'
set title "CThead 400 x 400: render time against RMS error to the reference" noenhanced font ',13'
plot "chart.dat" index 0 using 1:2:3:4 with xerrorbars lc rgb '#332288' pt 7 title "trilinear", \
  "chart.dat" index 1 using 1:2:3:4 with xerrorbars lc rgb '#CC6677' pt 5 title "jumps", \
  "chart.dat" index 2 using 1:2:3:4 with xerrorbars lc rgb '#117733' pt 9 title "bilinear", \
  "chart.dat" index 3 using 1:2 with steps lw 1.5 lc rgb '#444444' dt 2 notitle, \
  NaN with lines lw 1.5 lc rgb '#444444' dt 2 title 'Pareto front (per group)'
set terminal svg size 1000,640 noenhanced font 'DejaVu Sans,10'
set output 'chart.svg'
set title "CThead 400 x 400: render time against RMS error to the reference" noenhanced font ',13'
plot "chart.dat" index 0 using 1:2:3:4 with xerrorbars lc rgb '#332288' pt 7 title "trilinear", \
  "chart.dat" index 1 using 1:2:3:4 with xerrorbars lc rgb '#CC6677' pt 5 title "jumps", \
  "chart.dat" index 2 using 1:2:3:4 with xerrorbars lc rgb '#117733' pt 9 title "bilinear", \
  "chart.dat" index 3 using 1:2 with steps lw 1.5 lc rgb '#444444' dt 2 notitle, \
  NaN with lines lw 1.5 lc rgb '#444444' dt 2 title 'Pareto front (per group)'
