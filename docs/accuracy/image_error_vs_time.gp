set terminal pngcairo size 1400,1100 font ',10' noenhanced
set output 'image_error_vs_time.png'
set multiplot layout 2,2 title 'Images: error against time, one point per accuracy mode or knob change (red: the default)' font ',13'
set logscale xy
set grid
unset key
set format y '%.0e'
set xtics (1e-5, 2e-5, 5e-5, 1e-4, 2e-4, 5e-4, 1e-3, 2e-3, 5e-3, 1e-2, 2e-2, 5e-2, 1e-1, 2e-1, 5e-1, 1e0, 2e0, 5e0, 1e1, 2e1, 5e1, 1e2, 2e2, 5e2, 1e3, 2e3, 5e3, 1e4, 2e4, 5e4)
set format x '%g'
set xlabel 'seconds per frame (1 thread)'
set ylabel 'RMSE against the robust render'
set yrange [1e-12:1]
set ytics ('1e-09' 1e-09, '1e-08' 1e-08, '1e-07' 1e-07, '1e-06' 1e-06, '1e-05' 1e-05, '1e-04' 1e-04, '1e-03' 1e-03, '1e-02' 1e-02, '1e-01' 1e-01, '1e+00' 1e+00, 'exact (0)' 3.33333e-11)
set arrow 1 from graph 0, first 1e-09 to graph 1, first 1e-09 nohead dt 2 lc rgb 'gray40'
unset label
set label 1 'floor 1e-09: points below it are exact (zero), staggered apart' at graph 0.02, first 1.6e-09 font ',8' tc rgb 'gray40'
set label 2 "+ offset=fixed" at first 0.111013, first 0.000263231 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 3 "+ division=newton" at first 0.112854, first 5.89375e-07 left offset 0.8,2 font ',8' tc rgb 'gray10'
set label 4 "+ division=reciprocal" at first 0.114352, first 5.89503e-07 left offset 0.8,-3 font ',8' tc rgb 'gray10'
set label 5 "+ division=estimate" at first 0.117646, first 0.0465677 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 6 "+ interfaces=nearest" at first 0.149658, first 1.53858e-07 right offset -0.8,0 font ',8' tc rgb 'gray10'
set label 7 "+ quadric=textbook" at first 0.153022, first 7.38501e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 8 "+ torus=ferrari" at first 0.160606, first 1.54041e-07 left offset 0.8,-3 font ',8' tc rgb 'gray10'
set label 9 "+ triangle=moller_trumbore" at first 0.208718, first 1.59295e-07 left offset 0.8,-1 font ',8' tc rgb 'gray10'
set label 10 "default" at first 0.231125, first 1.53858e-07 left offset 0.8,1 font ',8' tc rgb '#b01010'
set label 11 "+ sphere=stable" at first 0.231482, first 1.93053e-07 left offset 0.8,2 font ',8' tc rgb 'gray10'
set label 12 "+ sphere=textbook" at first 0.231559, first 1.48619e-05 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 13 "fast" at first 0.236253, first 0.0690737 left offset 0.8,0 font ',8' tc rgb 'gray10'
set title 'showcase.json' font ',12'
set xrange [0.0853943:0.44405]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
0.111013 0.000263231
0.112854 5.89375e-07
0.114352 5.89503e-07
0.117646 0.0465677
0.149658 1.53858e-07
0.153022 7.38501e-07
0.160606 1.54041e-07
0.208718 1.59295e-07
0.231482 1.93053e-07
0.231559 1.48619e-05
0.236253 0.0690737
e
0.231125 1.53858e-07
e
unset label
set label 1 'floor 1e-09: points below it are exact (zero), staggered apart' at graph 0.02, first 1.6e-09 font ',8' tc rgb 'gray40'
set label 2 "+ offset=fixed" at first 0.00170378, first 0.00121314 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 3 "+ torus=ferrari" at first 0.00170485, first 3.33333e-12 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 4 "+ interfaces=nearest" at first 0.00173276, first 8.37295e-12 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 5 "+ quadric=textbook" at first 0.00174151, first 3.27192e-06 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 6 "default" at first 0.00263534, first 2.10319e-11 right offset -0.8,0 font ',8' tc rgb '#b01010'
set label 7 "fast" at first 0.00264288, first 0.00197102 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 8 "+ sphere=textbook" at first 0.00278119, first 5.28298e-11 right offset -0.8,0 font ',8' tc rgb 'gray10'
set label 9 "+ division=reciprocal" at first 0.00286291, first 1.32702e-10 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 10 "+ division=estimate" at first 0.0028755, first 3.33333e-12 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 11 "+ division=newton" at first 0.00293478, first 8.37295e-12 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 12 "+ sphere=stable" at first 0.00293642, first 2.10319e-11 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 13 "+ triangle=moller_trumbore" at first 0.00294866, first 5.28298e-11 left offset 0.8,2 font ',8' tc rgb 'gray10'
set title 'quadrics.json' font ',12'
set xrange [0.0013106:0.00681513]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
0.00170378 0.00121314
0.00170485 3.33333e-12
0.00173276 8.37295e-12
0.00174151 3.27192e-06
0.00264288 0.00197102
0.00278119 5.28298e-11
0.00286291 1.32702e-10
0.0028755 3.33333e-12
0.00293478 8.37295e-12
0.00293642 2.10319e-11
0.00294866 5.28298e-11
e
0.00263534 2.10319e-11
e
unset label
set label 1 'floor 1e-09: points below it are exact (zero), staggered apart' at graph 0.02, first 1.6e-09 font ',8' tc rgb 'gray40'
set label 2 "+ triangle=moller_trumbore" at first 0.0017992, first 3.33333e-12 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 3 "+ sphere=stable" at first 0.00181259, first 8.37295e-12 right offset -0.8,0 font ',8' tc rgb 'gray10'
set label 4 "+ division=estimate" at first 0.00182103, first 2.10319e-11 left offset 0.8,1 font ',8' tc rgb 'gray10'
set label 5 "+ interfaces=nearest" at first 0.00182164, first 5.28298e-11 left offset 0.8,1 font ',8' tc rgb 'gray10'
set label 6 "+ offset=fixed" at first 0.00182403, first 0.0255463 left offset 0.8,-1 font ',8' tc rgb 'gray10'
set label 7 "default" at first 0.00182561, first 1.32702e-10 right offset -0.8,0 font ',8' tc rgb '#b01010'
set label 8 "+ division=newton" at first 0.00183164, first 3.33333e-12 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 9 "+ division=reciprocal" at first 0.00184495, first 8.37295e-12 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 10 "+ sphere=textbook" at first 0.00185724, first 2.10319e-11 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 11 "fast" at first 0.00194383, first 0.0255463 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 12 "+ quadric=textbook" at first 0.00265981, first 5.28298e-11 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 13 "+ torus=ferrari" at first 0.00274419, first 7.78221e-08 left offset 0.8,0 font ',8' tc rgb 'gray10'
set title 'tori.json' font ',12'
set xrange [0.001384:0.00719681]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
0.0017992 3.33333e-12
0.00181259 8.37295e-12
0.00182103 2.10319e-11
0.00182164 5.28298e-11
0.00182403 0.0255463
0.00183164 3.33333e-12
0.00184495 8.37295e-12
0.00185724 2.10319e-11
0.00194383 0.0255463
0.00265981 5.28298e-11
0.00274419 7.78221e-08
e
0.00182561 1.32702e-10
e
unset label
set label 1 'floor 1e-09: points below it are exact (zero), staggered apart' at graph 0.02, first 1.6e-09 font ',8' tc rgb 'gray40'
set label 2 "+ division=estimate" at first 0.00143229, first 0.00791349 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 3 "+ division=reciprocal" at first 0.00144065, first 6.49424e-05 left offset 0.8,-1 font ',8' tc rgb 'gray10'
set label 4 "+ offset=fixed" at first 0.00144651, first 0.133782 left offset 0.8,1 font ',8' tc rgb 'gray10'
set label 5 "+ torus=ferrari" at first 0.00145032, first 6.25825e-05 left offset 0.8,1 font ',8' tc rgb 'gray10'
set label 6 "+ sphere=stable" at first 0.00145112, first 6.25931e-05 left offset 0.8,-2 font ',8' tc rgb 'gray10'
set label 7 "default" at first 0.00145764, first 6.25825e-05 left offset 0.8,2 font ',8' tc rgb '#b01010'
set label 8 "fast" at first 0.00146353, first 0.139827 left offset 0.8,-1 font ',8' tc rgb 'gray10'
set label 9 "+ quadric=textbook" at first 0.00146681, first 6.25825e-05 left offset 0.8,-3 font ',8' tc rgb 'gray10'
set label 10 "+ triangle=moller_trumbore" at first 0.00147131, first 6.25825e-05 left offset 0.8,3 font ',8' tc rgb 'gray10'
set label 11 "+ interfaces=nearest" at first 0.00147163, first 6.25825e-05 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 12 "+ division=newton" at first 0.00148067, first 6.49424e-05 right offset -0.8,-1 font ',8' tc rgb 'gray10'
set label 13 "+ sphere=textbook" at first 0.00148503, first 0.025402 right offset -0.8,0 font ',8' tc rgb 'gray10'
set title 'far-and-grazing.json' font ',12'
set xrange [0.00110176:0.00572914]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
0.00143229 0.00791349
0.00144065 6.49424e-05
0.00144651 0.133782
0.00145032 6.25825e-05
0.00145112 6.25931e-05
0.00146353 0.139827
0.00146681 6.25825e-05
0.00147131 6.25825e-05
0.00147163 6.25825e-05
0.00148067 6.49424e-05
0.00148503 0.025402
e
0.00145764 6.25825e-05
e
unset multiplot
