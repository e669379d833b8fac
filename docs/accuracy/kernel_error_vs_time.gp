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
set label 2 "textbook + division=estimate (fast)" at first 0.739502, first 0.146039 left offset 0.8,1 font ',8' tc rgb 'gray10'
set label 3 "textbook" at first 0.772369, first 0.146039 left offset 0.8,-2 font ',8' tc rgb 'gray10'
set label 4 "stable_fma + division=estimate" at first 1.20477, first 0.104457 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 5 "stable_fma + division=reciprocal" at first 1.27567, first 3.33333e-07 left offset 0.8,-1 font ',8' tc rgb 'gray10'
set label 6 "stable" at first 1.28442, first 8.37295e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 7 "stable_fma (default)" at first 1.31325, first 2.10319e-06 left offset 0.8,0 font ',8' tc rgb '#b01010'
set label 8 "stable_fma + division=newton" at first 1.38881, first 5.28298e-06 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 9 "compensated (robust)" at first 1.58813, first 1.32702e-05 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 10 "textbook [double x4]" at first 1.93968, first 3.33333e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 11 "stable_fma (default) [double x4]" at first 2.86368, first 8.37295e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 12 "stable_fma (default) [scalar float]" at first 13.2056, first 2.10319e-06 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 13 "stable_fma (default) [scalar double]" at first 14.3202, first 5.28298e-06 left offset 0.8,0 font ',8' tc rgb 'gray10'
set title 'sphere' font ',12'
set xrange [0.568848:105.647]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
0.739502 0.146039
0.772369 0.146039
1.20477 0.104457
1.27567 3.33333e-07
1.28442 8.37295e-07
1.38881 5.28298e-06
1.58813 1.32702e-05
1.93968 3.33333e-07
2.86368 8.37295e-07
13.2056 2.10319e-06
14.3202 5.28298e-06
e
1.31325 2.10319e-06
e
unset label
set label 1 'floor 1e-04: points below it are exact (zero), staggered apart' at graph 0.02, first 0.00016 font ',8' tc rgb 'gray40'
set label 2 "moller_trumbore + division=estimate (fast)" at first 1.02845, first 0.0683594 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 3 "moller_trumbore" at first 1.06886, first 0.0427246 left offset 0.8,-1 font ',8' tc rgb 'gray10'
set label 4 "moller_trumbore + division=newton" at first 1.14322, first 0.0407715 left offset 0.8,-2 font ',8' tc rgb 'gray10'
set label 5 "watertight + division=reciprocal" at first 2.45429, first 3.33333e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 6 "watertight (default)" at first 2.48991, first 8.37295e-07 left offset 0.8,0 font ',8' tc rgb '#b01010'
set label 7 "watertight + division=estimate" at first 2.49601, first 2.10319e-06 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 8 "watertight + division=newton" at first 2.53312, first 5.28298e-06 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 9 "watertight (default) [double x4]" at first 5.40074, first 1.32702e-05 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 10 "watertight (default) [scalar double]" at first 37.8845, first 3.33333e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 11 "watertight (default) [scalar float]" at first 38.9602, first 8.37295e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set title 'triangle' font ',12'
set xrange [0.791117:404.014]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
1.02845 0.0683594
1.06886 0.0427246
1.14322 0.0407715
2.45429 3.33333e-07
2.49601 2.10319e-06
2.53312 5.28298e-06
5.40074 1.32702e-05
37.8845 3.33333e-07
38.9602 8.37295e-07
e
2.48991 8.37295e-07
e
unset label
set label 1 'floor 1e-04: points below it are exact (zero), staggered apart' at graph 0.02, first 0.00016 font ',8' tc rgb 'gray40'
set label 2 "textbook" at first 1.38658, first 3.33333e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 3 "stable (default)" at first 1.39615, first 8.37295e-07 left offset 0.8,0 font ',8' tc rgb '#b01010'
set title 'quadric' font ',12'
set xrange [1.0666:5.54631]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
1.38658 3.33333e-07
e
1.39615 8.37295e-07
e
unset label
set label 1 'floor 1e-04: points below it are exact (zero), staggered apart' at graph 0.02, first 0.00016 font ',8' tc rgb 'gray40'
set label 2 "isolate (default)" at first 22.2499, first 3.33333e-07 left offset 0.8,0 font ',8' tc rgb '#b01010'
set label 3 "ferrari" at first 26.0364, first 0.510742 left offset 0.8,0 font ',8' tc rgb 'gray10'
set title 'torus' font ',12'
set xrange [17.1153:88.9995]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
26.0364 0.510742
e
22.2499 3.33333e-07
e
unset label
set label 1 'floor 1e-04: points below it are exact (zero), staggered apart' at graph 0.02, first 0.00016 font ',8' tc rgb 'gray40'
set label 2 "float inside" at first 138.456, first 3.33333e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 3 "double inside (default)" at first 290.271, first 8.37295e-07 left offset 0.8,0 font ',8' tc rgb '#b01010'
set title 'poly' font ',12'
set xrange [106.505:553.826]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
138.456 3.33333e-07
e
290.271 8.37295e-07
e
unset multiplot
