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
set label 2 "default" at first 0.110209, first 1.50825e-07 left offset 0.8,-1 font ',8' tc rgb '#b01010'
set label 3 "+ sphere=textbook" at first 0.110287, first 1.48724e-05 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 4 "+ offset=fixed" at first 0.110352, first 0.000317243 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 5 "+ triangle=moller_trumbore" at first 0.110771, first 1.56368e-07 left offset 0.8,-3 font ',8' tc rgb 'gray10'
set label 6 "+ sphere=stable" at first 0.111262, first 1.90956e-07 right offset -0.8,1 font ',8' tc rgb 'gray10'
set label 7 "+ quadric=textbook" at first 0.111681, first 7.37874e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 8 "+ division=reciprocal" at first 0.111887, first 5.89182e-07 left offset 0.8,2 font ',8' tc rgb 'gray10'
set label 9 "+ division=newton" at first 0.11226, first 7.48196e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 10 "+ torus=ferrari" at first 0.112943, first 1.51012e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 11 "fast" at first 0.129125, first 0.083769 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 12 "+ division=estimate" at first 0.179662, first 0.0849007 left offset 0.8,0 font ',8' tc rgb 'gray10'
set title 'showcase.json' font ',12'
set xrange [0.0847762:0.440836]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
0.110287 1.48724e-05
0.110352 0.000317243
0.110771 1.56368e-07
0.111262 1.90956e-07
0.111681 7.37874e-07
0.111887 5.89182e-07
0.11226 7.48196e-07
0.112943 1.51012e-07
0.129125 0.083769
0.179662 0.0849007
e
0.110209 1.50825e-07
e
unset label
set label 1 'floor 1e-09: points below it are exact (zero), staggered apart' at graph 0.02, first 1.6e-09 font ',8' tc rgb 'gray40'
set label 2 "+ offset=fixed" at first 0.00245382, first 0.00121314 left offset 0.8,-1 font ',8' tc rgb 'gray10'
set label 3 "+ division=estimate" at first 0.0024552, first 3.33333e-12 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 4 "+ division=newton" at first 0.00245575, first 8.37295e-12 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 5 "+ division=reciprocal" at first 0.00245892, first 2.10319e-11 left offset 0.8,1 font ',8' tc rgb 'gray10'
set label 6 "+ sphere=stable" at first 0.00246063, first 5.28298e-11 left offset 0.8,1 font ',8' tc rgb 'gray10'
set label 7 "+ sphere=textbook" at first 0.00246337, first 1.32702e-10 left offset 0.8,2 font ',8' tc rgb 'gray10'
set label 8 "+ triangle=moller_trumbore" at first 0.00246765, first 3.33333e-12 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 9 "default" at first 0.00246875, first 8.37295e-12 left offset 0.8,1 font ',8' tc rgb '#b01010'
set label 10 "+ torus=ferrari" at first 0.00247743, first 2.10319e-11 right offset -0.8,2 font ',8' tc rgb 'gray10'
set label 11 "fast" at first 0.00250044, first 0.00197102 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 12 "+ quadric=textbook" at first 0.00252932, first 3.27192e-06 left offset 0.8,0 font ',8' tc rgb 'gray10'
set title 'quadrics.json' font ',12'
set xrange [0.00188755:0.00981527]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
0.00245382 0.00121314
0.0024552 3.33333e-12
0.00245575 8.37295e-12
0.00245892 2.10319e-11
0.00246063 5.28298e-11
0.00246337 1.32702e-10
0.00246765 3.33333e-12
0.00247743 2.10319e-11
0.00250044 0.00197102
0.00252932 3.27192e-06
e
0.00246875 8.37295e-12
e
unset label
set label 1 'floor 1e-09: points below it are exact (zero), staggered apart' at graph 0.02, first 1.6e-09 font ',8' tc rgb 'gray40'
set label 2 "+ division=reciprocal" at first 0.00247067, first 3.33333e-12 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 3 "+ offset=fixed" at first 0.00247077, first 0.0255463 left offset 0.8,-1 font ',8' tc rgb 'gray10'
set label 4 "+ sphere=stable" at first 0.00247369, first 8.37295e-12 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 5 "default" at first 0.00247389, first 2.10319e-11 left offset 0.8,1 font ',8' tc rgb '#b01010'
set label 6 "+ triangle=moller_trumbore" at first 0.00247529, first 5.28298e-11 left offset 0.8,1 font ',8' tc rgb 'gray10'
set label 7 "+ sphere=textbook" at first 0.00247729, first 1.32702e-10 left offset 0.8,2 font ',8' tc rgb 'gray10'
set label 8 "+ division=estimate" at first 0.00248199, first 3.33333e-12 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 9 "+ division=newton" at first 0.00248262, first 8.37295e-12 left offset 0.8,1 font ',8' tc rgb 'gray10'
set label 10 "+ quadric=textbook" at first 0.00248905, first 2.10319e-11 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 11 "fast" at first 0.00269147, first 0.0255463 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 12 "+ torus=ferrari" at first 0.00269778, first 7.78221e-08 left offset 0.8,0 font ',8' tc rgb 'gray10'
set title 'tori.json' font ',12'
set xrange [0.00190051:0.00988268]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
0.00247067 3.33333e-12
0.00247077 0.0255463
0.00247369 8.37295e-12
0.00247529 5.28298e-11
0.00247729 1.32702e-10
0.00248199 3.33333e-12
0.00248262 8.37295e-12
0.00248905 2.10319e-11
0.00269147 0.0255463
0.00269778 7.78221e-08
e
0.00247389 2.10319e-11
e
unset label
set label 1 'floor 1e-09: points below it are exact (zero), staggered apart' at graph 0.02, first 1.6e-09 font ',8' tc rgb 'gray40'
set label 2 "+ offset=fixed" at first 0.00193617, first 0.133782 left offset 0.8,1 font ',8' tc rgb 'gray10'
set label 3 "default" at first 0.00197391, first 6.25825e-05 left offset 0.8,-1 font ',8' tc rgb '#b01010'
set label 4 "fast" at first 0.00198219, first 0.128897 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 5 "+ sphere=textbook" at first 0.00199378, first 0.0246184 left offset 0.8,-1 font ',8' tc rgb 'gray10'
set label 6 "+ division=estimate" at first 0.00201416, first 0.0303038 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 7 "+ triangle=moller_trumbore" at first 0.00202143, first 6.25825e-05 left offset 0.8,1 font ',8' tc rgb 'gray10'
set label 8 "+ sphere=stable" at first 0.00202173, first 6.25931e-05 left offset 0.8,2 font ',8' tc rgb 'gray10'
set label 9 "+ quadric=textbook" at first 0.00202751, first 6.25825e-05 left offset 0.8,-2 font ',8' tc rgb 'gray10'
set label 10 "+ division=reciprocal" at first 0.0020297, first 6.49424e-05 left offset 0.8,3 font ',8' tc rgb 'gray10'
set label 11 "+ torus=ferrari" at first 0.00203111, first 6.25825e-05 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 12 "+ division=newton" at first 0.0020404, first 6.55451e-05 right offset -0.8,-1 font ',8' tc rgb 'gray10'
set title 'far-and-grazing.json' font ',12'
set xrange [0.00148936:0.00774466]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
0.00193617 0.133782
0.00198219 0.128897
0.00199378 0.0246184
0.00201416 0.0303038
0.00202143 6.25825e-05
0.00202173 6.25931e-05
0.00202751 6.25825e-05
0.0020297 6.49424e-05
0.00203111 6.25825e-05
0.0020404 6.55451e-05
e
0.00197391 6.25825e-05
e
unset multiplot
