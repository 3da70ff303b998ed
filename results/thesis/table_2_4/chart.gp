# speed vs accuracy: fast.extract_ms against topo.boundary_edges per dataset
set xlabel "fast: surface production time (ms), log scale" noenhanced
set ylabel "topo: edges with one triangle" noenhanced
set logscale x
set format x "%g"
set format y "%g"
set grid lc rgb '#dddddd'
set border lc rgb '#555555'
set key outside right top noenhanced box lc rgb '#cccccc' title "dataset"
set errorbars small
set pointsize 1.3
set bmargin 6
set label 99 "bars: min–max over the repeats" at screen 0.01,0.02 font ',9' noenhanced
set terminal pngcairo size 1000,640 noenhanced font 'DejaVu Sans,10'
set output 'chart.png'
set title "Thesis Table 2.4: isosurface traversal methods" noenhanced font ',13'
plot "chart.dat" index 0 using 1:2:3:4 with xerrorbars lc rgb '#332288' pt 7 title "ct12", \
  "chart.dat" index 1 using 1:2:3:4 with xerrorbars lc rgb '#CC6677' pt 5 title "ct8", \
  "chart.dat" index 2 using 1:2:3:4 with xerrorbars lc rgb '#117733' pt 9 title "mri8", \
  "chart.dat" index 3 using 1:2:3:4 with xerrorbars lc rgb '#DDCC77' pt 11 title "hydrogen8", \
  "chart.dat" index 4 using 1:2:3:4 with xerrorbars lc rgb '#88CCEE' pt 13 title "lobster8", \
  "chart.dat" index 5 using 1:2:3:4 with xerrorbars lc rgb '#882255' pt 15 title "cube8", \
  "chart.dat" index 6 using 1:2:3:4 with xerrorbars lc rgb '#44AA99' pt 4 title "sphere8"
set terminal svg size 1000,640 noenhanced font 'DejaVu Sans,10'
set output 'chart.svg'
set title "Thesis Table 2.4: isosurface traversal methods" noenhanced font ',13'
plot "chart.dat" index 0 using 1:2:3:4 with xerrorbars lc rgb '#332288' pt 7 title "ct12", \
  "chart.dat" index 1 using 1:2:3:4 with xerrorbars lc rgb '#CC6677' pt 5 title "ct8", \
  "chart.dat" index 2 using 1:2:3:4 with xerrorbars lc rgb '#117733' pt 9 title "mri8", \
  "chart.dat" index 3 using 1:2:3:4 with xerrorbars lc rgb '#DDCC77' pt 11 title "hydrogen8", \
  "chart.dat" index 4 using 1:2:3:4 with xerrorbars lc rgb '#88CCEE' pt 13 title "lobster8", \
  "chart.dat" index 5 using 1:2:3:4 with xerrorbars lc rgb '#882255' pt 15 title "cube8", \
  "chart.dat" index 6 using 1:2:3:4 with xerrorbars lc rgb '#44AA99' pt 4 title "sphere8"
