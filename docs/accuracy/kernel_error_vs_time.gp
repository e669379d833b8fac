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
0.921823 0.146039
e
1.33098 1e-07
e
1.33605 1e-07
e
1.61778 1e-07
e
1.41023 1e-07
e
1.22773 0.104457
e
1.28922 1e-07
e
0.851404 0.146039
e
3.11008 1e-07
e
1.64215 1e-07
e
14.6104 1e-07
e
15.3078 1e-07
e
1.15078 0.0400391
e
2.68353 1e-07
e
1.19219 0.0383301
e
1.05657 0.0759277
e
2.71474 1e-07
e
2.6674 1e-07
e
2.67034 1e-07
e
6.04127 1e-07
e
42.7879 1e-07
e
41.2962 1e-07
e
1.52042 1e-07
e
1.53306 1e-07
e
24.3289 1e-07
e
28.3918 0.510742
e
