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
set ytics add ('exact (0)' 3.33333e-11)
set arrow 1 from graph 0, first 1e-09 to graph 1, first 1e-09 nohead dt 2 lc rgb 'gray40'
unset label
set label 1 'floor 1e-09: points below it are exact (zero), staggered apart' at graph 0.02, first 1.6e-09 font ',8' tc rgb 'gray40'
set label 2 "+ offset=fixed" at first 0.019847, first 2.09596e-05 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 3 "fast" at first 0.0220043, first 0.0794735 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 4 "+ torus=ferrari" at first 0.0243156, first 7.7318e-08 left offset 0.8,-1 font ',8' tc rgb 'gray10'
set label 5 "+ division=reciprocal" at first 0.0244257, first 2.64827e-07 right offset -0.8,0 font ',8' tc rgb 'gray10'
set label 6 "+ quadric=textbook" at first 0.0246006, first 5.97749e-07 left offset 0.8,1 font ',8' tc rgb 'gray10'
set label 7 "+ sphere=stable" at first 0.0247357, first 1.02069e-07 left offset 0.8,-3 font ',8' tc rgb 'gray10'
set label 8 "+ sphere=textbook" at first 0.0277437, first 5.94477e-06 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 9 "+ triangle=moller_trumbore" at first 0.0282063, first 8.41511e-08 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 10 "default" at first 0.0293968, first 7.71152e-08 left offset 0.8,2 font ',8' tc rgb '#b01010'
set label 11 "+ division=newton" at first 0.0294133, first 3.68523e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 12 "+ division=estimate" at first 0.0294313, first 0.0761304 left offset 0.8,0 font ',8' tc rgb 'gray10'
set title 'showcase.json' font ',12'
set xrange [0.0152669:0.0793881]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
0.019847 2.09596e-05
0.0220043 0.0794735
0.0243156 7.7318e-08
0.0244257 2.64827e-07
0.0246006 5.97749e-07
0.0247357 1.02069e-07
0.0277437 5.94477e-06
0.0282063 8.41511e-08
0.0294133 3.68523e-07
0.0294313 0.0761304
e
0.0293968 7.71152e-08
e
unset label
set label 1 'floor 1e-09: points below it are exact (zero), staggered apart' at graph 0.02, first 1.6e-09 font ',8' tc rgb 'gray40'
set label 2 "+ division=reciprocal" at first 0.000251498, first 3.33333e-12 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 3 "+ division=estimate" at first 0.000251678, first 8.37295e-12 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 4 "+ division=newton" at first 0.00025272, first 2.10319e-11 left offset 0.8,3 font ',8' tc rgb 'gray10'
set label 5 "+ sphere=stable" at first 0.00025277, first 5.28298e-11 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 6 "+ sphere=textbook" at first 0.000256456, first 1.32702e-10 left offset 0.8,3 font ',8' tc rgb 'gray10'
set label 7 "default" at first 0.000259312, first 3.33333e-12 left offset 0.8,0 font ',8' tc rgb '#b01010'
set label 8 "+ quadric=textbook" at first 0.000259894, first 2.08588e-06 left offset 0.8,-1 font ',8' tc rgb 'gray10'
set label 9 "+ offset=fixed" at first 0.000272687, first 8.37295e-12 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 10 "fast" at first 0.000286905, first 2.08588e-06 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 11 "+ torus=ferrari" at first 0.000297716, first 2.10319e-11 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 12 "+ triangle=moller_trumbore" at first 0.00033207, first 5.28298e-11 left offset 0.8,0 font ',8' tc rgb 'gray10'
set title 'quadrics.json' font ',12'
set xrange [0.00019346:0.00100599]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
0.000251498 3.33333e-12
0.000251678 8.37295e-12
0.00025272 2.10319e-11
0.00025277 5.28298e-11
0.000256456 1.32702e-10
0.000259894 2.08588e-06
0.000272687 8.37295e-12
0.000286905 2.08588e-06
0.000297716 2.10319e-11
0.00033207 5.28298e-11
e
0.000259312 3.33333e-12
e
unset label
set label 1 'floor 1e-09: points below it are exact (zero), staggered apart' at graph 0.02, first 1.6e-09 font ',8' tc rgb 'gray40'
set label 2 "+ division=reciprocal" at first 0.000261325, first 3.33333e-12 left offset 0.8,3 font ',8' tc rgb 'gray10'
set label 3 "+ division=estimate" at first 0.000261586, first 8.37295e-12 left offset 0.8,3 font ',8' tc rgb 'gray10'
set label 4 "+ quadric=textbook" at first 0.000262308, first 2.10319e-11 left offset 0.8,3 font ',8' tc rgb 'gray10'
set label 5 "+ sphere=stable" at first 0.000262669, first 5.28298e-11 left offset 0.8,3 font ',8' tc rgb 'gray10'
set label 6 "+ division=newton" at first 0.000262979, first 1.32702e-10 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 7 "+ sphere=textbook" at first 0.000267638, first 3.33333e-12 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 8 "default" at first 0.000269182, first 8.37295e-12 left offset 0.8,0 font ',8' tc rgb '#b01010'
set label 9 "+ triangle=moller_trumbore" at first 0.000280452, first 2.10319e-11 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 10 "+ offset=fixed" at first 0.000293587, first 0.027488 left offset 0.8,-1 font ',8' tc rgb 'gray10'
set label 11 "fast" at first 0.000323474, first 0.027488 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 12 "+ torus=ferrari" at first 0.00263076, first 3.59571e-08 left offset 0.8,0 font ',8' tc rgb 'gray10'
set title 'tori.json' font ',12'
set xrange [0.000201019:0.00477391]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
0.000261325 3.33333e-12
0.000261586 8.37295e-12
0.000262308 2.10319e-11
0.000262669 5.28298e-11
0.000262979 1.32702e-10
0.000267638 3.33333e-12
0.000280452 2.10319e-11
0.000293587 0.027488
0.000323474 0.027488
0.00263076 3.59571e-08
e
0.000269182 8.37295e-12
e
unset label
set label 1 'floor 1e-09: points below it are exact (zero), staggered apart' at graph 0.02, first 1.6e-09 font ',8' tc rgb 'gray40'
set label 2 "+ torus=ferrari" at first 0.000219085, first 1.31474e-05 left offset 0.8,-1 font ',8' tc rgb 'gray10'
set label 3 "+ quadric=textbook" at first 0.00022158, first 1.31474e-05 left offset 0.8,-2 font ',8' tc rgb 'gray10'
set label 4 "+ division=estimate" at first 0.00022624, first 0.0339208 left offset 0.8,-1 font ',8' tc rgb 'gray10'
set label 5 "+ offset=fixed" at first 0.000227281, first 0.135755 left offset 0.8,-1 font ',8' tc rgb 'gray10'
set label 6 "+ sphere=textbook" at first 0.000227843, first 0.0319532 left offset 0.8,-2 font ',8' tc rgb 'gray10'
set label 7 "default" at first 0.000228774, first 1.31474e-05 left offset 0.8,2 font ',8' tc rgb '#b01010'
set label 8 "+ triangle=moller_trumbore" at first 0.000228995, first 1.31474e-05 left offset 0.8,3 font ',8' tc rgb 'gray10'
set label 9 "+ division=newton" at first 0.000230128, first 2.61208e-05 right offset -0.8,1 font ',8' tc rgb 'gray10'
set label 10 "+ division=reciprocal" at first 0.00024773, first 2.61055e-05 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 11 "+ sphere=stable" at first 0.000252599, first 1.31628e-05 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 12 "fast" at first 0.000291203, first 0.119219 left offset 0.8,0 font ',8' tc rgb 'gray10'
set title 'far-and-grazing.json' font ',12'
set xrange [0.000168527:0.00087634]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
0.000219085 1.31474e-05
0.00022158 1.31474e-05
0.00022624 0.0339208
0.000227281 0.135755
0.000227843 0.0319532
0.000228995 1.31474e-05
0.000230128 2.61208e-05
0.00024773 2.61055e-05
0.000252599 1.31628e-05
0.000291203 0.119219
e
0.000228774 1.31474e-05
e
unset multiplot
