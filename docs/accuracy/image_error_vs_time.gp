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
set label 2 "+ sphere=textbook" at first 0.117795, first 1.48619e-05 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 3 "default" at first 0.119044, first 1.53858e-07 left offset 0.8,0 font ',8' tc rgb '#b01010'
set label 4 "fast" at first 0.120407, first 0.0690737 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 5 "+ interfaces=nearest" at first 0.177089, first 1.53858e-07 left offset 0.8,-1 font ',8' tc rgb 'gray10'
set label 6 "+ offset=fixed" at first 0.182862, first 0.000263231 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 7 "+ division=reciprocal" at first 0.183897, first 5.89503e-07 right offset -0.8,0 font ',8' tc rgb 'gray10'
set label 8 "+ sphere=stable" at first 0.184162, first 1.93053e-07 left offset 0.8,1 font ',8' tc rgb 'gray10'
set label 9 "+ division=newton" at first 0.185011, first 5.89375e-07 left offset 0.8,1 font ',8' tc rgb 'gray10'
set label 10 "+ torus=ferrari" at first 0.185087, first 1.54041e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 11 "+ quadric=textbook" at first 0.185103, first 7.38501e-07 left offset 0.8,2 font ',8' tc rgb 'gray10'
set label 12 "+ triangle=moller_trumbore" at first 0.18544, first 1.59295e-07 left offset 0.8,-3 font ',8' tc rgb 'gray10'
set label 13 "+ division=estimate" at first 0.193006, first 0.0465677 left offset 0.8,0 font ',8' tc rgb 'gray10'
set title 'showcase.json' font ',12'
set xrange [0.0906114:0.471179]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
0.117795 1.48619e-05
0.120407 0.0690737
0.177089 1.53858e-07
0.182862 0.000263231
0.183897 5.89503e-07
0.184162 1.93053e-07
0.185011 5.89375e-07
0.185087 1.54041e-07
0.185103 7.38501e-07
0.18544 1.59295e-07
0.193006 0.0465677
e
0.119044 1.53858e-07
e
unset label
set label 1 'floor 1e-09: points below it are exact (zero), staggered apart' at graph 0.02, first 1.6e-09 font ',8' tc rgb 'gray40'
set label 2 "+ interfaces=nearest" at first 0.00308306, first 3.33333e-12 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 3 "+ torus=ferrari" at first 0.00310617, first 8.37295e-12 right offset -0.8,0 font ',8' tc rgb 'gray10'
set label 4 "default" at first 0.00314632, first 2.10319e-11 right offset -0.8,0 font ',8' tc rgb '#b01010'
set label 5 "+ sphere=textbook" at first 0.00314905, first 5.28298e-11 left offset 0.8,1 font ',8' tc rgb 'gray10'
set label 6 "+ sphere=stable" at first 0.00315462, first 1.32702e-10 right offset -0.8,0 font ',8' tc rgb 'gray10'
set label 7 "+ offset=fixed" at first 0.00315951, first 0.00121314 left offset 0.8,-1 font ',8' tc rgb 'gray10'
set label 8 "+ division=newton" at first 0.00316167, first 3.33333e-12 left offset 0.8,1 font ',8' tc rgb 'gray10'
set label 9 "+ triangle=moller_trumbore" at first 0.00316842, first 8.37295e-12 left offset 0.8,1 font ',8' tc rgb 'gray10'
set label 10 "+ division=estimate" at first 0.00316949, first 2.10319e-11 left offset 0.8,1 font ',8' tc rgb 'gray10'
set label 11 "+ division=reciprocal" at first 0.00317409, first 5.28298e-11 left offset 0.8,2 font ',8' tc rgb 'gray10'
set label 12 "+ quadric=textbook" at first 0.00318126, first 3.27192e-06 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 13 "fast" at first 0.00318749, first 0.00197102 left offset 0.8,0 font ',8' tc rgb 'gray10'
set title 'quadrics.json' font ',12'
set xrange [0.00237158:0.0123322]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
0.00308306 3.33333e-12
0.00310617 8.37295e-12
0.00314905 5.28298e-11
0.00315462 1.32702e-10
0.00315951 0.00121314
0.00316167 3.33333e-12
0.00316842 8.37295e-12
0.00316949 2.10319e-11
0.00317409 5.28298e-11
0.00318126 3.27192e-06
0.00318749 0.00197102
e
0.00314632 2.10319e-11
e
unset label
set label 1 'floor 1e-09: points below it are exact (zero), staggered apart' at graph 0.02, first 1.6e-09 font ',8' tc rgb 'gray40'
set label 2 "+ division=newton" at first 0.00315678, first 3.33333e-12 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 3 "+ quadric=textbook" at first 0.00317965, first 8.37295e-12 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 4 "+ interfaces=nearest" at first 0.00319621, first 2.10319e-11 left offset 0.8,2 font ',8' tc rgb 'gray10'
set label 5 "+ triangle=moller_trumbore" at first 0.00320055, first 5.28298e-11 left offset 0.8,2 font ',8' tc rgb 'gray10'
set label 6 "+ offset=fixed" at first 0.00320411, first 0.0255463 left offset 0.8,-1 font ',8' tc rgb 'gray10'
set label 7 "+ division=estimate" at first 0.00320905, first 1.32702e-10 left offset 0.8,3 font ',8' tc rgb 'gray10'
set label 8 "+ division=reciprocal" at first 0.00320914, first 3.33333e-12 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 9 "+ sphere=stable" at first 0.00321756, first 8.37295e-12 left offset 0.8,1 font ',8' tc rgb 'gray10'
set label 10 "default" at first 0.00322892, first 2.10319e-11 left offset 0.8,1 font ',8' tc rgb '#b01010'
set label 11 "+ sphere=textbook" at first 0.00324362, first 5.28298e-11 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 12 "+ torus=ferrari" at first 0.0032759, first 7.78221e-08 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 13 "fast" at first 0.00333652, first 0.0255463 left offset 0.8,0 font ',8' tc rgb 'gray10'
set title 'tori.json' font ',12'
set xrange [0.00242829:0.0126271]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
0.00315678 3.33333e-12
0.00317965 8.37295e-12
0.00319621 2.10319e-11
0.00320055 5.28298e-11
0.00320411 0.0255463
0.00320905 1.32702e-10
0.00320914 3.33333e-12
0.00321756 8.37295e-12
0.00324362 5.28298e-11
0.0032759 7.78221e-08
0.00333652 0.0255463
e
0.00322892 2.10319e-11
e
unset label
set label 1 'floor 1e-09: points below it are exact (zero), staggered apart' at graph 0.02, first 1.6e-09 font ',8' tc rgb 'gray40'
set label 2 "+ offset=fixed" at first 0.00156594, first 0.133782 left offset 0.8,1 font ',8' tc rgb 'gray10'
set label 3 "+ division=estimate" at first 0.00157295, first 0.00791349 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 4 "+ division=reciprocal" at first 0.00157516, first 6.49424e-05 left offset 0.8,-1 font ',8' tc rgb 'gray10'
set label 5 "+ sphere=textbook" at first 0.00158797, first 0.025402 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 6 "+ sphere=stable" at first 0.00159562, first 6.25931e-05 left offset 0.8,1 font ',8' tc rgb 'gray10'
set label 7 "+ interfaces=nearest" at first 0.00159994, first 6.25825e-05 left offset 0.8,-2 font ',8' tc rgb 'gray10'
set label 8 "fast" at first 0.00160103, first 0.139827 right offset -0.8,-1 font ',8' tc rgb 'gray10'
set label 9 "+ triangle=moller_trumbore" at first 0.00160697, first 6.25825e-05 left offset 0.8,3 font ',8' tc rgb 'gray10'
set label 10 "default" at first 0.00161051, first 6.25825e-05 right offset -0.8,-1 font ',8' tc rgb '#b01010'
set label 11 "+ division=newton" at first 0.00161077, first 6.49424e-05 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 12 "+ quadric=textbook" at first 0.00162736, first 6.25825e-05 left offset 0.8,-3 font ',8' tc rgb 'gray10'
set label 13 "+ torus=ferrari" at first 0.00183445, first 6.25825e-05 left offset 0.8,0 font ',8' tc rgb 'gray10'
set title 'far-and-grazing.json' font ',12'
set xrange [0.00120457:0.00626374]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
0.00156594 0.133782
0.00157295 0.00791349
0.00157516 6.49424e-05
0.00158797 0.025402
0.00159562 6.25931e-05
0.00159994 6.25825e-05
0.00160103 0.139827
0.00160697 6.25825e-05
0.00161077 6.49424e-05
0.00162736 6.25825e-05
0.00183445 6.25825e-05
e
0.00161051 6.25825e-05
e
unset multiplot
