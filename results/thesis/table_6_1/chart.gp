# speed vs accuracy: field.volume_ms against fid.max per dataset
set xlabel "field: volume construction (ms), log scale" noenhanced
set ylabel "fid: largest distance between the cut and the input contours" noenhanced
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
set title "Volume construction time against contour fidelity (max distance of"."\n"."the cut to the input contour)" noenhanced font ',13'
plot "chart.dat" index 0 using 1:2:3:4 with xerrorbars lc rgb '#332288' pt 7 title "1to2", \
  "chart.dat" index 1 using 1:2:3:4 with xerrorbars lc rgb '#CC6677' pt 5 title "1to2_complex", \
  "chart.dat" index 2 using 1:2:3:4 with xerrorbars lc rgb '#117733' pt 9 title "1to4", \
  "chart.dat" index 3 using 1:2:3:4 with xerrorbars lc rgb '#DDCC77' pt 11 title "3to5", \
  "chart.dat" index 4 using 1:2:3:4 with xerrorbars lc rgb '#88CCEE' pt 13 title "1_2_3", \
  "chart.dat" index 5 using 1:2:3:4 with xerrorbars lc rgb '#882255' pt 15 title "s_to_o", \
  "chart.dat" index 6 using 1:2:3:4 with xerrorbars lc rgb '#44AA99' pt 4 title "c_hulls", \
  "chart.dat" index 7 using 1:2:3:4 with xerrorbars lc rgb '#999933' pt 6 title "spiral", \
  "chart.dat" index 8 using 1:2:3:4 with xerrorbars lc rgb '#AA4499' pt 8 title "offset", \
  "chart.dat" index 9 using 1:2:3:4 with xerrorbars lc rgb '#0072B2' pt 10 title "overlap", \
  "chart.dat" index 10 using 1:2:3:4 with xerrorbars lc rgb '#E69F00' pt 12 title "interior"
set terminal svg size 1000,640 noenhanced font 'DejaVu Sans,10'
set output 'chart.svg'
set title "Volume construction time against contour fidelity (max distance of"."\n"."the cut to the input contour)" noenhanced font ',13'
plot "chart.dat" index 0 using 1:2:3:4 with xerrorbars lc rgb '#332288' pt 7 title "1to2", \
  "chart.dat" index 1 using 1:2:3:4 with xerrorbars lc rgb '#CC6677' pt 5 title "1to2_complex", \
  "chart.dat" index 2 using 1:2:3:4 with xerrorbars lc rgb '#117733' pt 9 title "1to4", \
  "chart.dat" index 3 using 1:2:3:4 with xerrorbars lc rgb '#DDCC77' pt 11 title "3to5", \
  "chart.dat" index 4 using 1:2:3:4 with xerrorbars lc rgb '#88CCEE' pt 13 title "1_2_3", \
  "chart.dat" index 5 using 1:2:3:4 with xerrorbars lc rgb '#882255' pt 15 title "s_to_o", \
  "chart.dat" index 6 using 1:2:3:4 with xerrorbars lc rgb '#44AA99' pt 4 title "c_hulls", \
  "chart.dat" index 7 using 1:2:3:4 with xerrorbars lc rgb '#999933' pt 6 title "spiral", \
  "chart.dat" index 8 using 1:2:3:4 with xerrorbars lc rgb '#AA4499' pt 8 title "offset", \
  "chart.dat" index 9 using 1:2:3:4 with xerrorbars lc rgb '#0072B2' pt 10 title "overlap", \
  "chart.dat" index 10 using 1:2:3:4 with xerrorbars lc rgb '#E69F00' pt 12 title "interior"
