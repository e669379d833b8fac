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
set label 2 "textbook + division=estimate (fast)" at first 0.715598, first 0.146039 left offset 0.8,1 font ',8' tc rgb 'gray10'
set label 3 "textbook" at first 0.759744, first 0.146039 left offset 0.8,-2 font ',8' tc rgb 'gray10'
set label 4 "stable_fma + division=estimate" at first 1.1619, first 0.104457 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 5 "stable_fma + division=reciprocal" at first 1.23235, first 3.33333e-07 left offset 0.8,-1 font ',8' tc rgb 'gray10'
set label 6 "stable" at first 1.27654, first 8.37295e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 7 "stable_fma (default)" at first 1.30212, first 2.10319e-06 left offset 0.8,0 font ',8' tc rgb '#b01010'
set label 8 "stable_fma + division=newton" at first 1.38444, first 5.28298e-06 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 9 "compensated (robust)" at first 1.61677, first 1.32702e-05 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 10 "textbook [double x4]" at first 1.95941, first 3.33333e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 11 "stable_fma (default) [double x4]" at first 2.9109, first 8.37295e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 12 "stable_fma (default) [scalar float]" at first 13.3828, first 2.10319e-06 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 13 "stable_fma (default) [scalar double]" at first 14.2946, first 5.28298e-06 left offset 0.8,0 font ',8' tc rgb 'gray10'
set title 'sphere' font ',12'
set xrange [0.55046:107.351]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
0.715598 0.146039
0.759744 0.146039
1.1619 0.104457
1.23235 3.33333e-07
1.27654 8.37295e-07
1.38444 5.28298e-06
1.61677 1.32702e-05
1.95941 3.33333e-07
2.9109 8.37295e-07
13.3828 2.10319e-06
14.2946 5.28298e-06
e
1.30212 2.10319e-06
e
unset label
set label 1 'floor 1e-04: points below it are exact (zero), staggered apart' at graph 0.02, first 0.00016 font ',8' tc rgb 'gray40'
set label 2 "moller_trumbore + division=estimate (fast)" at first 1.1356, first 0.0683594 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 3 "moller_trumbore" at first 1.1884, first 0.0427246 left offset 0.8,-1 font ',8' tc rgb 'gray10'
set label 4 "moller_trumbore + division=newton" at first 1.27524, first 0.0407715 left offset 0.8,-2 font ',8' tc rgb 'gray10'
set label 5 "watertight + division=estimate" at first 2.51488, first 3.33333e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 6 "watertight + division=reciprocal" at first 2.5168, first 8.37295e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 7 "watertight (default)" at first 2.53909, first 2.10319e-06 left offset 0.8,0 font ',8' tc rgb '#b01010'
set label 8 "watertight + division=newton" at first 2.60728, first 5.28298e-06 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 9 "watertight (default) [double x4]" at first 5.70167, first 1.32702e-05 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 10 "watertight (default) [scalar float]" at first 38.1102, first 3.33333e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 11 "watertight (default) [scalar double]" at first 38.3733, first 8.37295e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set title 'triangle' font ',12'
set xrange [0.873538:389.486]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
1.1356 0.0683594
1.1884 0.0427246
1.27524 0.0407715
2.51488 3.33333e-07
2.5168 8.37295e-07
2.60728 5.28298e-06
5.70167 1.32702e-05
38.1102 3.33333e-07
38.3733 8.37295e-07
e
2.53909 2.10319e-06
e
unset label
set label 1 'floor 1e-04: points below it are exact (zero), staggered apart' at graph 0.02, first 0.00016 font ',8' tc rgb 'gray40'
set label 2 "textbook" at first 1.38155, first 3.33333e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 3 "stable (default)" at first 1.39336, first 8.37295e-07 left offset 0.8,0 font ',8' tc rgb '#b01010'
set title 'quadric' font ',12'
set xrange [1.06273:5.5262]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
1.38155 3.33333e-07
e
1.39336 8.37295e-07
e
unset label
set label 1 'floor 1e-04: points below it are exact (zero), staggered apart' at graph 0.02, first 0.00016 font ',8' tc rgb 'gray40'
set label 2 "isolate (default)" at first 22.2712, first 3.33333e-07 left offset 0.8,0 font ',8' tc rgb '#b01010'
set label 3 "ferrari" at first 25.9911, first 0.510742 left offset 0.8,0 font ',8' tc rgb 'gray10'
set title 'torus' font ',12'
set xrange [17.1317:89.085]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
25.9911 0.510742
e
22.2712 3.33333e-07
e
unset multiplot
