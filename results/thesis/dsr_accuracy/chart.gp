# speed vs accuracy: dsr.render_ms against several columns
set title "Render time (ms) against mean depth error (voxels), every field and view — speed vs accuracy" noenhanced
set xlabel "time, ms (per series) (log)" noenhanced
set ylabel "error (log)" noenhanced
set logscale x
set logscale y
set grid
set key outside right top noenhanced
set terminal pngcairo size 1000,640 noenhanced
set output 'chart.png'
plot "chart.dat" index 0 using 1:2 with points pt 7 ps 1.2 title "DSR linear (eq. 4.14)", "chart.dat" index 1 using 1:2 with points pt 7 ps 1.2 title "DSR exact (cubic root)", "chart.dat" index 2 using 1:2 with points pt 7 ps 1.2 title "depth only (§4.3.2)", "chart.dat" index 3 using 1:2 with points pt 7 ps 1.2 title "Z-gradient central (§4.3.3)", "chart.dat" index 4 using 1:2 with points pt 7 ps 1.2 title "Z-gradient forward", "chart.dat" index 5 using 1:2 with points pt 7 ps 1.2 title "Z-gradient backward", "chart.dat" index 6 using 1:2 with points pt 7 ps 1.2 title "constant / face (§4.3.4)", "chart.dat" index 7 using 1:2 with points pt 7 ps 1.2 title "contextual (§4.3.5)", "chart.dat" index 8 using 1:2 with points pt 7 ps 1.2 title "grey-level 6 (eq. 4.11)", "chart.dat" index 9 using 1:2 with points pt 7 ps 1.2 title "grey-level 26 (eq. 4.12)", "chart.dat" index 10 using 1:2 with points pt 7 ps 1.2 title "adaptive grey-level (§4.3.6)", "chart.dat" index 11 using 1:2 with steps lw 2 lc rgb 'black' dt 2 title 'Pareto front'
set terminal svg size 1000,640 noenhanced
set output 'chart.svg'
plot "chart.dat" index 0 using 1:2 with points pt 7 ps 1.2 title "DSR linear (eq. 4.14)", "chart.dat" index 1 using 1:2 with points pt 7 ps 1.2 title "DSR exact (cubic root)", "chart.dat" index 2 using 1:2 with points pt 7 ps 1.2 title "depth only (§4.3.2)", "chart.dat" index 3 using 1:2 with points pt 7 ps 1.2 title "Z-gradient central (§4.3.3)", "chart.dat" index 4 using 1:2 with points pt 7 ps 1.2 title "Z-gradient forward", "chart.dat" index 5 using 1:2 with points pt 7 ps 1.2 title "Z-gradient backward", "chart.dat" index 6 using 1:2 with points pt 7 ps 1.2 title "constant / face (§4.3.4)", "chart.dat" index 7 using 1:2 with points pt 7 ps 1.2 title "contextual (§4.3.5)", "chart.dat" index 8 using 1:2 with points pt 7 ps 1.2 title "grey-level 6 (eq. 4.11)", "chart.dat" index 9 using 1:2 with points pt 7 ps 1.2 title "grey-level 26 (eq. 4.12)", "chart.dat" index 10 using 1:2 with points pt 7 ps 1.2 title "adaptive grey-level (§4.3.6)", "chart.dat" index 11 using 1:2 with steps lw 2 lc rgb 'black' dt 2 title 'Pareto front'
