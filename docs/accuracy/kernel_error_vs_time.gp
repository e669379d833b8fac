set terminal pngcairo size 1200,760 font ',10' noenhanced
set output 'kernel_error_vs_time.png'
set logscale xy
set grid
set key outside right top font ',9' spacing 1.0
set yrange [5e-08:*]
set title 'Kernels: error against time, one point per variant'
set xlabel 'ns per ray-primitive test (mean over the ray sets)'
set ylabel 'worst hit/miss disagreement rate outside the band (floor 1e-7 = none)'
plot '-' using 1:2 with points pt 1 ps 1.6 title "sphere: textbook [float x8]", '-' using 1:2 with points pt 2 ps 1.6 title "sphere: stable [float x8]", '-' using 1:2 with points pt 3 ps 1.6 title "sphere: stable_fma (default) [float x8]", '-' using 1:2 with points pt 4 ps 1.6 title "sphere: compensated (robust) [float x8]", '-' using 1:2 with points pt 5 ps 1.6 title "sphere: stable_fma + division=newton [float x8]", '-' using 1:2 with points pt 6 ps 1.6 title "sphere: stable_fma + division=estimate [float x8]", '-' using 1:2 with points pt 7 ps 1.6 title "sphere: stable_fma + division=reciprocal [float x8]", '-' using 1:2 with points pt 8 ps 1.6 title "sphere: textbook + division=estimate (fast) [float x8]", '-' using 1:2 with points pt 9 ps 1.6 title "sphere: stable_fma (default) [double x4]", '-' using 1:2 with points pt 10 ps 1.6 title "sphere: textbook [double x4]", '-' using 1:2 with points pt 11 ps 1.6 title "sphere: stable_fma (default) [scalar float]", '-' using 1:2 with points pt 12 ps 1.6 title "sphere: stable_fma (default) [scalar double]", '-' using 1:2 with points pt 13 ps 1.6 title "triangle: moller_trumbore [float x8]", '-' using 1:2 with points pt 14 ps 1.6 title "triangle: watertight (default) [float x8]", '-' using 1:2 with points pt 1 ps 1.6 title "triangle: moller_trumbore + division=newton [float x8]", '-' using 1:2 with points pt 2 ps 1.6 title "triangle: moller_trumbore + division=estimate (fast) [float x8]", '-' using 1:2 with points pt 3 ps 1.6 title "triangle: watertight + division=newton [float x8]", '-' using 1:2 with points pt 4 ps 1.6 title "triangle: watertight + division=estimate [float x8]", '-' using 1:2 with points pt 5 ps 1.6 title "triangle: watertight + division=reciprocal [float x8]", '-' using 1:2 with points pt 6 ps 1.6 title "triangle: watertight (default) [double x4]", '-' using 1:2 with points pt 7 ps 1.6 title "triangle: watertight (default) [scalar float]", '-' using 1:2 with points pt 8 ps 1.6 title "triangle: watertight (default) [scalar double]", '-' using 1:2 with points pt 9 ps 1.6 title "quadric: textbook [float x8]", '-' using 1:2 with points pt 10 ps 1.6 title "quadric: stable (default) [float x8]", '-' using 1:2 with points pt 11 ps 1.6 title "torus: isolate (default) [float x8]", '-' using 1:2 with points pt 12 ps 1.6 title "torus: ferrari [float x8]"
1.21646 0.146039
e
1.70742 1e-07
e
1.74502 1e-07
e
2.12701 1e-07
e
1.86387 1e-07
e
1.63406 0.104457
e
1.78205 1e-07
e
1.16873 0.146039
e
4.27138 1e-07
e
2.13906 1e-07
e
16.3554 1e-07
e
18.2705 1e-07
e
1.90138 0.0400391
e
3.71854 1e-07
e
1.9568 0.0383301
e
1.83691 0.0759277
e
3.7713 1e-07
e
3.66013 1e-07
e
3.73304 1e-07
e
8.04511 1e-07
e
43.462 1e-07
e
43.7602 1e-07
e
1.50595 1e-07
e
1.49495 1e-07
e
30.7879 1e-07
e
32.1633 0.554688
e
