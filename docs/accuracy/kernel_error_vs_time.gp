set terminal pngcairo size 2100,1100 font ',10' noenhanced
set output 'kernel_error_vs_time.png'
set multiplot layout 2,3 title 'Kernels: error against time, one point per variant (float x8 lanes unless named; red: the default)' font ',13'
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
set label 2 "textbook + division=estimate (fast)" at first 0.814542, first 0.146039 left offset 0.8,1 font ',8' tc rgb 'gray10'
set label 3 "textbook" at first 0.892868, first 0.146039 left offset 0.8,-2 font ',8' tc rgb 'gray10'
set label 4 "stable_fma + division=estimate" at first 1.29961, first 0.104457 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 5 "stable_fma + division=reciprocal" at first 1.3732, first 3.33333e-07 left offset 0.8,-1 font ',8' tc rgb 'gray10'
set label 6 "stable_fma + division=newton" at first 1.50084, first 8.37295e-07 left offset 0.8,1 font ',8' tc rgb 'gray10'
set label 7 "stable" at first 1.51208, first 2.10319e-06 right offset -0.8,0 font ',8' tc rgb 'gray10'
set label 8 "stable_fma (default)" at first 1.55909, first 5.28298e-06 left offset 0.8,0 font ',8' tc rgb '#b01010'
set label 9 "compensated (robust)" at first 1.71713, first 1.32702e-05 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 10 "textbook [double x4]" at first 2.15321, first 3.33333e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 11 "stable_fma (default) [double x4]" at first 2.82574, first 8.37295e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 12 "stable_fma (default) [scalar float]" at first 14.1303, first 2.10319e-06 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 13 "stable_fma (default) [scalar double]" at first 15.5045, first 5.28298e-06 left offset 0.8,0 font ',8' tc rgb 'gray10'
set title 'sphere' font ',12'
set xrange [0.62657:113.262]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
0.814542 0.146039
0.892868 0.146039
1.29961 0.104457
1.3732 3.33333e-07
1.50084 8.37295e-07
1.51208 2.10319e-06
1.71713 1.32702e-05
2.15321 3.33333e-07
2.82574 8.37295e-07
14.1303 2.10319e-06
15.5045 5.28298e-06
e
1.55909 5.28298e-06
e
unset label
set label 1 'floor 1e-04: points below it are exact (zero), staggered apart' at graph 0.02, first 0.00016 font ',8' tc rgb 'gray40'
set label 2 "moller_trumbore + division=estimate (fast)" at first 1.04827, first 0.0683594 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 3 "moller_trumbore + division=newton" at first 1.16984, first 0.0407715 left offset 0.8,-1 font ',8' tc rgb 'gray10'
set label 4 "moller_trumbore" at first 1.2105, first 0.0427246 left offset 0.8,2 font ',8' tc rgb 'gray10'
set label 5 "watertight + division=reciprocal" at first 2.6469, first 3.33333e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 6 "watertight + division=estimate" at first 2.64972, first 8.37295e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 7 "watertight (default)" at first 2.67846, first 2.10319e-06 left offset 0.8,0 font ',8' tc rgb '#b01010'
set label 8 "watertight + division=newton" at first 2.70245, first 5.28298e-06 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 9 "watertight (default) [double x4]" at first 5.90463, first 1.32702e-05 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 10 "watertight (default) [scalar float]" at first 40.5148, first 3.33333e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 11 "watertight (default) [scalar double]" at first 41.1928, first 8.37295e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set title 'triangle' font ',12'
set xrange [0.806363:455.87]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
1.04827 0.0683594
1.16984 0.0407715
1.2105 0.0427246
2.6469 3.33333e-07
2.64972 8.37295e-07
2.70245 5.28298e-06
5.90463 1.32702e-05
40.5148 3.33333e-07
41.1928 8.37295e-07
e
2.67846 2.10319e-06
e
unset label
set label 1 'floor 1e-04: points below it are exact (zero), staggered apart' at graph 0.02, first 0.00016 font ',8' tc rgb 'gray40'
set label 2 "textbook" at first 1.50995, first 3.33333e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 3 "stable (default)" at first 1.52007, first 8.37295e-07 left offset 0.8,0 font ',8' tc rgb '#b01010'
set title 'quadric' font ',12'
set xrange [1.1615:6.03979]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
1.50995 3.33333e-07
e
1.52007 8.37295e-07
e
unset label
set label 1 'floor 1e-04: points below it are exact (zero), staggered apart' at graph 0.02, first 0.00016 font ',8' tc rgb 'gray40'
set label 2 "isolate (default)" at first 24.2012, first 3.33333e-07 left offset 0.8,0 font ',8' tc rgb '#b01010'
set label 3 "ferrari" at first 28.197, first 0.510742 left offset 0.8,0 font ',8' tc rgb 'gray10'
set title 'torus' font ',12'
set xrange [18.6163:96.8047]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
28.197 0.510742
e
24.2012 3.33333e-07
e
unset label
set label 1 'floor 1e-04: points below it are exact (zero), staggered apart' at graph 0.02, first 0.00016 font ',8' tc rgb 'gray40'
set label 2 "float inside" at first 148.485, first 3.33333e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 3 "double inside (default)" at first 317.864, first 8.37295e-07 left offset 0.8,0 font ',8' tc rgb '#b01010'
set title 'poly' font ',12'
set xrange [114.219:593.938]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
148.485 3.33333e-07
e
317.864 8.37295e-07
e
unset label
set label 1 'floor 1e-04: points below it are exact (zero), staggered apart' at graph 0.02, first 0.00016 font ',8' tc rgb 'gray40'
set label 2 "tessellated 1e-3" at first 1913.44, first 0.0366103 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 3 "direct (default)" at first 5024.06, first 3.33333e-07 left offset 0.8,0 font ',8' tc rgb '#b01010'
set label 4 "tessellated 1e-4" at first 5566.56, first 0.00486431 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 5 "tessellated 1e-5" at first 9849.68, first 8.37295e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set title 'patch' font ',12'
set xrange [1471.88:16206.6]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
1913.44 0.0366103
5566.56 0.00486431
9849.68 8.37295e-07
e
5024.06 3.33333e-07
e
unset multiplot
