# speed vs accuracy: vex.time_ms against several columns
set xlabel "stage time (ms), log scale" noenhanced
set ylabel "sign_errors / sign-checked voxels" noenhanced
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
set output 'chart_sign.png'
set title "Sign errors (fraction of checked voxels): winding number against"."\n"."parity" noenhanced font ',13'
plot "chart_sign.dat" index 0 using 1:2:3:4 with xerrorbars lc rgb '#332288' pt 7 title "winding number", \
  "chart_sign.dat" index 1 using 1:2:3:4 with xerrorbars lc rgb '#CC6677' pt 5 title "parity", \
  "chart_sign.dat" index 2 using 1:2 with steps lw 1.5 lc rgb '#444444' dt 2 notitle, \
  NaN with lines lw 1.5 lc rgb '#444444' dt 2 title 'Pareto front (per group)'
set terminal svg size 1000,640 noenhanced font 'DejaVu Sans,10'
set output 'chart_sign.svg'
set title "Sign errors (fraction of checked voxels): winding number against"."\n"."parity" noenhanced font ',13'
plot "chart_sign.dat" index 0 using 1:2:3:4 with xerrorbars lc rgb '#332288' pt 7 title "winding number", \
  "chart_sign.dat" index 1 using 1:2:3:4 with xerrorbars lc rgb '#CC6677' pt 5 title "parity", \
  "chart_sign.dat" index 2 using 1:2 with steps lw 1.5 lc rgb '#444444' dt 2 notitle, \
  NaN with lines lw 1.5 lc rgb '#444444' dt 2 title 'Pareto front (per group)'
