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
set label 2 "+ interfaces=nearest" at first 0.101263, first 1.53858e-07 left offset 0.8,-1 font ',8' tc rgb 'gray10'
set label 3 "default" at first 0.102406, first 1.53858e-07 left offset 0.8,-2 font ',8' tc rgb '#b01010'
set label 4 "+ sphere=textbook" at first 0.102899, first 1.48619e-05 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 5 "+ offset=fixed" at first 0.103067, first 0.000263231 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 6 "+ sphere=stable" at first 0.103617, first 1.93053e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 7 "+ triangle=moller_trumbore" at first 0.103887, first 1.59295e-07 left offset 0.8,3 font ',8' tc rgb 'gray10'
set label 8 "+ division=newton" at first 0.103931, first 5.89375e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 9 "+ torus=ferrari" at first 0.104115, first 1.54041e-07 right offset -0.8,-1 font ',8' tc rgb 'gray10'
set label 10 "fast" at first 0.104478, first 0.0690737 left offset 0.8,1 font ',8' tc rgb 'gray10'
set label 11 "+ division=reciprocal" at first 0.104491, first 5.89503e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 12 "+ quadric=textbook" at first 0.104547, first 7.38501e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 13 "+ division=estimate" at first 0.108761, first 0.0465677 left offset 0.8,0 font ',8' tc rgb 'gray10'
set title 'showcase.json' font ',12'
set xrange [0.0778949:0.405053]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
0.101263 1.53858e-07
0.102899 1.48619e-05
0.103067 0.000263231
0.103617 1.93053e-07
0.103887 1.59295e-07
0.103931 5.89375e-07
0.104115 1.54041e-07
0.104478 0.0690737
0.104491 5.89503e-07
0.104547 7.38501e-07
0.108761 0.0465677
e
0.102406 1.53858e-07
e
unset label
set label 1 'floor 1e-09: points below it are exact (zero), staggered apart' at graph 0.02, first 1.6e-09 font ',8' tc rgb 'gray40'
set label 2 "+ torus=ferrari" at first 0.00152307, first 3.33333e-12 right offset -0.8,0 font ',8' tc rgb 'gray10'
set label 3 "+ interfaces=nearest" at first 0.00152765, first 8.37295e-12 left offset 0.8,3 font ',8' tc rgb 'gray10'
set label 4 "+ sphere=stable" at first 0.00152976, first 2.10319e-11 right offset -0.8,0 font ',8' tc rgb 'gray10'
set label 5 "+ triangle=moller_trumbore" at first 0.0015326, first 5.28298e-11 left offset 0.8,2 font ',8' tc rgb 'gray10'
set label 6 "+ division=estimate" at first 0.00153416, first 1.32702e-10 left offset 0.8,-3 font ',8' tc rgb 'gray10'
set label 7 "+ sphere=textbook" at first 0.00153866, first 3.33333e-12 left offset 0.8,2 font ',8' tc rgb 'gray10'
set label 8 "+ quadric=textbook" at first 0.00154259, first 3.27192e-06 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 9 "+ division=newton" at first 0.00154299, first 8.37295e-12 left offset 0.8,2 font ',8' tc rgb 'gray10'
set label 10 "default" at first 0.00154695, first 2.10319e-11 left offset 0.8,0 font ',8' tc rgb '#b01010'
set label 11 "+ division=reciprocal" at first 0.00154731, first 5.28298e-11 left offset 0.8,3 font ',8' tc rgb 'gray10'
set label 12 "+ offset=fixed" at first 0.00154867, first 0.00121314 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 13 "fast" at first 0.00155642, first 0.00197102 left offset 0.8,1 font ',8' tc rgb 'gray10'
set title 'quadrics.json' font ',12'
set xrange [0.00117159:0.00609228]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
0.00152307 3.33333e-12
0.00152765 8.37295e-12
0.00152976 2.10319e-11
0.0015326 5.28298e-11
0.00153416 1.32702e-10
0.00153866 3.33333e-12
0.00154259 3.27192e-06
0.00154299 8.37295e-12
0.00154731 5.28298e-11
0.00154867 0.00121314
0.00155642 0.00197102
e
0.00154695 2.10319e-11
e
unset label
set label 1 'floor 1e-09: points below it are exact (zero), staggered apart' at graph 0.02, first 1.6e-09 font ',8' tc rgb 'gray40'
set label 2 "+ quadric=textbook" at first 0.00154966, first 3.33333e-12 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 3 "+ division=estimate" at first 0.00155422, first 8.37295e-12 left offset 0.8,3 font ',8' tc rgb 'gray10'
set label 4 "+ interfaces=nearest" at first 0.00155509, first 2.10319e-11 left offset 0.8,3 font ',8' tc rgb 'gray10'
set label 5 "default" at first 0.00155557, first 5.28298e-11 right offset -0.8,0 font ',8' tc rgb '#b01010'
set label 6 "+ division=reciprocal" at first 0.00155577, first 1.32702e-10 left offset 0.8,3 font ',8' tc rgb 'gray10'
set label 7 "+ offset=fixed" at first 0.00156514, first 0.0255463 left offset 0.8,-1 font ',8' tc rgb 'gray10'
set label 8 "+ triangle=moller_trumbore" at first 0.00156663, first 3.33333e-12 left offset 0.8,1 font ',8' tc rgb 'gray10'
set label 9 "+ sphere=textbook" at first 0.00157001, first 8.37295e-12 left offset 0.8,1 font ',8' tc rgb 'gray10'
set label 10 "+ sphere=stable" at first 0.00157334, first 2.10319e-11 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 11 "+ division=newton" at first 0.00157558, first 5.28298e-11 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 12 "+ torus=ferrari" at first 0.00166389, first 7.78221e-08 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 13 "fast" at first 0.00166696, first 0.0255463 left offset 0.8,0 font ',8' tc rgb 'gray10'
set title 'tori.json' font ',12'
set xrange [0.00119205:0.00619865]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
0.00154966 3.33333e-12
0.00155422 8.37295e-12
0.00155509 2.10319e-11
0.00155577 1.32702e-10
0.00156514 0.0255463
0.00156663 3.33333e-12
0.00157001 8.37295e-12
0.00157334 2.10319e-11
0.00157558 5.28298e-11
0.00166389 7.78221e-08
0.00166696 0.0255463
e
0.00155557 5.28298e-11
e
unset label
set label 1 'floor 1e-09: points below it are exact (zero), staggered apart' at graph 0.02, first 1.6e-09 font ',8' tc rgb 'gray40'
set label 2 "default" at first 0.00129564, first 6.25825e-05 left offset 0.8,-1 font ',8' tc rgb '#b01010'
set label 3 "+ interfaces=nearest" at first 0.00129882, first 6.25825e-05 left offset 0.8,1 font ',8' tc rgb 'gray10'
set label 4 "fast" at first 0.00129897, first 0.139827 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 5 "+ offset=fixed" at first 0.00129907, first 0.133782 right offset -0.8,0 font ',8' tc rgb 'gray10'
set label 6 "+ triangle=moller_trumbore" at first 0.00131081, first 6.25825e-05 left offset 0.8,2 font ',8' tc rgb 'gray10'
set label 7 "+ division=estimate" at first 0.0013121, first 0.00791349 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 8 "+ torus=ferrari" at first 0.00131256, first 6.25825e-05 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 9 "+ quadric=textbook" at first 0.00131356, first 6.25825e-05 left offset 0.8,-2 font ',8' tc rgb 'gray10'
set label 10 "+ division=newton" at first 0.00131557, first 6.49424e-05 left offset 0.8,3 font ',8' tc rgb 'gray10'
set label 11 "+ sphere=stable" at first 0.00131602, first 6.25931e-05 right offset -0.8,-1 font ',8' tc rgb 'gray10'
set label 12 "+ sphere=textbook" at first 0.00131789, first 0.025402 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 13 "+ division=reciprocal" at first 0.00131865, first 6.49424e-05 left offset 0.8,0 font ',8' tc rgb 'gray10'
set title 'far-and-grazing.json' font ',12'
set xrange [0.000996646:0.00518256]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
0.00129882 6.25825e-05
0.00129897 0.139827
0.00129907 0.133782
0.00131081 6.25825e-05
0.0013121 0.00791349
0.00131256 6.25825e-05
0.00131356 6.25825e-05
0.00131557 6.49424e-05
0.00131602 6.25931e-05
0.00131789 0.025402
0.00131865 6.49424e-05
e
0.00129564 6.25825e-05
e
unset multiplot
