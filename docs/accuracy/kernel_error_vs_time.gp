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
set ytics ('1e-04' 1e-04, '1e-03' 1e-03, '1e-02' 1e-02, '1e-01' 1e-01, '1e+00' 1e+00, 'exact (0)' 3.33333e-06)
set arrow 1 from graph 0, first 0.0001 to graph 1, first 0.0001 nohead dt 2 lc rgb 'gray40'
unset label
set label 1 'floor 1e-04: points below it are exact (zero), staggered apart' at graph 0.02, first 0.00016 font ',8' tc rgb 'gray40'
set label 2 "textbook + division=estimate (fast)" at first 0.790048, first 0.146039 left offset 0.8,1 font ',8' tc rgb 'gray10'
set label 3 "textbook" at first 0.863821, first 0.146039 left offset 0.8,-2 font ',8' tc rgb 'gray10'
set label 4 "stable_fma + division=estimate" at first 1.13928, first 0.104457 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 5 "stable_fma + division=reciprocal" at first 1.20584, first 3.33333e-07 left offset 0.8,-1 font ',8' tc rgb 'gray10'
set label 6 "stable" at first 1.22783, first 8.37295e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 7 "stable_fma (default)" at first 1.24357, first 2.10319e-06 left offset 0.8,0 font ',8' tc rgb '#b01010'
set label 8 "stable_fma + division=newton" at first 1.31793, first 5.28298e-06 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 9 "compensated (robust)" at first 1.51025, first 1.32702e-05 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 10 "textbook [double x4]" at first 1.8989, first 3.33333e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 11 "stable_fma (default) [double x4]" at first 3.20414, first 8.37295e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 12 "stable_fma (default) [scalar float]" at first 13.3732, first 2.10319e-06 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 13 "stable_fma (default) [scalar double]" at first 14.0469, first 5.28298e-06 left offset 0.8,0 font ',8' tc rgb 'gray10'
set title 'sphere' font ',12'
set xrange [0.607729:98.6819]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
0.790048 0.146039
0.863821 0.146039
1.13928 0.104457
1.20584 3.33333e-07
1.22783 8.37295e-07
1.31793 5.28298e-06
1.51025 1.32702e-05
1.8989 3.33333e-07
3.20414 8.37295e-07
13.3732 2.10319e-06
14.0469 5.28298e-06
e
1.24357 2.10319e-06
e
unset label
set label 1 'floor 1e-04: points below it are exact (zero), staggered apart' at graph 0.02, first 0.00016 font ',8' tc rgb 'gray40'
set label 2 "moller_trumbore + division=estimate (fast)" at first 1.05524, first 0.0759277 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 3 "moller_trumbore" at first 1.14616, first 0.0400391 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 4 "moller_trumbore + division=newton" at first 1.17157, first 0.0383301 left offset 0.8,-1 font ',8' tc rgb 'gray10'
set label 5 "watertight + division=reciprocal" at first 2.45662, first 3.33333e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 6 "watertight (default)" at first 2.48859, first 8.37295e-07 left offset 0.8,0 font ',8' tc rgb '#b01010'
set label 7 "watertight + division=estimate" at first 2.5078, first 2.10319e-06 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 8 "watertight + division=newton" at first 2.54047, first 5.28298e-06 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 9 "watertight (default) [double x4]" at first 5.50615, first 1.32702e-05 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 10 "watertight (default) [scalar double]" at first 38.1668, first 3.33333e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 11 "watertight (default) [scalar float]" at first 38.3146, first 8.37295e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set title 'triangle' font ',12'
set xrange [0.81172:402.783]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
1.05524 0.0759277
1.14616 0.0400391
1.17157 0.0383301
2.45662 3.33333e-07
2.5078 2.10319e-06
2.54047 5.28298e-06
5.50615 1.32702e-05
38.1668 3.33333e-07
38.3146 8.37295e-07
e
2.48859 8.37295e-07
e
unset label
set label 1 'floor 1e-04: points below it are exact (zero), staggered apart' at graph 0.02, first 0.00016 font ',8' tc rgb 'gray40'
set label 2 "textbook" at first 1.38807, first 3.33333e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 3 "stable (default)" at first 1.39873, first 8.37295e-07 left offset 0.8,0 font ',8' tc rgb '#b01010'
set title 'quadric' font ',12'
set xrange [1.06774:5.55227]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
1.38807 3.33333e-07
e
1.39873 8.37295e-07
e
unset label
set label 1 'floor 1e-04: points below it are exact (zero), staggered apart' at graph 0.02, first 0.00016 font ',8' tc rgb 'gray40'
set label 2 "isolate (default)" at first 22.2053, first 3.33333e-07 left offset 0.8,0 font ',8' tc rgb '#b01010'
set label 3 "ferrari" at first 25.9868, first 0.510742 left offset 0.8,0 font ',8' tc rgb 'gray10'
set title 'torus' font ',12'
set xrange [17.081:88.821]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
25.9868 0.510742
e
22.2053 3.33333e-07
e
unset multiplot
