# speed vs accuracy: dense.resolution against several columns
set xlabel "resolution" noenhanced
set ylabel "memory of the output volumes (bytes), log scale" noenhanced
set logscale y
set format x "%g"
set format y "%g"
set grid lc rgb '#dddddd'
set border lc rgb '#555555'
set key outside right top noenhanced box lc rgb '#cccccc'
set errorbars small
set pointsize 1.3
set terminal pngcairo size 1000,640 noenhanced font 'DejaVu Sans,10'
set output 'chart_memory.png'
set title "bunny.ply: memory of vox.distance's output against the grid"."\n"."resolution (bytes)" noenhanced font ',13'
plot "chart_memory.dat" index 0 using 1:2 with points lc rgb '#332288' pt 7 title "dense (three volumes)", \
  "chart_memory.dat" index 1 using 1:2 with points lc rgb '#CC6677' pt 5 title "sparse (the tree)"
set terminal svg size 1000,640 noenhanced font 'DejaVu Sans,10'
set output 'chart_memory.svg'
set title "bunny.ply: memory of vox.distance's output against the grid"."\n"."resolution (bytes)" noenhanced font ',13'
plot "chart_memory.dat" index 0 using 1:2 with points lc rgb '#332288' pt 7 title "dense (three volumes)", \
  "chart_memory.dat" index 1 using 1:2 with points lc rgb '#CC6677' pt 5 title "sparse (the tree)"
