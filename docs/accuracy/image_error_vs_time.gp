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
set label 2 "+ interfaces=nearest" at first 0.0977867, first 1.53858e-07 left offset 0.8,-1 font ',8' tc rgb 'gray10'
set label 3 "+ offset=fixed" at first 0.0997081, first 0.000263231 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 4 "+ sphere=textbook" at first 0.100252, first 1.48619e-05 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 5 "default" at first 0.100316, first 1.53858e-07 left offset 0.8,-2 font ',8' tc rgb '#b01010'
set label 6 "+ division=reciprocal" at first 0.10099, first 5.89503e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 7 "+ division=newton" at first 0.101133, first 5.89375e-07 right offset -0.8,0 font ',8' tc rgb 'gray10'
set label 8 "+ sphere=stable" at first 0.101249, first 1.93053e-07 left offset 0.8,3 font ',8' tc rgb 'gray10'
set label 9 "+ triangle=moller_trumbore" at first 0.101396, first 1.59295e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 10 "+ quadric=textbook" at first 0.101457, first 7.38501e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 11 "+ torus=ferrari" at first 0.10247, first 1.54041e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 12 "fast" at first 0.103033, first 0.0690737 left offset 0.8,1 font ',8' tc rgb 'gray10'
set label 13 "+ division=estimate" at first 0.10564, first 0.0465677 left offset 0.8,0 font ',8' tc rgb 'gray10'
set title 'showcase.json' font ',12'
set xrange [0.0752206:0.391147]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
0.0977867 1.53858e-07
0.0997081 0.000263231
0.100252 1.48619e-05
0.10099 5.89503e-07
0.101133 5.89375e-07
0.101249 1.93053e-07
0.101396 1.59295e-07
0.101457 7.38501e-07
0.10247 1.54041e-07
0.103033 0.0690737
0.10564 0.0465677
e
0.100316 1.53858e-07
e
unset label
set label 1 'floor 1e-09: points below it are exact (zero), staggered apart' at graph 0.02, first 1.6e-09 font ',8' tc rgb 'gray40'
set label 2 "+ torus=ferrari" at first 0.00154414, first 3.33333e-12 right offset -0.8,0 font ',8' tc rgb 'gray10'
set label 3 "+ division=newton" at first 0.00154492, first 8.37295e-12 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 4 "+ division=reciprocal" at first 0.00154787, first 2.10319e-11 left offset 0.8,2 font ',8' tc rgb 'gray10'
set label 5 "+ division=estimate" at first 0.00155037, first 5.28298e-11 left offset 0.8,2 font ',8' tc rgb 'gray10'
set label 6 "default" at first 0.00155545, first 1.32702e-10 right offset -0.8,0 font ',8' tc rgb '#b01010'
set label 7 "+ offset=fixed" at first 0.0015579, first 0.00121314 left offset 0.8,-1 font ',8' tc rgb 'gray10'
set label 8 "+ interfaces=nearest" at first 0.00155959, first 3.33333e-12 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 9 "+ triangle=moller_trumbore" at first 0.0015602, first 8.37295e-12 left offset 0.8,1 font ',8' tc rgb 'gray10'
set label 10 "+ sphere=stable" at first 0.00156062, first 2.10319e-11 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 11 "+ quadric=textbook" at first 0.00157044, first 3.27192e-06 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 12 "+ sphere=textbook" at first 0.00157749, first 5.28298e-11 left offset 0.8,3 font ',8' tc rgb 'gray10'
set label 13 "fast" at first 0.00160137, first 0.00197102 left offset 0.8,0 font ',8' tc rgb 'gray10'
set title 'quadrics.json' font ',12'
set xrange [0.0011878:0.00617657]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
0.00154414 3.33333e-12
0.00154492 8.37295e-12
0.00154787 2.10319e-11
0.00155037 5.28298e-11
0.0015579 0.00121314
0.00155959 3.33333e-12
0.0015602 8.37295e-12
0.00156062 2.10319e-11
0.00157044 3.27192e-06
0.00157749 5.28298e-11
0.00160137 0.00197102
e
0.00155545 1.32702e-10
e
unset label
set label 1 'floor 1e-09: points below it are exact (zero), staggered apart' at graph 0.02, first 1.6e-09 font ',8' tc rgb 'gray40'
set label 2 "default" at first 0.00157703, first 3.33333e-12 left offset 0.8,0 font ',8' tc rgb '#b01010'
set label 3 "+ division=estimate" at first 0.00157829, first 8.37295e-12 left offset 0.8,3 font ',8' tc rgb 'gray10'
set label 4 "+ sphere=stable" at first 0.0015806, first 2.10319e-11 left offset 0.8,-1 font ',8' tc rgb 'gray10'
set label 5 "+ division=reciprocal" at first 0.00158108, first 5.28298e-11 left offset 0.8,-1 font ',8' tc rgb 'gray10'
set label 6 "+ triangle=moller_trumbore" at first 0.00158181, first 1.32702e-10 left offset 0.8,2 font ',8' tc rgb 'gray10'
set label 7 "+ division=newton" at first 0.00158493, first 3.33333e-12 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 8 "+ quadric=textbook" at first 0.00158986, first 8.37295e-12 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 9 "+ interfaces=nearest" at first 0.00159003, first 2.10319e-11 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 10 "+ offset=fixed" at first 0.00159446, first 0.0255463 left offset 0.8,-1 font ',8' tc rgb 'gray10'
set label 11 "+ sphere=textbook" at first 0.00159619, first 5.28298e-11 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 12 "fast" at first 0.00166602, first 0.0255463 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 13 "+ torus=ferrari" at first 0.0016916, first 7.78221e-08 left offset 0.8,0 font ',8' tc rgb 'gray10'
set title 'tori.json' font ',12'
set xrange [0.0012131:0.00630814]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
0.00157829 8.37295e-12
0.0015806 2.10319e-11
0.00158108 5.28298e-11
0.00158181 1.32702e-10
0.00158493 3.33333e-12
0.00158986 8.37295e-12
0.00159003 2.10319e-11
0.00159446 0.0255463
0.00159619 5.28298e-11
0.00166602 0.0255463
0.0016916 7.78221e-08
e
0.00157703 3.33333e-12
e
unset label
set label 1 'floor 1e-09: points below it are exact (zero), staggered apart' at graph 0.02, first 1.6e-09 font ',8' tc rgb 'gray40'
set label 2 "+ offset=fixed" at first 0.00129532, first 0.133782 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 3 "+ interfaces=nearest" at first 0.00130336, first 6.25825e-05 left offset 0.8,-1 font ',8' tc rgb 'gray10'
set label 4 "+ division=estimate" at first 0.00130862, first 0.00791349 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 5 "default" at first 0.00131361, first 6.25825e-05 left offset 0.8,1 font ',8' tc rgb '#b01010'
set label 6 "+ division=newton" at first 0.00131568, first 6.49424e-05 left offset 0.8,2 font ',8' tc rgb 'gray10'
set label 7 "+ division=reciprocal" at first 0.0013185, first 6.49424e-05 left offset 0.8,-3 font ',8' tc rgb 'gray10'
set label 8 "+ torus=ferrari" at first 0.0013284, first 6.25825e-05 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 9 "+ quadric=textbook" at first 0.00132935, first 6.25825e-05 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 10 "fast" at first 0.0022268, first 0.139827 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 11 "+ sphere=textbook" at first 0.00228447, first 0.025402 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 12 "+ sphere=stable" at first 0.00228702, first 6.25931e-05 left offset 0.8,-1 font ',8' tc rgb 'gray10'
set label 13 "+ triangle=moller_trumbore" at first 0.00235764, first 6.25825e-05 left offset 0.8,1 font ',8' tc rgb 'gray10'
set title 'far-and-grazing.json' font ',12'
set xrange [0.000996399:0.00518128]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
0.00129532 0.133782
0.00130336 6.25825e-05
0.00130862 0.00791349
0.00131568 6.49424e-05
0.0013185 6.49424e-05
0.0013284 6.25825e-05
0.00132935 6.25825e-05
0.0022268 0.139827
0.00228447 0.025402
0.00228702 6.25931e-05
0.00235764 6.25825e-05
e
0.00131361 6.25825e-05
e
unset multiplot
