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
set label 2 "+ interfaces=nearest" at first 0.0980393, first 1.53858e-07 left offset 0.8,-1 font ',8' tc rgb 'gray10'
set label 3 "+ offset=fixed" at first 0.0992081, first 0.000263231 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 4 "+ sphere=textbook" at first 0.0994404, first 1.48619e-05 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 5 "default" at first 0.09982, first 1.53858e-07 left offset 0.8,-2 font ',8' tc rgb '#b01010'
set label 6 "+ division=reciprocal" at first 0.100051, first 5.89503e-07 left offset 0.8,2 font ',8' tc rgb 'gray10'
set label 7 "+ triangle=moller_trumbore" at first 0.10016, first 1.59295e-07 left offset 0.8,1 font ',8' tc rgb 'gray10'
set label 8 "+ division=newton" at first 0.100316, first 5.89375e-07 left offset 0.8,1 font ',8' tc rgb 'gray10'
set label 9 "+ sphere=stable" at first 0.100357, first 1.93053e-07 right offset -0.8,1 font ',8' tc rgb 'gray10'
set label 10 "+ quadric=textbook" at first 0.100738, first 7.38501e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 11 "+ torus=ferrari" at first 0.100947, first 1.54041e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 12 "fast" at first 0.101538, first 0.0690737 left offset 0.8,1 font ',8' tc rgb 'gray10'
set label 13 "+ division=estimate" at first 0.105254, first 0.0465677 left offset 0.8,0 font ',8' tc rgb 'gray10'
set title 'showcase.json' font ',12'
set xrange [0.0754149:0.392157]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
0.0980393 1.53858e-07
0.0992081 0.000263231
0.0994404 1.48619e-05
0.100051 5.89503e-07
0.10016 1.59295e-07
0.100316 5.89375e-07
0.100357 1.93053e-07
0.100738 7.38501e-07
0.100947 1.54041e-07
0.101538 0.0690737
0.105254 0.0465677
e
0.09982 1.53858e-07
e
unset label
set label 1 'floor 1e-09: points below it are exact (zero), staggered apart' at graph 0.02, first 1.6e-09 font ',8' tc rgb 'gray40'
set label 2 "default" at first 0.00155093, first 3.33333e-12 right offset -0.8,0 font ',8' tc rgb '#b01010'
set label 3 "+ offset=fixed" at first 0.00155454, first 0.00121314 left offset 0.8,-1 font ',8' tc rgb 'gray10'
set label 4 "+ interfaces=nearest" at first 0.00155977, first 8.37295e-12 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 5 "+ triangle=moller_trumbore" at first 0.00157336, first 2.10319e-11 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 6 "+ division=estimate" at first 0.0015741, first 5.28298e-11 left offset 0.8,1 font ',8' tc rgb 'gray10'
set label 7 "+ sphere=stable" at first 0.0015757, first 1.32702e-10 right offset -0.8,0 font ',8' tc rgb 'gray10'
set label 8 "+ division=reciprocal" at first 0.00157589, first 3.33333e-12 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 9 "+ sphere=textbook" at first 0.00157839, first 8.37295e-12 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 10 "+ division=newton" at first 0.00157912, first 2.10319e-11 left offset 0.8,3 font ',8' tc rgb 'gray10'
set label 11 "fast" at first 0.00158917, first 0.00197102 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 12 "+ torus=ferrari" at first 0.00159089, first 5.28298e-11 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 13 "+ quadric=textbook" at first 0.00159823, first 3.27192e-06 left offset 0.8,0 font ',8' tc rgb 'gray10'
set title 'quadrics.json' font ',12'
set xrange [0.00119303:0.00620374]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
0.00155454 0.00121314
0.00155977 8.37295e-12
0.00157336 2.10319e-11
0.0015741 5.28298e-11
0.0015757 1.32702e-10
0.00157589 3.33333e-12
0.00157839 8.37295e-12
0.00157912 2.10319e-11
0.00158917 0.00197102
0.00159089 5.28298e-11
0.00159823 3.27192e-06
e
0.00155093 3.33333e-12
e
unset label
set label 1 'floor 1e-09: points below it are exact (zero), staggered apart' at graph 0.02, first 1.6e-09 font ',8' tc rgb 'gray40'
set label 2 "+ offset=fixed" at first 0.00158282, first 0.0255463 left offset 0.8,-1 font ',8' tc rgb 'gray10'
set label 3 "+ interfaces=nearest" at first 0.00158399, first 3.33333e-12 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 4 "default" at first 0.00158406, first 8.37295e-12 right offset -0.8,0 font ',8' tc rgb '#b01010'
set label 5 "+ division=estimate" at first 0.00160022, first 2.10319e-11 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 6 "+ sphere=stable" at first 0.00160103, first 5.28298e-11 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 7 "+ division=newton" at first 0.00160135, first 1.32702e-10 left offset 0.8,1 font ',8' tc rgb 'gray10'
set label 8 "+ sphere=textbook" at first 0.00160154, first 3.33333e-12 left offset 0.8,1 font ',8' tc rgb 'gray10'
set label 9 "+ quadric=textbook" at first 0.00160233, first 8.37295e-12 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 10 "+ division=reciprocal" at first 0.00160541, first 2.10319e-11 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 11 "+ triangle=moller_trumbore" at first 0.00160583, first 5.28298e-11 left offset 0.8,3 font ',8' tc rgb 'gray10'
set label 12 "fast" at first 0.00170388, first 0.0255463 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 13 "+ torus=ferrari" at first 0.00170628, first 7.78221e-08 left offset 0.8,0 font ',8' tc rgb 'gray10'
set title 'tori.json' font ',12'
set xrange [0.00121756:0.0063313]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
0.00158282 0.0255463
0.00158399 3.33333e-12
0.00160022 2.10319e-11
0.00160103 5.28298e-11
0.00160135 1.32702e-10
0.00160154 3.33333e-12
0.00160233 8.37295e-12
0.00160541 2.10319e-11
0.00160583 5.28298e-11
0.00170388 0.0255463
0.00170628 7.78221e-08
e
0.00158406 8.37295e-12
e
unset label
set label 1 'floor 1e-09: points below it are exact (zero), staggered apart' at graph 0.02, first 1.6e-09 font ',8' tc rgb 'gray40'
set label 2 "+ offset=fixed" at first 0.0013159, first 0.133782 left offset 0.8,1 font ',8' tc rgb 'gray10'
set label 3 "+ interfaces=nearest" at first 0.00132089, first 6.25825e-05 left offset 0.8,-1 font ',8' tc rgb 'gray10'
set label 4 "default" at first 0.00132092, first 6.25825e-05 left offset 0.8,1 font ',8' tc rgb '#b01010'
set label 5 "fast" at first 0.00132913, first 0.139827 left offset 0.8,-1 font ',8' tc rgb 'gray10'
set label 6 "+ sphere=textbook" at first 0.00133329, first 0.025402 left offset 0.8,-1 font ',8' tc rgb 'gray10'
set label 7 "+ division=estimate" at first 0.00133515, first 0.00791349 left offset 0.8,-1 font ',8' tc rgb 'gray10'
set label 8 "+ division=reciprocal" at first 0.00134034, first 6.49424e-05 left offset 0.8,2 font ',8' tc rgb 'gray10'
set label 9 "+ triangle=moller_trumbore" at first 0.00134154, first 6.25825e-05 left offset 0.8,-3 font ',8' tc rgb 'gray10'
set label 10 "+ quadric=textbook" at first 0.00134341, first 6.25825e-05 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 11 "+ division=newton" at first 0.00134417, first 6.49424e-05 left offset 0.8,3 font ',8' tc rgb 'gray10'
set label 12 "+ torus=ferrari" at first 0.00134439, first 6.25825e-05 right offset -0.8,-1 font ',8' tc rgb 'gray10'
set label 13 "+ sphere=stable" at first 0.00134616, first 6.25931e-05 right offset -0.8,1 font ',8' tc rgb 'gray10'
set title 'far-and-grazing.json' font ',12'
set xrange [0.00101223:0.00526359]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
0.0013159 0.133782
0.00132089 6.25825e-05
0.00132913 0.139827
0.00133329 0.025402
0.00133515 0.00791349
0.00134034 6.49424e-05
0.00134154 6.25825e-05
0.00134341 6.25825e-05
0.00134417 6.49424e-05
0.00134439 6.25825e-05
0.00134616 6.25931e-05
e
0.00132092 6.25825e-05
e
unset multiplot
