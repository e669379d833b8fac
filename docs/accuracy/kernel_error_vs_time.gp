set terminal pngcairo size 1400,1100 font ',10' noenhanced
set output 'kernel_error_vs_time.png'
set multiplot layout 2,2 title 'Kernels: error against time, one point per variant (float x8 lanes unless named; red: the default)' font ',13'
set logscale xy
set grid
unset key
set format y '%.0e'
set xtics (1e-5, 2e-5, 5e-5, 1e-4, 2e-4, 5e-4, 1e-3, 2e-3, 5e-3, 1e-2, 2e-2, 5e-2, 1e-1, 2e-1, 5e-1, 1e0, 2e0, 5e0, 1e1, 2e1, 5e1, 1e2, 2e2, 5e2, 1e3, 2e3, 5e3, 1e4, 2e4, 5e4)
set format x '%g'
set xlabel 'ns per ray-primitive test (mean over the ray sets)'
set ylabel 'worst hit/miss disagreement rate'
set yrange [1e-07:1]
set ytics add ('exact (0)' 3.33333e-06)
set arrow 1 from graph 0, first 0.0001 to graph 1, first 0.0001 nohead dt 2 lc rgb 'gray40'
unset label
set label 1 'floor 1e-04: points below it are exact (zero), staggered apart' at graph 0.02, first 0.00016 font ',8' tc rgb 'gray40'
set label 2 "textbook + division=estimate (fast)" at first 0.738721, first 0.14922 left offset 0.8,1 font ',8' tc rgb 'gray10'
set label 3 "textbook" at first 0.787646, first 0.14922 left offset 0.8,-2 font ',8' tc rgb 'gray10'
set label 4 "stable_fma + division=estimate" at first 1.07969, first 0.113091 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 5 "stable_fma + division=reciprocal" at first 1.15308, first 3.33333e-07 left offset 0.8,-1 font ',8' tc rgb 'gray10'
set label 6 "stable" at first 1.17554, first 8.37295e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 7 "stable_fma (default)" at first 1.18877, first 2.10319e-06 left offset 0.8,0 font ',8' tc rgb '#b01010'
set label 8 "stable_fma + division=newton" at first 1.26611, first 5.28298e-06 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 9 "compensated (robust)" at first 1.47979, first 1.32702e-05 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 10 "textbook [double x4]" at first 1.57666, first 3.33333e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 11 "stable_fma (default) [double x4]" at first 2.68726, first 8.37295e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 12 "stable_fma (default) [scalar float]" at first 9.85806, first 2.10319e-06 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 13 "stable_fma (default) [scalar double]" at first 12.2606, first 5.28298e-06 left offset 0.8,0 font ',8' tc rgb 'gray10'
set title 'sphere' font ',12'
set xrange [0.568247:82.8016]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
0.738721 0.14922
0.787646 0.14922
1.07969 0.113091
1.15308 3.33333e-07
1.17554 8.37295e-07
1.26611 5.28298e-06
1.47979 1.32702e-05
1.57666 3.33333e-07
2.68726 8.37295e-07
9.85806 2.10319e-06
12.2606 5.28298e-06
e
1.18877 2.10319e-06
e
unset label
set label 1 'floor 1e-04: points below it are exact (zero), staggered apart' at graph 0.02, first 0.00016 font ',8' tc rgb 'gray40'
set label 2 "moller_trumbore + division=estimate (fast)" at first 0.910758, first 0.0488281 left offset 0.8,1 font ',8' tc rgb 'gray10'
set label 3 "moller_trumbore" at first 0.95229, first 0.0351562 left offset 0.8,-1 font ',8' tc rgb 'gray10'
set label 4 "moller_trumbore + division=newton" at first 1.30181, first 0.0351562 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 5 "watertight (default)" at first 2.3385, first 3.33333e-07 left offset 0.8,0 font ',8' tc rgb '#b01010'
set label 6 "watertight + division=reciprocal" at first 2.36578, first 8.37295e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 7 "watertight + division=newton" at first 2.49507, first 2.10319e-06 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 8 "watertight + division=estimate" at first 2.64659, first 5.28298e-06 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 9 "watertight (default) [double x4]" at first 5.10637, first 1.32702e-05 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 10 "watertight (default) [scalar double]" at first 32.7164, first 3.33333e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 11 "watertight (default) [scalar float]" at first 36.5591, first 8.37295e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set title 'triangle' font ',12'
set xrange [0.700583:371.722]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
0.910758 0.0488281
0.95229 0.0351562
1.30181 0.0351562
2.36578 8.37295e-07
2.49507 2.10319e-06
2.64659 5.28298e-06
5.10637 1.32702e-05
32.7164 3.33333e-07
36.5591 8.37295e-07
e
2.3385 3.33333e-07
e
unset label
set label 1 'floor 1e-04: points below it are exact (zero), staggered apart' at graph 0.02, first 0.00016 font ',8' tc rgb 'gray40'
set label 2 "textbook" at first 1.95193, first 3.33333e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 3 "stable (default)" at first 1.98296, first 8.37295e-07 left offset 0.8,0 font ',8' tc rgb '#b01010'
set title 'quadric' font ',12'
set xrange [1.50149:7.80773]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
1.95193 3.33333e-07
e
1.98296 8.37295e-07
e
unset label
set label 1 'floor 1e-04: points below it are exact (zero), staggered apart' at graph 0.02, first 0.00016 font ',8' tc rgb 'gray40'
set label 2 "ferrari" at first 45.1938, first 0.523438 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 3 "isolate (default)" at first 46.4062, first 3.33333e-07 left offset 0.8,0 font ',8' tc rgb '#b01010'
set title 'torus' font ',12'
set xrange [34.7645:180.775]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
45.1938 0.523438
e
46.4062 3.33333e-07
e
unset multiplot
