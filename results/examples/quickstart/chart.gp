# speed vs accuracy: mc.extract_ms against err.rms_voxels per dataset
set title "Quickstart: marching cubes on CThead and an analytic sphere — speed vs accuracy" noenhanced
set xlabel "mc.extract_median_ms (log)" noenhanced
set ylabel "err.rms_voxels" noenhanced
set logscale x
set grid
set key outside right top noenhanced
set terminal pngcairo size 1000,640 noenhanced
set output 'chart.png'
plot "chart.dat" index 0 using 1:2 with points pt 7 ps 1.2 title "dataset=sphere", "chart.dat" index 1 using 1:2 with steps lw 2 lc rgb 'black' dt 2 title 'Pareto front'
set terminal svg size 1000,640 noenhanced
set output 'chart.svg'
plot "chart.dat" index 0 using 1:2 with points pt 7 ps 1.2 title "dataset=sphere", "chart.dat" index 1 using 1:2 with steps lw 2 lc rgb 'black' dt 2 title 'Pareto front'
