# speed vs accuracy: std.render_ms against several columns
set xlabel "ray casting (ms), log scale" noenhanced
set ylabel "RMS error against the reference render" noenhanced
set logscale x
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
set title "Levoy-model variants: render time against RMS error to the"."\n"."reference (all three data sets)" noenhanced font ',13'
plot "chart.dat" index 0 using 1:2:3:4 with xerrorbars lc rgb '#332288' pt 7 title "Standard no", \
  "chart.dat" index 1 using 1:2:3:4 with xerrorbars lc rgb '#CC6677' pt 5 title "Standard yes (eps = 0.1)", \
  "chart.dat" index 2 using 1:2:3:4 with xerrorbars lc rgb '#117733' pt 9 title "No shading yes (eps = 0.1)", \
  "chart.dat" index 3 using 1:2:3:4 with xerrorbars lc rgb '#DDCC77' pt 11 title "Template yes (eps = 0.1)", \
  "chart.dat" index 4 using 1:2:3:4 with xerrorbars lc rgb '#88CCEE' pt 13 title "Bilinear yes (eps = 0.1)", \
  "chart.dat" index 5 using 1:2:3:4 with xerrorbars lc rgb '#882255' pt 15 title "Jumps yes (eps = 0.1)", \
  "chart.dat" index 6 using 1:2:3:4 with xerrorbars lc rgb '#44AA99' pt 4 title "Bilinear no", \
  "chart.dat" index 7 using 1:2 with steps lw 1.5 lc rgb '#444444' dt 2 notitle, \
  "chart.dat" index 8 using 1:2 with steps lw 1.5 lc rgb '#444444' dt 2 notitle, \
  "chart.dat" index 9 using 1:2 with steps lw 1.5 lc rgb '#444444' dt 2 notitle, \
  NaN with lines lw 1.5 lc rgb '#444444' dt 2 title 'Pareto front (per group)'
set terminal svg size 1000,640 noenhanced font 'DejaVu Sans,10'
set output 'chart.svg'
set title "Levoy-model variants: render time against RMS error to the"."\n"."reference (all three data sets)" noenhanced font ',13'
plot "chart.dat" index 0 using 1:2:3:4 with xerrorbars lc rgb '#332288' pt 7 title "Standard no", \
  "chart.dat" index 1 using 1:2:3:4 with xerrorbars lc rgb '#CC6677' pt 5 title "Standard yes (eps = 0.1)", \
  "chart.dat" index 2 using 1:2:3:4 with xerrorbars lc rgb '#117733' pt 9 title "No shading yes (eps = 0.1)", \
  "chart.dat" index 3 using 1:2:3:4 with xerrorbars lc rgb '#DDCC77' pt 11 title "Template yes (eps = 0.1)", \
  "chart.dat" index 4 using 1:2:3:4 with xerrorbars lc rgb '#88CCEE' pt 13 title "Bilinear yes (eps = 0.1)", \
  "chart.dat" index 5 using 1:2:3:4 with xerrorbars lc rgb '#882255' pt 15 title "Jumps yes (eps = 0.1)", \
  "chart.dat" index 6 using 1:2:3:4 with xerrorbars lc rgb '#44AA99' pt 4 title "Bilinear no", \
  "chart.dat" index 7 using 1:2 with steps lw 1.5 lc rgb '#444444' dt 2 notitle, \
  "chart.dat" index 8 using 1:2 with steps lw 1.5 lc rgb '#444444' dt 2 notitle, \
  "chart.dat" index 9 using 1:2 with steps lw 1.5 lc rgb '#444444' dt 2 notitle, \
  NaN with lines lw 1.5 lc rgb '#444444' dt 2 title 'Pareto front (per group)'
