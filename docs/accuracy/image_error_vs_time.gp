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
set label 2 "+ sphere=textbook" at first 0.108603, first 1.48724e-05 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 3 "+ sphere=stable" at first 0.109564, first 1.90956e-07 right offset -0.8,0 font ',8' tc rgb 'gray10'
set label 4 "+ offset=fixed" at first 0.11032, first 0.000317243 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 5 "+ triangle=moller_trumbore" at first 0.110814, first 1.56368e-07 left offset 0.8,-1 font ',8' tc rgb 'gray10'
set label 6 "+ division=newton" at first 0.111083, first 7.48196e-07 left offset 0.8,1 font ',8' tc rgb 'gray10'
set label 7 "default" at first 0.11125, first 1.50825e-07 left offset 0.8,-2 font ',8' tc rgb '#b01010'
set label 8 "+ division=reciprocal" at first 0.111491, first 5.89182e-07 left offset 0.8,-1 font ',8' tc rgb 'gray10'
set label 9 "+ torus=ferrari" at first 0.111919, first 1.51012e-07 right offset -0.8,-1 font ',8' tc rgb 'gray10'
set label 10 "+ quadric=textbook" at first 0.112234, first 7.37874e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 11 "fast" at first 0.128647, first 0.083769 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 12 "+ division=estimate" at first 0.177979, first 0.0849007 left offset 0.8,0 font ',8' tc rgb 'gray10'
set title 'showcase.json' font ',12'
set xrange [0.0835408:0.434412]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
0.108603 1.48724e-05
0.109564 1.90956e-07
0.11032 0.000317243
0.110814 1.56368e-07
0.111083 7.48196e-07
0.111491 5.89182e-07
0.111919 1.51012e-07
0.112234 7.37874e-07
0.128647 0.083769
0.177979 0.0849007
e
0.11125 1.50825e-07
e
unset label
set label 1 'floor 1e-09: points below it are exact (zero), staggered apart' at graph 0.02, first 1.6e-09 font ',8' tc rgb 'gray40'
set label 2 "+ sphere=textbook" at first 0.00249272, first 3.33333e-12 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 3 "+ division=newton" at first 0.00249862, first 8.37295e-12 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 4 "+ triangle=moller_trumbore" at first 0.0024996, first 2.10319e-11 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 5 "+ sphere=stable" at first 0.00249961, first 5.28298e-11 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 6 "default" at first 0.00250518, first 1.32702e-10 left offset 0.8,1 font ',8' tc rgb '#b01010'
set label 7 "+ division=reciprocal" at first 0.00250568, first 3.33333e-12 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 8 "+ torus=ferrari" at first 0.00250702, first 8.37295e-12 right offset -0.8,0 font ',8' tc rgb 'gray10'
set label 9 "+ division=estimate" at first 0.00250908, first 2.10319e-11 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 10 "+ offset=fixed" at first 0.0025154, first 0.00121314 left offset 0.8,-1 font ',8' tc rgb 'gray10'
set label 11 "fast" at first 0.00254002, first 0.00197102 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 12 "+ quadric=textbook" at first 0.0025532, first 3.27192e-06 left offset 0.8,0 font ',8' tc rgb 'gray10'
set title 'quadrics.json' font ',12'
set xrange [0.00191748:0.00997089]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
0.00249272 3.33333e-12
0.00249862 8.37295e-12
0.0024996 2.10319e-11
0.00249961 5.28298e-11
0.00250568 3.33333e-12
0.00250702 8.37295e-12
0.00250908 2.10319e-11
0.0025154 0.00121314
0.00254002 0.00197102
0.0025532 3.27192e-06
e
0.00250518 1.32702e-10
e
unset label
set label 1 'floor 1e-09: points below it are exact (zero), staggered apart' at graph 0.02, first 1.6e-09 font ',8' tc rgb 'gray40'
set label 2 "+ sphere=stable" at first 0.00248277, first 3.33333e-12 right offset -0.8,0 font ',8' tc rgb 'gray10'
set label 3 "+ division=newton" at first 0.00248507, first 8.37295e-12 left offset 0.8,-1 font ',8' tc rgb 'gray10'
set label 4 "+ sphere=textbook" at first 0.00248809, first 2.10319e-11 left offset 0.8,1 font ',8' tc rgb 'gray10'
set label 5 "+ division=reciprocal" at first 0.0024903, first 5.28298e-11 left offset 0.8,1 font ',8' tc rgb 'gray10'
set label 6 "+ triangle=moller_trumbore" at first 0.00249198, first 1.32702e-10 left offset 0.8,2 font ',8' tc rgb 'gray10'
set label 7 "+ quadric=textbook" at first 0.00249849, first 3.33333e-12 left offset 0.8,2 font ',8' tc rgb 'gray10'
set label 8 "default" at first 0.00251089, first 8.37295e-12 left offset 0.8,0 font ',8' tc rgb '#b01010'
set label 9 "+ division=estimate" at first 0.00251166, first 2.10319e-11 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 10 "+ offset=fixed" at first 0.00251425, first 0.0255463 left offset 0.8,-1 font ',8' tc rgb 'gray10'
set label 11 "fast" at first 0.00269392, first 0.0255463 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 12 "+ torus=ferrari" at first 0.00270305, first 7.78221e-08 left offset 0.8,0 font ',8' tc rgb 'gray10'
set title 'tori.json' font ',12'
set xrange [0.00190983:0.00993109]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
0.00248277 3.33333e-12
0.00248507 8.37295e-12
0.00248809 2.10319e-11
0.0024903 5.28298e-11
0.00249198 1.32702e-10
0.00249849 3.33333e-12
0.00251166 2.10319e-11
0.00251425 0.0255463
0.00269392 0.0255463
0.00270305 7.78221e-08
e
0.00251089 8.37295e-12
e
unset label
set label 1 'floor 1e-09: points below it are exact (zero), staggered apart' at graph 0.02, first 1.6e-09 font ',8' tc rgb 'gray40'
set label 2 "fast" at first 0.00198494, first 0.128897 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 3 "+ offset=fixed" at first 0.00199421, first 0.133782 left offset 0.8,1 font ',8' tc rgb 'gray10'
set label 4 "+ division=estimate" at first 0.00200563, first 0.0303038 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 5 "+ sphere=textbook" at first 0.00201439, first 0.0246184 left offset 0.8,-1 font ',8' tc rgb 'gray10'
set label 6 "default" at first 0.0020149, first 6.25825e-05 left offset 0.8,-1 font ',8' tc rgb '#b01010'
set label 7 "+ division=newton" at first 0.00202338, first 6.55451e-05 left offset 0.8,1 font ',8' tc rgb 'gray10'
set label 8 "+ torus=ferrari" at first 0.00202784, first 6.25825e-05 left offset 0.8,-2 font ',8' tc rgb 'gray10'
set label 9 "+ quadric=textbook" at first 0.00202801, first 6.25825e-05 left offset 0.8,-3 font ',8' tc rgb 'gray10'
set label 10 "+ division=reciprocal" at first 0.00203001, first 6.49424e-05 left offset 0.8,3 font ',8' tc rgb 'gray10'
set label 11 "+ triangle=moller_trumbore" at first 0.00205252, first 6.25825e-05 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 12 "+ sphere=stable" at first 0.00205357, first 6.25931e-05 right offset -0.8,-1 font ',8' tc rgb 'gray10'
set title 'far-and-grazing.json' font ',12'
set xrange [0.00152687:0.00793975]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
0.00198494 0.128897
0.00199421 0.133782
0.00200563 0.0303038
0.00201439 0.0246184
0.00202338 6.55451e-05
0.00202784 6.25825e-05
0.00202801 6.25825e-05
0.00203001 6.49424e-05
0.00205252 6.25825e-05
0.00205357 6.25931e-05
e
0.0020149 6.25825e-05
e
unset multiplot
