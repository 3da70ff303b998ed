# speed vs accuracy: std.render_ms against several columns
set title "Levoy-model variants: render time against RMS error to the reference (all three data sets) — speed vs accuracy" noenhanced
set xlabel "time, ms (per series) (log)" noenhanced
set ylabel "error" noenhanced
set logscale x
set grid
set key outside right top noenhanced
set terminal pngcairo size 1000,640 noenhanced
set output 'chart.png'
plot "chart.dat" index 0 using 1:2 with points pt 7 ps 1.2 title "Standard no", "chart.dat" index 1 using 1:2 with points pt 7 ps 1.2 title "Standard yes (eps = 0.1)", "chart.dat" index 2 using 1:2 with points pt 7 ps 1.2 title "No shading yes (eps = 0.1)", "chart.dat" index 3 using 1:2 with points pt 7 ps 1.2 title "Template yes (eps = 0.1)", "chart.dat" index 4 using 1:2 with points pt 7 ps 1.2 title "Bilinear yes (eps = 0.1)", "chart.dat" index 5 using 1:2 with points pt 7 ps 1.2 title "Jumps yes (eps = 0.1)", "chart.dat" index 6 using 1:2 with points pt 7 ps 1.2 title "Bilinear no", "chart.dat" index 7 using 1:2 with steps lw 2 lc rgb 'black' dt 2 title 'Pareto front'
set terminal svg size 1000,640 noenhanced
set output 'chart.svg'
plot "chart.dat" index 0 using 1:2 with points pt 7 ps 1.2 title "Standard no", "chart.dat" index 1 using 1:2 with points pt 7 ps 1.2 title "Standard yes (eps = 0.1)", "chart.dat" index 2 using 1:2 with points pt 7 ps 1.2 title "No shading yes (eps = 0.1)", "chart.dat" index 3 using 1:2 with points pt 7 ps 1.2 title "Template yes (eps = 0.1)", "chart.dat" index 4 using 1:2 with points pt 7 ps 1.2 title "Bilinear yes (eps = 0.1)", "chart.dat" index 5 using 1:2 with points pt 7 ps 1.2 title "Jumps yes (eps = 0.1)", "chart.dat" index 6 using 1:2 with points pt 7 ps 1.2 title "Bilinear no", "chart.dat" index 7 using 1:2 with steps lw 2 lc rgb 'black' dt 2 title 'Pareto front'
