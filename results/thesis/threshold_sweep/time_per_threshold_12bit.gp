# mc.threshold against several columns
set xlabel "mc: threshold" noenhanced
set ylabel "surface production time (ms), log scale" noenhanced
set logscale y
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
set output 'time_per_threshold_12bit.png'
set title "CThead 12 bit: extraction time per threshold (build once, query"."\n"."many)" noenhanced font ',13'
plot "time_per_threshold_12bit.dat" index 0 using 1:2:5:6 with yerrorlines lw 2 lc rgb '#332288' pt 7 title "mc (iso.marching_cubes)", \
  "time_per_threshold_12bit.dat" index 1 using 1:2:5:6 with yerrorlines lw 2 lc rgb '#CC6677' pt 5 title "oct (iso.octree)", \
  "time_per_threshold_12bit.dat" index 2 using 1:2:5:6 with yerrorlines lw 2 lc rgb '#117733' pt 9 title "idx (iso.index)", \
  "time_per_threshold_12bit.dat" index 3 using 1:2:5:6 with yerrorlines lw 2 lc rgb '#DDCC77' pt 11 title "fast (iso.fast)"
set terminal svg size 1000,640 noenhanced font 'DejaVu Sans,10'
set output 'time_per_threshold_12bit.svg'
set title "CThead 12 bit: extraction time per threshold (build once, query"."\n"."many)" noenhanced font ',13'
plot "time_per_threshold_12bit.dat" index 0 using 1:2:5:6 with yerrorlines lw 2 lc rgb '#332288' pt 7 title "mc (iso.marching_cubes)", \
  "time_per_threshold_12bit.dat" index 1 using 1:2:5:6 with yerrorlines lw 2 lc rgb '#CC6677' pt 5 title "oct (iso.octree)", \
  "time_per_threshold_12bit.dat" index 2 using 1:2:5:6 with yerrorlines lw 2 lc rgb '#117733' pt 9 title "idx (iso.index)", \
  "time_per_threshold_12bit.dat" index 3 using 1:2:5:6 with yerrorlines lw 2 lc rgb '#DDCC77' pt 11 title "fast (iso.fast)"
