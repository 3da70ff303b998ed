# speed vs accuracy: dsr.render_ms against several columns
set title "Render time against mean hit-distance error (voxels) on voxelised meshes — speed vs accuracy" noenhanced
set xlabel "time, ms (per series) (log)" noenhanced
set ylabel "error (log)" noenhanced
set logscale x
set logscale y
set grid
set key outside right top noenhanced
set terminal pngcairo size 1000,640 noenhanced
set output 'chart.png'
plot "chart.dat" index 0 using 1:2 with points pt 7 ps 1.2 title "DSR, eq. 4.14", "chart.dat" index 1 using 1:2 with points pt 7 ps 1.2 title "DSR, exact root", "chart.dat" index 2 using 1:2 with points pt 7 ps 1.2 title "grey-level gradient, 26 neighbours", "chart.dat" index 3 using 1:2 with steps lw 2 lc rgb 'black' dt 2 title 'Pareto front'
set terminal svg size 1000,640 noenhanced
set output 'chart.svg'
plot "chart.dat" index 0 using 1:2 with points pt 7 ps 1.2 title "DSR, eq. 4.14", "chart.dat" index 1 using 1:2 with points pt 7 ps 1.2 title "DSR, exact root", "chart.dat" index 2 using 1:2 with points pt 7 ps 1.2 title "grey-level gradient, 26 neighbours", "chart.dat" index 3 using 1:2 with steps lw 2 lc rgb 'black' dt 2 title 'Pareto front'
