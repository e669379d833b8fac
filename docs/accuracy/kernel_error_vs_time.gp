set terminal pngcairo size 1200,760 font ',10' noenhanced
set output 'kernel_error_vs_time.png'
set logscale xy
set grid
set key outside right top font ',9' spacing 1.0
set yrange [5e-08:*]
set title 'Kernels: error against time, one point per variant'
set xlabel 'ns per ray-primitive test (mean over the ray sets)'
set ylabel 'worst hit/miss disagreement rate outside the band (floor 1e-7 = none)'
plot '-' using 1:2 with points pt 1 ps 1.6 title "sphere: textbook [float x8]", '-' using 1:2 with points pt 2 ps 1.6 title "sphere: stable [float x8]", '-' using 1:2 with points pt 3 ps 1.6 title "sphere: stable_fma (default) [float x8]", '-' using 1:2 with points pt 4 ps 1.6 title "sphere: compensated (robust) [float x8]", '-' using 1:2 with points pt 5 ps 1.6 title "sphere: stable_fma + division=newton [float x8]", '-' using 1:2 with points pt 6 ps 1.6 title "sphere: stable_fma + division=estimate [float x8]", '-' using 1:2 with points pt 7 ps 1.6 title "sphere: textbook + division=estimate (fast) [float x8]", '-' using 1:2 with points pt 8 ps 1.6 title "sphere: stable_fma (default) [double x4]", '-' using 1:2 with points pt 9 ps 1.6 title "sphere: textbook [double x4]", '-' using 1:2 with points pt 10 ps 1.6 title "sphere: stable_fma (default) [scalar float]", '-' using 1:2 with points pt 11 ps 1.6 title "sphere: stable_fma (default) [scalar double]", '-' using 1:2 with points pt 12 ps 1.6 title "triangle: moller_trumbore [float x8]", '-' using 1:2 with points pt 13 ps 1.6 title "triangle: watertight (default) [float x8]", '-' using 1:2 with points pt 14 ps 1.6 title "triangle: moller_trumbore + division=newton [float x8]", '-' using 1:2 with points pt 1 ps 1.6 title "triangle: moller_trumbore + division=estimate (fast) [float x8]", '-' using 1:2 with points pt 2 ps 1.6 title "triangle: watertight + division=newton [float x8]", '-' using 1:2 with points pt 3 ps 1.6 title "triangle: watertight + division=estimate [float x8]", '-' using 1:2 with points pt 4 ps 1.6 title "triangle: watertight (default) [double x4]", '-' using 1:2 with points pt 5 ps 1.6 title "triangle: watertight (default) [scalar float]", '-' using 1:2 with points pt 6 ps 1.6 title "triangle: watertight (default) [scalar double]"
0.821817 0.146039
e
1.20212 1e-07
e
1.19963 1e-07
e
1.36038 1e-07
e
1.24195 1e-07
e
1.01166 0.104457
e
0.685599 0.146039
e
2.80279 1e-07
e
1.93869 1e-07
e
14.4465 1e-07
e
15.3962 1e-07
e
1.23564 0.0427246
e
3.9796 1e-07
e
1.47952 0.0407715
e
1.40855 0.0683594
e
3.49244 1e-07
e
3.24246 1e-07
e
8.3956 1e-07
e
44.2693 1e-07
e
38.8707 1e-07
e
