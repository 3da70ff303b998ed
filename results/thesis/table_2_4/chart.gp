# speed vs accuracy: fast.extract_ms against topo.boundary_edges per dataset
set title "Thesis Table 2.4: isosurface traversal methods — speed vs accuracy" noenhanced
set xlabel "fast.extract_median_ms (log)" noenhanced
set ylabel "topo.boundary_edges" noenhanced
set logscale x
set grid
set key outside right top noenhanced
set terminal pngcairo size 1000,640 noenhanced
set output 'chart.png'
plot "chart.dat" index 0 using 1:2 with points pt 7 ps 1.2 title "dataset=ct12", "chart.dat" index 1 using 1:2 with points pt 7 ps 1.2 title "dataset=ct8", "chart.dat" index 2 using 1:2 with points pt 7 ps 1.2 title "dataset=mri8", "chart.dat" index 3 using 1:2 with points pt 7 ps 1.2 title "dataset=hydrogen8", "chart.dat" index 4 using 1:2 with points pt 7 ps 1.2 title "dataset=lobster8", "chart.dat" index 5 using 1:2 with points pt 7 ps 1.2 title "dataset=cube8", "chart.dat" index 6 using 1:2 with points pt 7 ps 1.2 title "dataset=sphere8", "chart.dat" index 7 using 1:2 with steps lw 2 lc rgb 'black' dt 2 title 'Pareto front'
set terminal svg size 1000,640 noenhanced
set output 'chart.svg'
plot "chart.dat" index 0 using 1:2 with points pt 7 ps 1.2 title "dataset=ct12", "chart.dat" index 1 using 1:2 with points pt 7 ps 1.2 title "dataset=ct8", "chart.dat" index 2 using 1:2 with points pt 7 ps 1.2 title "dataset=mri8", "chart.dat" index 3 using 1:2 with points pt 7 ps 1.2 title "dataset=hydrogen8", "chart.dat" index 4 using 1:2 with points pt 7 ps 1.2 title "dataset=lobster8", "chart.dat" index 5 using 1:2 with points pt 7 ps 1.2 title "dataset=cube8", "chart.dat" index 6 using 1:2 with points pt 7 ps 1.2 title "dataset=sphere8", "chart.dat" index 7 using 1:2 with steps lw 2 lc rgb 'black' dt 2 title 'Pareto front'
