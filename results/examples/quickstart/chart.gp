# speed vs accuracy: mc.extract_ms against err.rms_voxels per dataset
set xlabel "mc: surface production time (ms), log scale" noenhanced
set ylabel "err: root-mean-square vertex distance (voxels)" noenhanced
set logscale x
set format x "%g"
set format y "%g"
set grid lc rgb '#dddddd'
set border lc rgb '#555555'
set key outside right top noenhanced box lc rgb '#cccccc' title "dataset"
set errorbars small
set pointsize 1.3
set terminal pngcairo size 1000,640 noenhanced font 'DejaVu Sans,10'
set output 'chart.png'
set title "Quickstart: marching cubes on CThead and an analytic sphere" noenhanced font ',13'
plot "chart.dat" index 0 using 1:2 with points lc rgb '#332288' pt 7 title "sphere"
set terminal svg size 1000,640 noenhanced font 'DejaVu Sans,10'
set output 'chart.svg'
set title "Quickstart: marching cubes on CThead and an analytic sphere" noenhanced font ',13'
plot "chart.dat" index 0 using 1:2 with points lc rgb '#332288' pt 7 title "sphere"
