# speed vs accuracy: vr.render_ms against vr.rmse per vr.sampling
set title "CThead 400 x 400: render time against RMS error to the reference — speed vs accuracy" noenhanced
set xlabel "vr.render_median_ms (log)" noenhanced
set ylabel "vr.rmse" noenhanced
set logscale x
set grid
set key outside right top noenhanced
set terminal pngcairo size 1000,640 noenhanced
set output 'chart.png'
plot "chart.dat" index 0 using 1:2 with points pt 7 ps 1.2 title "vr.sampling=trilinear", "chart.dat" index 1 using 1:2 with points pt 7 ps 1.2 title "vr.sampling=jumps", "chart.dat" index 2 using 1:2 with points pt 7 ps 1.2 title "vr.sampling=bilinear", "chart.dat" index 3 using 1:2 with steps lw 2 lc rgb 'black' dt 2 title 'Pareto front'
set terminal svg size 1000,640 noenhanced
set output 'chart.svg'
plot "chart.dat" index 0 using 1:2 with points pt 7 ps 1.2 title "vr.sampling=trilinear", "chart.dat" index 1 using 1:2 with points pt 7 ps 1.2 title "vr.sampling=jumps", "chart.dat" index 2 using 1:2 with points pt 7 ps 1.2 title "vr.sampling=bilinear", "chart.dat" index 3 using 1:2 with steps lw 2 lc rgb 'black' dt 2 title 'Pareto front'
