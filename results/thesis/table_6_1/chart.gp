# speed vs accuracy: field.volume_ms against fid.max per dataset
set title "Volume construction time against contour fidelity (max distance of the cut to the input contour) — speed vs accuracy" noenhanced
set xlabel "field.volume_median_ms (log)" noenhanced
set ylabel "fid.max" noenhanced
set logscale x
set grid
set key outside right top noenhanced
set terminal pngcairo size 1000,640 noenhanced
set output 'chart.png'
plot "chart.dat" index 0 using 1:2 with points pt 7 ps 1.2 title "dataset=1to2", "chart.dat" index 1 using 1:2 with points pt 7 ps 1.2 title "dataset=1to2_complex", "chart.dat" index 2 using 1:2 with points pt 7 ps 1.2 title "dataset=1to4", "chart.dat" index 3 using 1:2 with points pt 7 ps 1.2 title "dataset=3to5", "chart.dat" index 4 using 1:2 with points pt 7 ps 1.2 title "dataset=1_2_3", "chart.dat" index 5 using 1:2 with points pt 7 ps 1.2 title "dataset=s_to_o", "chart.dat" index 6 using 1:2 with points pt 7 ps 1.2 title "dataset=c_hulls", "chart.dat" index 7 using 1:2 with points pt 7 ps 1.2 title "dataset=spiral", "chart.dat" index 8 using 1:2 with points pt 7 ps 1.2 title "dataset=offset", "chart.dat" index 9 using 1:2 with points pt 7 ps 1.2 title "dataset=overlap", "chart.dat" index 10 using 1:2 with points pt 7 ps 1.2 title "dataset=interior", "chart.dat" index 11 using 1:2 with steps lw 2 lc rgb 'black' dt 2 title 'Pareto front'
set terminal svg size 1000,640 noenhanced
set output 'chart.svg'
plot "chart.dat" index 0 using 1:2 with points pt 7 ps 1.2 title "dataset=1to2", "chart.dat" index 1 using 1:2 with points pt 7 ps 1.2 title "dataset=1to2_complex", "chart.dat" index 2 using 1:2 with points pt 7 ps 1.2 title "dataset=1to4", "chart.dat" index 3 using 1:2 with points pt 7 ps 1.2 title "dataset=3to5", "chart.dat" index 4 using 1:2 with points pt 7 ps 1.2 title "dataset=1_2_3", "chart.dat" index 5 using 1:2 with points pt 7 ps 1.2 title "dataset=s_to_o", "chart.dat" index 6 using 1:2 with points pt 7 ps 1.2 title "dataset=c_hulls", "chart.dat" index 7 using 1:2 with points pt 7 ps 1.2 title "dataset=spiral", "chart.dat" index 8 using 1:2 with points pt 7 ps 1.2 title "dataset=offset", "chart.dat" index 9 using 1:2 with points pt 7 ps 1.2 title "dataset=overlap", "chart.dat" index 10 using 1:2 with points pt 7 ps 1.2 title "dataset=interior", "chart.dat" index 11 using 1:2 with steps lw 2 lc rgb 'black' dt 2 title 'Pareto front'
