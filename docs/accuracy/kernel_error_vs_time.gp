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
1.0142 0.146039
e
1.42507 1e-07
e
1.44653 1e-07
e
1.73591 1e-07
e
1.51116 1e-07
e
1.32047 0.104457
e
1.40746 1e-07
e
0.960315 0.146039
e
3.52437 1e-07
e
1.94807 1e-07
e
14.5515 1e-07
e
15.6206 1e-07
e
1.14509 0.0400391
e
2.84754 1e-07
e
1.22567 0.0383301
e
1.10301 0.0759277
e
2.92078 1e-07
e
2.8125 1e-07
e
2.8209 1e-07
e
6.19247 1e-07
e
41.9242 1e-07
e
41.181 1e-07
e
1.47355 1e-07
e
1.4298 1e-07
e
25.9136 1e-07
e
32.4275 0.505859
e
