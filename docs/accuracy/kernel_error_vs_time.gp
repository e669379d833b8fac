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
set label 2 "textbook + division=estimate (fast)" at first 0.747699, first 0.146039 left offset 0.8,1 font ',8' tc rgb 'gray10'
set label 3 "textbook" at first 0.793533, first 0.146039 left offset 0.8,-2 font ',8' tc rgb 'gray10'
set label 4 "stable_fma + division=estimate" at first 1.21606, first 0.104457 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 5 "stable_fma + division=reciprocal" at first 1.28143, first 3.33333e-07 left offset 0.8,-1 font ',8' tc rgb 'gray10'
set label 6 "stable" at first 1.30314, first 8.37295e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 7 "stable_fma (default)" at first 1.31965, first 2.10319e-06 left offset 0.8,0 font ',8' tc rgb '#b01010'
set label 8 "stable_fma + division=newton" at first 1.3931, first 5.28298e-06 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 9 "compensated (robust)" at first 1.59896, first 1.32702e-05 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 10 "textbook [double x4]" at first 1.96208, first 3.33333e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 11 "stable_fma (default) [double x4]" at first 2.64643, first 8.37295e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 12 "stable_fma (default) [scalar float]" at first 12.9321, first 2.10319e-06 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 13 "stable_fma (default) [scalar double]" at first 14.101, first 5.28298e-06 left offset 0.8,0 font ',8' tc rgb 'gray10'
set title 'sphere' font ',12'
set xrange [0.575153:102.464]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
0.747699 0.146039
0.793533 0.146039
1.21606 0.104457
1.28143 3.33333e-07
1.30314 8.37295e-07
1.3931 5.28298e-06
1.59896 1.32702e-05
1.96208 3.33333e-07
2.64643 8.37295e-07
12.9321 2.10319e-06
14.101 5.28298e-06
e
1.31965 2.10319e-06
e
unset label
set label 1 'floor 1e-04: points below it are exact (zero), staggered apart' at graph 0.02, first 0.00016 font ',8' tc rgb 'gray40'
set label 2 "moller_trumbore + division=estimate (fast)" at first 1.03387, first 0.0683594 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 3 "moller_trumbore + division=newton" at first 1.14832, first 0.0407715 left offset 0.8,-1 font ',8' tc rgb 'gray10'
set label 4 "moller_trumbore" at first 1.15343, first 0.0427246 left offset 0.8,2 font ',8' tc rgb 'gray10'
set label 5 "watertight + division=reciprocal" at first 2.43004, first 3.33333e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 6 "watertight + division=estimate" at first 2.4628, first 8.37295e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 7 "watertight + division=newton" at first 2.50282, first 2.10319e-06 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 8 "watertight (default)" at first 2.52113, first 5.28298e-06 left offset 0.8,0 font ',8' tc rgb '#b01010'
set label 9 "watertight (default) [double x4]" at first 5.51647, first 1.32702e-05 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 10 "watertight (default) [scalar double]" at first 37.787, first 3.33333e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 11 "watertight (default) [scalar float]" at first 38.0435, first 8.37295e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set title 'triangle' font ',12'
set xrange [0.795286:401.171]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
1.03387 0.0683594
1.14832 0.0407715
1.15343 0.0427246
2.43004 3.33333e-07
2.4628 8.37295e-07
2.50282 2.10319e-06
5.51647 1.32702e-05
37.787 3.33333e-07
38.0435 8.37295e-07
e
2.52113 5.28298e-06
e
unset label
set label 1 'floor 1e-04: points below it are exact (zero), staggered apart' at graph 0.02, first 0.00016 font ',8' tc rgb 'gray40'
set label 2 "textbook" at first 1.36763, first 3.33333e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 3 "stable (default)" at first 1.37884, first 8.37295e-07 left offset 0.8,0 font ',8' tc rgb '#b01010'
set title 'quadric' font ',12'
set xrange [1.05202:5.47051]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
1.36763 3.33333e-07
e
1.37884 8.37295e-07
e
unset label
set label 1 'floor 1e-04: points below it are exact (zero), staggered apart' at graph 0.02, first 0.00016 font ',8' tc rgb 'gray40'
set label 2 "isolate (default)" at first 22.1192, first 3.33333e-07 left offset 0.8,0 font ',8' tc rgb '#b01010'
set label 3 "ferrari" at first 25.6818, first 0.510742 left offset 0.8,0 font ',8' tc rgb 'gray10'
set title 'torus' font ',12'
set xrange [17.0148:88.4768]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
25.6818 0.510742
e
22.1192 3.33333e-07
e
unset label
set label 1 'floor 1e-04: points below it are exact (zero), staggered apart' at graph 0.02, first 0.00016 font ',8' tc rgb 'gray40'
set label 2 "float inside" at first 127.203, first 3.33333e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 3 "double inside (default)" at first 276.66, first 8.37295e-07 left offset 0.8,0 font ',8' tc rgb '#b01010'
set title 'poly' font ',12'
set xrange [97.8488:508.814]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
127.203 3.33333e-07
e
276.66 8.37295e-07
e
unset label
set label 1 'floor 1e-04: points below it are exact (zero), staggered apart' at graph 0.02, first 0.00016 font ',8' tc rgb 'gray40'
set label 2 "tessellated 1e-3" at first 844.446, first 0.0366103 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 3 "tessellated 1e-4" at first 1597.5, first 0.00486431 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 4 "direct (default)" at first 2615.02, first 3.33333e-07 left offset 0.8,0 font ',8' tc rgb '#b01010'
set label 5 "tessellated 1e-5" at first 4758.56, first 8.37295e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set title 'patch' font ',12'
set xrange [649.574:7973.91]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
844.446 0.0366103
1597.5 0.00486431
4758.56 8.37295e-07
e
2615.02 3.33333e-07
e
unset multiplot
