# speed vs accuracy: vox.time_ms against err.max_abs_error_voxels per dataset
set title "Voxelisation at 60^3: time against the largest band distance error (voxels) — speed vs accuracy" noenhanced
set xlabel "vox.time_median_ms (log)" noenhanced
set ylabel "err.max_abs_error_voxels (log)" noenhanced
set logscale x
set logscale y
set grid
set key outside right top noenhanced
set terminal pngcairo size 1000,640 noenhanced
set output 'chart.png'
plot "chart.dat" index 0 using 1:2 with points pt 7 ps 1.2 title "dataset=octahedron", "chart.dat" index 1 using 1:2 with points pt 7 ps 1.2 title "dataset=dodecahedron", "chart.dat" index 2 using 1:2 with points pt 7 ps 1.2 title "dataset=soccerball", "chart.dat" index 3 using 1:2 with points pt 7 ps 1.2 title "dataset=teapot", "chart.dat" index 4 using 1:2 with points pt 7 ps 1.2 title "dataset=bunny_lowres", "chart.dat" index 5 using 1:2 with points pt 7 ps 1.2 title "dataset=cow", "chart.dat" index 6 using 1:2 with steps lw 2 lc rgb 'black' dt 2 title 'Pareto front'
set terminal svg size 1000,640 noenhanced
set output 'chart.svg'
plot "chart.dat" index 0 using 1:2 with points pt 7 ps 1.2 title "dataset=octahedron", "chart.dat" index 1 using 1:2 with points pt 7 ps 1.2 title "dataset=dodecahedron", "chart.dat" index 2 using 1:2 with points pt 7 ps 1.2 title "dataset=soccerball", "chart.dat" index 3 using 1:2 with points pt 7 ps 1.2 title "dataset=teapot", "chart.dat" index 4 using 1:2 with points pt 7 ps 1.2 title "dataset=bunny_lowres", "chart.dat" index 5 using 1:2 with points pt 7 ps 1.2 title "dataset=cow", "chart.dat" index 6 using 1:2 with steps lw 2 lc rgb 'black' dt 2 title 'Pareto front'
