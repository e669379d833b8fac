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
set label 2 "+ offset=fixed" at first 0.170817, first 0.000317243 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 3 "+ sphere=textbook" at first 0.172631, first 1.48724e-05 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 4 "default" at first 0.173459, first 1.50825e-07 left offset 0.8,-1 font ',8' tc rgb '#b01010'
set label 5 "+ division=newton" at first 0.174297, first 7.48196e-07 left offset 0.8,1 font ',8' tc rgb 'gray10'
set label 6 "+ division=reciprocal" at first 0.175142, first 5.89182e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 7 "+ sphere=stable" at first 0.175496, first 1.90956e-07 left offset 0.8,-3 font ',8' tc rgb 'gray10'
set label 8 "+ torus=ferrari" at first 0.175579, first 1.51012e-07 right offset -0.8,-1 font ',8' tc rgb 'gray10'
set label 9 "+ quadric=textbook" at first 0.17696, first 7.37874e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 10 "+ triangle=moller_trumbore" at first 0.177418, first 1.56368e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 11 "fast" at first 0.204256, first 0.083769 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 12 "+ division=estimate" at first 0.274439, first 0.0849007 left offset 0.8,0 font ',8' tc rgb 'gray10'
set title 'showcase.json' font ',12'
set xrange [0.131398:0.683268]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
0.170817 0.000317243
0.172631 1.48724e-05
0.174297 7.48196e-07
0.175142 5.89182e-07
0.175496 1.90956e-07
0.175579 1.51012e-07
0.17696 7.37874e-07
0.177418 1.56368e-07
0.204256 0.083769
0.274439 0.0849007
e
0.173459 1.50825e-07
e
unset label
set label 1 'floor 1e-09: points below it are exact (zero), staggered apart' at graph 0.02, first 1.6e-09 font ',8' tc rgb 'gray40'
set label 2 "+ division=newton" at first 0.00255193, first 3.33333e-12 left offset 0.8,3 font ',8' tc rgb 'gray10'
set label 3 "+ torus=ferrari" at first 0.00256167, first 8.37295e-12 left offset 0.8,-1 font ',8' tc rgb 'gray10'
set label 4 "+ triangle=moller_trumbore" at first 0.00256405, first 2.10319e-11 left offset 0.8,-1 font ',8' tc rgb 'gray10'
set label 5 "+ sphere=stable" at first 0.00256653, first 5.28298e-11 left offset 0.8,1 font ',8' tc rgb 'gray10'
set label 6 "+ sphere=textbook" at first 0.00256725, first 1.32702e-10 left offset 0.8,2 font ',8' tc rgb 'gray10'
set label 7 "+ offset=fixed" at first 0.00256797, first 0.00121314 left offset 0.8,-1 font ',8' tc rgb 'gray10'
set label 8 "+ division=estimate" at first 0.00257021, first 3.33333e-12 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 9 "+ division=reciprocal" at first 0.00257854, first 8.37295e-12 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 10 "fast" at first 0.00259826, first 0.00197102 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 11 "default" at first 0.00259994, first 2.10319e-11 left offset 0.8,0 font ',8' tc rgb '#b01010'
set label 12 "+ quadric=textbook" at first 0.00262375, first 3.27192e-06 left offset 0.8,0 font ',8' tc rgb 'gray10'
set title 'quadrics.json' font ',12'
set xrange [0.00196303:0.0102077]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
0.00255193 3.33333e-12
0.00256167 8.37295e-12
0.00256405 2.10319e-11
0.00256653 5.28298e-11
0.00256725 1.32702e-10
0.00256797 0.00121314
0.00257021 3.33333e-12
0.00257854 8.37295e-12
0.00259826 0.00197102
0.00262375 3.27192e-06
e
0.00259994 2.10319e-11
e
unset label
set label 1 'floor 1e-09: points below it are exact (zero), staggered apart' at graph 0.02, first 1.6e-09 font ',8' tc rgb 'gray40'
set label 2 "+ division=newton" at first 0.00254969, first 3.33333e-12 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 3 "+ quadric=textbook" at first 0.0025926, first 8.37295e-12 left offset 0.8,2 font ',8' tc rgb 'gray10'
set label 4 "default" at first 0.00259523, first 2.10319e-11 right offset -0.8,0 font ',8' tc rgb '#b01010'
set label 5 "+ sphere=textbook" at first 0.00259705, first 5.28298e-11 left offset 0.8,1 font ',8' tc rgb 'gray10'
set label 6 "+ sphere=stable" at first 0.00260084, first 1.32702e-10 right offset -0.8,0 font ',8' tc rgb 'gray10'
set label 7 "+ triangle=moller_trumbore" at first 0.00261481, first 3.33333e-12 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 8 "+ offset=fixed" at first 0.00262267, first 0.0255463 left offset 0.8,-1 font ',8' tc rgb 'gray10'
set label 9 "+ division=estimate" at first 0.00271422, first 8.37295e-12 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 10 "fast" at first 0.00278778, first 0.0255463 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 11 "+ torus=ferrari" at first 0.00278946, first 7.78221e-08 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 12 "+ division=reciprocal" at first 0.00314092, first 2.10319e-11 left offset 0.8,3 font ',8' tc rgb 'gray10'
set title 'tori.json' font ',12'
set xrange [0.0019613:0.0101988]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
0.00254969 3.33333e-12
0.0025926 8.37295e-12
0.00259705 5.28298e-11
0.00260084 1.32702e-10
0.00261481 3.33333e-12
0.00262267 0.0255463
0.00271422 8.37295e-12
0.00278778 0.0255463
0.00278946 7.78221e-08
0.00314092 2.10319e-11
e
0.00259523 2.10319e-11
e
unset label
set label 1 'floor 1e-09: points below it are exact (zero), staggered apart' at graph 0.02, first 1.6e-09 font ',8' tc rgb 'gray40'
set label 2 "fast" at first 0.00199949, first 0.128897 left offset 0.8,1 font ',8' tc rgb 'gray10'
set label 3 "+ division=estimate" at first 0.00204277, first 0.0303038 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 4 "+ sphere=textbook" at first 0.00204345, first 0.0246184 left offset 0.8,-1 font ',8' tc rgb 'gray10'
set label 5 "default" at first 0.00204619, first 6.25825e-05 left offset 0.8,-1 font ',8' tc rgb '#b01010'
set label 6 "+ triangle=moller_trumbore" at first 0.00205331, first 6.25825e-05 left offset 0.8,1 font ',8' tc rgb 'gray10'
set label 7 "+ sphere=stable" at first 0.00205353, first 6.25931e-05 right offset -0.8,0 font ',8' tc rgb 'gray10'
set label 8 "+ torus=ferrari" at first 0.00205494, first 6.25825e-05 left offset 0.8,-2 font ',8' tc rgb 'gray10'
set label 9 "+ offset=fixed" at first 0.00205684, first 0.133782 right offset -0.8,1 font ',8' tc rgb 'gray10'
set label 10 "+ division=reciprocal" at first 0.00206968, first 6.49424e-05 left offset 0.8,2 font ',8' tc rgb 'gray10'
set label 11 "+ division=newton" at first 0.00206982, first 6.55451e-05 right offset -0.8,1 font ',8' tc rgb 'gray10'
set label 12 "+ quadric=textbook" at first 0.00208339, first 6.25825e-05 left offset 0.8,0 font ',8' tc rgb 'gray10'
set title 'far-and-grazing.json' font ',12'
set xrange [0.00153807:0.00799794]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
0.00199949 0.128897
0.00204277 0.0303038
0.00204345 0.0246184
0.00205331 6.25825e-05
0.00205353 6.25931e-05
0.00205494 6.25825e-05
0.00205684 0.133782
0.00206968 6.49424e-05
0.00206982 6.55451e-05
0.00208339 6.25825e-05
e
0.00204619 6.25825e-05
e
unset multiplot
