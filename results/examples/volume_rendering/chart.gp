# speed vs accuracy: levoy.render_ms against several columns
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
set label 99 "bars: min–max over the repeats" at screen 0.01,0.02 font ',9' noenhanced
set terminal pngcairo size 1000,640 noenhanced font 'DejaVu Sans,10'
set output 'chart.png'
set title "Render time against RMS error to each model's reference" noenhanced font ',13'
plot "chart.dat" index 0 using 1:2:3:4 with xerrorbars lc rgb '#332288' pt 7 title "Levoy trilinear", \
  "chart.dat" index 1 using 1:2:3:4 with xerrorbars lc rgb '#CC6677' pt 5 title "Levoy bilinear", \
  "chart.dat" index 2 using 1:2:3:4 with xerrorbars lc rgb '#117733' pt 9 title "depth cue", \
  "chart.dat" index 3 using 1:2:3:4 with xerrorbars lc rgb '#DDCC77' pt 11 title "MIP"
set terminal svg size 1000,640 noenhanced font 'DejaVu Sans,10'
set output 'chart.svg'
set title "Render time against RMS error to each model's reference" noenhanced font ',13'
plot "chart.dat" index 0 using 1:2:3:4 with xerrorbars lc rgb '#332288' pt 7 title "Levoy trilinear", \
  "chart.dat" index 1 using 1:2:3:4 with xerrorbars lc rgb '#CC6677' pt 5 title "Levoy bilinear", \
  "chart.dat" index 2 using 1:2:3:4 with xerrorbars lc rgb '#117733' pt 9 title "depth cue", \
  "chart.dat" index 3 using 1:2:3:4 with xerrorbars lc rgb '#DDCC77' pt 11 title "MIP"
