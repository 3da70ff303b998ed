# speed vs accuracy: vex.time_ms against several columns
set title "Sign errors (fraction of checked voxels): winding number against parity — speed vs accuracy" noenhanced
set xlabel "time, ms (per series) (log)" noenhanced
set ylabel "error" noenhanced
set logscale x
set grid
set key outside right top noenhanced
set terminal pngcairo size 1000,640 noenhanced
set output 'chart_sign.png'
plot "chart_sign.dat" index 0 using 1:2 with points pt 7 ps 1.2 title "winding number", "chart_sign.dat" index 1 using 1:2 with points pt 7 ps 1.2 title "parity", "chart_sign.dat" index 2 using 1:2 with steps lw 2 lc rgb 'black' dt 2 title 'Pareto front'
set terminal svg size 1000,640 noenhanced
set output 'chart_sign.svg'
plot "chart_sign.dat" index 0 using 1:2 with points pt 7 ps 1.2 title "winding number", "chart_sign.dat" index 1 using 1:2 with points pt 7 ps 1.2 title "parity", "chart_sign.dat" index 2 using 1:2 with steps lw 2 lc rgb 'black' dt 2 title 'Pareto front'
