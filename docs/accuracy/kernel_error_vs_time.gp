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
set label 2 "textbook + division=estimate (fast)" at first 1.05119, first 0.146039 left offset 0.8,1 font ',8' tc rgb 'gray10'
set label 3 "textbook" at first 1.22736, first 0.146039 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 4 "stable_fma + division=estimate" at first 2.12594, first 0.104457 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 5 "stable_fma (default)" at first 2.14758, first 3.33333e-07 left offset 0.8,-1 font ',8' tc rgb '#b01010'
set label 6 "stable_fma + division=reciprocal" at first 2.24077, first 8.37295e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 7 "stable" at first 2.32451, first 2.10319e-06 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 8 "stable_fma + division=newton" at first 2.3603, first 5.28298e-06 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 9 "compensated (robust)" at first 2.81639, first 1.32702e-05 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 10 "textbook [double x4]" at first 2.9299, first 3.33333e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 11 "stable_fma (default) [double x4]" at first 3.88415, first 8.37295e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 12 "stable_fma (default) [scalar float]" at first 19.1184, first 2.10319e-06 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 13 "stable_fma (default) [scalar double]" at first 20.7369, first 5.28298e-06 left offset 0.8,0 font ',8' tc rgb 'gray10'
set title 'sphere' font ',12'
set xrange [0.808608:154.62]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
1.05119 0.146039
1.22736 0.146039
2.12594 0.104457
2.24077 8.37295e-07
2.32451 2.10319e-06
2.3603 5.28298e-06
2.81639 1.32702e-05
2.9299 3.33333e-07
3.88415 8.37295e-07
19.1184 2.10319e-06
20.7369 5.28298e-06
e
2.14758 3.33333e-07
e
unset label
set label 1 'floor 1e-04: points below it are exact (zero), staggered apart' at graph 0.02, first 0.00016 font ',8' tc rgb 'gray40'
set label 2 "moller_trumbore + division=estimate (fast)" at first 1.73016, first 0.0683594 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 3 "moller_trumbore" at first 1.79323, first 0.0427246 left offset 0.8,-1 font ',8' tc rgb 'gray10'
set label 4 "moller_trumbore + division=newton" at first 1.85863, first 0.0407715 left offset 0.8,-2 font ',8' tc rgb 'gray10'
set label 5 "watertight + division=estimate" at first 3.71639, first 3.33333e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 6 "watertight + division=newton" at first 3.71781, first 8.37295e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 7 "watertight + division=reciprocal" at first 3.74419, first 2.10319e-06 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 8 "watertight (default)" at first 3.74995, first 5.28298e-06 left offset 0.8,0 font ',8' tc rgb '#b01010'
set label 9 "watertight (default) [double x4]" at first 8.08384, first 1.32702e-05 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 10 "watertight (default) [scalar float]" at first 51.8924, first 3.33333e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 11 "watertight (default) [scalar double]" at first 52.6612, first 8.37295e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set title 'triangle' font ',12'
set xrange [1.33089:503.428]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
1.73016 0.0683594
1.79323 0.0427246
1.85863 0.0407715
3.71639 3.33333e-07
3.71781 8.37295e-07
3.74419 2.10319e-06
8.08384 1.32702e-05
51.8924 3.33333e-07
52.6612 8.37295e-07
e
3.74995 5.28298e-06
e
unset label
set label 1 'floor 1e-04: points below it are exact (zero), staggered apart' at graph 0.02, first 0.00016 font ',8' tc rgb 'gray40'
set label 2 "textbook" at first 1.8274, first 3.33333e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 3 "stable (default)" at first 1.90096, first 8.37295e-07 left offset 0.8,0 font ',8' tc rgb '#b01010'
set title 'quadric' font ',12'
set xrange [1.40569:7.3096]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
1.8274 3.33333e-07
e
1.90096 8.37295e-07
e
unset label
set label 1 'floor 1e-04: points below it are exact (zero), staggered apart' at graph 0.02, first 0.00016 font ',8' tc rgb 'gray40'
set label 2 "isolate (default)" at first 28.2894, first 3.33333e-07 left offset 0.8,0 font ',8' tc rgb '#b01010'
set label 3 "ferrari" at first 30.8743, first 0.510742 left offset 0.8,0 font ',8' tc rgb 'gray10'
set title 'torus' font ',12'
set xrange [21.7611:113.157]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
30.8743 0.510742
e
28.2894 3.33333e-07
e
unset label
set label 1 'floor 1e-04: points below it are exact (zero), staggered apart' at graph 0.02, first 0.00016 font ',8' tc rgb 'gray40'
set label 2 "float inside" at first 156.299, first 3.33333e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 3 "double inside (default)" at first 357.829, first 8.37295e-07 left offset 0.8,0 font ',8' tc rgb '#b01010'
set title 'poly' font ',12'
set xrange [120.23:625.197]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
156.299 3.33333e-07
e
357.829 8.37295e-07
e
unset label
set label 1 'floor 1e-04: points below it are exact (zero), staggered apart' at graph 0.02, first 0.00016 font ',8' tc rgb 'gray40'
set label 2 "tessellated 1e-3" at first 1003.88, first 0.0366103 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 3 "direct (default)" at first 3072, first 3.33333e-07 left offset 0.8,0 font ',8' tc rgb '#b01010'
set label 4 "tessellated 1e-4" at first 3389.44, first 0.00486431 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 5 "tessellated 1e-5" at first 7323.96, first 8.37295e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set title 'patch' font ',12'
set xrange [772.215:12929.1]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
1003.88 0.0366103
3389.44 0.00486431
7323.96 8.37295e-07
e
3072 3.33333e-07
e
unset multiplot
