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
set label 2 "+ interfaces=nearest" at first 0.0984347, first 1.53858e-07 left offset 0.8,-1 font ',8' tc rgb 'gray10'
set label 3 "+ offset=fixed" at first 0.100354, first 0.000263231 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 4 "default" at first 0.101507, first 1.53858e-07 left offset 0.8,-2 font ',8' tc rgb '#b01010'
set label 5 "+ division=reciprocal" at first 0.101871, first 5.89503e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 6 "+ sphere=textbook" at first 0.101877, first 1.48619e-05 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 7 "+ sphere=stable" at first 0.101966, first 1.93053e-07 right offset -0.8,1 font ',8' tc rgb 'gray10'
set label 8 "+ triangle=moller_trumbore" at first 0.102079, first 1.59295e-07 left offset 0.8,3 font ',8' tc rgb 'gray10'
set label 9 "+ division=newton" at first 0.102089, first 5.89375e-07 right offset -0.8,1 font ',8' tc rgb 'gray10'
set label 10 "+ quadric=textbook" at first 0.102273, first 7.38501e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 11 "+ torus=ferrari" at first 0.102962, first 1.54041e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 12 "fast" at first 0.103436, first 0.0690737 left offset 0.8,1 font ',8' tc rgb 'gray10'
set label 13 "+ division=estimate" at first 0.106677, first 0.0465677 left offset 0.8,0 font ',8' tc rgb 'gray10'
set title 'showcase.json' font ',12'
set xrange [0.075719:0.393739]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
0.0984347 1.53858e-07
0.100354 0.000263231
0.101871 5.89503e-07
0.101877 1.48619e-05
0.101966 1.93053e-07
0.102079 1.59295e-07
0.102089 5.89375e-07
0.102273 7.38501e-07
0.102962 1.54041e-07
0.103436 0.0690737
0.106677 0.0465677
e
0.101507 1.53858e-07
e
unset label
set label 1 'floor 1e-09: points below it are exact (zero), staggered apart' at graph 0.02, first 1.6e-09 font ',8' tc rgb 'gray40'
set label 2 "+ interfaces=nearest" at first 0.00159344, first 3.33333e-12 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 3 "default" at first 0.00159602, first 8.37295e-12 left offset 0.8,0 font ',8' tc rgb '#b01010'
set label 4 "+ offset=fixed" at first 0.00159615, first 0.00121314 left offset 0.8,-1 font ',8' tc rgb 'gray10'
set label 5 "+ sphere=stable" at first 0.00159695, first 2.10319e-11 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 6 "+ sphere=textbook" at first 0.00159713, first 5.28298e-11 left offset 0.8,1 font ',8' tc rgb 'gray10'
set label 7 "+ division=newton" at first 0.0016004, first 1.32702e-10 left offset 0.8,2 font ',8' tc rgb 'gray10'
set label 8 "+ division=estimate" at first 0.00160148, first 3.33333e-12 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 9 "+ torus=ferrari" at first 0.00160333, first 8.37295e-12 right offset -0.8,0 font ',8' tc rgb 'gray10'
set label 10 "+ triangle=moller_trumbore" at first 0.00160596, first 2.10319e-11 left offset 0.8,1 font ',8' tc rgb 'gray10'
set label 11 "+ division=reciprocal" at first 0.00160848, first 5.28298e-11 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 12 "fast" at first 0.00162586, first 0.00197102 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 13 "+ quadric=textbook" at first 0.00162767, first 3.27192e-06 left offset 0.8,0 font ',8' tc rgb 'gray10'
set title 'quadrics.json' font ',12'
set xrange [0.00122572:0.00637374]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
0.00159344 3.33333e-12
0.00159615 0.00121314
0.00159695 2.10319e-11
0.00159713 5.28298e-11
0.0016004 1.32702e-10
0.00160148 3.33333e-12
0.00160333 8.37295e-12
0.00160596 2.10319e-11
0.00160848 5.28298e-11
0.00162586 0.00197102
0.00162767 3.27192e-06
e
0.00159602 8.37295e-12
e
unset label
set label 1 'floor 1e-09: points below it are exact (zero), staggered apart' at graph 0.02, first 1.6e-09 font ',8' tc rgb 'gray40'
set label 2 "+ interfaces=nearest" at first 0.00162609, first 3.33333e-12 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 3 "+ division=newton" at first 0.00163455, first 8.37295e-12 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 4 "+ offset=fixed" at first 0.00163484, first 0.0255463 left offset 0.8,-1 font ',8' tc rgb 'gray10'
set label 5 "+ triangle=moller_trumbore" at first 0.00163512, first 2.10319e-11 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 6 "+ sphere=stable" at first 0.00163673, first 5.28298e-11 left offset 0.8,1 font ',8' tc rgb 'gray10'
set label 7 "+ sphere=textbook" at first 0.00163843, first 1.32702e-10 left offset 0.8,2 font ',8' tc rgb 'gray10'
set label 8 "+ division=estimate" at first 0.00163969, first 3.33333e-12 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 9 "default" at first 0.00164104, first 8.37295e-12 right offset -0.8,0 font ',8' tc rgb '#b01010'
set label 10 "+ quadric=textbook" at first 0.00164204, first 2.10319e-11 left offset 0.8,1 font ',8' tc rgb 'gray10'
set label 11 "+ division=reciprocal" at first 0.00165093, first 5.28298e-11 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 12 "+ torus=ferrari" at first 0.00173595, first 7.78221e-08 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 13 "fast" at first 0.00175286, first 0.0255463 left offset 0.8,0 font ',8' tc rgb 'gray10'
set title 'tori.json' font ',12'
set xrange [0.00125084:0.00650434]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
0.00162609 3.33333e-12
0.00163455 8.37295e-12
0.00163484 0.0255463
0.00163512 2.10319e-11
0.00163673 5.28298e-11
0.00163843 1.32702e-10
0.00163969 3.33333e-12
0.00164204 2.10319e-11
0.00165093 5.28298e-11
0.00173595 7.78221e-08
0.00175286 0.0255463
e
0.00164104 8.37295e-12
e
unset label
set label 1 'floor 1e-09: points below it are exact (zero), staggered apart' at graph 0.02, first 1.6e-09 font ',8' tc rgb 'gray40'
set label 2 "fast" at first 0.0013553, first 0.139827 left offset 0.8,-1 font ',8' tc rgb 'gray10'
set label 3 "+ offset=fixed" at first 0.0013756, first 0.133782 left offset 0.8,1 font ',8' tc rgb 'gray10'
set label 4 "default" at first 0.00137582, first 6.25825e-05 left offset 0.8,-1 font ',8' tc rgb '#b01010'
set label 5 "+ interfaces=nearest" at first 0.00137848, first 6.25825e-05 left offset 0.8,1 font ',8' tc rgb 'gray10'
set label 6 "+ sphere=textbook" at first 0.00138021, first 0.025402 left offset 0.8,-3 font ',8' tc rgb 'gray10'
set label 7 "+ torus=ferrari" at first 0.00138748, first 6.25825e-05 left offset 0.8,-2 font ',8' tc rgb 'gray10'
set label 8 "+ quadric=textbook" at first 0.00138786, first 6.25825e-05 left offset 0.8,2 font ',8' tc rgb 'gray10'
set label 9 "+ sphere=stable" at first 0.00138998, first 6.25931e-05 right offset -0.8,-1 font ',8' tc rgb 'gray10'
set label 10 "+ division=estimate" at first 0.00139114, first 0.00791349 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 11 "+ division=reciprocal" at first 0.00139172, first 6.49424e-05 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 12 "+ triangle=moller_trumbore" at first 0.00139205, first 6.25825e-05 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 13 "+ division=newton" at first 0.00140302, first 6.49424e-05 right offset -0.8,1 font ',8' tc rgb 'gray10'
set title 'far-and-grazing.json' font ',12'
set xrange [0.00104254:0.0054212]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
0.0013553 0.139827
0.0013756 0.133782
0.00137848 6.25825e-05
0.00138021 0.025402
0.00138748 6.25825e-05
0.00138786 6.25825e-05
0.00138998 6.25931e-05
0.00139114 0.00791349
0.00139172 6.49424e-05
0.00139205 6.25825e-05
0.00140302 6.49424e-05
e
0.00137582 6.25825e-05
e
unset multiplot
