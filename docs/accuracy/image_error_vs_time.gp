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
set label 2 "+ interfaces=nearest" at first 0.0981518, first 1.53858e-07 left offset 0.8,-1 font ',8' tc rgb 'gray10'
set label 3 "+ offset=fixed" at first 0.100019, first 0.000263231 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 4 "default" at first 0.100211, first 1.53858e-07 left offset 0.8,-2 font ',8' tc rgb '#b01010'
set label 5 "+ sphere=textbook" at first 0.100574, first 1.48619e-05 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 6 "+ triangle=moller_trumbore" at first 0.100994, first 1.59295e-07 left offset 0.8,3 font ',8' tc rgb 'gray10'
set label 7 "+ division=newton" at first 0.101545, first 5.89375e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 8 "+ sphere=stable" at first 0.101638, first 1.93053e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 9 "+ torus=ferrari" at first 0.101867, first 1.54041e-07 right offset -0.8,1 font ',8' tc rgb 'gray10'
set label 10 "+ division=reciprocal" at first 0.101923, first 5.89503e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 11 "+ quadric=textbook" at first 0.101986, first 7.38501e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 12 "fast" at first 0.102619, first 0.0690737 left offset 0.8,1 font ',8' tc rgb 'gray10'
set label 13 "+ division=estimate" at first 0.107811, first 0.0465677 left offset 0.8,0 font ',8' tc rgb 'gray10'
set title 'showcase.json' font ',12'
set xrange [0.0755014:0.392607]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
0.0981518 1.53858e-07
0.100019 0.000263231
0.100574 1.48619e-05
0.100994 1.59295e-07
0.101545 5.89375e-07
0.101638 1.93053e-07
0.101867 1.54041e-07
0.101923 5.89503e-07
0.101986 7.38501e-07
0.102619 0.0690737
0.107811 0.0465677
e
0.100211 1.53858e-07
e
unset label
set label 1 'floor 1e-09: points below it are exact (zero), staggered apart' at graph 0.02, first 1.6e-09 font ',8' tc rgb 'gray40'
set label 2 "+ sphere=textbook" at first 0.00154567, first 3.33333e-12 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 3 "default" at first 0.00155139, first 8.37295e-12 left offset 0.8,0 font ',8' tc rgb '#b01010'
set label 4 "+ sphere=stable" at first 0.00155148, first 2.10319e-11 right offset -0.8,0 font ',8' tc rgb 'gray10'
set label 5 "+ triangle=moller_trumbore" at first 0.0015526, first 5.28298e-11 left offset 0.8,1 font ',8' tc rgb 'gray10'
set label 6 "+ interfaces=nearest" at first 0.00155421, first 1.32702e-10 left offset 0.8,2 font ',8' tc rgb 'gray10'
set label 7 "+ offset=fixed" at first 0.0015543, first 0.00121314 left offset 0.8,-1 font ',8' tc rgb 'gray10'
set label 8 "+ division=reciprocal" at first 0.00155616, first 3.33333e-12 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 9 "+ division=newton" at first 0.00155672, first 8.37295e-12 left offset 0.8,1 font ',8' tc rgb 'gray10'
set label 10 "+ division=estimate" at first 0.00156306, first 2.10319e-11 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 11 "fast" at first 0.00156874, first 0.00197102 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 12 "+ torus=ferrari" at first 0.00158046, first 5.28298e-11 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 13 "+ quadric=textbook" at first 0.00161063, first 3.27192e-06 left offset 0.8,0 font ',8' tc rgb 'gray10'
set title 'quadrics.json' font ',12'
set xrange [0.00118898:0.0061827]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
0.00154567 3.33333e-12
0.00155148 2.10319e-11
0.0015526 5.28298e-11
0.00155421 1.32702e-10
0.0015543 0.00121314
0.00155616 3.33333e-12
0.00155672 8.37295e-12
0.00156306 2.10319e-11
0.00156874 0.00197102
0.00158046 5.28298e-11
0.00161063 3.27192e-06
e
0.00155139 8.37295e-12
e
unset label
set label 1 'floor 1e-09: points below it are exact (zero), staggered apart' at graph 0.02, first 1.6e-09 font ',8' tc rgb 'gray40'
set label 2 "+ offset=fixed" at first 0.00157485, first 0.0255463 left offset 0.8,-1 font ',8' tc rgb 'gray10'
set label 3 "default" at first 0.00159147, first 3.33333e-12 right offset -0.8,0 font ',8' tc rgb '#b01010'
set label 4 "+ sphere=textbook" at first 0.00159926, first 8.37295e-12 left offset 0.8,-1 font ',8' tc rgb 'gray10'
set label 5 "+ division=newton" at first 0.0016015, first 2.10319e-11 left offset 0.8,2 font ',8' tc rgb 'gray10'
set label 6 "+ interfaces=nearest" at first 0.00160594, first 5.28298e-11 left offset 0.8,-1 font ',8' tc rgb 'gray10'
set label 7 "+ division=reciprocal" at first 0.00160725, first 1.32702e-10 left offset 0.8,2 font ',8' tc rgb 'gray10'
set label 8 "+ sphere=stable" at first 0.00160865, first 3.33333e-12 right offset -0.8,1 font ',8' tc rgb 'gray10'
set label 9 "+ division=estimate" at first 0.00161309, first 8.37295e-12 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 10 "+ triangle=moller_trumbore" at first 0.00161421, first 2.10319e-11 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 11 "+ quadric=textbook" at first 0.00161851, first 5.28298e-11 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 12 "fast" at first 0.00169433, first 0.0255463 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 13 "+ torus=ferrari" at first 0.0017217, first 7.78221e-08 left offset 0.8,0 font ',8' tc rgb 'gray10'
set title 'tori.json' font ',12'
set xrange [0.00121142:0.0062994]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
0.00157485 0.0255463
0.00159926 8.37295e-12
0.0016015 2.10319e-11
0.00160594 5.28298e-11
0.00160725 1.32702e-10
0.00160865 3.33333e-12
0.00161309 8.37295e-12
0.00161421 2.10319e-11
0.00161851 5.28298e-11
0.00169433 0.0255463
0.0017217 7.78221e-08
e
0.00159147 3.33333e-12
e
unset label
set label 1 'floor 1e-09: points below it are exact (zero), staggered apart' at graph 0.02, first 1.6e-09 font ',8' tc rgb 'gray40'
set label 2 "+ interfaces=nearest" at first 0.00131989, first 6.25825e-05 left offset 0.8,-1 font ',8' tc rgb 'gray10'
set label 3 "fast" at first 0.0013201, first 0.139827 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 4 "+ offset=fixed" at first 0.00132118, first 0.133782 right offset -0.8,0 font ',8' tc rgb 'gray10'
set label 5 "default" at first 0.0013286, first 6.25825e-05 left offset 0.8,1 font ',8' tc rgb '#b01010'
set label 6 "+ division=estimate" at first 0.00134346, first 0.00791349 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 7 "+ sphere=stable" at first 0.0013446, first 6.25931e-05 left offset 0.8,2 font ',8' tc rgb 'gray10'
set label 8 "+ division=newton" at first 0.00134465, first 6.49424e-05 left offset 0.8,-3 font ',8' tc rgb 'gray10'
set label 9 "+ triangle=moller_trumbore" at first 0.00134736, first 6.25825e-05 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 10 "+ torus=ferrari" at first 0.00134809, first 6.25825e-05 right offset -0.8,-1 font ',8' tc rgb 'gray10'
set label 11 "+ quadric=textbook" at first 0.00134906, first 6.25825e-05 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 12 "+ division=reciprocal" at first 0.00135095, first 6.49424e-05 left offset 0.8,3 font ',8' tc rgb 'gray10'
set label 13 "+ sphere=textbook" at first 0.00135624, first 0.025402 left offset 0.8,0 font ',8' tc rgb 'gray10'
set title 'far-and-grazing.json' font ',12'
set xrange [0.0010153:0.00527958]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
0.00131989 6.25825e-05
0.0013201 0.139827
0.00132118 0.133782
0.00134346 0.00791349
0.0013446 6.25931e-05
0.00134465 6.49424e-05
0.00134736 6.25825e-05
0.00134809 6.25825e-05
0.00134906 6.25825e-05
0.00135095 6.49424e-05
0.00135624 0.025402
e
0.0013286 6.25825e-05
e
unset multiplot
