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
set label 2 "textbook + division=estimate (fast)" at first 0.837466, first 0.146039 left offset 0.8,1 font ',8' tc rgb 'gray10'
set label 3 "textbook" at first 0.886081, first 0.146039 left offset 0.8,-2 font ',8' tc rgb 'gray10'
set label 4 "stable_fma + division=estimate" at first 1.35104, first 0.104457 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 5 "stable_fma + division=reciprocal" at first 1.41688, first 3.33333e-07 left offset 0.8,-1 font ',8' tc rgb 'gray10'
set label 6 "stable_fma (default)" at first 1.47678, first 8.37295e-07 left offset 0.8,0 font ',8' tc rgb '#b01010'
set label 7 "stable_fma + division=newton" at first 1.56169, first 2.10319e-06 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 8 "stable" at first 1.56591, first 5.28298e-06 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 9 "compensated (robust)" at first 1.78043, first 1.32702e-05 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 10 "textbook [double x4]" at first 2.28185, first 3.33333e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 11 "stable_fma (default) [double x4]" at first 2.93611, first 8.37295e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 12 "stable_fma (default) [scalar float]" at first 14.4314, first 2.10319e-06 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 13 "stable_fma (default) [scalar double]" at first 15.6246, first 5.28298e-06 left offset 0.8,0 font ',8' tc rgb 'gray10'
set title 'sphere' font ',12'
set xrange [0.644205:112.836]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
0.837466 0.146039
0.886081 0.146039
1.35104 0.104457
1.41688 3.33333e-07
1.56169 2.10319e-06
1.56591 5.28298e-06
1.78043 1.32702e-05
2.28185 3.33333e-07
2.93611 8.37295e-07
14.4314 2.10319e-06
15.6246 5.28298e-06
e
1.47678 8.37295e-07
e
unset label
set label 1 'floor 1e-04: points below it are exact (zero), staggered apart' at graph 0.02, first 0.00016 font ',8' tc rgb 'gray40'
set label 2 "moller_trumbore + division=estimate (fast)" at first 1.39893, first 0.0683594 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 3 "moller_trumbore" at first 1.45173, first 0.0427246 left offset 0.8,-1 font ',8' tc rgb 'gray10'
set label 4 "moller_trumbore + division=newton" at first 1.51252, first 0.0407715 left offset 0.8,-2 font ',8' tc rgb 'gray10'
set label 5 "watertight + division=reciprocal" at first 2.80762, first 3.33333e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 6 "watertight + division=estimate" at first 2.84119, first 8.37295e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 7 "watertight (default)" at first 2.91506, first 2.10319e-06 left offset 0.8,0 font ',8' tc rgb '#b01010'
set label 8 "watertight + division=newton" at first 2.91963, first 5.28298e-06 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 9 "watertight (default) [double x4]" at first 6.22605, first 1.32702e-05 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 10 "watertight (default) [scalar double]" at first 41.99, first 3.33333e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 11 "watertight (default) [scalar float]" at first 42.4475, first 8.37295e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set title 'triangle' font ',12'
set xrange [1.0761:398.22]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
1.39893 0.0683594
1.45173 0.0427246
1.51252 0.0407715
2.80762 3.33333e-07
2.84119 8.37295e-07
2.91963 5.28298e-06
6.22605 1.32702e-05
41.99 3.33333e-07
42.4475 8.37295e-07
e
2.91506 2.10319e-06
e
unset label
set label 1 'floor 1e-04: points below it are exact (zero), staggered apart' at graph 0.02, first 0.00016 font ',8' tc rgb 'gray40'
set label 2 "textbook" at first 1.53495, first 3.33333e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 3 "stable (default)" at first 1.5384, first 8.37295e-07 left offset 0.8,0 font ',8' tc rgb '#b01010'
set title 'quadric' font ',12'
set xrange [1.18073:6.13981]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
1.53495 3.33333e-07
e
1.5384 8.37295e-07
e
unset label
set label 1 'floor 1e-04: points below it are exact (zero), staggered apart' at graph 0.02, first 0.00016 font ',8' tc rgb 'gray40'
set label 2 "isolate (default)" at first 24.5001, first 3.33333e-07 left offset 0.8,0 font ',8' tc rgb '#b01010'
set label 3 "ferrari" at first 28.6218, first 0.510742 left offset 0.8,0 font ',8' tc rgb 'gray10'
set title 'torus' font ',12'
set xrange [18.8462:98.0002]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
28.6218 0.510742
e
24.5001 3.33333e-07
e
unset label
set label 1 'floor 1e-04: points below it are exact (zero), staggered apart' at graph 0.02, first 0.00016 font ',8' tc rgb 'gray40'
set label 2 "float inside" at first 151.158, first 3.33333e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 3 "double inside (default)" at first 321.963, first 8.37295e-07 left offset 0.8,0 font ',8' tc rgb '#b01010'
set title 'poly' font ',12'
set xrange [116.275:604.632]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
151.158 3.33333e-07
e
321.963 8.37295e-07
e
unset label
set label 1 'floor 1e-04: points below it are exact (zero), staggered apart' at graph 0.02, first 0.00016 font ',8' tc rgb 'gray40'
set label 2 "tessellated 1e-3" at first 1159.2, first 0.0366103 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 3 "direct (default)" at first 3223.69, first 3.33333e-07 left offset 0.8,0 font ',8' tc rgb '#b01010'
set label 4 "tessellated 1e-4" at first 4898.93, first 0.00486431 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 5 "tessellated 1e-5" at first 7806.67, first 8.37295e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set title 'patch' font ',12'
set xrange [891.69:13560.5]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
1159.2 0.0366103
4898.93 0.00486431
7806.67 8.37295e-07
e
3223.69 3.33333e-07
e
unset multiplot
