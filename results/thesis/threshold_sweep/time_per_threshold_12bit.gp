# mc.threshold against several columns
set title "CThead 12 bit: extraction time per threshold (build once, query many)" noenhanced
set xlabel "mc.threshold" noenhanced
set ylabel "value (log)" noenhanced
set logscale y
set grid
set key outside right top noenhanced
set terminal pngcairo size 1000,640 noenhanced
set output 'time_per_threshold_12bit.png'
plot "time_per_threshold_12bit.dat" index 0 using 1:2 with linespoints lw 2 pt 7 ps 1.2 title "mc.extract_median_ms", "time_per_threshold_12bit.dat" index 1 using 1:2 with linespoints lw 2 pt 7 ps 1.2 title "oct.extract_median_ms", "time_per_threshold_12bit.dat" index 2 using 1:2 with linespoints lw 2 pt 7 ps 1.2 title "idx.extract_median_ms", "time_per_threshold_12bit.dat" index 3 using 1:2 with linespoints lw 2 pt 7 ps 1.2 title "fast.extract_median_ms"
set terminal svg size 1000,640 noenhanced
set output 'time_per_threshold_12bit.svg'
plot "time_per_threshold_12bit.dat" index 0 using 1:2 with linespoints lw 2 pt 7 ps 1.2 title "mc.extract_median_ms", "time_per_threshold_12bit.dat" index 1 using 1:2 with linespoints lw 2 pt 7 ps 1.2 title "oct.extract_median_ms", "time_per_threshold_12bit.dat" index 2 using 1:2 with linespoints lw 2 pt 7 ps 1.2 title "idx.extract_median_ms", "time_per_threshold_12bit.dat" index 3 using 1:2 with linespoints lw 2 pt 7 ps 1.2 title "fast.extract_median_ms"
