# speed vs accuracy: mc.extract_ms against several columns
set title "Extraction time against RMS vertex error (voxels), all fields and resolutions — speed vs accuracy" noenhanced
set xlabel "time, ms (per series) (log)" noenhanced
set ylabel "error (log)" noenhanced
set logscale x
set logscale y
set grid
set key outside right top noenhanced
set terminal pngcairo size 1000,640 noenhanced
set output 'chart.png'
plot "chart.dat" index 0 using 1:2 with points pt 7 ps 1.2 title "marching cubes", "chart.dat" index 1 using 1:2 with points pt 7 ps 1.2 title "MC facial average", "chart.dat" index 2 using 1:2 with points pt 7 ps 1.2 title "MC asymptotic decider", "chart.dat" index 3 using 1:2 with points pt 7 ps 1.2 title "tetrahedra (5)", "chart.dat" index 4 using 1:2 with points pt 7 ps 1.2 title "tetrahedra (6)", "chart.dat" index 5 using 1:2 with points pt 7 ps 1.2 title "MC33", "chart.dat" index 6 using 1:2 with points pt 7 ps 1.2 title "iso.fast", "chart.dat" index 7 using 1:2 with points pt 7 ps 1.2 title "iso.fast (MC33)", "chart.dat" index 8 using 1:2 with steps lw 2 lc rgb 'black' dt 2 title 'Pareto front'
set terminal svg size 1000,640 noenhanced
set output 'chart.svg'
plot "chart.dat" index 0 using 1:2 with points pt 7 ps 1.2 title "marching cubes", "chart.dat" index 1 using 1:2 with points pt 7 ps 1.2 title "MC facial average", "chart.dat" index 2 using 1:2 with points pt 7 ps 1.2 title "MC asymptotic decider", "chart.dat" index 3 using 1:2 with points pt 7 ps 1.2 title "tetrahedra (5)", "chart.dat" index 4 using 1:2 with points pt 7 ps 1.2 title "tetrahedra (6)", "chart.dat" index 5 using 1:2 with points pt 7 ps 1.2 title "MC33", "chart.dat" index 6 using 1:2 with points pt 7 ps 1.2 title "iso.fast", "chart.dat" index 7 using 1:2 with points pt 7 ps 1.2 title "iso.fast (MC33)", "chart.dat" index 8 using 1:2 with steps lw 2 lc rgb 'black' dt 2 title 'Pareto front'
