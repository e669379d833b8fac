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
set label 2 "+ sphere=textbook" at first 0.0827428, first 1.48724e-05 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 3 "+ offset=fixed" at first 0.083089, first 0.000317243 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 4 "+ sphere=stable" at first 0.0833414, first 1.90956e-07 right offset -0.8,0 font ',8' tc rgb 'gray10'
set label 5 "default" at first 0.0833738, first 1.50825e-07 left offset 0.8,-1 font ',8' tc rgb '#b01010'
set label 6 "+ triangle=moller_trumbore" at first 0.0834982, first 1.56368e-07 left offset 0.8,-3 font ',8' tc rgb 'gray10'
set label 7 "+ division=reciprocal" at first 0.0838248, first 5.89182e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 8 "+ division=newton" at first 0.0839073, first 5.89047e-07 left offset 0.8,2 font ',8' tc rgb 'gray10'
set label 9 "+ quadric=textbook" at first 0.0840473, first 7.37874e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 10 "+ torus=ferrari" at first 0.0852165, first 1.51012e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 11 "fast" at first 0.0858972, first 0.0690733 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 12 "+ division=estimate" at first 0.0862743, first 0.0465675 left offset 0.8,-1 font ',8' tc rgb 'gray10'
set title 'showcase.json' font ',12'
set xrange [0.0636483:0.330971]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
0.0827428 1.48724e-05
0.083089 0.000317243
0.0833414 1.90956e-07
0.0834982 1.56368e-07
0.0838248 5.89182e-07
0.0839073 5.89047e-07
0.0840473 7.37874e-07
0.0852165 1.51012e-07
0.0858972 0.0690733
0.0862743 0.0465675
e
0.0833738 1.50825e-07
e
unset label
set label 1 'floor 1e-09: points below it are exact (zero), staggered apart' at graph 0.02, first 1.6e-09 font ',8' tc rgb 'gray40'
set label 2 "+ torus=ferrari" at first 0.00149019, first 3.33333e-12 right offset -0.8,0 font ',8' tc rgb 'gray10'
set label 3 "+ offset=fixed" at first 0.00149149, first 0.00121314 left offset 0.8,-1 font ',8' tc rgb 'gray10'
set label 4 "default" at first 0.00149188, first 8.37295e-12 left offset 0.8,-1 font ',8' tc rgb '#b01010'
set label 5 "+ division=estimate" at first 0.00149195, first 2.10319e-11 left offset 0.8,1 font ',8' tc rgb 'gray10'
set label 6 "+ division=newton" at first 0.00149285, first 5.28298e-11 left offset 0.8,1 font ',8' tc rgb 'gray10'
set label 7 "+ division=reciprocal" at first 0.0014984, first 1.32702e-10 left offset 0.8,-2 font ',8' tc rgb 'gray10'
set label 8 "+ sphere=textbook" at first 0.00150001, first 3.33333e-12 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 9 "+ sphere=stable" at first 0.00150109, first 8.37295e-12 right offset -0.8,2 font ',8' tc rgb 'gray10'
set label 10 "+ triangle=moller_trumbore" at first 0.00150192, first 2.10319e-11 left offset 0.8,3 font ',8' tc rgb 'gray10'
set label 11 "fast" at first 0.00150737, first 0.00197102 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 12 "+ quadric=textbook" at first 0.00152336, first 3.27192e-06 left offset 0.8,0 font ',8' tc rgb 'gray10'
set title 'quadrics.json' font ',12'
set xrange [0.0011463:0.00596076]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
0.00149019 3.33333e-12
0.00149149 0.00121314
0.00149195 2.10319e-11
0.00149285 5.28298e-11
0.0014984 1.32702e-10
0.00150001 3.33333e-12
0.00150109 8.37295e-12
0.00150192 2.10319e-11
0.00150737 0.00197102
0.00152336 3.27192e-06
e
0.00149188 8.37295e-12
e
unset label
set label 1 'floor 1e-09: points below it are exact (zero), staggered apart' at graph 0.02, first 1.6e-09 font ',8' tc rgb 'gray40'
set label 2 "+ offset=fixed" at first 0.00154935, first 0.0255463 left offset 0.8,-1 font ',8' tc rgb 'gray10'
set label 3 "default" at first 0.00155215, first 3.33333e-12 right offset -0.8,0 font ',8' tc rgb '#b01010'
set label 4 "+ triangle=moller_trumbore" at first 0.00155812, first 8.37295e-12 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 5 "+ sphere=textbook" at first 0.0015583, first 2.10319e-11 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 6 "+ division=reciprocal" at first 0.00156154, first 5.28298e-11 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 7 "+ division=newton" at first 0.00156225, first 1.32702e-10 left offset 0.8,1 font ',8' tc rgb 'gray10'
set label 8 "+ division=estimate" at first 0.00156252, first 3.33333e-12 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 9 "+ quadric=textbook" at first 0.00156267, first 8.37295e-12 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 10 "+ sphere=stable" at first 0.00156331, first 2.10319e-11 right offset -0.8,0 font ',8' tc rgb 'gray10'
set label 11 "+ torus=ferrari" at first 0.00164573, first 7.78221e-08 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 12 "fast" at first 0.00165343, first 0.0255463 left offset 0.8,0 font ',8' tc rgb 'gray10'
set title 'tori.json' font ',12'
set xrange [0.00119181:0.00619741]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
0.00154935 0.0255463
0.00155812 8.37295e-12
0.0015583 2.10319e-11
0.00156154 5.28298e-11
0.00156225 1.32702e-10
0.00156252 3.33333e-12
0.00156267 8.37295e-12
0.00156331 2.10319e-11
0.00164573 7.78221e-08
0.00165343 0.0255463
e
0.00155215 3.33333e-12
e
unset label
set label 1 'floor 1e-09: points below it are exact (zero), staggered apart' at graph 0.02, first 1.6e-09 font ',8' tc rgb 'gray40'
set label 2 "+ offset=fixed" at first 0.00127807, first 0.133782 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 3 "fast" at first 0.00127842, first 0.139827 left offset 0.8,1 font ',8' tc rgb 'gray10'
set label 4 "default" at first 0.00128336, first 6.25825e-05 left offset 0.8,-1 font ',8' tc rgb '#b01010'
set label 5 "+ sphere=textbook" at first 0.00128992, first 0.025402 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 6 "+ division=estimate" at first 0.00129416, first 0.00791349 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 7 "+ torus=ferrari" at first 0.00129827, first 6.25825e-05 left offset 0.8,1 font ',8' tc rgb 'gray10'
set label 8 "+ quadric=textbook" at first 0.00129852, first 6.25825e-05 left offset 0.8,-2 font ',8' tc rgb 'gray10'
set label 9 "+ triangle=moller_trumbore" at first 0.00129906, first 6.25825e-05 left offset 0.8,2 font ',8' tc rgb 'gray10'
set label 10 "+ sphere=stable" at first 0.0012993, first 6.25931e-05 right offset -0.8,-1 font ',8' tc rgb 'gray10'
set label 11 "+ division=newton" at first 0.00130178, first 6.49424e-05 left offset 0.8,3 font ',8' tc rgb 'gray10'
set label 12 "+ division=reciprocal" at first 0.0013079, first 6.49424e-05 left offset 0.8,0 font ',8' tc rgb 'gray10'
set title 'far-and-grazing.json' font ',12'
set xrange [0.000983128:0.00511226]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
0.00127807 0.133782
0.00127842 0.139827
0.00128992 0.025402
0.00129416 0.00791349
0.00129827 6.25825e-05
0.00129852 6.25825e-05
0.00129906 6.25825e-05
0.0012993 6.25931e-05
0.00130178 6.49424e-05
0.0013079 6.49424e-05
e
0.00128336 6.25825e-05
e
unset multiplot
