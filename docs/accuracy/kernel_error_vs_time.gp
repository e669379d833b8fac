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
0.869241 0.146039
e
1.25156 1e-07
e
1.1521 1e-07
e
1.40062 1e-07
e
1.34026 1e-07
e
1.14204 0.104457
e
1.14412 1e-07
e
0.711285 0.146039
e
3.0108 1e-07
e
2.13939 1e-07
e
14.3028 1e-07
e
15.3176 1e-07
e
1.23473 0.0400391
e
2.9733 1e-07
e
1.31896 0.0383301
e
1.12377 0.0759277
e
3.05754 1e-07
e
3.65049 1e-07
e
3.72394 1e-07
e
8.13529 1e-07
e
39.4812 1e-07
e
37.8473 1e-07
e
1.53918 1e-07
e
1.66198 1e-07
e
32.5627 1e-07
e
31.7322 0.554688
e
