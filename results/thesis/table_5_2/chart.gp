# speed vs accuracy: naive.time_ms against several columns
set title "bunny_lowres at 60^3: time against the largest band distance error (voxels) — speed vs accuracy" noenhanced
set xlabel "time, ms (per series) (log)" noenhanced
set ylabel "error (log)" noenhanced
set logscale x
set logscale y
set grid
set key outside right top noenhanced
set terminal pngcairo size 1000,640 noenhanced
set output 'chart.png'
plot "chart.dat" index 0 using 1:2 with points pt 7 ps 1.2 title "naive", "chart.dat" index 1 using 1:2 with points pt 7 ps 1.2 title "5.5.1 + 2D", "chart.dat" index 2 using 1:2 with points pt 7 ps 1.2 title "all three (2D)", "chart.dat" index 3 using 1:2 with points pt 7 ps 1.2 title "5.5.1 + 3D", "chart.dat" index 4 using 1:2 with points pt 7 ps 1.2 title "all three (3D)", "chart.dat" index 5 using 1:2 with points pt 7 ps 1.2 title "all three (exact)", "chart.dat" index 6 using 1:2 with points pt 7 ps 1.2 title "exact + bins", "chart.dat" index 7 using 1:2 with steps lw 2 lc rgb 'black' dt 2 title 'Pareto front'
set terminal svg size 1000,640 noenhanced
set output 'chart.svg'
plot "chart.dat" index 0 using 1:2 with points pt 7 ps 1.2 title "naive", "chart.dat" index 1 using 1:2 with points pt 7 ps 1.2 title "5.5.1 + 2D", "chart.dat" index 2 using 1:2 with points pt 7 ps 1.2 title "all three (2D)", "chart.dat" index 3 using 1:2 with points pt 7 ps 1.2 title "5.5.1 + 3D", "chart.dat" index 4 using 1:2 with points pt 7 ps 1.2 title "all three (3D)", "chart.dat" index 5 using 1:2 with points pt 7 ps 1.2 title "all three (exact)", "chart.dat" index 6 using 1:2 with points pt 7 ps 1.2 title "exact + bins", "chart.dat" index 7 using 1:2 with steps lw 2 lc rgb 'black' dt 2 title 'Pareto front'
