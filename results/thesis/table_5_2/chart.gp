# speed vs accuracy: naive.time_ms against several columns
set xlabel "stage time (ms), log scale" noenhanced
set ylabel "largest |distance − exact| over the checked voxels, log scale" noenhanced
set logscale x
set logscale y
set format x "%g"
set format y "%g"
set grid lc rgb '#dddddd'
set border lc rgb '#555555'
set key outside right top noenhanced box lc rgb '#cccccc'
set errorbars small
set pointsize 1.3
set terminal pngcairo size 1000,640 noenhanced font 'DejaVu Sans,10'
set output 'chart.png'
set title "bunny_lowres at 60^3: time against the largest band distance error"."\n"."(voxels)" noenhanced font ',13'
plot "chart.dat" index 0 using 1:2 with points lc rgb '#332288' pt 7 title "naive", \
  "chart.dat" index 1 using 1:2 with points lc rgb '#CC6677' pt 5 title "5.5.1 + 2D", \
  "chart.dat" index 2 using 1:2 with points lc rgb '#117733' pt 9 title "all three (2D)", \
  "chart.dat" index 3 using 1:2 with points lc rgb '#DDCC77' pt 11 title "5.5.1 + 3D", \
  "chart.dat" index 4 using 1:2 with points lc rgb '#88CCEE' pt 13 title "all three (3D)", \
  "chart.dat" index 5 using 1:2 with points lc rgb '#882255' pt 15 title "all three (exact)", \
  "chart.dat" index 6 using 1:2 with points lc rgb '#44AA99' pt 4 title "exact + bins"
set terminal svg size 1000,640 noenhanced font 'DejaVu Sans,10'
set output 'chart.svg'
set title "bunny_lowres at 60^3: time against the largest band distance error"."\n"."(voxels)" noenhanced font ',13'
plot "chart.dat" index 0 using 1:2 with points lc rgb '#332288' pt 7 title "naive", \
  "chart.dat" index 1 using 1:2 with points lc rgb '#CC6677' pt 5 title "5.5.1 + 2D", \
  "chart.dat" index 2 using 1:2 with points lc rgb '#117733' pt 9 title "all three (2D)", \
  "chart.dat" index 3 using 1:2 with points lc rgb '#DDCC77' pt 11 title "5.5.1 + 3D", \
  "chart.dat" index 4 using 1:2 with points lc rgb '#88CCEE' pt 13 title "all three (3D)", \
  "chart.dat" index 5 using 1:2 with points lc rgb '#882255' pt 15 title "all three (exact)", \
  "chart.dat" index 6 using 1:2 with points lc rgb '#44AA99' pt 4 title "exact + bins"
