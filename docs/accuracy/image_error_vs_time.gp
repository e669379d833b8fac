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
set label 2 "+ interfaces=nearest" at first 0.0976267, first 1.53858e-07 left offset 0.8,-1 font ',8' tc rgb 'gray10'
set label 3 "+ offset=fixed" at first 0.0986792, first 0.000263231 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 4 "+ sphere=textbook" at first 0.0999056, first 1.48619e-05 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 5 "+ triangle=moller_trumbore" at first 0.0999236, first 1.59295e-07 left offset 0.8,-3 font ',8' tc rgb 'gray10'
set label 6 "+ division=reciprocal" at first 0.100023, first 5.89503e-07 left offset 0.8,2 font ',8' tc rgb 'gray10'
set label 7 "default" at first 0.100123, first 1.53858e-07 right offset -0.8,-1 font ',8' tc rgb '#b01010'
set label 8 "+ division=newton" at first 0.100964, first 5.89375e-07 right offset -0.8,1 font ',8' tc rgb 'gray10'
set label 9 "+ sphere=stable" at first 0.101312, first 1.93053e-07 left offset 0.8,1 font ',8' tc rgb 'gray10'
set label 10 "+ quadric=textbook" at first 0.101771, first 7.38501e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 11 "fast" at first 0.101988, first 0.0690737 left offset 0.8,1 font ',8' tc rgb 'gray10'
set label 12 "+ torus=ferrari" at first 0.102198, first 1.54041e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 13 "+ division=estimate" at first 0.10481, first 0.0465677 left offset 0.8,0 font ',8' tc rgb 'gray10'
set title 'showcase.json' font ',12'
set xrange [0.0750975:0.390507]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
0.0976267 1.53858e-07
0.0986792 0.000263231
0.0999056 1.48619e-05
0.0999236 1.59295e-07
0.100023 5.89503e-07
0.100964 5.89375e-07
0.101312 1.93053e-07
0.101771 7.38501e-07
0.101988 0.0690737
0.102198 1.54041e-07
0.10481 0.0465677
e
0.100123 1.53858e-07
e
unset label
set label 1 'floor 1e-09: points below it are exact (zero), staggered apart' at graph 0.02, first 1.6e-09 font ',8' tc rgb 'gray40'
set label 2 "+ offset=fixed" at first 0.00158369, first 0.00121314 left offset 0.8,-1 font ',8' tc rgb 'gray10'
set label 3 "default" at first 0.00158754, first 3.33333e-12 left offset 0.8,0 font ',8' tc rgb '#b01010'
set label 4 "+ interfaces=nearest" at first 0.00158799, first 8.37295e-12 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 5 "+ sphere=stable" at first 0.00158969, first 2.10319e-11 right offset -0.8,0 font ',8' tc rgb 'gray10'
set label 6 "+ division=reciprocal" at first 0.00159557, first 5.28298e-11 left offset 0.8,-1 font ',8' tc rgb 'gray10'
set label 7 "+ triangle=moller_trumbore" at first 0.00159646, first 1.32702e-10 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 8 "+ division=newton" at first 0.0015966, first 3.33333e-12 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 9 "+ sphere=textbook" at first 0.00159679, first 8.37295e-12 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 10 "+ torus=ferrari" at first 0.00160139, first 2.10319e-11 right offset -0.8,1 font ',8' tc rgb 'gray10'
set label 11 "+ division=estimate" at first 0.00160595, first 5.28298e-11 left offset 0.8,2 font ',8' tc rgb 'gray10'
set label 12 "+ quadric=textbook" at first 0.00162274, first 3.27192e-06 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 13 "fast" at first 0.00163176, first 0.00197102 left offset 0.8,0 font ',8' tc rgb 'gray10'
set title 'quadrics.json' font ',12'
set xrange [0.00121822:0.00633474]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
0.00158369 0.00121314
0.00158799 8.37295e-12
0.00158969 2.10319e-11
0.00159557 5.28298e-11
0.00159646 1.32702e-10
0.0015966 3.33333e-12
0.00159679 8.37295e-12
0.00160139 2.10319e-11
0.00160595 5.28298e-11
0.00162274 3.27192e-06
0.00163176 0.00197102
e
0.00158754 3.33333e-12
e
unset label
set label 1 'floor 1e-09: points below it are exact (zero), staggered apart' at graph 0.02, first 1.6e-09 font ',8' tc rgb 'gray40'
set label 2 "+ sphere=stable" at first 0.00164765, first 3.33333e-12 right offset -0.8,0 font ',8' tc rgb 'gray10'
set label 3 "+ interfaces=nearest" at first 0.0016484, first 8.37295e-12 left offset 0.8,-1 font ',8' tc rgb 'gray10'
set label 4 "default" at first 0.00165234, first 2.10319e-11 left offset 0.8,-1 font ',8' tc rgb '#b01010'
set label 5 "+ quadric=textbook" at first 0.00165361, first 5.28298e-11 left offset 0.8,1 font ',8' tc rgb 'gray10'
set label 6 "+ triangle=moller_trumbore" at first 0.00165631, first 1.32702e-10 left offset 0.8,2 font ',8' tc rgb 'gray10'
set label 7 "+ sphere=textbook" at first 0.00165789, first 3.33333e-12 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 8 "+ division=estimate" at first 0.00165843, first 8.37295e-12 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 9 "+ offset=fixed" at first 0.00165878, first 0.0255463 left offset 0.8,-1 font ',8' tc rgb 'gray10'
set label 10 "+ division=reciprocal" at first 0.00166731, first 2.10319e-11 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 11 "+ division=newton" at first 0.00167347, first 5.28298e-11 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 12 "fast" at first 0.00174997, first 0.0255463 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 13 "+ torus=ferrari" at first 0.00175392, first 7.78221e-08 left offset 0.8,0 font ',8' tc rgb 'gray10'
set title 'tori.json' font ',12'
set xrange [0.00126742:0.00659059]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
0.00164765 3.33333e-12
0.0016484 8.37295e-12
0.00165361 5.28298e-11
0.00165631 1.32702e-10
0.00165789 3.33333e-12
0.00165843 8.37295e-12
0.00165878 0.0255463
0.00166731 2.10319e-11
0.00167347 5.28298e-11
0.00174997 0.0255463
0.00175392 7.78221e-08
e
0.00165234 2.10319e-11
e
unset label
set label 1 'floor 1e-09: points below it are exact (zero), staggered apart' at graph 0.02, first 1.6e-09 font ',8' tc rgb 'gray40'
set label 2 "fast" at first 0.00136914, first 0.139827 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 3 "+ offset=fixed" at first 0.00137269, first 0.133782 right offset -0.8,0 font ',8' tc rgb 'gray10'
set label 4 "default" at first 0.00138038, first 6.25825e-05 left offset 0.8,-1 font ',8' tc rgb '#b01010'
set label 5 "+ interfaces=nearest" at first 0.00138298, first 6.25825e-05 left offset 0.8,1 font ',8' tc rgb 'gray10'
set label 6 "+ sphere=textbook" at first 0.0013847, first 0.025402 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 7 "+ division=estimate" at first 0.00138967, first 0.00791349 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 8 "+ torus=ferrari" at first 0.00139174, first 6.25825e-05 left offset 0.8,-2 font ',8' tc rgb 'gray10'
set label 9 "+ triangle=moller_trumbore" at first 0.00139383, first 6.25825e-05 left offset 0.8,2 font ',8' tc rgb 'gray10'
set label 10 "+ sphere=stable" at first 0.0013939, first 6.25931e-05 right offset -0.8,-1 font ',8' tc rgb 'gray10'
set label 11 "+ division=newton" at first 0.00139496, first 6.49424e-05 left offset 0.8,3 font ',8' tc rgb 'gray10'
set label 12 "+ division=reciprocal" at first 0.0013985, first 6.49424e-05 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 13 "+ quadric=textbook" at first 0.00140434, first 6.25825e-05 left offset 0.8,-3 font ',8' tc rgb 'gray10'
set title 'far-and-grazing.json' font ',12'
set xrange [0.00105318:0.00547655]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
0.00136914 0.139827
0.00137269 0.133782
0.00138298 6.25825e-05
0.0013847 0.025402
0.00138967 0.00791349
0.00139174 6.25825e-05
0.00139383 6.25825e-05
0.0013939 6.25931e-05
0.00139496 6.49424e-05
0.0013985 6.49424e-05
0.00140434 6.25825e-05
e
0.00138038 6.25825e-05
e
unset multiplot
