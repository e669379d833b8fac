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
set label 2 "+ sphere=textbook" at first 0.110887, first 1.48724e-05 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 3 "+ offset=fixed" at first 0.111302, first 0.000317243 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 4 "default" at first 0.111641, first 1.50825e-07 left offset 0.8,-1 font ',8' tc rgb '#b01010'
set label 5 "+ quadric=textbook" at first 0.111864, first 7.37874e-07 left offset 0.8,1 font ',8' tc rgb 'gray10'
set label 6 "+ triangle=moller_trumbore" at first 0.112163, first 1.56368e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 7 "+ sphere=stable" at first 0.112382, first 1.90956e-07 right offset -0.8,1 font ',8' tc rgb 'gray10'
set label 8 "+ torus=ferrari" at first 0.112508, first 1.51012e-07 right offset -0.8,-1 font ',8' tc rgb 'gray10'
set label 9 "+ division=newton" at first 0.113154, first 7.48196e-07 left offset 0.8,2 font ',8' tc rgb 'gray10'
set label 10 "+ division=reciprocal" at first 0.113328, first 5.89182e-07 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 11 "fast" at first 0.129422, first 0.083769 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 12 "+ division=estimate" at first 0.180706, first 0.0849007 left offset 0.8,0 font ',8' tc rgb 'gray10'
set title 'showcase.json' font ',12'
set xrange [0.0852976:0.443548]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
0.110887 1.48724e-05
0.111302 0.000317243
0.111864 7.37874e-07
0.112163 1.56368e-07
0.112382 1.90956e-07
0.112508 1.51012e-07
0.113154 7.48196e-07
0.113328 5.89182e-07
0.129422 0.083769
0.180706 0.0849007
e
0.111641 1.50825e-07
e
unset label
set label 1 'floor 1e-09: points below it are exact (zero), staggered apart' at graph 0.02, first 1.6e-09 font ',8' tc rgb 'gray40'
set label 2 "+ division=reciprocal" at first 0.0024827, first 3.33333e-12 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 3 "+ division=estimate" at first 0.00248666, first 8.37295e-12 left offset 0.8,2 font ',8' tc rgb 'gray10'
set label 4 "+ triangle=moller_trumbore" at first 0.00248859, first 2.10319e-11 left offset 0.8,2 font ',8' tc rgb 'gray10'
set label 5 "+ offset=fixed" at first 0.00249117, first 0.00121314 left offset 0.8,-1 font ',8' tc rgb 'gray10'
set label 6 "+ torus=ferrari" at first 0.00249843, first 5.28298e-11 right offset -0.8,0 font ',8' tc rgb 'gray10'
set label 7 "+ division=newton" at first 0.00249986, first 1.32702e-10 left offset 0.8,2 font ',8' tc rgb 'gray10'
set label 8 "+ sphere=textbook" at first 0.00250403, first 3.33333e-12 left offset 0.8,1 font ',8' tc rgb 'gray10'
set label 9 "+ sphere=stable" at first 0.00250713, first 8.37295e-12 left offset 0.8,1 font ',8' tc rgb 'gray10'
set label 10 "default" at first 0.0025148, first 2.10319e-11 left offset 0.8,0 font ',8' tc rgb '#b01010'
set label 11 "+ quadric=textbook" at first 0.00253629, first 3.27192e-06 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 12 "fast" at first 0.00256622, first 0.00197102 left offset 0.8,0 font ',8' tc rgb 'gray10'
set title 'quadrics.json' font ',12'
set xrange [0.00190977:0.00993081]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
0.0024827 3.33333e-12
0.00248666 8.37295e-12
0.00248859 2.10319e-11
0.00249117 0.00121314
0.00249843 5.28298e-11
0.00249986 1.32702e-10
0.00250403 3.33333e-12
0.00250713 8.37295e-12
0.00253629 3.27192e-06
0.00256622 0.00197102
e
0.0025148 2.10319e-11
e
unset label
set label 1 'floor 1e-09: points below it are exact (zero), staggered apart' at graph 0.02, first 1.6e-09 font ',8' tc rgb 'gray40'
set label 2 "+ division=reciprocal" at first 0.00248533, first 3.33333e-12 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 3 "+ division=estimate" at first 0.00248865, first 8.37295e-12 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 4 "+ sphere=textbook" at first 0.00249176, first 2.10319e-11 left offset 0.8,1 font ',8' tc rgb 'gray10'
set label 5 "+ quadric=textbook" at first 0.00249263, first 5.28298e-11 left offset 0.8,1 font ',8' tc rgb 'gray10'
set label 6 "+ division=newton" at first 0.00249414, first 1.32702e-10 left offset 0.8,2 font ',8' tc rgb 'gray10'
set label 7 "+ sphere=stable" at first 0.00249614, first 3.33333e-12 right offset -0.8,0 font ',8' tc rgb 'gray10'
set label 8 "+ triangle=moller_trumbore" at first 0.00249974, first 8.37295e-12 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 9 "+ offset=fixed" at first 0.00250886, first 0.0255463 left offset 0.8,-1 font ',8' tc rgb 'gray10'
set label 10 "default" at first 0.00252173, first 2.10319e-11 left offset 0.8,0 font ',8' tc rgb '#b01010'
set label 11 "+ torus=ferrari" at first 0.00269429, first 7.78221e-08 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 12 "fast" at first 0.00270042, first 0.0255463 left offset 0.8,0 font ',8' tc rgb 'gray10'
set title 'tori.json' font ',12'
set xrange [0.00191179:0.00994131]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
0.00248533 3.33333e-12
0.00248865 8.37295e-12
0.00249176 2.10319e-11
0.00249263 5.28298e-11
0.00249414 1.32702e-10
0.00249614 3.33333e-12
0.00249974 8.37295e-12
0.00250886 0.0255463
0.00269429 7.78221e-08
0.00270042 0.0255463
e
0.00252173 2.10319e-11
e
unset label
set label 1 'floor 1e-09: points below it are exact (zero), staggered apart' at graph 0.02, first 1.6e-09 font ',8' tc rgb 'gray40'
set label 2 "+ offset=fixed" at first 0.0019697, first 0.133782 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 3 "fast" at first 0.00197305, first 0.128897 right offset -0.8,0 font ',8' tc rgb 'gray10'
set label 4 "+ sphere=textbook" at first 0.00198997, first 0.0246184 left offset 0.8,-1 font ',8' tc rgb 'gray10'
set label 5 "+ torus=ferrari" at first 0.00200935, first 6.25825e-05 left offset 0.8,-1 font ',8' tc rgb 'gray10'
set label 6 "+ quadric=textbook" at first 0.00200954, first 6.25825e-05 left offset 0.8,1 font ',8' tc rgb 'gray10'
set label 7 "+ sphere=stable" at first 0.00201471, first 6.25931e-05 right offset -0.8,0 font ',8' tc rgb 'gray10'
set label 8 "+ division=estimate" at first 0.00202556, first 0.0303038 left offset 0.8,0 font ',8' tc rgb 'gray10'
set label 9 "+ triangle=moller_trumbore" at first 0.00202981, first 6.25825e-05 left offset 0.8,2 font ',8' tc rgb 'gray10'
set label 10 "default" at first 0.00203071, first 6.25825e-05 left offset 0.8,-2 font ',8' tc rgb '#b01010'
set label 11 "+ division=newton" at first 0.00204238, first 6.55451e-05 right offset -0.8,1 font ',8' tc rgb 'gray10'
set label 12 "+ division=reciprocal" at first 0.00204991, first 6.49424e-05 left offset 0.8,3 font ',8' tc rgb 'gray10'
set title 'far-and-grazing.json' font ',12'
set xrange [0.00151515:0.00787879]
plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', '-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'
0.0019697 0.133782
0.00197305 0.128897
0.00198997 0.0246184
0.00200935 6.25825e-05
0.00200954 6.25825e-05
0.00201471 6.25931e-05
0.00202556 0.0303038
0.00202981 6.25825e-05
0.00204238 6.55451e-05
0.00204991 6.49424e-05
e
0.00203071 6.25825e-05
e
unset multiplot
